#include "core/analysis/plot_spec.h"
#include "core/experiment/transient.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

ExperimentKind transientKind()
{
    return {
        .name = "transient",
        .title = "Transient",
        .description = "simulates the model over time and records its outputs (with metrics such as stroke, "
                       "overshoot, settling time)",
        .hasChildren = false,
        .settings = {}, // a transient is set by the experiment's time span, solver, outputs and metrics
        .check
        = [](const RunContext& c,
              const Experiment& e) { return checkTransient(c.project, e, c.overrides, c.sourceDirectory); },
        .run =
            [](const RunContext& c, const Experiment& e) {
                return runTransient(c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live);
            },
        .plot = analysis::columnsPlot,
    };
}

} // namespace paynter::kinds
