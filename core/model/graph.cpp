#include "core/model/graph.h"

namespace paynter {

const Element* Graph::element(ElementId id) const
{
    const auto it = elements.find(id);
    return it == elements.end() ? nullptr : &it->second;
}

const Element* Graph::elementByName(const QString& name) const
{
    for (const auto& [id, e] : elements)
        if (e.name == name)
            return &e;
    return nullptr;
}

const Bond* Graph::bond(BondId id) const
{
    const auto it = bonds.find(id);
    return it == bonds.end() ? nullptr : &it->second;
}

const Bond* Graph::bondByName(const QString& name) const
{
    for (const auto& [id, b] : bonds)
        if (!b.name.isEmpty() && b.name == name)
            return &b;
    return nullptr;
}

std::vector<BondId> Graph::bondsOf(ElementId id) const
{
    std::vector<BondId> result;
    for (const auto& [bondId, b] : bonds)
        if (b.from.element == id || b.to.element == id)
            result.push_back(bondId);
    return result;
}

ElementId Graph::nextElementId() const
{
    return ElementId { elements.empty() ? 1u : elements.rbegin()->first.value + 1 };
}

BondId Graph::nextBondId() const
{
    return BondId { bonds.empty() ? 1u : bonds.rbegin()->first.value + 1 };
}

} // namespace paynter
