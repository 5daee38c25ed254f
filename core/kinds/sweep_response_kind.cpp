#include "core/analysis/chirp_response.h"
#include "core/analysis/plot_spec.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

namespace {

    Diagnostics checkSweepResponse(const RunContext& context, const Experiment& experiment)
    {
        Diagnostics notes;
        auto settings = analysis::readSweepResponseSettings(experiment, notes);
        if (!settings) {
            notes.append(settings.errors());
            return notes;
        }
        QString recorded, gate;
        auto driven = analysis::chirpProject(
            context.project, settings.value(), Subject::experiment(experiment.name), recorded, gate);
        if (!driven)
            return driven.errors();
        return notes;
    }

} // namespace

ExperimentKind sweepResponseKind()
{
    return {
        .name = "sweep_response",
        .title = "Sine sweep response",
        .description
        = "drives the model with a sine sweep and estimates its frequency response from the simulated record",
        .hasChildren = false,
        .settings = analysis::sweepResponseSettings(),
        .check = checkSweepResponse,
        .run =
            [](const RunContext& c, const Experiment& e) {
                return analysis::runSweepResponse(c.project, e, c.overrides, c.cancel, c.live);
            },
        .plot = analysis::sweepResponsePlot,
    };
}

} // namespace paynter::kinds
