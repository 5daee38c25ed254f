#include "core/equations/equation_system.h"

namespace paynter::equations {

int EquationSystem::addVariable(const QString& name, VariableKind kind, const QString& origin)
{
    const int index = static_cast<int>(variables.size());
    variables.push_back({ name, kind, origin });
    m_byName.insert(name, index);
    return index;
}

int EquationSystem::findVariable(const QString& nameOrAlias) const
{
    if (const auto it = m_byName.find(nameOrAlias); it != m_byName.end())
        return it.value();
    if (const auto it = aliases.find(nameOrAlias); it != aliases.end())
        return it.value();
    return -1;
}

const Equation* EquationSystem::equationFor(int variable) const
{
    for (const auto& eq : equations)
        if (eq.target == variable)
            return &eq;
    return nullptr;
}

std::vector<std::vector<QString>> EquationSystem::loops() const
{
    std::vector<std::vector<QString>> result;
    for (const auto& block : blocks) {
        if (!block.simultaneous)
            continue;
        std::vector<QString> names;
        for (int eq : block.equations)
            names.push_back(variables[equations[eq].target].name);
        result.push_back(std::move(names));
    }
    return result;
}

} // namespace paynter::equations
