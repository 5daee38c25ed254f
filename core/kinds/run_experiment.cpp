#include "core/kinds/run_experiment.h"

#include "core/io/library.h"
#include "core/kinds/experiment_kinds.h"
#include "core/model/flatten.h"

namespace paynter {

namespace {

    Subject where(const Experiment& experiment)
    {
        return Subject::experiment(experiment.name);
    }

    Result<const kinds::ExperimentKind*> kindOf(const Experiment& experiment)
    {
        if (const auto* kind = kinds::findExperimentKind(experiment.kind))
            return kind;
        return Result<const kinds::ExperimentKind*>::failure(where(experiment),
            QStringLiteral("unknown experiment kind '%1' (this version runs: %2)")
                .arg(experiment.kind, kinds::experimentKindNames().join(QStringLiteral(", "))));
    }

    // The project with the experiment's model flattened into its main graph, or nullopt when
    // the kind sees the project as it is (a study; a flat main graph).
    Result<std::optional<Project>> flattenedFor(
        const kinds::ExperimentKind& kind, const kinds::RunContext& context, const Experiment& experiment)
    {
        if (kind.hasChildren || (experiment.model.isEmpty() && isFlat(context.project.graph)))
            return std::optional<Project>();
        auto flat = io::flattenProject(context.project, experiment.model, context.sourceDirectory);
        if (!flat)
            return Result<std::optional<Project>>(flat.errors());
        for (auto& e : flat->project.experiments)
            e.model.clear();
        return std::optional<Project>(std::move(flat->project));
    }

} // namespace

Result<ExperimentResult> runExperiment(const kinds::RunContext& context, const Experiment& experiment)
{
    auto kind = kindOf(experiment);
    if (!kind)
        return Result<ExperimentResult>(kind.errors());
    auto flat = flattenedFor(*kind.value(), context, experiment);
    if (!flat)
        return Result<ExperimentResult>(flat.errors());
    if (!flat->has_value())
        return kind.value()->run(context, experiment);
    Experiment selected = experiment;
    selected.model.clear();
    const kinds::RunContext flatContext { **flat, context.overrides, context.cancel, context.sourceDirectory,
        context.live, context.pool };
    return kind.value()->run(flatContext, selected);
}

Result<ExperimentResult> runExperiment(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live)
{
    return runExperiment(kinds::RunContext { project, overrides, cancel, sourceDirectory, live }, experiment);
}

Diagnostics checkExperiment(const kinds::RunContext& context, const Experiment& experiment)
{
    auto kind = kindOf(experiment);
    if (!kind)
        return kind.errors();
    Diagnostics found;
    auto flat = flattenedFor(*kind.value(), context, experiment);
    if (!flat) {
        found.append(flat.errors());
        return found;
    }
    if (!flat->has_value()) {
        found.append(kind.value()->check(context, experiment));
        return found;
    }
    Experiment selected = experiment;
    selected.model.clear();
    const kinds::RunContext flatContext { **flat, context.overrides, context.cancel, context.sourceDirectory,
        context.live, context.pool };
    found.append(kind.value()->check(flatContext, selected));
    return found;
}

} // namespace paynter
