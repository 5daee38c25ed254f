#pragma once
// What simulate() and simulateSensitivities() share of driving CVODE(S): owners of the
// SUNDIALS objects, the integrator with its tolerances and step limits, the linear solver
// (dense or band) filled from the exact state Jacobian (state_jacobian.h), the solver's
// counters, and the restart times at known input discontinuities.
#include "core/equations/equation_system.h"
#include "core/solve/simulation.h"
#include "core/solve/state_jacobian.h"

#include <cvodes/cvodes.h> // the CVODE API; the core links CVODES only (see core/CMakeLists.txt)
#include <nvector/nvector_serial.h>

#include <atomic>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace paynter::solve::cvode {

struct ContextDeleter {
    void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct IntegratorDeleter {
    void operator()(void* mem) const { CVodeFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using IntegratorPtr = std::unique_ptr<void, IntegratorDeleter>;

// CVODE's user data: callbacks get it as a void* made from a CallbackState*, so a caller
// with more to carry derives from it and casts back from there.
struct CallbackState {
    equations::Tape* tape = nullptr;
    const std::atomic<bool>* cancel = nullptr;
    bool cancelled = false;
    QString lastFailure;
    double failureTime = 0.0;
    std::optional<StateJacobian> jacobian;

    // True (and remembered) once the user asked to stop.
    bool stopRequested();
    void failed(double t, const QString& why);
    // "last failed evaluation at t = ...: why", or "" when nothing failed.
    QString failureDetail() const;
};

bool allFinite(const double* values, sunindextype n);

// The right-hand side x' = f(t, x) through the tape, for CVODE and ARKODE alike (their
// callback types agree); user data is a CallbackState*.
int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user);
// The exact state Jacobian into a dense or band SUNMatrix (CVLsJacFn and ARKLsJacFn agree).
int exactJacobian(
    sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* user, N_Vector, N_Vector, N_Vector);

// An integrator (Adams or BDF) at (start, y) with the settings' tolerances and step
// limits, `state` as user data; null when CVODE refuses.
IntegratorPtr createIntegrator(SUNContext context, const SolverSettings& settings, CVRhsFn rightHandSide,
    double start, N_Vector y, CallbackState& state);

struct LinearSystem {
    MatrixPtr matrix;
    SolverPtr solver;
    QString description; // "dense" or "band(upper,lower)"
};

// The settings' linear solver (auto: band when the Jacobian's band is at most a quarter of
// a system of more than 40 states, else dense), not attached to any integrator; `state`
// gets the exact Jacobian's storage. Nullopt when SUNDIALS refuses.
std::optional<LinearSystem> makeLinearSystem(N_Vector y, SUNContext context, LinearSolverKind kind,
    const equations::EquationSystem& system, CallbackState& state);

// makeLinearSystem attached to CVODE (auto: band when the Jacobian's band is at most a quarter of
// a system of more than 40 states, else dense), attached with the exact Jacobian kept in
// `state`. Nullopt when CVODE refuses.
std::optional<LinearSystem> attachLinearSolver(void* integrator, N_Vector y, SUNContext context,
    LinearSolverKind kind, const equations::EquationSystem& system, CallbackState& state);

// Adds the integrator's counters (which CVodeReInit resets) to `statistics`.
void addCounters(void* integrator, SolverStatistics& statistics);

// The known input discontinuities strictly between start and stop, sorted, then stop.
std::vector<double> segmentEnds(const equations::EquationSystem& system, double start, double stop);

} // namespace paynter::solve::cvode
