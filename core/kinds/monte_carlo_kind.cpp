#include "core/analysis/monte_carlo.h"
#include "core/analysis/plot_spec.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    // The plan's checks (child, parameters), with the settings' warnings also when it fails.
    Diagnostics checkMonteCarlo(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics found;
        if (auto settings = analysis::readMonteCarloSettings(experiment, found); !settings) {
            found.append(settings.errors());
            return found;
        }
        auto plan = analysis::planMonteCarlo(
            context.project, experiment, context.overrides, context.sourceDirectory);
        return plan ? plan->notes : plan.errors();
    }

} // namespace

ExperimentKind monteCarloKind()
{
    return {
        .name = "monte_carlo",
        .title = "Monte Carlo",
        .description = "samples parameters within their tolerances, runs a child per sample and reports the "
                       "metrics' statistics",
        .hasChildren = true,
        .settings = analysis::monteCarloSettings(),
        .check = checkMonteCarlo,
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runMonteCarlo(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::monteCarloPlot,
        .shards = { analysis::planMonteCarlo, analysis::aggregateMonteCarlo },
    };
}

} // namespace paynter::kinds
