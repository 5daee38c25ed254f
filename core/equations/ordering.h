#pragma once
// Orders the equations so that each is evaluated after what it uses: strongly connected
// components of the dependency graph (Tarjan, iterative so that 100,000-element chains
// cannot overflow the stack). A component of more than one equation, or an implicit
// equation, is an algebraic loop solved simultaneously.
#include "core/equations/equation_system.h"
#include "core/util/diagnostic.h"

namespace paynter::equations {

// Fills system.blocks. Errors if a variable has no equation or more than one.
Diagnostics sortEquations(EquationSystem& system);

} // namespace paynter::equations
