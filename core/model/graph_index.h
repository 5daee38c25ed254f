#pragma once
// Which bonds touch which element, built once in linear time, so that per-element
// questions during validation and equation building do not scan every bond (which would
// make a 100,000-element chain quadratic).
#include "core/model/graph.h"

#include <unordered_map>
#include <vector>

namespace paynter {

class GraphIndex {
public:
    explicit GraphIndex(const Graph& graph);

    // Bonds attached to the element, in bond id order (a bond joining an element to
    // itself appears once).
    const std::vector<BondId>& bondsOf(ElementId element) const;

private:
    std::unordered_map<ElementId, std::vector<BondId>> m_bonds;
    std::vector<BondId> m_none;
};

} // namespace paynter
