#pragma once
// The `workspace` experiment kind: combines the strokes of several single-direction
// experiments (X, Y, Z, rotations) into the reachable workspace: the range along each axis
// and the corners of the box they span (the paper's Fig. 14). A symmetric design reaches
// the stroke in both senses, so its interval is [-stroke, +stroke] and its range twice the
// stroke; otherwise the interval runs from 0 to the stroke.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "axes": [ { "axis": "x", "experiment": "sine_x", "metric": "stroke", "symmetric": true, "unit": "um" },
//               ... ],
//     "threads": 0 }
// Metrics: range_<axis> in SI. CSV: one row per corner (2^axes rows), one column per axis,
// in the axis's display unit; the first axis varies slowest.
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

struct WorkspaceAxis {
    QString axis; // "x", "y", "z", "rx", ...: names the metric range_<axis> and the column
    QString experiment; // the child that measures it
    QString metric; // the child's metric holding the stroke
    bool symmetric = false;
    QString unit; // display unit of the corners; "" = the metric's SI unit
};

// The settings a `workspace` experiment reads.
std::vector<kinds::SettingField> workspaceSettings();

Result<std::vector<WorkspaceAxis>> readWorkspaceSettings(const Experiment& experiment, Diagnostics& notes);

// `live`, when given, receives the box of the axes finished so far as each axis finishes.
Result<ExperimentResult> runWorkspace(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
