#pragma once
// Forward sensitivity analysis with SUNDIALS CVODES: the states x(t) and, for each
// parameter direction j, s_j(t) = dx/dp_j from
//     s_j' = J s_j + df/dp_j,   s_j(0) = dx0/dp_j,
// integrated together with the model (staggered corrector). The sensitivities are left out
// of the error test (CVODES' default): the steps follow the model, and BDF integrates s
// with the same formula and Jacobian as x. With them in the test the flagship's 1 s travel
// took 755,102 steps instead of 10,133, for sensitivities that agreed to 1e-8. The right-hand side J s_j +
// df/dp_j is one forward-mode pass over the model's tape per direction (Tape::tangents), exact to rounding,
// with algebraic loops by the implicit function theorem. The recorded variables' sensitivities are the tape's
// tangents along (s_j, dp_j) at each output time. The integration is split at the same known input
// discontinuities as simulate() (CVodeReInit and CVodeSensReInit there); across them the
// sensitivities are continuous only if the switching time does not depend on the
// parameter, which callers check with switchingDependence().
#include "core/solve/simulation.h"

#include <vector>

namespace paynter::solve {

struct SensitivityRequest {
    SimulationRequest simulation; // record: the variables whose sensitivities are wanted
    // One direction per parameter: the tangent of every entry of the parameter table
    // (params::tableTangent), so derived parameters follow their inputs.
    std::vector<std::vector<double>> parameterTangents;
    // |nominal value| of each direction's parameter (> 0): CVODES scales the sensitivities'
    // error weights by it (its pbar).
    std::vector<double> parameterScales;
};

struct SensitivityResult {
    SimulationResult nominal; // times and the recorded variables, as simulate() gives them
    // [direction][recorded variable][output time]: d(variable) / d(parameter), SI per SI.
    std::vector<std::vector<std::vector<double>>> sensitivities;
    long sensitivityRhsEvaluations = 0;
};

// Method Adams or BDF (not RK4). The tape's parameters must be set. Errors as simulate().
Result<SensitivityResult> simulateSensitivities(
    const equations::EquationSystem& system, equations::Tape& tape, const SensitivityRequest& request);

// d(initial states) along a tangent of the parameter table: each state's initial
// expression differentiated symbolically and evaluated at the table's values.
std::vector<double> initialStateTangent(
    const equations::EquationSystem& system, const std::vector<double>& tableTangent);

// Where the equations switch (comparisons, if-conditions, sign, floor, ceil) on something
// that moves: `parameterMoves` names an element whose switching condition depends on a
// parameter with a non-zero entry in `tableTangent` (a step time: the sensitivity would
// miss the jump at the switch); `stateMoves` one whose condition reads a model variable
// other than time (a switch at a state-dependent time). Empty when there is none.
struct SwitchingDependence {
    QString parameterMoves;
    QString stateMoves;
};
SwitchingDependence switchingDependence(
    const equations::EquationSystem& system, const std::vector<double>& tableTangent);

} // namespace paynter::solve
