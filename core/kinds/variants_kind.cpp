#include "core/analysis/plot_spec.h"
#include "core/analysis/variants.h"
#include "core/kinds/study_check.h"

namespace paynter::kinds {

ExperimentKind variantsKind()
{
    return {
        .name = "variants",
        .title = "Variants",
        .description = "runs a child under named sets of parameter values and overlays one of its outputs",
        .hasChildren = true,
        .settings = analysis::variantsSettings(),
        .check
        = [](const RunContext& c,
              const Experiment& e) { return checkSettingsAndChild(c, e, analysis::readVariantSettings); },
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runVariants(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::variantsPlot,
    };
}

} // namespace paynter::kinds
