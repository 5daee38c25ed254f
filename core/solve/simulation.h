#pragma once
// Time integration of a compiled equation system: the exact solver for linear
// time-invariant models, SUNDIALS CVODE (Adams for non-stiff, BDF for stiff models; dense
// or banded Newton linear solver), ARKODE's L-stable implicit Runge-Kutta methods and a fixed-step RK4 for
// cross-checks. Results at the requested output times, with solver statistics.
#include "core/equations/equation_system.h"
#include "core/equations/tape.h"
#include "core/model/experiment.h"
#include "core/util/result.h"

#include <atomic>
#include <functional>
#include <vector>

namespace paynter::solve {

struct SimulationRequest {
    double start = 0.0;
    double stop = 1.0;
    double outputInterval = 0.01;
    SolverSettings settings;
    std::vector<int> record; // variables to record at each output time
    const std::atomic<bool>* cancel = nullptr; // set from another thread to stop the run
    // Called on the solving thread after every recorded output time with the result so far
    // (a live view copies the new rows); empty = nobody watches.
    std::function<void(const struct SimulationResult& soFar)> onRecord {};
};

struct SolverStatistics {
    long steps = 0;
    long rhsEvaluations = 0;
    long errorTestFailures = 0;
    long convergenceFailures = 0;
    long jacobianEvaluations = 0;
    QString method;
    QString linearSolver;
    QString reason {}; // why this solver ran (the exact one, or why not)
};

struct SimulationResult {
    std::vector<double> times;
    std::vector<std::vector<double>> columns; // one per recorded variable, aligned with times
    SolverStatistics statistics;
};

// The output times of a request: start, every outputInterval, and stop.
std::vector<double> outputTimes(const SimulationRequest& request);
// A CVODE return flag in words a user can act on.
QString describeCvodeFlag(int flag, const SimulationRequest& request);

// Evaluates the tape at (t, state) and appends the recorded variables; false if it fails.
bool recordOutputs(equations::Tape& tape, double t, const double* state, const SimulationRequest& request,
    SimulationResult& result);

// "" if every state is finite and within 1e100; otherwise which state of which element is
// not, and what that means (the model is unstable).
QString stateBlowUp(const equations::EquationSystem& system, const double* state);

// The tape's parameters must be set. Method auto solves a linear time-invariant model
// exactly (core/solve/exact_linear.h) and any other by CVODE BDF; the ARKODE methods run
// core/solve/arkode_solver.h; the statistics' reason
// says which ran and why. Errors name the time reached and, when an
// evaluation failed, the variable and element.
Result<SimulationResult> simulate(
    const equations::EquationSystem& system, equations::Tape& tape, const SimulationRequest& request);

} // namespace paynter::solve
