#include "core/solve/arkode_solver.h"

#include "core/solve/cvode_setup.h"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_butcher_dirk.h>

#include <cstdlib>
#include <memory>

namespace paynter::solve {

namespace {

    using equations::EquationSystem;
    using equations::Tape;

    struct ArkodeDeleter {
        void operator()(void* mem) const { ARKStepFree(&mem); }
    };
    using ArkodePtr = std::unique_ptr<void, ArkodeDeleter>;

    struct Method {
        SolverMethod method;
        const char* name;
        ARKODE_DIRKTableID table;
        const char* table_name;
    };

    // All L-stable and stiffly accurate (the last stage is the solution, so a stiff mode is
    // damped to zero in one step, not left ringing as by the A-stable trapezoidal rule).
    constexpr Method kMethods[] = {
        { SolverMethod::ArkodeEsdirk, "arkode-esdirk4", ARKODE_ARK436L2SA_DIRK_6_3_4,
            "ARK4(3)6L[2]SA ESDIRK, order 4" },
        { SolverMethod::ArkodeSdirk, "arkode-sdirk4", ARKODE_SDIRK_5_3_4,
            "SDIRK 5-stage (Hairer-Wanner), order 4" },
        { SolverMethod::ArkodeKvaerno, "arkode-kvaerno5", ARKODE_KVAERNO_7_4_5,
            "Kvaerno 7-stage ESDIRK, order 5" },
    };

    const Method* find(SolverMethod method)
    {
        for (const Method& m : kMethods)
            if (m.method == method)
                return &m;
        return nullptr;
    }

    Result<SimulationResult> failure(double t, const QString& what, const QString& detail = {})
    {
        QString message = QStringLiteral("solver failed at t = %1 s: %2").arg(t, 0, 'g', 10).arg(what);
        if (!detail.isEmpty())
            message += QStringLiteral(" (%1)").arg(detail);
        return Result<SimulationResult>::failure(QStringLiteral("simulation"), message);
    }

    QString describeFlag(int flag, const SimulationRequest& request)
    {
        // ARKODE's failure flags -1 .. -4 mean what CVODE's do (the same numbers).
        if (flag >= ARK_CONV_FAILURE && flag <= ARK_TOO_MUCH_WORK)
            return describeCvodeFlag(flag, request);
        const std::unique_ptr<char, decltype(&std::free)> name(ARKStepGetReturnFlagName(flag), &std::free);
        return name ? QString::fromLatin1(name.get()) : QStringLiteral("ARKODE error %1").arg(flag);
    }

    void addCounters(void* mem, SolverStatistics& statistics)
    {
        long value = 0, explicitEvaluations = 0;
        ARKStepGetNumSteps(mem, &value);
        statistics.steps = value;
        ARKStepGetNumRhsEvals(mem, &explicitEvaluations, &value);
        statistics.rhsEvaluations = value + explicitEvaluations;
        ARKStepGetNumErrTestFails(mem, &value);
        statistics.errorTestFailures = value;
        ARKStepGetNumNonlinSolvConvFails(mem, &value);
        statistics.convergenceFailures = value;
        ARKStepGetNumJacEvals(mem, &value);
        statistics.jacobianEvaluations = value;
    }

} // namespace

bool isArkodeMethod(SolverMethod method)
{
    return find(method) != nullptr;
}

QString arkodeMethodDescription(SolverMethod method)
{
    const Method* m = find(method);
    return m ? QStringLiteral("%1 (%2)").arg(QLatin1String(m->name), QLatin1String(m->table_name))
             : QString();
}

Result<SimulationResult> simulateArkode(const EquationSystem& system, Tape& tape,
    const SimulationRequest& request, const std::vector<double>& times, bool linearModel)
{
    const Method* method = find(request.settings.method);
    if (!method)
        return failure(request.start, QStringLiteral("not an ARKODE method"));
    SimulationResult result;
    result.columns.resize(request.record.size());
    const std::vector<double> x0 = tape.initialState(system);
    const auto n = static_cast<sunindextype>(x0.size());

    SUNContext rawContext = nullptr;
    if (SUNContext_Create(nullptr, &rawContext) != 0)
        return failure(request.start, QStringLiteral("cannot create the SUNDIALS context"));
    const cvode::ContextPtr context(rawContext);
    const cvode::VectorPtr y(N_VNew_Serial(n, rawContext));
    std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(y.get()));

    cvode::CallbackState callbacks;
    callbacks.tape = &tape;
    callbacks.cancel = request.cancel;
    // Fully implicit: no explicit part.
    const ArkodePtr mem(ARKStepCreate(nullptr, cvode::rightHandSide, request.start, y.get(), rawContext));
    if (!mem)
        return failure(request.start, QStringLiteral("cannot initialise ARKODE"));
    const SolverSettings& settings = request.settings;
    ARKStepSStolerances(mem.get(), settings.relTol, settings.absTol);
    ARKStepSetUserData(mem.get(), &callbacks);
    ARKStepSetErrHandlerFn(
        mem.get(), [](int, const char*, const char*, char*, void*) {}, nullptr);
    ARKStepSetMaxNumSteps(mem.get(), settings.maxSteps);
    if (settings.maxStep > 0)
        ARKStepSetMaxStep(mem.get(), settings.maxStep);
    if (ARKStepSetTableNum(mem.get(), method->table, ARKODE_ERK_NONE) != ARK_SUCCESS)
        return failure(request.start,
            QStringLiteral("ARKODE refused the Butcher table %1").arg(QLatin1String(method->table_name)));
    auto linear = cvode::makeLinearSystem(y.get(), rawContext, settings.linearSolver, system, callbacks);
    if (!linear
        || ARKStepSetLinearSolver(mem.get(), linear->solver.get(), linear->matrix.get()) != ARKLS_SUCCESS
        || ARKStepSetJacFn(mem.get(), cvode::exactJacobian) != ARKLS_SUCCESS)
        return failure(request.start, QStringLiteral("cannot attach the linear solver"));
    if (linearModel)
        ARKStepSetLinear(mem.get(), 0); // constant Jacobian: one Newton iteration per stage
    result.statistics.method = QLatin1String(method->name);
    result.statistics.linearSolver = linear->description;
    result.statistics.reason
        = QStringLiteral("requested by the experiment's solver method: %1%2")
              .arg(arkodeMethodDescription(settings.method),
                  linearModel ? QStringLiteral(", the model declared linear to ARKODE") : QString());

    double* state = N_VGetArrayPointer(y.get());
    if (!recordOutputs(tape, times.front(), state, request, result))
        return failure(times.front(), tape.failure());
    std::size_t nextOutput = 1;
    double t = request.start;
    for (double segmentEnd : cvode::segmentEnds(system, request.start, request.stop)) {
        ARKStepSetStopTime(mem.get(), segmentEnd);
        const auto advance = [&](double target) -> std::optional<Result<SimulationResult>> {
            const int flag = ARKStepEvolve(mem.get(), target, y.get(), &t, ARK_NORMAL);
            if (callbacks.cancelled)
                return failure(t, QStringLiteral("cancelled"));
            if (flag < 0)
                return failure(t, describeFlag(flag, request), callbacks.failureDetail());
            return std::nullopt;
        };
        while (nextOutput < times.size() && times[nextOutput] <= segmentEnd * (1 + 1e-14)) {
            if (request.cancel && request.cancel->load(std::memory_order_relaxed))
                return failure(t, QStringLiteral("cancelled"));
            if (auto problem = advance(std::min(times[nextOutput], segmentEnd)))
                return std::move(*problem);
            if (const QString problem = stateBlowUp(system, state); !problem.isEmpty())
                return failure(t, problem);
            if (!recordOutputs(tape, times[nextOutput], state, request, result))
                return failure(t, tape.failure());
            ++nextOutput;
        }
        if (segmentEnd < request.stop) {
            if (t < segmentEnd)
                if (auto problem = advance(segmentEnd))
                    return std::move(*problem);
            // A fresh start past the jump (first-order startup, new step size estimate).
            ARKStepReset(mem.get(), segmentEnd, y.get());
            t = segmentEnd;
        }
    }
    addCounters(mem.get(), result.statistics);
    return result;
}

} // namespace paynter::solve
