#pragma once
// Runs a transient experiment: compiles the project with the experiment's and the
// caller's parameter overrides, simulates, and collects the outputs in display units.
#include "core/experiment/compiled_model.h"
#include "core/experiment/experiment_result.h"
#include "core/solve/simulation.h"

#include <QJsonObject>

namespace paynter {

class LiveResult;

// Simulates the experiment's model (Experiment::model, "" = the main graph), flattening
// submodels first; library components are searched in `sourceDirectory` first. `live`,
// when given, receives the rows as they are computed.
Result<ExperimentResult> runTransient(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    const QString& sourceDirectory = {}, LiveResult* live = nullptr);

// What runTransient would refuse before simulating (the model, unknown outputs and
// quantities, output units, metric settings), with its locations.
Diagnostics checkTransient(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const QString& sourceDirectory = {});

// runTransient on a model already compiled for `project` (flat) with the experiment's and
// the caller's parameters: studies compile once and change only values between points
// (CompiledModel::withParameters).
Result<ExperimentResult> runCompiledTransient(const Project& project, const Experiment& experiment,
    CompiledModel& model, const std::atomic<bool>* cancel = nullptr, LiveResult* live = nullptr);

} // namespace paynter
