#include "core/kinds/experiment_kinds.h"

namespace paynter::kinds {

// Each kind describes itself in core/kinds/<kind>_kind.cpp.
ExperimentKind transientKind();
ExperimentKind linearKind();
ExperimentKind sweepResponseKind();
ExperimentKind parameterSweepKind();
ExperimentKind monteCarloKind();
ExperimentKind workspaceKind();
ExperimentKind sensitivityKind();
ExperimentKind variantsKind();
ExperimentKind fitKind();

const std::vector<ExperimentKind>& experimentKinds()
{
    static const std::vector<ExperimentKind> table { transientKind(), linearKind(), sweepResponseKind(),
        parameterSweepKind(), monteCarloKind(), workspaceKind(), sensitivityKind(), variantsKind(),
        fitKind() };
    return table;
}

const ExperimentKind* findExperimentKind(const QString& name)
{
    for (const ExperimentKind& kind : experimentKinds())
        if (kind.name == name)
            return &kind;
    return nullptr;
}

QStringList experimentKindNames()
{
    QStringList names;
    for (const ExperimentKind& kind : experimentKinds())
        names << kind.name;
    return names;
}

} // namespace paynter::kinds
