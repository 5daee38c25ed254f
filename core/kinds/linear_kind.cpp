#include "core/analysis/linear_analysis.h"
#include "core/analysis/plot_spec.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

ExperimentKind linearKind()
{
    return {
        .name = "linear",
        .title = "Linear analysis",
        .description = "linearises the model about an operating point: modes, natural frequencies and the "
                       "frequency response (Bode)",
        .hasChildren = false,
        .settings = analysis::linearSettings(),
        .check = [](const RunContext& c,
                     const Experiment& e) { return analysis::checkLinear(c.project, e, c.overrides); },
        .run = [](const RunContext& c,
                   const Experiment& e) { return analysis::runLinear(c.project, e, c.overrides, c.cancel); },
        .plot = analysis::linearPlot,
    };
}

} // namespace paynter::kinds
