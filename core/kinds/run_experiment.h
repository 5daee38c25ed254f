#pragma once
// Runs or checks an experiment of any kind, through the table of kinds
// (core/kinds/experiment_kinds.h). The experiment's model is flattened first and becomes
// the main graph of the project the kind sees; a study (a kind with children) leaves that
// to each child, which may simulate another model of the project.
#include "core/kinds/experiment_kind.h"

namespace paynter {

// `sourceDirectory` is the folder of the project file: kinds resolve relative file names (a
// fit's measured data) against it, and library components are searched there first. `live`
// follows a transient run row by row and a study child by child; other kinds leave it empty.
Result<ExperimentResult> runExperiment(const kinds::RunContext& context, const Experiment& experiment);
Result<ExperimentResult> runExperiment(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    const QString& sourceDirectory = {}, LiveResult* live = nullptr);

// Everything a run of the experiment would refuse before it starts computing, located as the
// run would locate it (an unknown kind or key, a settings value out of range, a child that
// does not exist, an unknown output), and the warnings it would give. Nothing is simulated.
Diagnostics checkExperiment(const kinds::RunContext& context, const Experiment& experiment);

} // namespace paynter
