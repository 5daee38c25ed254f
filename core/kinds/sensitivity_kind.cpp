#include "core/analysis/plot_spec.h"
#include "core/analysis/sensitivity.h"
#include "core/kinds/study_check.h"

namespace paynter::kinds {

ExperimentKind sensitivityKind()
{
    return {
        .name = "sensitivity",
        .title = "Sensitivity",
        .description = "normalised sensitivities d ln(metric) / d ln(parameter) of a child's metrics, ranked "
                       "as a tornado chart",
        .hasChildren = true,
        .settings = analysis::sensitivitySettings(),
        .check
        = [](const RunContext& c,
              const Experiment& e) { return checkSettingsAndChild(c, e, analysis::readSensitivitySettings); },
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runSensitivity(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::sensitivityPlot,
    };
}

} // namespace paynter::kinds
