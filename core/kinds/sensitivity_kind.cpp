#include "core/analysis/plot_spec.h"
#include "core/analysis/sensitivity.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    Diagnostics check(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics found;
        auto settings = analysis::readSensitivitySettings(experiment, found);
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

ExperimentKind sensitivityKind()
{
    return {
        .name = "sensitivity",
        .title = "Sensitivity",
        .description = "normalised sensitivities d ln(metric) / d ln(parameter) of a child's metrics, ranked as a tornado chart",
        .hasChildren = true,
        .settings = analysis::sensitivitySettings(),
        .check = check,
        .run = [](const RunContext& c, const Experiment& e) {
            return analysis::runSensitivity(c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live);
        },
        .plot = analysis::sensitivityPlot,
    };
}

} // namespace paynter::kinds
