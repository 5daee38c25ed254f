#include "core/model/graph_index.h"

namespace paynter {

GraphIndex::GraphIndex(const Graph& graph)
{
    m_bonds.reserve(graph.elements.size());
    for (const auto& [id, bond] : graph.bonds) {
        m_bonds[bond.from.element].push_back(id);
        if (bond.to.element != bond.from.element)
            m_bonds[bond.to.element].push_back(id);
    }
}

const std::vector<BondId>& GraphIndex::bondsOf(ElementId element) const
{
    const auto it = m_bonds.find(element);
    return it == m_bonds.end() ? m_none : it->second;
}

} // namespace paynter
