#include "core/experiment/repeated_transient.h"

#include "core/io/library.h"
#include "core/model/flatten.h"

namespace paynter {

namespace {

    // The experiment's own parameters, then the caller's: what runTransient compiles with.
    QMap<QString, QString> combinedParameters(
        const Experiment& experiment, const QMap<QString, QString>& overrides)
    {
        QMap<QString, QString> combined = experiment.parameters;
        for (auto it = overrides.begin(); it != overrides.end(); ++it)
            combined.insert(it.key(), it.value());
        return combined;
    }

} // namespace

RepeatedTransient::RepeatedTransient(
    Project flat, Experiment experiment, QMap<QString, QString> parameters, CompiledModel model)
    : m_flat(std::move(flat))
    , m_experiment(std::move(experiment))
    , m_parameters(std::move(parameters))
    , m_model(std::move(model))
{
}

std::optional<RepeatedTransient> RepeatedTransient::prepare(const Project& project,
    const Experiment& experiment, const QMap<QString, QString>& firstOverrides,
    const QString& sourceDirectory)
{
    if (experiment.kind != QLatin1String("transient"))
        return std::nullopt;
    // As runExperiment does: the experiment's model flattened becomes the main graph.
    Project flat = project;
    Experiment selected = experiment;
    if (!experiment.model.isEmpty() || !isFlat(project.graph)) {
        auto flattened = io::flattenProject(project, experiment.model, sourceDirectory);
        if (!flattened)
            return std::nullopt;
        flat = std::move(flattened->project);
        for (auto& e : flat.experiments)
            e.model.clear();
        selected.model.clear();
    }
    QMap<QString, QString> parameters = combinedParameters(selected, firstOverrides);
    auto model = CompiledModel::build(flat, parameters, QString(), sourceDirectory);
    if (!model)
        return std::nullopt;
    return RepeatedTransient(
        std::move(flat), std::move(selected), std::move(parameters), std::move(model.value()));
}

std::optional<Result<ExperimentResult>> RepeatedTransient::run(
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, LiveResult* live) const
{
    const QMap<QString, QString> parameters = combinedParameters(m_experiment, overrides);
    if (parameters.keys() != m_parameters.keys())
        return std::nullopt;
    QMap<QString, QString> changed;
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
        if (it.value() != m_parameters.value(it.key()))
            changed.insert(it.key(), it.value());
    std::optional<CompiledModel> model = m_model.withParameters(changed);
    if (!model)
        return std::nullopt;
    return runCompiledTransient(m_flat, m_experiment, *model, cancel, live);
}

} // namespace paynter
