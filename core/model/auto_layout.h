#pragma once
// Places the elements of a graph that has no positions (an imported model): a layered
// layout, breadth first over bonds and signal connections from the most connected element,
// one column per layer, each column centred. Simple and deterministic; the user tidies up.
#include "core/model/graph.h"

namespace paynter {

inline constexpr double kLayoutColumnSpacing = 140.0;
inline constexpr double kLayoutRowSpacing = 90.0;

// Sets every element's position. Unconnected parts follow each other to the right.
void layoutGraph(Graph& graph);

// True when a graph of two or more elements has every element at the same place: a file
// written without positions (by hand, by another tool), which the editor lays out.
bool lacksLayout(const Graph& graph);

} // namespace paynter
