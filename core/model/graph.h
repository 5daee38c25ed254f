#pragma once
// Elements and bonds of one bond graph, keyed by stable id (ordered, so iteration and
// saving are deterministic).
#include "core/model/bond.h"
#include "core/model/element.h"

#include <map>
#include <vector>

namespace paynter {

struct Graph {
    std::map<ElementId, Element> elements;
    std::map<BondId, Bond> bonds;

    bool operator==(const Graph&) const = default;

    const Element* element(ElementId id) const;
    const Element* elementByName(const QString& name) const;
    const Bond* bond(BondId id) const;
    const Bond* bondByName(const QString& name) const;
    // Bonds attached to an element, in id order.
    std::vector<BondId> bondsOf(ElementId id) const;
    ElementId nextElementId() const;
    BondId nextBondId() const;
};

} // namespace paynter
