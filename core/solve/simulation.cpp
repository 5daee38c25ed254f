#include "core/solve/simulation.h"

#include "core/solve/arkode_solver.h"
#include "core/solve/cvode_setup.h"
#include "core/solve/exact_linear.h"
#include "core/solve/linearity.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace paynter::solve {

namespace {

    using equations::EquationSystem;
    using equations::Tape;

    // Far beyond any physical quantity in SI units; a state this large means the model is
    // unstable (a negative resistance, positive feedback), not that the curve is right.
    constexpr double kBlowUpBound = 1e100;

} // namespace

bool recordOutputs(
    Tape& tape, double t, const double* state, const SimulationRequest& request, SimulationResult& result)
{
    if (!tape.evaluateRecorded(t, state))
        return false;
    result.times.push_back(t);
    for (std::size_t i = 0; i < request.record.size(); ++i)
        result.columns[i].push_back(tape.value(request.record[i]));
    if (request.onRecord)
        request.onRecord(result);
    return true;
}

QString stateBlowUp(const EquationSystem& system, const double* state)
{
    for (std::size_t i = 0; i < system.states.size(); ++i) {
        const double v = state[i];
        // False for NaN and for infinities too: one comparison per state on the fast path.
        if (std::abs(v) <= kBlowUpBound)
            continue;
        const auto& s = system.states[i];
        const QString which
            = QStringLiteral("state '%1' of element '%2'").arg(system.variables[s.variable].name, s.origin);
        if (!std::isfinite(v))
            return QStringLiteral("%1 became %2; the model is unstable or singular")
                .arg(which, std::isnan(v) ? QStringLiteral("NaN") : QStringLiteral("infinite"));
        return QStringLiteral("%1 reached %2, beyond %3; the model is unstable (a negative resistance or "
                              "positive feedback?)")
            .arg(which, QString::number(v, 'g', 6), QString::number(kBlowUpBound, 'g', 6));
    }
    return {};
}

std::vector<double> outputTimes(const SimulationRequest& r)
{
    std::vector<double> times;
    const double span = r.stop - r.start;
    const long count = std::lround(std::floor(span / r.outputInterval + 1e-9));
    for (long k = 0; k <= count; ++k)
        times.push_back(r.start + static_cast<double>(k) * r.outputInterval);
    if (times.back() < r.stop - 1e-12 * std::max(1.0, std::abs(r.stop)))
        times.push_back(r.stop);
    return times;
}

// CVODE's flag names, in words a user can act on.
QString describeCvodeFlag(int flag, const SimulationRequest& request)
{
    switch (flag) {
    case CV_TOO_MUCH_WORK:
        return QStringLiteral(
            "too much work: more than %1 steps in one output interval (maxSteps); the model "
            "may be stiff (use the bdf method), unstable, or need a larger maxSteps")
            .arg(request.settings.maxSteps);
    case CV_TOO_MUCH_ACC:
        return QStringLiteral("the requested accuracy cannot be reached (relTol %1, absTol %2 are too small "
                              "for double precision)")
            .arg(request.settings.relTol)
            .arg(request.settings.absTol);
    case CV_ERR_FAILURE:
        return QStringLiteral("repeated error test failures: the step size became too small (a discontinuity "
                              "or a singularity?)");
    case CV_CONV_FAILURE:
        return QStringLiteral("repeated Newton convergence failures: the step size became too small");
    default: {
        // SUNDIALS allocates the name with malloc and leaves it to the caller to free.
        const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
        return name ? QString::fromLatin1(name.get()) : QStringLiteral("CVODE error %1").arg(flag);
    }
    }
}

namespace {

    Result<SimulationResult> failure(double t, const QString& what, const QString& detail = {})
    {
        QString message = QStringLiteral("solver failed at t = %1 s: %2").arg(t, 0, 'g', 10).arg(what);
        if (!detail.isEmpty())
            message += QStringLiteral(" (%1)").arg(detail);
        return Result<SimulationResult>::failure(QStringLiteral("simulation"), message);
    }

    bool isCancelled(const SimulationRequest& r)
    {
        return r.cancel && r.cancel->load(std::memory_order_relaxed);
    }

    Result<SimulationResult> simulateRk4(const EquationSystem& system, Tape& tape,
        const SimulationRequest& request, const std::vector<double>& times)
    {
        SimulationResult result;
        result.columns.resize(request.record.size());
        result.statistics.method = QStringLiteral("rk4");
        result.statistics.linearSolver = QStringLiteral("none");
        result.statistics.reason = QStringLiteral("requested by the experiment's solver method");
        const std::size_t n = system.states.size();
        std::vector<double> x = tape.initialState(system), k1(n), k2(n), k3(n), k4(n), tmp(n);
        if (!recordOutputs(tape, times.front(), x.data(), request, result))
            return failure(times.front(), tape.failure());
        const int substeps = std::max(1, request.settings.rk4Substeps);
        // A fixed step that straddles an input discontinuity is only first-order accurate
        // there, so steps are split at the known ones; the piece that ends at a jump is
        // evaluated just before it (inputs switch at t >= the jump time).
        std::vector<double> breaks = system.breakpoints;
        std::sort(breaks.begin(), breaks.end());
        const auto step = [&](double a, double c, bool endsAtJump) {
            const double h = c - a;
            const double end = endsAtJump ? std::nextafter(c, a) : c;
            const auto stage
                = [&](double tt, const std::vector<double>* slope, double factor, std::vector<double>& out) {
                      for (std::size_t i = 0; i < n; ++i)
                          tmp[i] = x[i] + (slope ? factor * (*slope)[i] : 0.0);
                      return tape.derivatives(tt, tmp.data(), out.data());
                  };
            if (!stage(a, nullptr, 0.0, k1) || !stage(a + h / 2, &k1, h / 2, k2)
                || !stage(a + h / 2, &k2, h / 2, k3) || !stage(end, &k3, h, k4))
                return false;
            for (std::size_t i = 0; i < n; ++i)
                x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            result.statistics.rhsEvaluations += 4;
            result.statistics.steps += 1;
            return true;
        };
        for (std::size_t k = 1; k < times.size(); ++k) {
            if (isCancelled(request))
                return failure(times[k - 1], QStringLiteral("cancelled"));
            const double h = (times[k] - times[k - 1]) / substeps;
            for (int s = 0; s < substeps; ++s) {
                if ((s & 1023) == 1023 && isCancelled(request))
                    return failure(times[k - 1] + s * h, QStringLiteral("cancelled"));
                double t = times[k - 1] + s * h;
                const double next = s + 1 == substeps ? times[k] : times[k - 1] + (s + 1) * h;
                for (auto b = std::upper_bound(breaks.begin(), breaks.end(), t);
                     b != breaks.end() && *b < next; ++b) {
                    if (!step(t, *b, true))
                        return failure(t, tape.failure());
                    t = *b;
                }
                if (!step(t, next, std::binary_search(breaks.begin(), breaks.end(), next)))
                    return failure(t, tape.failure());
            }
            if (const QString problem = stateBlowUp(system, x.data()); !problem.isEmpty())
                return failure(times[k], problem);
            if (!recordOutputs(tape, times[k], x.data(), request, result))
                return failure(times[k], tape.failure());
        }
        return result;
    }

} // namespace

Result<SimulationResult> simulate(const EquationSystem& system, Tape& tape, const SimulationRequest& request)
{
    if (!(request.stop > request.start) || !(request.outputInterval > 0.0) || !std::isfinite(request.stop))
        return Result<SimulationResult>::failure(QStringLiteral("experiment"),
            QStringLiteral(
                "need start < stop and a positive output interval (got start %1, stop %2, interval %3)")
                .arg(request.start)
                .arg(request.stop)
                .arg(request.outputInterval));
    // Every output point costs memory for each recorded variable; a typo such as an
    // interval of 1e-9 s over 1000 s would otherwise allocate until the machine gives up.
    constexpr double kMaxOutputPoints = 1e7;
    if ((request.stop - request.start) / request.outputInterval > kMaxOutputPoints)
        return Result<SimulationResult>::failure(QStringLiteral("experiment"),
            QStringLiteral("%1 output points (from %2 s to %3 s every %4 s); at most %5 are supported: use a "
                           "larger output interval")
                .arg(QString::number((request.stop - request.start) / request.outputInterval, 'g', 3),
                    QString::number(request.start, 'g', 10), QString::number(request.stop, 'g', 10),
                    QString::number(request.outputInterval, 'g', 10),
                    QString::number(kMaxOutputPoints, 'g', 3)));
    const std::vector<double> times = outputTimes(request);
    std::vector<double> x0 = tape.initialState(system);
    for (std::size_t i = 0; i < x0.size(); ++i)
        if (!std::isfinite(x0[i]))
            return Result<SimulationResult>::failure(Subject::element(system.states[i].origin),
                QStringLiteral("initial value of '%1' is not finite")
                    .arg(system.variables[system.states[i].variable].name));

    tape.setRecorded(request.record);
    if (request.settings.method == SolverMethod::Rk4)
        return simulateRk4(system, tape, request, times);
    if (isArkodeMethod(request.settings.method) && !x0.empty())
        return simulateArkode(system, tape, request, times, analyseLinearity(system).linear);

    SimulationResult result;
    result.columns.resize(request.record.size());
    const sunindextype n = static_cast<sunindextype>(x0.size());
    if (n == 0) {
        // No storage: the model is algebraic; evaluate it at the output times.
        result.statistics.method = QStringLiteral("algebraic");
        for (double t : times)
            if (!recordOutputs(tape, t, nullptr, request, result))
                return failure(t, tape.failure());
        return result;
    }

    SUNContext rawContext = nullptr;
    if (SUNContext_Create(nullptr, &rawContext) != 0)
        return failure(request.start, QStringLiteral("cannot create the SUNDIALS context"));
    cvode::ContextPtr context(rawContext);
    cvode::VectorPtr y(N_VNew_Serial(n, rawContext));
    std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(y.get()));

    QString reason = QStringLiteral("requested by the experiment's solver method");
    const SolverMethod method = request.settings.method;
    if (method == SolverMethod::Auto || method == SolverMethod::Exact) {
        const LinearStructure linear = analyseLinearity(system, tape, request.start);
        if (linear.linear) {
            ExactAttempt exact = simulateExactLinear(system, tape, request, linear);
            if (exact.result)
                return std::move(*exact.result);
            reason = QStringLiteral("the model is linear but %1; CVODE BDF ran instead").arg(exact.whyNot);
        } else {
            reason = QStringLiteral("not linear time-invariant: %1").arg(linear.reason);
        }
        if (method == SolverMethod::Exact)
            return Result<SimulationResult>::failure(QStringLiteral("experiment"),
                QStringLiteral("the exact solver (solver method \"exact\") cannot run: %1; use \"auto\" or a "
                               "CVODE method")
                    .arg(reason));
    }
    result.statistics.reason = reason;
    result.statistics.method
        = method == SolverMethod::Adams ? QStringLiteral("cvode-adams") : QStringLiteral("cvode-bdf");
    cvode::CallbackState callbacks;
    callbacks.tape = &tape;
    callbacks.cancel = request.cancel;
    const cvode::IntegratorPtr mem = cvode::createIntegrator(
        rawContext, request.settings, cvode::rightHandSide, request.start, y.get(), callbacks);
    if (!mem)
        return failure(request.start, QStringLiteral("cannot initialise CVODE"));
    const auto linear = cvode::attachLinearSolver(
        mem.get(), y.get(), rawContext, request.settings.linearSolver, system, callbacks);
    if (!linear)
        return failure(request.start, QStringLiteral("cannot attach the linear solver"));
    result.statistics.linearSolver = linear->description;

    // Integrate segment by segment between known input discontinuities, restarting the
    // integrator at each so that no step straddles a jump.
    double* state = N_VGetArrayPointer(y.get());
    if (!recordOutputs(tape, times.front(), state, request, result))
        return failure(times.front(), tape.failure());
    std::size_t nextOutput = 1;
    double t = request.start;
    for (double segmentEnd : cvode::segmentEnds(system, request.start, request.stop)) {
        CVodeSetStopTime(mem.get(), segmentEnd);
        while (nextOutput < times.size() && times[nextOutput] <= segmentEnd * (1 + 1e-14)) {
            if (isCancelled(request))
                return failure(t, QStringLiteral("cancelled"));
            const double target = std::min(times[nextOutput], segmentEnd);
            const int flag = CVode(mem.get(), target, y.get(), &t, CV_NORMAL);
            if (callbacks.cancelled)
                return failure(t, QStringLiteral("cancelled"));
            if (flag < 0)
                return failure(t, describeCvodeFlag(flag, request), callbacks.failureDetail());
            if (const QString problem = stateBlowUp(system, state); !problem.isEmpty())
                return failure(t, problem);
            if (!recordOutputs(tape, times[nextOutput], state, request, result))
                return failure(t, tape.failure());
            ++nextOutput;
        }
        if (segmentEnd < request.stop) {
            if (t < segmentEnd) {
                const int flag = CVode(mem.get(), segmentEnd, y.get(), &t, CV_NORMAL);
                if (callbacks.cancelled)
                    return failure(t, QStringLiteral("cancelled"));
                if (flag < 0)
                    return failure(t, describeCvodeFlag(flag, request), callbacks.failureDetail());
            }
            cvode::addCounters(mem.get(), result.statistics);
            CVodeReInit(mem.get(), segmentEnd, y.get());
            t = segmentEnd;
        }
    }
    cvode::addCounters(mem.get(), result.statistics);
    return result;
}

} // namespace paynter::solve
