#include "core/analysis/plot_spec.h"
#include "core/analysis/variants.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    Diagnostics check(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics found;
        auto settings = analysis::readVariantSettings(experiment, found);
        if (!settings) {
            found.append(settings.errors());
            return found;
        }
        auto child = analysis::findChild(context.project, experiment, settings->experiment,
            QStringLiteral("experiment '%1': analysis.experiment").arg(experiment.name));
        if (!child)
            found.append(child.errors());
        return found;
    }

} // namespace

ExperimentKind variantsKind()
{
    return {
        .name = "variants",
        .title = "Variants",
        .description = "runs a child under named sets of parameter values and overlays one of its outputs",
        .hasChildren = true,
        .settings = analysis::variantsSettings(),
        .check = check,
        .run = [](const RunContext& c, const Experiment& e) {
            return analysis::runVariants(c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live);
        },
        .plot = analysis::variantsPlot,
    };
}

} // namespace paynter::kinds
