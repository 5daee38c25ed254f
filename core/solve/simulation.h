#pragma once
// Time integration of a compiled equation system: SUNDIALS CVODE (Adams for non-stiff,
// BDF for stiff models; dense or banded Newton linear solver) and a fixed-step RK4 for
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
    std::vector<int> record;                  // variables to record at each output time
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

// The tape's parameters must be set. Errors name the time reached and, when an
// evaluation failed, the variable and element.
Result<SimulationResult> simulate(
    const equations::EquationSystem& system, equations::Tape& tape, const SimulationRequest& request);

} // namespace paynter::solve
