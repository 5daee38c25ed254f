#pragma once
// Structural checks of a graph that do not need causality: names, port connections,
// signal inputs, sensor settings. Each problem names the element or bond.
#include "core/model/graph.h"
#include "core/util/diagnostic.h"

namespace paynter {

Diagnostics validateStructure(const Graph& graph);

// Human-readable reference to a bond for messages: "bond 3 (Se1 -> J1)".
QString describeBond(const Graph& graph, const Bond& bond); // bondSubject(...).text()
Subject bondSubject(const Graph& graph, const Bond& bond);
Subject describeElement(const Element& element);

bool isValidName(const QString& name);
// Dot-separated valid names ("pzt.Kp"), as flattening produces.
bool isValidHierarchicalName(const QString& name);

} // namespace paynter
