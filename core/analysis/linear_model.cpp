#include "core/analysis/linear_model.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace paynter::analysis {

namespace {

    constexpr int kMaxNewtonSteps = 50;

    QString stateName(const CompiledModel& model, int i)
    {
        const auto& s = model.system.states[static_cast<std::size_t>(i)];
        return model.system.variables[static_cast<std::size_t>(s.variable)].name;
    }

    // Newton's method on f(x) = 0 with the minimum-norm step (complete orthogonal
    // decomposition), so that states the derivatives do not depend on (an integrating
    // sensor, a free rigid-body position) keep their initial values instead of making the
    // Jacobian singular.
    Diagnostics solveSteadyState(
        CompiledModel& model, double time, std::vector<double>& x, const Subject& where)
    {
        Diagnostics errors;
        const int n = model.tape.stateCount();
        std::vector<double> f(static_cast<std::size_t>(n));
        Eigen::MatrixXd a, b, c, d;
        double initialNorm = -1.0;
        for (int step = 0; step <= kMaxNewtonSteps; ++step) {
            if (!model.tape.derivatives(time, x.data(), f.data())) {
                errors.error(
                    where, QStringLiteral("searching the steady state: %1").arg(model.tape.failure()));
                return errors;
            }
            const Eigen::Map<Eigen::VectorXd> residual(f.data(), n);
            const double norm = residual.lpNorm<Eigen::Infinity>();
            if (initialNorm < 0.0)
                initialNorm = norm;
            const double xNorm = Eigen::Map<Eigen::VectorXd>(x.data(), n).lpNorm<Eigen::Infinity>();
            if (norm <= 1e-10 * (1.0 + initialNorm))
                return errors;
            if (!model.tape.linearise(time, x.data(), {}, {}, a, b, c, d)) {
                errors.error(
                    where, QStringLiteral("searching the steady state: %1").arg(model.tape.failure()));
                return errors;
            }
            const Eigen::VectorXd delta = a.completeOrthogonalDecomposition().solve(-residual);
            if (!delta.allFinite())
                break;
            if (delta.lpNorm<Eigen::Infinity>() <= 1e-14 * (1.0 + xNorm))
                break; // no step reduces the residual: it lies outside the range of A
            for (int i = 0; i < n; ++i)
                x[static_cast<std::size_t>(i)] += delta[i];
        }
        int worst = 0;
        for (int i = 1; i < n; ++i)
            if (std::abs(f[static_cast<std::size_t>(i)]) > std::abs(f[static_cast<std::size_t>(worst)]))
                worst = i;
        errors.error(where,
            QStringLiteral("no steady state for the inputs' values at t = %1 s: d/dt of '%2' stays %3 (the "
                           "inputs may drive "
                           "an integrator or a free motion); use \"operatingPoint\": \"initial\"")
                .arg(time)
                .arg(n > 0 ? stateName(model, worst) : QString())
                .arg(n > 0 ? f[static_cast<std::size_t>(worst)] : 0.0, 0, 'g', 6));
        return errors;
    }

    struct InputDerivativeSeed {
        int variable = 0; // der(u), der(der(u)), ...
        int input = 0; // index of u among the inputs
        int order = 1;
    };

    // The time derivatives of the inputs that the equations use (derivative causality).
    std::vector<InputDerivativeSeed> inputDerivativeSeeds(
        const equations::EquationSystem& system, const std::vector<int>& inputs)
    {
        std::vector<InputDerivativeSeed> seeds;
        for (std::size_t i = 0; i < inputs.size(); ++i) {
            int order = 0;
            for (auto it = system.timeDerivatives.find(inputs[i]); it != system.timeDerivatives.end();
                 it = system.timeDerivatives.find(it->second))
                seeds.push_back({ it->second, static_cast<int>(i), ++order });
        }
        return seeds;
    }

} // namespace

Result<LinearModel> linearise(CompiledModel& model, OperatingPoint point, double time,
    const std::vector<int>& inputs, const std::vector<int>& outputs, const Subject& where)
{
    LinearModel linear;
    linear.time = time;
    linear.operatingPoint = model.tape.initialState(model.system);
    for (std::size_t i = 0; i < linear.operatingPoint.size(); ++i)
        if (!std::isfinite(linear.operatingPoint[i]))
            return Result<LinearModel>::failure(Subject::element(model.system.states[i].origin),
                QStringLiteral("the initial value of state '%1' is not finite")
                    .arg(stateName(model, static_cast<int>(i))));
    if (point == OperatingPoint::Steady)
        if (auto errors = solveSteadyState(model, time, linear.operatingPoint, where); errors.hasErrors())
            return Result<LinearModel>(errors);
    // The inputs' time derivatives are inputs of their own (columns after the inputs').
    const std::vector<InputDerivativeSeed> seeds = inputDerivativeSeeds(model.system, inputs);
    std::vector<int> columns = inputs;
    for (const InputDerivativeSeed& seed : seeds)
        columns.push_back(seed.variable);
    Eigen::MatrixXd b, d;
    if (!model.tape.linearise(time, linear.operatingPoint.data(), columns, outputs, linear.a, b, linear.c, d))
        return Result<LinearModel>::failure(
            where, QStringLiteral("linearising: %1").arg(model.tape.failure()));
    if (!linear.a.allFinite() || !b.allFinite() || !linear.c.allFinite() || !d.allFinite())
        return Result<LinearModel>::failure(where,
            QStringLiteral(
                "the Jacobian at the operating point is not finite (a law is not differentiable there)"));
    const Eigen::Index m = static_cast<Eigen::Index>(inputs.size());
    linear.b = b.leftCols(m);
    linear.d = d.leftCols(m);
    int highestOrder = 0;
    for (const InputDerivativeSeed& seed : seeds)
        highestOrder = std::max(highestOrder, seed.order);
    for (int order = 1; order <= highestOrder; ++order)
        linear.inputDerivatives.push_back(
            { order, Eigen::MatrixXd::Zero(b.rows(), m), Eigen::MatrixXd::Zero(d.rows(), m) });
    for (std::size_t k = 0; k < seeds.size(); ++k) {
        InputDerivativeTerm& term = linear.inputDerivatives[static_cast<std::size_t>(seeds[k].order - 1)];
        const Eigen::Index column = m + static_cast<Eigen::Index>(k);
        term.b.col(seeds[k].input) = b.col(column);
        term.d.col(seeds[k].input) = d.col(column);
    }
    return linear;
}

std::vector<Mode> modesOf(const Eigen::MatrixXd& a)
{
    std::vector<Mode> modes;
    if (a.rows() == 0)
        return modes;
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(a, false);
    const Eigen::VectorXcd values = solver.eigenvalues();
    double largest = 0.0;
    for (Eigen::Index i = 0; i < values.size(); ++i)
        largest = std::max(largest, std::abs(values[i]));
    for (Eigen::Index i = 0; i < values.size(); ++i) {
        Mode mode;
        mode.eigenvalue = values[i];
        const double magnitude = std::abs(values[i]);
        // Round-off leaves zero eigenvalues (integrators) at ~1e-16 of the largest one.
        if (magnitude <= 1e-13 * largest || magnitude == 0.0) {
            mode.eigenvalue = 0.0;
            mode.dampingRatio = std::numeric_limits<double>::quiet_NaN();
        } else {
            mode.naturalFrequency = magnitude / (2.0 * std::numbers::pi);
            mode.dampedFrequency = std::abs(values[i].imag()) / (2.0 * std::numbers::pi);
            mode.dampingRatio = -values[i].real() / magnitude;
        }
        modes.push_back(mode);
    }
    std::sort(modes.begin(), modes.end(), [](const Mode& x, const Mode& y) {
        if (x.naturalFrequency != y.naturalFrequency)
            return x.naturalFrequency < y.naturalFrequency;
        return x.eigenvalue.imag() > y.eigenvalue.imag();
    });
    return modes;
}

bool isLightlyDamped(const Mode& mode)
{
    return mode.eigenvalue.imag() > 0.0 && mode.dampingRatio < 0.7;
}

std::optional<Mode> lightlyDampedMode(const std::vector<Mode>& modes, int n)
{
    int seen = 0;
    for (const Mode& mode : modes)
        if (isLightlyDamped(mode) && ++seen == n)
            return mode;
    return std::nullopt;
}

Eigen::MatrixXcd frequencyResponseAt(const LinearModel& model, double frequency)
{
    const Eigen::Index n = model.a.rows();
    const Complex jw(0.0, 2.0 * std::numbers::pi * frequency);
    Eigen::MatrixXcd h = model.d.cast<Complex>();
    Eigen::MatrixXcd b = model.b.cast<Complex>();
    for (const InputDerivativeTerm& term : model.inputDerivatives) {
        const Complex power = std::pow(jw, term.order);
        h += power * term.d.cast<Complex>();
        b += power * term.b.cast<Complex>();
    }
    if (n == 0)
        return h;
    const Eigen::MatrixXcd m = jw * Eigen::MatrixXcd::Identity(n, n) - model.a.cast<Complex>();
    const Eigen::MatrixXcd x = m.partialPivLu().solve(b);
    h += model.c.cast<Complex>() * x;
    return h;
}

} // namespace paynter::analysis
