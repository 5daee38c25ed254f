#include "handwritten_cvode.h"

#include "harness.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

namespace paynter::bench {

namespace {

    // x' = A x + b u(t) + e with A in compressed rows: what one would write by hand.
    struct HandRhs {
        std::vector<int> rowStart;
        std::vector<int> column;
        std::vector<double> value;
        std::vector<double> b;
        std::vector<double> e;
        SineInput input;
        bool inputFirst = false;
        Eigen::MatrixXd a;
    };

    int handRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user)
    {
        const auto* m = static_cast<const HandRhs*>(user);
        const double* x = N_VGetArrayPointer(y);
        double* dx = N_VGetArrayPointer(ydot);
        const double u = m->input.offset + m->input.amplitude * std::sin(m->input.omega * t + m->input.phase);
        const std::size_t n = m->b.size();
        for (std::size_t i = 0; i < n; ++i) {
            double sum = m->inputFirst ? m->e[i] + m->b[i] * u : 0.0;
            for (int k = m->rowStart[i]; k < m->rowStart[i + 1]; ++k)
                sum += m->value[static_cast<std::size_t>(k)] * x[m->column[static_cast<std::size_t>(k)]];
            dx[i] = m->inputFirst ? sum : sum + m->b[i] * u + m->e[i];
        }
        return 0;
    }

    int exactJacobian(
        sunrealtype, N_Vector, N_Vector, SUNMatrix jacobian, void* user, N_Vector, N_Vector, N_Vector)
    {
        const auto* m = static_cast<const HandRhs*>(user);
        const Eigen::Index n = m->a.rows();
        for (Eigen::Index j = 0; j < n; ++j) {
            double* column = SUNDenseMatrix_Column(jacobian, j);
            for (Eigen::Index i = 0; i < n; ++i)
                column[i] = m->a(i, j);
        }
        return 0;
    }

} // namespace

QString HandwrittenVariant::name() const
{
    return QStringLiteral("%1, %2").arg(
        inputFirst ? QStringLiteral("(e + B u) + A x") : QStringLiteral("A x + (B u + e)"),
        exactJacobian ? QStringLiteral("exact Jacobian A") : QStringLiteral("difference-quotient Jacobian"));
}

HandwrittenRun solveHandwritten(const StateSpace& model, HandwrittenVariant variant)
{
    HandwrittenRun run;
    HandRhs rhs;
    rhs.inputFirst = variant.inputFirst;
    rhs.a = model.a;
    const int n = static_cast<int>(model.a.rows());
    rhs.rowStart.push_back(0);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j)
            if (model.a(i, j) != 0.0) {
                rhs.column.push_back(j);
                rhs.value.push_back(model.a(i, j));
            }
        rhs.rowStart.push_back(static_cast<int>(rhs.column.size()));
        rhs.b.push_back(model.b(i, 0));
        rhs.e.push_back(model.e[i]);
    }
    rhs.input = model.input;
    std::vector<double> c(model.c.data(), model.c.data() + n);
    const double d = model.d(0, 0);
    const std::vector<double> times = outputTimes(model.start, model.stop, model.outputInterval);

    const Stopwatch watch;
    SUNContext context = nullptr;
    SUNContext_Create(nullptr, &context);
    N_Vector y = N_VNew_Serial(n, context);
    double* x = N_VGetArrayPointer(y);
    for (int i = 0; i < n; ++i)
        x[i] = model.x0[i];
    void* mem = CVodeCreate(model.method == QLatin1String("bdf") ? CV_BDF : CV_ADAMS, context);
    CVodeInit(mem, handRhs, model.start, y);
    CVodeSStolerances(mem, model.relTol, model.absTol);
    CVodeSetUserData(mem, &rhs);
    CVodeSetMaxNumSteps(mem, model.maxSteps);
    if (model.maxStep > 0)
        CVodeSetMaxStep(mem, model.maxStep);
    SUNMatrix matrix = SUNDenseMatrix(n, n, context);
    SUNLinearSolver linear = SUNLinSol_Dense(y, matrix, context);
    CVodeSetLinearSolver(mem, linear, matrix);
    if (variant.exactJacobian)
        CVodeSetJacFn(mem, exactJacobian);
    CVodeSetStopTime(mem, model.stop);

    run.times.reserve(times.size());
    run.output.reserve(times.size());
    const auto record = [&](double t) {
        double value = d * model.input.at(t);
        for (int i = 0; i < n; ++i)
            value += c[static_cast<std::size_t>(i)] * x[i];
        run.times.push_back(t);
        run.output.push_back(value);
    };
    record(times.front());
    run.ok = true;
    double t = model.start;
    for (std::size_t k = 1; k < times.size(); ++k) {
        const int flag = CVode(mem, times[k], y, &t, CV_NORMAL);
        if (flag < 0) {
            run.ok = false;
            run.error = QStringLiteral("CVODE failed at t = %1: %2")
                            .arg(t)
                            .arg(QString::fromLatin1(CVodeGetReturnFlagName(flag)));
            break;
        }
        record(times[k]);
    }
    CVodeGetNumSteps(mem, &run.steps);
    CVodeGetNumRhsEvals(mem, &run.rhsEvaluations);
    CVodeGetNumErrTestFails(mem, &run.errorTestFailures);
    CVodeGetNumNonlinSolvConvFails(mem, &run.convergenceFailures);
    CVodeGetNumJacEvals(mem, &run.jacobianEvaluations);
    CVodeFree(&mem);
    SUNLinSolFree(linear);
    SUNMatDestroy(matrix);
    N_VDestroy(y);
    SUNContext_Free(&context);
    run.seconds = watch.wall(); // solve::simulate frees its objects before returning too
    run.cpuSeconds = watch.cpu();
    return run;
}

} // namespace paynter::bench
