#pragma once
// Runs a transient experiment: compiles the project with the experiment's and the
// caller's parameter overrides, simulates, and collects the outputs in display units.
#include "core/experiment/compiled_model.h"
#include "core/solve/simulation.h"

#include <QJsonObject>

namespace paynter {

struct OutputColumn {
    QString name;
    QString unit;        // display unit ("" = SI)
    double scale = 1.0;  // SI value = scale * displayed value
    std::vector<double> values; // in the display unit
    QString siUnit {};   // the quantity's SI unit from its domain ("m/s"); "" if unknown
};

// A secondary table of a result (the modes of a linear analysis, the time record of a
// sweep, ...): written as NAME_<table>.csv and into NAME.json under "tables".
struct ResultTable {
    QString name;
    std::vector<OutputColumn> columns; // values in each column's unit; scale unused
};

struct ExperimentResult {
    QString experiment;
    QString kind;
    QString independentName = QStringLiteral("time");
    QString independentUnit = QStringLiteral("s");
    std::vector<double> independent;
    std::vector<OutputColumn> columns;
    QJsonObject metrics; // NAME -> {"value": SI number, "unit": SI unit}
    // Optional text column written first in NAME.csv, one label per row of `independent`
    // (a sensitivity ranking's parameter names); its header is `labelName`, without a unit.
    QString labelName;
    QStringList labels;
    // Further text columns written after the numeric ones in NAME.csv (a sensitivity's
    // method per metric): header and one entry per row of `independent`.
    std::vector<std::pair<QString, QStringList>> textColumns {};
    std::vector<ResultTable> tables; // kind-specific extra tables
    QJsonObject details;             // kind-specific extra JSON (written under "details" when not empty)
    solve::SolverStatistics statistics;
    Diagnostics notes;
};

class LiveResult;

// Simulates the experiment's model (Experiment::model, "" = the main graph), flattening
// submodels first; library components are searched in `sourceDirectory` first. `live`,
// when given, receives the rows as they are computed.
Result<ExperimentResult> runTransient(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    const QString& sourceDirectory = {}, LiveResult* live = nullptr);

struct CompiledModel;

// runTransient on a model already compiled for `project` (flat) with the experiment's and
// the caller's parameters: studies compile once and change only values between points
// (CompiledModel::withParameters).
Result<ExperimentResult> runCompiledTransient(const Project& project, const Experiment& experiment, CompiledModel& model,
    const std::atomic<bool>* cancel = nullptr, LiveResult* live = nullptr);

// Runs any experiment kind this version knows. `sourceDirectory` is the folder of the
// project file: analyses resolve relative file names (a fit's measured data) against it,
// and library components are searched there first. The experiment's model is flattened
// first and becomes the main graph of the project the analysis sees; analyses made of
// child experiments (sweeps, Monte Carlo, ...) leave that to each child, which may
// simulate another model. `live` follows a transient run row by row and a study (sweep,
// Monte Carlo, workspace, variants, sensitivity) child by child; other kinds leave it empty.
Result<ExperimentResult> runExperiment(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    const QString& sourceDirectory = {}, LiveResult* live = nullptr);

} // namespace paynter
