#include "core/analysis/parameter_sweep.h"
#include "core/analysis/plot_spec.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    // The plan's checks (child, parameters), with the settings' warnings also when it fails.
    Diagnostics checkParameterSweep(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics found;
        if (auto settings = analysis::readSweepSettings(experiment, found); !settings) {
            found.append(settings.errors());
            return found;
        }
        auto plan = analysis::planParameterSweep(
            context.project, experiment, context.overrides, context.sourceDirectory);
        return plan ? plan->notes : plan.errors();
    }

} // namespace

ExperimentKind parameterSweepKind()
{
    return {
        .name = "parameter_sweep",
        .title = "Parameter sweep",
        .description = "runs a child experiment over a grid of one or two parameters and tabulates its "
                       "metrics (a load curve)",
        .hasChildren = true,
        .settings = analysis::parameterSweepSettings(),
        .check = checkParameterSweep,
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runParameterSweep(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::parameterSweepPlot,
        .shards = { analysis::planParameterSweep, analysis::aggregateParameterSweep },
    };
}

} // namespace paynter::kinds
