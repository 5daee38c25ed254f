#pragma once
// What a user asks to record and how a simulation is run.
#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QStringList>

#include <limits>
#include <vector>

namespace paynter {

struct OutputSpec {
    QString name;
    QString quantity; // "C1.e", "C1.f", "C1.state", "TF1.p2.f", "<bond>.e", "<signal block>"
    QString unit; // display unit; "" = SI
    bool operator==(const OutputSpec&) const = default;
};

// Auto: the exact solver for linear time-invariant models (core/solve/exact_linear), CVODE
// BDF otherwise; Exact: the exact solver or an error saying why the model is not linear.
// The Arkode methods are ARKODE's L-stable implicit Runge-Kutta methods
// (core/solve/arkode_solver.h).
enum class SolverMethod { Auto, Exact, Adams, Bdf, Rk4, ArkodeEsdirk, ArkodeSdirk, ArkodeKvaerno };
enum class LinearSolverKind { Auto, Dense, Band };

struct SolverSettings {
    SolverMethod method = SolverMethod::Auto;
    LinearSolverKind linearSolver = LinearSolverKind::Auto;
    double relTol = 1e-6;
    double absTol = 1e-9;
    double maxStep = 0.0; // 0 = no limit
    long maxSteps = 100000; // per output interval
    int rk4Substeps = 10; // RK4 steps per output interval
    bool operator==(const SolverSettings&) const = default;
};

// A number computed from an experiment's result, e.g. the stroke of an output.
struct MetricSpec {
    QString name; // key in the result JSON
    QString kind; // stroke, max, min, final, overshoot, settling_time, rise_time, peak_time, rms, ...
    QString output; // the OutputSpec it reads (transient metrics)
    double from = -std::numeric_limits<double>::infinity(); // time window
    double to = std::numeric_limits<double>::infinity();
    QMap<QString, QString> options; // kind-specific: "band" for settling_time, ...
    bool operator==(const MetricSpec&) const = default;
};

struct Experiment {
    QString name;
    QString kind = QStringLiteral("transient");
    QString description;
    double start = 0.0;
    double stop = 1.0;
    double outputInterval = 0.01;
    SolverSettings solver;
    QStringList outputs; // names of OutputSpecs; empty = all
    QMap<QString, QString> parameters; // overrides for this experiment: name -> expression
    QString model; // which model of the project to simulate; "" = the main graph
    std::vector<MetricSpec> metrics;
    QJsonObject analysis; // kind-specific settings (linear, parameter_sweep, ...), read by the analysis
    bool operator==(const Experiment&) const = default;
};

QString methodName(SolverMethod m);
// Also takes "cvode-adams" and "cvode-bdf", the names results give the CVODE methods.
bool methodFromName(const QString& name, SolverMethod& m);

} // namespace paynter
