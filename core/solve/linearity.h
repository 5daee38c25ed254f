#pragma once
// Whether a causal model is linear and time-invariant, decided from the structure of its
// equations (no evaluation, so no point can be unlucky): the state derivatives must be
//   x' = A x + B w(t) + c
// with A, B, c built from parameters and numbers only, and w signals that depend on no
// state (source blocks, blocks fed only by them, time). Outputs may be anything: they are
// evaluated from the state, not integrated. Used to choose the exact solver
// (core/solve/exact_linear.h).
//
// Given the parameter values (a tape whose parameters are set), two things a switch made of
// a parameter leaves behind are seen through, as a modeller expects when the switch is off:
// a product with a factor that is exactly zero is zero whatever the other factor is, and
// states whose derivatives, so folded, depend on nothing but themselves and that are at rest
// at the start (derivative exactly zero) stay there: an autonomous system at an equilibrium
// does not move. These states are `atRest`; the exact solver holds them.
#include "core/equations/equation_system.h"
#include "core/equations/tape.h"

#include <vector>

namespace paynter::solve {

struct LinearStructure {
    bool linear = false;
    QString reason; // why not, naming the variable and element; "" when linear
    // The signals w, as variables: Input variables of source blocks, the time variable, or
    // other state-free signals (a product of a chirp and a gate). Every one is set by an
    // explicit equation (none lies in an algebraic loop).
    std::vector<int> signals;
    // Indices into the system's states held at their initial values (see above); their
    // derivatives may be nonlinear, nothing else depends on them but constants do.
    std::vector<int> atRest;
};

// Structure only (no parameter values): products with zero and states at rest are not seen.
LinearStructure analyseLinearity(const equations::EquationSystem& system);
// With the parameters of `tape` (set) and its initial state at time `start`.
LinearStructure analyseLinearity(
    const equations::EquationSystem& system, equations::Tape& tape, double start);

} // namespace paynter::solve
