#include "core/solve/stepper.h"

#include "core/solve/cvode_setup.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace paynter::solve {

struct Stepper::Solver {
    cvode::ContextPtr context;
    cvode::VectorPtr y;
    cvode::CallbackState callbacks;
    cvode::IntegratorPtr integrator;
    std::optional<cvode::LinearSystem> linear;
    SolverSettings settings;
};

namespace {

    Diagnostics solverFailure(double t, const QString& what)
    {
        Diagnostics d;
        d.error(QStringLiteral("simulation"),
            QStringLiteral("solver failed at t = %1 s: %2").arg(t, 0, 'g', 10).arg(what));
        return d;
    }

} // namespace

Stepper::Stepper(const equations::EquationSystem&, equations::Tape& tape, double stop)
    : m_tape(tape)
    , m_stop(stop)
{
}

Stepper::~Stepper() = default;

Result<std::unique_ptr<Stepper>> Stepper::start(const equations::EquationSystem& system,
    equations::Tape& tape, const SolverSettings& settings, double start, double stop)
{
    using R = Result<std::unique_ptr<Stepper>>;
    if (!(stop >= start) || !std::isfinite(start))
        return R::failure(QStringLiteral("experiment"),
            QStringLiteral("need a finite start <= stop (got %1, %2)").arg(start).arg(stop));
    if (settings.method == SolverMethod::Rk4)
        return R::failure(QStringLiteral("solver"),
            QStringLiteral("the stepping integrator runs CVODE (adams or bdf), not rk4"));
    std::unique_ptr<Stepper> stepper(new Stepper(system, tape, stop));
    stepper->m_time = start;
    stepper->m_state = tape.initialState(system);
    for (std::size_t i = 0; i < stepper->m_state.size(); ++i)
        if (!std::isfinite(stepper->m_state[i]))
            return R::failure(Subject::element(system.states[i].origin),
                QStringLiteral("initial value of '%1' is not finite")
                    .arg(system.variables[std::size_t(system.states[i].variable)].name));
    if (!stepper->m_state.empty()) {
        auto solver = std::make_unique<Solver>();
        solver->settings = settings;
        SUNContext raw = nullptr;
        if (SUNContext_Create(nullptr, &raw) != 0)
            return R::failure(
                QStringLiteral("simulation"), QStringLiteral("cannot create the SUNDIALS context"));
        solver->context.reset(raw);
        const auto n = static_cast<sunindextype>(stepper->m_state.size());
        solver->y.reset(N_VNew_Serial(n, raw));
        std::copy(stepper->m_state.begin(), stepper->m_state.end(), N_VGetArrayPointer(solver->y.get()));
        solver->callbacks.tape = &tape;
        solver->integrator = cvode::createIntegrator(
            raw, settings, cvode::rightHandSide, start, solver->y.get(), solver->callbacks);
        if (!solver->integrator)
            return R::failure(QStringLiteral("simulation"), QStringLiteral("cannot initialise CVODE"));
        solver->linear = cvode::attachLinearSolver(
            solver->integrator.get(), solver->y.get(), raw, settings.linearSolver, system, solver->callbacks);
        if (!solver->linear)
            return R::failure(
                QStringLiteral("simulation"), QStringLiteral("cannot attach the linear solver"));
        stepper->m_segmentEnds = cvode::segmentEnds(system, start, stop);
        CVodeSetStopTime(solver->integrator.get(), stepper->m_segmentEnds.front());
        stepper->m_solver = std::move(solver);
    }
    if (!tape.evaluateAll(
            start, stepper->m_state.empty() ? nullptr : N_VGetArrayPointer(stepper->m_solver->y.get())))
        return R::failure(QStringLiteral("simulation"), tape.failure());
    return stepper;
}

Diagnostics Stepper::advanceTo(double target)
{
    if (target < m_time || target > m_stop * (1 + 1e-14) + 1e-300)
        return solverFailure(m_time,
            QStringLiteral("cannot advance to t = %1 s (now %2 s, stop %3 s)")
                .arg(target, 0, 'g', 17)
                .arg(m_time, 0, 'g', 17)
                .arg(m_stop, 0, 'g', 17));
    if (!m_solver) {
        m_time = target;
        return m_tape.evaluateAll(target, nullptr) ? Diagnostics {} : solverFailure(target, m_tape.failure());
    }
    Solver& s = *m_solver;
    void* mem = s.integrator.get();
    double t = m_time;
    // As simulate(): an output time belongs to the segment it ends at or before; the
    // integrator restarts at each segment end the run passes.
    while (m_segment + 1 < m_segmentEnds.size() && target > m_segmentEnds[m_segment] * (1 + 1e-14)) {
        const double end = m_segmentEnds[m_segment];
        if (t < end) {
            const int flag = CVode(mem, end, s.y.get(), &t, CV_NORMAL);
            if (flag < 0)
                return solverFailure(t,
                    describeCvodeFlag(flag, { 0.0, m_stop, 1.0, s.settings, {}, nullptr, {} })
                        + QLatin1Char(' ') + s.callbacks.failureDetail());
        }
        CVodeReInit(mem, end, s.y.get());
        t = end;
        ++m_segment;
        CVodeSetStopTime(mem, m_segmentEnds[m_segment]);
    }
    const double goal = std::min(target, m_segmentEnds[m_segment]);
    if (goal > t) {
        const int flag = CVode(mem, goal, s.y.get(), &t, CV_NORMAL);
        if (flag < 0)
            return solverFailure(t,
                describeCvodeFlag(flag, { 0.0, m_stop, 1.0, s.settings, {}, nullptr, {} }) + QLatin1Char(' ')
                    + s.callbacks.failureDetail());
    }
    m_time = target;
    if (!m_tape.evaluateAll(target, N_VGetArrayPointer(s.y.get())))
        return solverFailure(target, m_tape.failure());
    return {};
}

} // namespace paynter::solve
