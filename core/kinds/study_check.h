#pragma once
// The check most studies share: their settings read (with the reader's warnings), and the
// child experiment they name found, without a cycle back to the study.
#include "core/analysis/parallel_children.h"
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

template <class Settings>
Diagnostics checkSettingsAndChild(const RunContext& context, const Experiment& experiment,
    Result<Settings> (*read)(const Experiment&, Diagnostics&))
{
    Diagnostics found;
    auto settings = read(experiment, found);
    if (!settings) {
        found.append(settings.errors());
        return found;
    }
    auto child = analysis::findChild(context.project, experiment, settings->experiment,
        Subject::experiment(experiment.name, QStringLiteral("analysis.experiment")));
    if (!child)
        found.append(child.errors());
    return found;
}

} // namespace paynter::kinds
