#pragma once
// The limit of row 1: a hand-written right-hand side of the exported state-space model,
// solved by CVODE exactly as core/solve/simulation.cpp configures it (same method, same
// tolerances, same step limits, Newton iteration with a dense difference-quotient
// Jacobian, the same stop time and output times, the output recorded at every output
// time). Only the right-hand side differs: a loop over the nonzeros of A instead of the
// tape.
//
// On stiff, lightly damped models such as the flagship, CVODE's step count reacts
// strongly to rounding in the right-hand side (through the difference-quotient Jacobian
// and BDF's stability near the imaginary axis): summing B u before or after A x changed
// the flagship's BDF steps from about 10,000 to 185,000. So the limit is measured in
// both natural summation orders, and once with the exact Jacobian A, and the table says
// which is which.
#include "state_space.h"

namespace paynter::bench {

struct HandwrittenVariant {
    bool inputFirst = false; // dx_i = (e_i + b_i u) + sum_j A_ij x_j, else sum first
    bool exactJacobian = false; // CVodeSetJacFn with A, else CVODE's difference quotients
    QString name() const;
};

struct HandwrittenRun {
    bool ok = false;
    QString error;
    double seconds = 0.0; // context creation to the last output, like solve::simulate
    double cpuSeconds = 0.0;
    std::vector<double> times;
    std::vector<double> output; // y in SI
    long steps = 0;
    long rhsEvaluations = 0;
    long errorTestFailures = 0;
    long convergenceFailures = 0;
    long jacobianEvaluations = 0;
};

HandwrittenRun solveHandwritten(const StateSpace& model, HandwrittenVariant variant = {});

} // namespace paynter::bench
