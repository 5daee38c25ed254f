#pragma once
// Internal to flattening: an instance's override is written in the graph that holds the
// instance, but its table entry lives inside the instance, where a name may mean
// something else. Such names are rewritten to the fully qualified entry they meant.
#include "core/model/graph.h"
#include "core/parameters/parameter_table.h"
#include "core/util/diagnostic.h"

#include <map>
#include <optional>
#include <vector>

namespace paynter {

// (element, parameter) -> the scope its override was written in.
using ElementScopes = std::map<std::pair<ElementId, QString>, QString>;

// parameterScope[i]: the scope entry i's expression was written in (nullopt: its own).
void rewriteOverrideScopes(Graph& graph, std::vector<params::Parameter>& parameters,
    const std::vector<std::optional<QString>>& parameterScope, const ElementScopes& elementScopes,
    Diagnostics& errors);

} // namespace paynter
