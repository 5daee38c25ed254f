#pragma once
// Sequential causality assignment (SCAP): sources first, then storage elements in
// preferred integral causality, then resistors, then any bond still open, propagating
// through junctions, transformers and gyrators after each choice. Conflicts are reported
// naming the elements and bonds involved. Derivative causality is not an error: the
// equation builder handles it.
#include "core/model/graph.h"
#include "core/util/result.h"

#include <map>
#include <vector>

namespace paynter::causality {

enum class End { Tail, Head }; // Tail = the bond's `from` element, Head = its `to` element

struct Assignment {
    // Which end of each bond sets its effort. The causal stroke is drawn at the other end.
    std::map<BondId, End> effortSetter;
    std::vector<ElementId> integralStorage;
    std::vector<ElementId> derivativeStorage;
    // Elements and bonds whose causality was an arbitrary choice (R elements, open loops).
    std::vector<ElementId> arbitraryElements;
    std::vector<BondId> arbitraryBonds;

    End strokeEnd(BondId bond) const { return effortSetter.at(bond) == End::Tail ? End::Head : End::Tail; }
    // True when the element at the given end of the bond sets the bond's effort.
    bool setsEffort(BondId bond, End end) const { return effortSetter.at(bond) == end; }
    bool isDerivative(ElementId storage) const;
};

// Expects a graph that passed validateStructure().
Result<Assignment> assign(const Graph& graph);

} // namespace paynter::causality
