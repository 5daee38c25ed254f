#include "core/solve/cvode_setup.h"

#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

namespace paynter::solve::cvode {

namespace {

    // Half-bandwidths of the state Jacobian from the equation structure.
    HalfBandwidths bandwidths(const equations::EquationSystem& system, const equations::Tape& tape)
    {
        HalfBandwidths band;
        const auto dependencies = tape.derivativeDependencies(system);
        for (std::size_t i = 0; i < dependencies.size(); ++i)
            for (int j : dependencies[i]) {
                band.upper = std::max(band.upper, j - static_cast<int>(i));
                band.lower = std::max(band.lower, static_cast<int>(i) - j);
            }
        return band;
    }

} // namespace

int exactJacobian(
    sunrealtype t, N_Vector y, N_Vector, SUNMatrix jacobian, void* user, N_Vector, N_Vector, N_Vector)
{
    auto* state = static_cast<CallbackState*>(user);
    StateJacobian& exact = *state->jacobian;
    if (!exact.evaluate(*state->tape, t, N_VGetArrayPointer(y))) {
        state->failed(t, state->tape->failure());
        return 1; // recoverable, like a failing right-hand side
    }
    const bool band = SUNMatGetID(jacobian) == SUNMATRIX_BAND;
    const auto n = static_cast<int>(N_VGetLength(y));
    for (int j = 0; j < n; ++j)
        for (int i = exact.firstRow(j); i <= exact.lastRow(j); ++i) {
            if (band)
                SM_ELEMENT_B(jacobian, i, j) = exact.entry(i, j);
            else
                SM_ELEMENT_D(jacobian, i, j) = exact.entry(i, j);
        }
    return 0;
}

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user)
{
    auto* state = static_cast<CallbackState*>(user);
    // Checked here too, so that a run stuck inside one long output interval still stops.
    if (state->stopRequested())
        return -1; // unrecoverable: the integrator returns at once
    double* out = N_VGetArrayPointer(ydot);
    if (!state->tape->derivatives(t, N_VGetArrayPointer(y), out)) {
        state->failed(t, state->tape->failure());
        return 1; // recoverable: the integrator retries with a smaller step, then gives up
    }
    const sunindextype n = N_VGetLength(ydot);
    for (sunindextype i = 0; i < n; ++i)
        if (!std::isfinite(out[i])) {
            state->failed(t, QStringLiteral("the derivative of state %1 is not finite").arg(i));
            return 1;
        }
    return 0;
}

bool CallbackState::stopRequested()
{
    if (cancel && cancel->load(std::memory_order_relaxed))
        cancelled = true;
    return cancelled;
}

void CallbackState::failed(double t, const QString& why)
{
    lastFailure = why;
    failureTime = t;
}

QString CallbackState::failureDetail() const
{
    if (lastFailure.isEmpty())
        return {};
    return QStringLiteral("last failed evaluation at t = %1 s: %2")
        .arg(failureTime, 0, 'g', 10)
        .arg(lastFailure);
}

bool allFinite(const double* values, sunindextype n)
{
    for (sunindextype i = 0; i < n; ++i)
        if (!std::isfinite(values[i]))
            return false;
    return true;
}

IntegratorPtr createIntegrator(SUNContext context, const SolverSettings& settings, CVRhsFn rightHandSide,
    double start, N_Vector y, CallbackState& state)
{
    IntegratorPtr mem(CVodeCreate(settings.method == SolverMethod::Adams ? CV_ADAMS : CV_BDF, context));
    if (!mem || CVodeInit(mem.get(), rightHandSide, start, y) != CV_SUCCESS)
        return nullptr;
    CVodeSStolerances(mem.get(), settings.relTol, settings.absTol);
    CVodeSetUserData(mem.get(), &state);
    // Failures come back as Diagnostics; CVODE's own printing to stderr would only repeat them.
    CVodeSetErrHandlerFn(
        mem.get(), [](int, const char*, const char*, char*, void*) {}, nullptr);
    CVodeSetMaxNumSteps(mem.get(), settings.maxSteps);
    if (settings.maxStep > 0)
        CVodeSetMaxStep(mem.get(), settings.maxStep);
    return mem;
}

std::optional<LinearSystem> makeLinearSystem(N_Vector y, SUNContext context, LinearSolverKind kind,
    const equations::EquationSystem& system, CallbackState& state)
{
    const sunindextype n = N_VGetLength(y);
    HalfBandwidths band;
    if (kind != LinearSolverKind::Dense && n > 40) {
        band = bandwidths(system, *state.tape);
        if (kind == LinearSolverKind::Auto)
            kind = (band.upper + band.lower + 1) * 4 < n ? LinearSolverKind::Band : LinearSolverKind::Dense;
    }
    const bool banded = kind == LinearSolverKind::Band;
    LinearSystem linear;
    linear.matrix.reset(
        banded ? SUNBandMatrix(n, band.upper, band.lower, context) : SUNDenseMatrix(n, n, context));
    if (!linear.matrix)
        return std::nullopt;
    linear.solver.reset(banded ? SUNLinSol_Band(y, linear.matrix.get(), context)
                               : SUNLinSol_Dense(y, linear.matrix.get(), context));
    linear.description
        = banded ? QStringLiteral("band(%1,%2)").arg(band.upper).arg(band.lower) : QStringLiteral("dense");
    if (!linear.solver)
        return std::nullopt;
    state.jacobian.emplace(static_cast<int>(n), banded ? std::optional(band) : std::nullopt);
    return linear;
}

std::optional<LinearSystem> attachLinearSolver(void* integrator, N_Vector y, SUNContext context,
    LinearSolverKind kind, const equations::EquationSystem& system, CallbackState& state)
{
    auto linear = makeLinearSystem(y, context, kind, system, state);
    if (!linear
        || CVodeSetLinearSolver(integrator, linear->solver.get(), linear->matrix.get()) != CVLS_SUCCESS)
        return std::nullopt;
    CVodeSetJacFn(integrator, exactJacobian);
    return linear;
}

void addCounters(void* integrator, SolverStatistics& statistics)
{
    long value = 0;
    CVodeGetNumSteps(integrator, &value);
    statistics.steps += value;
    CVodeGetNumRhsEvals(integrator, &value);
    statistics.rhsEvaluations += value;
    CVodeGetNumErrTestFails(integrator, &value);
    statistics.errorTestFailures += value;
    CVodeGetNumNonlinSolvConvFails(integrator, &value);
    statistics.convergenceFailures += value;
    CVodeGetNumJacEvals(integrator, &value);
    statistics.jacobianEvaluations += value;
}

std::vector<double> segmentEnds(const equations::EquationSystem& system, double start, double stop)
{
    std::vector<double> ends;
    for (double b : system.breakpoints)
        if (b > start && b < stop)
            ends.push_back(b);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    ends.push_back(stop);
    return ends;
}

} // namespace paynter::solve::cvode
