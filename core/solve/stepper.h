#pragma once
// A time integration advanced on request, for a caller that owns the clock (the FMU's
// fmi2DoStep, core/fmi): the CVODE integrator, tolerances, exact-Jacobian linear solver and
// restarts at the system's known input discontinuities of simulate(), in the same order of
// calls, so advancing it to each of simulate()'s output times gives simulate()'s numbers.
// A model without states is evaluated at the requested times; RK4 is not offered (its fixed
// steps belong to an output grid the stepper does not know).
#include "core/equations/equation_system.h"
#include "core/equations/tape.h"
#include "core/model/experiment.h"
#include "core/util/result.h"

#include <memory>

namespace paynter::solve {

class Stepper {
public:
    // Starts at `start` from the tape's initial state (its parameters must be set); `stop`
    // is the last time it may be advanced to (the integrator never steps past it).
    static Result<std::unique_ptr<Stepper>> start(const equations::EquationSystem& system,
        equations::Tape& tape, const SolverSettings& settings, double start, double stop);
    ~Stepper();
    Stepper(const Stepper&) = delete;
    Stepper& operator=(const Stepper&) = delete;

    // Integrates to `t` (time() <= t <= stop) and evaluates every variable there: the tape's
    // value() holds them afterwards. An error names the time reached and why.
    Diagnostics advanceTo(double t);
    double time() const { return m_time; }

private:
    struct Solver; // the SUNDIALS objects
    Stepper(const equations::EquationSystem& system, equations::Tape& tape, double stop);

    equations::Tape& m_tape;
    std::unique_ptr<Solver> m_solver; // null for a model without states
    std::vector<double> m_state; // without states: empty
    std::vector<double> m_segmentEnds;
    std::size_t m_segment = 0;
    double m_time = 0.0;
    double m_stop = 0.0;
};

} // namespace paynter::solve
