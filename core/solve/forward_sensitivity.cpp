#include "core/solve/forward_sensitivity.h"

#include "core/expression/calculus.h"
#include "core/solve/cvode_setup.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace paynter::solve {

namespace {

    using equations::EquationSystem;
    using equations::Tape;

    struct Context : cvode::CallbackState {
        std::vector<const double*> ds;
        std::vector<const double*> dp;
        std::vector<double*> out;
    };

    Context& contextOf(void* user)
    {
        return static_cast<Context&>(*static_cast<cvode::CallbackState*>(user));
    }

    int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user)
    {
        Context& context = contextOf(user);
        if (context.stopRequested())
            return -1; // unrecoverable: CVODES returns at once
        double* out = N_VGetArrayPointer(ydot);
        if (!context.tape->derivatives(t, N_VGetArrayPointer(y), out)
            || !cvode::allFinite(out, N_VGetLength(ydot))) {
            context.failed(t,
                context.tape->failure().isEmpty() ? QStringLiteral("a state derivative is not finite")
                                                  : context.tape->failure());
            return 1; // recoverable: a smaller step may avoid it
        }
        return 0;
    }

    // All directions at once: one double evaluation at (t, y), then one dual pass each.
    int sensitivityRightHandSide(int count, sunrealtype t, N_Vector y, N_Vector, N_Vector* yS,
        N_Vector* ySdot, void* user, N_Vector, N_Vector)
    {
        Context& context = contextOf(user);
        if (context.stopRequested())
            return -1;
        for (int k = 0; k < count; ++k) {
            context.ds[static_cast<std::size_t>(k)] = N_VGetArrayPointer(yS[k]);
            context.out[static_cast<std::size_t>(k)] = N_VGetArrayPointer(ySdot[k]);
        }
        bool ok = context.tape->tangents(
            t, N_VGetArrayPointer(y), count, context.ds.data(), context.dp.data(), context.out.data());
        for (int k = 0; k < count && ok; ++k)
            ok = cvode::allFinite(N_VGetArrayPointer(ySdot[k]), N_VGetLength(ySdot[k]));
        if (!ok) {
            context.failed(t,
                context.tape->failure().isEmpty() ? QStringLiteral("a sensitivity derivative is not finite")
                                                  : context.tape->failure());
            return 1;
        }
        return 0;
    }

    class VectorArray {
    public:
        VectorArray(int count, N_Vector like)
            : m_count(count)
            , m_vectors(count > 0 ? N_VCloneVectorArray(count, like) : nullptr)
        {
        }
        ~VectorArray()
        {
            if (m_vectors)
                N_VDestroyVectorArray(m_vectors, m_count);
        }
        VectorArray(const VectorArray&) = delete;
        VectorArray& operator=(const VectorArray&) = delete;
        N_Vector* get() const { return m_vectors; }
        double* data(int k) const { return N_VGetArrayPointer(m_vectors[k]); }

    private:
        int m_count;
        N_Vector* m_vectors;
    };

    Result<SensitivityResult> sensitivityFailure(double t, const QString& what, const QString& detail = {})
    {
        QString message = QStringLiteral("solver failed at t = %1 s (with sensitivities): %2")
                              .arg(t, 0, 'g', 10)
                              .arg(what);
        if (!detail.isEmpty())
            message += QStringLiteral(" (%1)").arg(detail);
        return Result<SensitivityResult>::failure(QStringLiteral("simulation"), message);
    }

    // Records the variables and their sensitivities at t: ds = nullptr for a model without states.
    bool record(Tape& tape, double t, const double* state, const std::vector<const double*>& ds,
        Context& context, const SensitivityRequest& request, SensitivityResult& result)
    {
        const auto& variables = request.simulation.record;
        const int directions = static_cast<int>(request.parameterTangents.size());
        if (!tape.evaluateAll(t, state))
            return false;
        result.nominal.times.push_back(t);
        for (std::size_t i = 0; i < variables.size(); ++i)
            result.nominal.columns[i].push_back(tape.value(variables[i]));
        if (directions == 0 || variables.empty())
            return true;
        std::vector<std::vector<double>> derivative(static_cast<std::size_t>(directions),
            std::vector<double>(static_cast<std::size_t>(tape.stateCount())));
        std::vector<std::vector<double>> value(
            static_cast<std::size_t>(directions), std::vector<double>(variables.size()));
        std::vector<double*> derivativePointers, valuePointers;
        for (int k = 0; k < directions; ++k) {
            derivativePointers.push_back(derivative[static_cast<std::size_t>(k)].data());
            valuePointers.push_back(value[static_cast<std::size_t>(k)].data());
        }
        if (!tape.tangents(t, state, directions, ds.empty() ? nullptr : ds.data(), context.dp.data(),
                derivativePointers.data(), variables, valuePointers.data()))
            return false;
        for (std::size_t k = 0; k < value.size(); ++k)
            for (std::size_t i = 0; i < variables.size(); ++i)
                result.sensitivities[k][i].push_back(value[k][i]);
        return true;
    }

    bool isSwitch(const expr::Node& node)
    {
        using expr::Op;
        switch (node.op) {
        case Op::Less:
        case Op::LessEqual:
        case Op::Greater:
        case Op::GreaterEqual:
        case Op::Equal:
        case Op::NotEqual:
        case Op::And:
        case Op::Or:
        case Op::Not:
            return true;
        case Op::Call:
            return node.func == expr::Func::Sign || node.func == expr::Func::Floor
                || node.func == expr::Func::Ceil;
        default:
            return false;
        }
    }

    // Collects the leaves of every switching argument in e (an if's condition, a
    // comparison's operands, sign/floor/ceil's argument).
    void switchingLeaves(const expr::Expr& e, std::set<int>& parameters, std::set<int>& variables)
    {
        if (!e)
            return;
        if (isSwitch(*e)) {
            const auto p = expr::leafIndices(e, expr::Op::Parameter);
            const auto v = expr::leafIndices(e, expr::Op::Variable);
            parameters.insert(p.begin(), p.end());
            variables.insert(v.begin(), v.end());
            return;
        }
        for (const auto& a : e->args)
            switchingLeaves(a, parameters, variables);
    }

} // namespace

std::vector<double> initialStateTangent(const EquationSystem& system, const std::vector<double>& tableTangent)
{
    const expr::LeafValues values { {}, [&](int p) { return system.parameters.value(p); } };
    std::vector<double> tangent;
    for (const auto& s : system.states) {
        double sum = 0.0;
        for (int leaf : expr::leafIndices(s.initial, expr::Op::Parameter))
            if (tableTangent[static_cast<std::size_t>(leaf)] != 0.0)
                sum += expr::evaluate(expr::differentiate(s.initial, expr::Op::Parameter, leaf), values)
                           .value_or(std::nan(""))
                    * tableTangent[static_cast<std::size_t>(leaf)];
        tangent.push_back(sum);
    }
    return tangent;
}

SwitchingDependence switchingDependence(const EquationSystem& system, const std::vector<double>& tableTangent)
{
    SwitchingDependence found;
    for (const auto& eq : system.equations) {
        std::set<int> parameters, variables;
        switchingLeaves(eq.rhs, parameters, variables);
        if (found.parameterMoves.isEmpty())
            for (int p : parameters)
                if (tableTangent[static_cast<std::size_t>(p)] != 0.0)
                    found.parameterMoves = eq.origin;
        if (found.stateMoves.isEmpty())
            for (int v : variables)
                if (v != system.timeVariable)
                    found.stateMoves = eq.origin;
    }
    return found;
}

Result<SensitivityResult> simulateSensitivities(
    const EquationSystem& system, Tape& tape, const SensitivityRequest& request)
{
    const SimulationRequest& simulation = request.simulation;
    if (simulation.settings.method == SolverMethod::Rk4)
        return Result<SensitivityResult>::failure(QStringLiteral("experiment"),
            QStringLiteral("forward sensitivities need CVODES (method adams or bdf), not rk4"));
    if (!(simulation.stop > simulation.start) || !(simulation.outputInterval > 0.0)
        || !std::isfinite(simulation.stop)
        || (simulation.stop - simulation.start) / simulation.outputInterval > 1e7)
        return Result<SensitivityResult>::failure(QStringLiteral("experiment"),
            QStringLiteral(
                "need start < stop and a positive output interval giving at most 1e7 output points"));
    const int directions = static_cast<int>(request.parameterTangents.size());
    for (const auto& tangent : request.parameterTangents)
        if (static_cast<int>(tangent.size()) != tape.parameterCount())
            return Result<SensitivityResult>::failure(QStringLiteral("experiment"),
                QStringLiteral("a parameter tangent has %1 entries for a table of %2")
                    .arg(tangent.size())
                    .arg(tape.parameterCount()));
    if (static_cast<int>(request.parameterScales.size()) != directions
        || std::any_of(request.parameterScales.begin(), request.parameterScales.end(),
            [](double s) { return !(s > 0.0) || !std::isfinite(s); }))
        return Result<SensitivityResult>::failure(QStringLiteral("experiment"),
            QStringLiteral(
                "every sensitivity parameter needs a positive, finite scale (its nominal magnitude)"));

    const std::vector<double> times = outputTimes(simulation);
    SensitivityResult result;
    result.nominal.columns.resize(simulation.record.size());
    result.sensitivities.assign(
        static_cast<std::size_t>(directions), std::vector<std::vector<double>>(simulation.record.size()));
    Context context;
    context.tape = &tape;
    context.cancel = simulation.cancel;
    context.ds.resize(static_cast<std::size_t>(directions));
    context.out.resize(static_cast<std::size_t>(directions));
    for (const auto& tangent : request.parameterTangents)
        context.dp.push_back(tangent.data());

    const std::vector<double> x0 = tape.initialState(system);
    const sunindextype n = static_cast<sunindextype>(x0.size());
    if (n == 0) {
        // No storage: the outputs are functions of time and parameters only.
        result.nominal.statistics.method = QStringLiteral("algebraic");
        for (double t : times)
            if (!record(tape, t, nullptr, {}, context, request, result))
                return sensitivityFailure(t, tape.failure());
        return result;
    }
    if (!cvode::allFinite(x0.data(), n))
        return sensitivityFailure(simulation.start, QStringLiteral("an initial state is not finite"));

    SUNContext rawContext = nullptr;
    if (SUNContext_Create(nullptr, &rawContext) != 0)
        return sensitivityFailure(simulation.start, QStringLiteral("cannot create the SUNDIALS context"));
    cvode::ContextPtr sundials(rawContext);
    cvode::VectorPtr y(N_VNew_Serial(n, rawContext));
    std::copy(x0.begin(), x0.end(), N_VGetArrayPointer(y.get()));
    VectorArray yS(directions, y.get());
    for (int k = 0; k < directions; ++k) {
        const std::vector<double> s0
            = initialStateTangent(system, request.parameterTangents[static_cast<std::size_t>(k)]);
        if (!cvode::allFinite(s0.data(), n))
            return sensitivityFailure(
                simulation.start, QStringLiteral("the derivative of an initial state is not finite"));
        std::copy(s0.begin(), s0.end(), yS.data(k));
    }

    result.nominal.statistics.method = simulation.settings.method == SolverMethod::Adams
        ? QStringLiteral("cvodes-adams")
        : QStringLiteral("cvodes-bdf");
    const cvode::IntegratorPtr mem = cvode::createIntegrator(
        rawContext, simulation.settings, rightHandSide, simulation.start, y.get(), context);
    if (!mem)
        return sensitivityFailure(simulation.start, QStringLiteral("cannot initialise CVODES"));
    const auto linear = cvode::attachLinearSolver(
        mem.get(), y.get(), rawContext, simulation.settings.linearSolver, system, context);
    if (!linear)
        return sensitivityFailure(simulation.start, QStringLiteral("cannot attach the linear solver"));
    result.nominal.statistics.linearSolver = linear->description;

    if (directions > 0) {
        if (CVodeSensInit(mem.get(), directions, CV_STAGGERED, sensitivityRightHandSide, yS.get())
            != CV_SUCCESS)
            return sensitivityFailure(
                simulation.start, QStringLiteral("cannot initialise the sensitivities"));
        // pbar scales the sensitivities' error weights: p_j s_j has the states' magnitude.
        std::vector<double> scales = request.parameterScales;
        CVodeSetSensParams(mem.get(), nullptr, scales.data(), nullptr);
        CVodeSensEEtolerances(mem.get());
        CVodeSetSensErrCon(mem.get(), SUNFALSE); // see the header
    }

    auto& statistics = result.nominal.statistics;
    const auto accumulate = [&] {
        cvode::addCounters(mem.get(), statistics);
        if (directions > 0) {
            long value = 0;
            CVodeGetSensNumRhsEvals(mem.get(), &value);
            result.sensitivityRhsEvaluations += value;
        }
    };
    // Integrates to `target` and reads the sensitivities there: nullopt, or the sensitivityFailure to return.
    double t = simulation.start;
    const auto advance = [&](double target) -> std::optional<Result<SensitivityResult>> {
        const int flag = CVode(mem.get(), target, y.get(), &t, CV_NORMAL);
        if (context.cancelled)
            return sensitivityFailure(t, QStringLiteral("cancelled"));
        if (flag < 0)
            return sensitivityFailure(t, describeCvodeFlag(flag, simulation), context.failureDetail());
        if (directions > 0 && CVodeGetSens(mem.get(), &t, yS.get()) != CV_SUCCESS)
            return sensitivityFailure(t, QStringLiteral("cannot read the sensitivities"));
        return std::nullopt;
    };

    double* state = N_VGetArrayPointer(y.get());
    std::vector<const double*> ds;
    for (int k = 0; k < directions; ++k)
        ds.push_back(yS.data(k));
    if (!record(tape, times.front(), state, ds, context, request, result))
        return sensitivityFailure(times.front(), tape.failure());
    std::size_t nextOutput = 1;
    for (double segmentEnd : cvode::segmentEnds(system, simulation.start, simulation.stop)) {
        CVodeSetStopTime(mem.get(), segmentEnd);
        while (nextOutput < times.size() && times[nextOutput] <= segmentEnd * (1 + 1e-14)) {
            if (context.stopRequested())
                return sensitivityFailure(t, QStringLiteral("cancelled"));
            if (auto failed = advance(std::min(times[nextOutput], segmentEnd)))
                return std::move(*failed);
            if (!record(tape, times[nextOutput], state, ds, context, request, result))
                return sensitivityFailure(t, tape.failure());
            ++nextOutput;
        }
        if (segmentEnd < simulation.stop) {
            if (t < segmentEnd)
                if (auto failed = advance(segmentEnd))
                    return std::move(*failed);
            accumulate();
            CVodeReInit(mem.get(), segmentEnd, y.get());
            if (directions > 0)
                CVodeSensReInit(mem.get(), CV_STAGGERED, yS.get());
            t = segmentEnd;
        }
    }
    accumulate();
    return result;
}

} // namespace paynter::solve
