#pragma once
// Evaluates an expression (a parameter name or a formula such as "k_e*2") over a built
// parameter table, with the table's global scope, as analyses need for options that name
// parameters.
#include "core/parameters/parameter_table.h"

namespace paynter::analysis {

// The SI value of `expression`; errors name `where` (the setting that holds the expression).
Result<double> evaluateOverTable(
    const params::ParameterTable& table, const QString& expression, const Subject& where);

} // namespace paynter::analysis
