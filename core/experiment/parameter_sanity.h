#pragma once
// Physical sanity of parameter values, checked once the parameter table is evaluated and
// before anything is simulated: a zero or negative mass or capacitance turns the state
// equations into a division by zero or an unstable system, and is far better reported
// here, naming the element and the value, than as a solver failure at some time later.
#include "core/equations/equation_system.h"
#include "core/model/graph.h"
#include "core/util/diagnostic.h"

namespace paynter {

// Errors: a C whose C, or an I whose I, is not positive (when its law uses it; the linear
// law always does). Warnings: a negative resistance, which supplies energy instead of
// dissipating it. Locations are "element 'NAME'".
Diagnostics checkParameterValues(const Graph& graph, const equations::EquationSystem& system);

} // namespace paynter
