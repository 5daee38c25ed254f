#include "core/analysis/plot_spec.h"
#include "core/analysis/workspace.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    Diagnostics checkWorkspace(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics found;
        auto axes = analysis::readWorkspaceSettings(experiment, found);
        if (!axes) {
            found.append(axes.errors());
            return found;
        }
        for (std::size_t i = 0; i < axes->size(); ++i) {
            auto child = analysis::findChild(context.project, experiment, axes.value()[i].experiment,
                Subject::experiment(experiment.name, QStringLiteral("analysis.axes[%1].experiment").arg(i)));
            if (!child)
                found.append(child.errors());
        }
        return found;
    }

} // namespace

ExperimentKind workspaceKind()
{
    return {
        .name = "workspace",
        .title = "Workspace",
        .description
        = "combines the strokes of single-direction experiments into the reachable box and its corners",
        .hasChildren = true,
        .settings = analysis::workspaceSettings(),
        .check = checkWorkspace,
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runWorkspace(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::workspacePlot,
    };
}

} // namespace paynter::kinds
