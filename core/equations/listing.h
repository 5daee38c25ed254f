#pragma once
// A readable listing of the equations in the user's names, in evaluation order, like
// 20-sim's equation view: plain text or LaTeX.
#include "core/equations/equation_system.h"

namespace paynter::equations {

enum class ListingFormat { Text, Latex };

QString listing(const EquationSystem& system, ListingFormat format);

} // namespace paynter::equations
