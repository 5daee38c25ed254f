#pragma once
// Child experiments of an analysis (the transient a sweep repeats, the experiments a
// workspace combines): found by name with a check that no chain of analyses leads back to
// itself, and run at many parameter points in parallel. Every point runs on its own copy
// of the compiled model (a transient child is compiled once and copied with its values
// changed, core/experiment/repeated_transient.h; other kinds compile their own), so points
// share nothing mutable and their results do not depend on the number of threads.
#include "core/analysis/worker_pool.h"
#include "core/experiment/transient.h"
#include "core/kinds/setting_field.h"

#include <QMap>
#include <QStringList>

#include <atomic>
#include <functional>
#include <vector>

namespace paynter::analysis {

// What an analysis keeps of one child run.
struct PointResult {
    Metrics metrics; // the child's
    std::vector<double> times; // time base of the requested output, when one was requested
    QString timesName, timesUnit; // what the time base is ("time", "s"; "frequency", "Hz" for a linear child)
    std::vector<double> series; // the requested output, in its display unit
    QString seriesUnit;
    solve::SolverStatistics statistics;
    Diagnostics notes;
};

// The settings every study has: its child experiment, and its worker threads.
kinds::SettingField childExperimentSetting(const QString& help = QStringLiteral("the child experiment"));
kinds::SettingField threadsSetting();

// The names of the experiments an analysis runs (its "experiment" setting and the
// "experiment" of each of its "axes").
QStringList childExperimentNames(const Experiment& experiment);

// The experiment `name` as a child of `parent`. Errors (at `location`) when it does not
// exist or when following children from it leads back to `parent` ("a -> b -> a").
Result<const Experiment*> findChild(
    const Project& project, const Experiment& parent, const QString& name, const Subject& location);

// Overrides a child runs with: the parent experiment's own parameters, then the caller's.
QMap<QString, QString> parentOverrides(const Experiment& parent, const QMap<QString, QString>& overrides);

// A number as an expression that parses back to exactly the same double.
QString exactText(double value);

struct ChildRuns {
    const Project* project = nullptr;
    const Experiment* child = nullptr;
    std::vector<QMap<QString, QString>> overrides; // complete overrides of each point
    QString seriesOutput; // output to keep as PointResult::series ("" = none)
    int threads = 1; // when `pool` is null: the threads of a pool of these runs' own
    WorkerPool* pool = nullptr; // the run's pool (kinds::RunContext::pool), shared by nested studies
    const std::atomic<bool>* cancel = nullptr;
    QString sourceDirectory;
    // Called on the worker thread as each point finishes (its index here, its result), for
    // a live view; may be empty.
    std::function<void(int, const PointResult&)> onPoint {};
};

// How a study runs its one child experiment (a fit, a sensitivity study, variants): the child
// its "experiment" setting names (errors at analysis.experiment), the overrides it runs under
// (parentOverrides: the study's parameters, then the caller's), and the run's part of the
// child runs. The study adds its points to `runs`.
struct StudyChild {
    const Experiment* child = nullptr;
    QMap<QString, QString> base;
    ChildRuns runs; // project, child, threads (workerCount), pool, cancel and source folder set
};
// A malformed PAYNTER_THREADS is a warning of the study in `notes`.
Result<StudyChild> studyChild(const Project& project, const Experiment& study, const QString& childName,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    WorkerPool* pool, Diagnostics& notes);

// Runs the child at every point in parallel, on runs.pool (which the child, when it is a study
// itself, runs its own children on), else on a pool of runs.threads threads that the child's
// children share; results in point order. Errors name the
// parent (`where`) and the point (`describePoint(i)`, e.g. "point 3 (k = 120)").
Result<std::vector<PointResult>> runChildPoints(
    const ChildRuns& runs, const Subject& where, const std::function<QString(int)>& describePoint);

// A study that runs one child experiment at many points, each a set of parameter values
// (a parameter sweep, a Monte Carlo run). A shard of it runs a subset of the points.
struct PointPlan {
    Subject where {}; // the study experiment
    const Experiment* child = nullptr;
    QMap<QString, QString> base; // parentOverrides() of the study
    std::vector<std::pair<QString, QString>> parameters; // varied parameters: name, unit of their numbers
    std::vector<std::vector<double>> values; // [point][parameter], in the parameter's unit
    QString seriesOutput; // output kept per point ("" = none)
    int threads = 1;
    Diagnostics notes; // from reading the settings
    QJsonObject details; // for the result's details (seed, tolerances, ...)

    int size() const { return static_cast<int>(values.size()); }
    QMap<QString, QString> overrides(int point) const;
    QString describe(int point) const; // "point 3 (k = 120)", counting from 1
    std::vector<int> allIndices() const; // 0 .. size() - 1
    // Runs the points with the given indices in parallel; results in the same order.
    // `onPoint` (may be empty) hears of each finished point by its position in `indices`.
    // On `pool` when given (the run's), else on a pool of `threads` threads of its own.
    Result<std::vector<PointResult>> run(const Project& project, const std::vector<int>& indices,
        const std::atomic<bool>* cancel, const QString& sourceDirectory,
        const std::function<void(int, const PointResult&)>& onPoint = {}, WorkerPool* pool = nullptr) const;
};

// The table entry `name` as the child sees it (its unit and nominal value in that unit),
// or an error at `location` listing what exists.
struct TableEntry {
    QString unit;
    double nominal = 0.0; // in `unit`
    params::Parameter parameter;
};
Result<TableEntry> lookupParameter(
    const params::ParameterTable& table, const QString& name, const Subject& location);

// Fills result.independent and result.columns with one row per point: the point number
// (from 1, named `indexName`) when `indexName` is not empty, else the first varied
// parameter; then the (other) varied parameters in their units; then every child metric
// (SI; NaN where a point lacks it).
void fillPointTable(const PointPlan& plan, const std::vector<int>& indices,
    const std::vector<PointResult>& points, const QString& indexName, ExperimentResult& result);

// result's independent and columns as {"columns": [{"name", "unit"}], "rows": [[...], ...]}
// (non-finite numbers as null).
QJsonObject tableJson(const ExperimentResult& result);

// A number for JSON: null when not finite.
QJsonValue jsonNumber(double value);

// Sums the statistics of many runs (method and linear solver of the first).
solve::SolverStatistics sumStatistics(const std::vector<PointResult>& points);

// The distinct notes of all points, in point order, as warnings of the analysis.
Diagnostics collectNotes(const std::vector<PointResult>& points);

// The metrics over all points, by name, each as the first point with it reports it (its
// unit and display unit say what it is; its value is that point's).
std::vector<Metric> metricsOfAnyPoint(const std::vector<PointResult>& points);

// The value of metric `name` at a point; NaN when the point lacks it.
double metricValue(const PointResult& point, const QString& name);

// Rewrites every location of `diagnostics` as "<where>: <location>".
Diagnostics located(const Subject& where, const Diagnostics& diagnostics);

} // namespace paynter::analysis
