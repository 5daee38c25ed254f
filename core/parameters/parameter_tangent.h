#pragma once
// How every entry of the parameter table moves when one entry moves: the tangent
// d value(i) / d value(base) for all i, in SI per SI. Derived parameters (formulas of
// others, "spring.C = 1/k") follow their inputs, so a sensitivity to k includes the
// dependence through spring.C.
//
// Exact: each formula is differentiated symbolically (core/expression/calculus) and the
// derivatives, evaluated at the table's values, are chained in dependency order. The base
// entry's own formula is cut (its tangent is 1), as an override of the base by a number
// cuts it, so the tangent is the derivative of exactly what a finite difference varies.
#include "core/parameters/parameter_table.h"

#include <vector>

namespace paynter::params {

// One entry per entry of the table; 0 for entries that do not depend on `base`.
std::vector<double> tableTangent(const ParameterTable& table, int base);

} // namespace paynter::params
