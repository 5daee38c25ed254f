#pragma once
// The `parameter_sweep` experiment kind: runs a child experiment at every point of a grid
// of one or two parameters and tabulates the child's metrics (the paper's load curve:
// stroke against load mass). Points run in parallel; each is independent and written into
// its own slot, so the table is the same whatever the number of threads.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "static",
//     "parameters": [ { "name": "F0", "values": [0, 5, 10] },
//                     { "name": "k", "from": 50, "to": 200, "points": 4, "spacing": "log" } ],
//     "threads": 0 }
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

struct SweepAxis {
    QString name;
    std::vector<double> values; // in the parameter's unit
    QString spacing = QStringLiteral("values"); // "linear" or "log" for a range, "values" for a list
};

struct SweepSettings {
    QString experiment;
    std::vector<SweepAxis> axes; // one or two; the first varies slowest
};

// The settings a `parameter_sweep` experiment reads.
std::vector<kinds::SettingField> parameterSweepSettings();

// Reads and checks the settings; errors are located ("experiment 'load':
// analysis.parameters[0].values"); warnings (unknown keys) go to `notes`.
Result<SweepSettings> readSweepSettings(const Experiment& experiment, Diagnostics& notes);

// The points of the sweep, checked against the project (child exists, parameters exist).
// Children compile their own `model`; library components are found from sourceDirectory.
Result<PointPlan> planParameterSweep(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& sourceDirectory = {});

// The result from the points with the given indices (a whole run: all of them, in order).
// CSV: one row per point, the first parameter as the first column, then the second
// parameter, then every child metric (SI). Metrics: NAME.min and NAME.max over the points.
// details.table holds the same table as JSON; details.parameters the varied parameters
// ({"name", "unit", "spacing"}), so a plot knows them and draws a log sweep on a log axis.
ExperimentResult aggregateParameterSweep(const PointPlan& plan, const Experiment& experiment,
    const std::vector<int>& indices, const std::vector<PointResult>& points);

// `live`, when given, receives the partial result (the points finished so far) as points finish.
Result<ExperimentResult> runParameterSweep(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
