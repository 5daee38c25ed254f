#pragma once
// A transient experiment run at many parameter points that differ only in values (the
// points of a sweep, the samples of a Monte Carlo run): flattened and compiled once, after
// which a point re-evaluates only the parameter table (CompiledModel::withParameters)
// instead of reading library components, checking, assigning causality and building
// equations again. A point's result equals runExperiment's with the same overrides, value
// for value (tests/core/experiment/test_repeated_transient).
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"

#include <atomic>
#include <optional>

namespace paynter {

class RepeatedTransient {
public:
    // nullopt when the experiment is not a transient or does not compile with the first
    // point's overrides: every point then runs on its own and reports its error.
    static std::optional<RepeatedTransient> prepare(const Project& project, const Experiment& experiment,
        const QMap<QString, QString>& firstOverrides, const QString& sourceDirectory);

    // nullopt when the point's overrides do not fit the compiled model (other names than
    // the first point's, an expression that does not apply): run it with runExperiment.
    // `live`, when given, receives the rows as they are computed.
    std::optional<Result<ExperimentResult>> run(const QMap<QString, QString>& overrides,
        const std::atomic<bool>* cancel, LiveResult* live = nullptr) const;

private:
    RepeatedTransient(
        Project flat, Experiment experiment, QMap<QString, QString> parameters, CompiledModel model);

    Project m_flat; // the experiment's model, flattened
    Experiment m_experiment; // with its model cleared: it is m_flat's main graph
    QMap<QString, QString> m_parameters; // what m_model was compiled with
    CompiledModel m_model;
};

} // namespace paynter
