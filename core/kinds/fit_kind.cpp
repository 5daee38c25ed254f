#include "core/analysis/fit.h"
#include "core/analysis/plot_spec.h"
#include "core/io/project_paths.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    Diagnostics checkFit(const RunContext& context, const Experiment& experiment)
    {
        const Subject where = Subject::experiment(experiment.name);
        Diagnostics found;
        auto settings = analysis::readFitSettings(experiment, found);
        if (!settings) {
            found.append(settings.errors());
            return found;
        }
        auto child = analysis::findChild(context.project, experiment, settings->experiment,
            where.at(QStringLiteral("analysis.experiment")));
        if (!child)
            found.append(child.errors());
        if (!context.project.output(settings->output))
            found.error(Subject::experiment(experiment.name, QStringLiteral("analysis.output")),
                QStringLiteral("no output '%1'").arg(settings->output));
        const auto data = io::resolveProjectDataFile(context.sourceDirectory, settings->data, settings->data);
        if (!data)
            found.append(analysis::located(
                Subject::experiment(experiment.name, QStringLiteral("analysis.data")), data.errors()));
        return found;
    }

} // namespace

ExperimentKind fitKind()
{
    return {
        .name = "fit",
        .title = "Parameter fit",
        .description = "estimates parameters so that a child's output matches measured data (least squares)",
        .hasChildren = true,
        .settings = analysis::fitSettings(),
        .check = checkFit,
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runFit(
                    c.project, e, c.overrides, c.cancel, c.sourceDirectory, c.live, c.pool);
            },
        .plot = analysis::fitPlot,
    };
}

} // namespace paynter::kinds
