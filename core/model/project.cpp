#include "core/model/project.h"

namespace paynter {

const Experiment* Project::experiment(const QString& experimentName) const
{
    for (const auto& e : experiments)
        if (e.name == experimentName)
            return &e;
    return nullptr;
}

const SubmodelDefinition* Project::submodel(const QString& definitionName) const
{
    for (const auto& d : submodels)
        if (d.name == definitionName)
            return &d;
    return nullptr;
}

const OutputSpec* Project::output(const QString& outputName) const
{
    for (const auto& o : outputs)
        if (o.name == outputName)
            return &o;
    return nullptr;
}

} // namespace paynter
