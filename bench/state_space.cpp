#include "state_space.h"

#include "core/experiment/compiled_model.h"
#include "core/units/unit.h"

#include <QJsonArray>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <random>

namespace paynter::bench {

namespace {

    QJsonArray matrixJson(const Eigen::MatrixXd& m)
    {
        QJsonArray rows;
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            QJsonArray row;
            for (Eigen::Index j = 0; j < m.cols(); ++j)
                row.append(m(i, j));
            rows.append(row);
        }
        return rows;
    }

    QJsonArray vectorJson(const Eigen::VectorXd& v)
    {
        QJsonArray out;
        for (Eigen::Index i = 0; i < v.size(); ++i)
            out.append(v[i]);
        return out;
    }

    Eigen::MatrixXd matrixFrom(const QJsonValue& value, Eigen::Index cols)
    {
        const QJsonArray rows = value.toArray();
        Eigen::MatrixXd m(rows.size(), cols);
        for (Eigen::Index i = 0; i < m.rows(); ++i) {
            const QJsonArray row = rows[static_cast<qsizetype>(i)].toArray();
            for (Eigen::Index j = 0; j < cols; ++j)
                m(i, j) = row[static_cast<qsizetype>(j)].toDouble(std::nan(""));
        }
        return m;
    }

    Eigen::VectorXd vectorFrom(const QJsonValue& value)
    {
        const QJsonArray a = value.toArray();
        Eigen::VectorXd v(a.size());
        for (Eigen::Index i = 0; i < v.size(); ++i)
            v[i] = a[static_cast<qsizetype>(i)].toDouble(std::nan(""));
        return v;
    }

    // The one sine block of the project: the flagship's and the stand-in's drive.
    const Element* sineBlock(const Project& project)
    {
        const Element* found = nullptr;
        for (const auto& [id, element] : project.graph.elements)
            if (element.kind == ElementKind::Sine) {
                if (found)
                    return nullptr;
                found = &element;
            }
        return found;
    }

} // namespace

double SineInput::at(double t) const
{
    return offset + amplitude * std::sin(omega * t + phase);
}

Result<StateSpace> exportStateSpace(const Project& project, const Experiment& experiment)
{
    const QString where = QStringLiteral("experiment '%1'").arg(experiment.name);
    if (experiment.kind != QLatin1String("transient"))
        return Result<StateSpace>::failure(
            where, QStringLiteral("the benchmark needs a transient experiment"));
    const Element* sine = sineBlock(project);
    if (!sine)
        return Result<StateSpace>::failure(
            where, QStringLiteral("the benchmark needs exactly one sine block as the input"));
    auto compiled = CompiledModel::build(project, experiment.parameters);
    if (!compiled)
        return Result<StateSpace>(compiled.errors());
    CompiledModel& model = compiled.value();

    StateSpace ss;
    ss.experiment = experiment.name;
    ss.inputName = sine->name;
    ss.start = experiment.start;
    ss.stop = experiment.stop;
    ss.outputInterval = experiment.outputInterval;
    ss.method = methodName(experiment.solver.method);
    ss.relTol = experiment.solver.relTol;
    ss.absTol = experiment.solver.absTol;
    ss.maxSteps = experiment.solver.maxSteps;
    ss.maxStep = experiment.solver.maxStep;

    const auto& table = model.system.parameters;
    const auto parameter = [&](const char* name) {
        const int index = table.indexOf(sine->name + QLatin1Char('.') + QLatin1String(name));
        return index >= 0 ? table.value(index) : std::nan("");
    };
    ss.input.offset = parameter("offset");
    ss.input.amplitude = parameter("amplitude");
    ss.input.omega = 2.0 * std::numbers::pi * parameter("frequency");
    ss.input.phase = parameter("phase");

    const QString outputName = experiment.outputs.isEmpty()
        ? (project.outputs.empty() ? QString() : project.outputs.front().name)
        : experiment.outputs.front();
    const OutputSpec* output = project.output(outputName);
    if (!output)
        return Result<StateSpace>::failure(where, QStringLiteral("the benchmark needs an output"));
    ss.outputName = output->name;
    ss.outputUnit = output->unit;
    if (!output->unit.isEmpty()) {
        auto unit = units::parse(output->unit);
        if (!unit)
            return Result<StateSpace>::failure(
                QStringLiteral("output '%1'").arg(output->name), unit.errorText());
        ss.outputScale = unit->scale;
    }
    const int outputVariable = model.resolveQuantity(output->quantity);
    const int inputVariable = model.resolveQuantity(sine->name);
    if (outputVariable < 0 || inputVariable < 0)
        return Result<StateSpace>::failure(where, QStringLiteral("cannot resolve the input or the output"));

    std::vector<double> x0 = model.tape.initialState(model.system);
    const int n = model.tape.stateCount();
    for (const auto& s : model.system.states)
        ss.stateNames << model.system.variables[static_cast<std::size_t>(s.variable)].name;
    if (!model.tape.linearise(
            ss.start, x0.data(), { inputVariable }, { outputVariable }, ss.a, ss.b, ss.c, ss.d))
        return Result<StateSpace>::failure(where, model.tape.failure());
    ss.x0 = Eigen::Map<const Eigen::VectorXd>(x0.data(), n);

    // The affine part, and the checks that the matrices describe the tape everywhere.
    std::vector<double> f(static_cast<std::size_t>(n));
    const auto rhs = [&](double t, const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
        if (!model.tape.derivatives(t, x.data(), f.data()))
            return std::nullopt;
        return Eigen::Map<const Eigen::VectorXd>(f.data(), n);
    };
    const auto f0 = rhs(ss.start, ss.x0);
    if (!f0)
        return Result<StateSpace>::failure(where, model.tape.failure());
    ss.e = *f0 - ss.a * ss.x0 - ss.b.col(0) * ss.input.at(ss.start);
    std::mt19937 random(6);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double xScale = std::max(1e-6, ss.x0.cwiseAbs().maxCoeff());
    for (int trial = 0; trial < 5; ++trial) {
        const double t = ss.start + (ss.stop - ss.start) * (0.5 + 0.5 * unit(random));
        Eigen::VectorXd x(n);
        for (int i = 0; i < n; ++i)
            x[i] = xScale * unit(random);
        const auto fx = rhs(t, x);
        if (!fx)
            return Result<StateSpace>::failure(where, model.tape.failure());
        const Eigen::VectorXd predicted = ss.a * x + ss.b.col(0) * ss.input.at(t) + ss.e;
        const double scale = fx->cwiseAbs().maxCoeff() + predicted.cwiseAbs().maxCoeff();
        if ((*fx - predicted).cwiseAbs().maxCoeff() > 1e-9 * scale)
            return Result<StateSpace>::failure(where,
                QStringLiteral("the model is not linear in its states with the sine input %1 (or the sine is "
                               "not its only input)")
                    .arg(sine->name));
        if (!model.tape.evaluateAll(t, x.data()))
            return Result<StateSpace>::failure(where, model.tape.failure());
        const double u = model.tape.value(inputVariable);
        if (std::abs(u - ss.input.at(t)) > 1e-12 * (std::abs(ss.input.offset) + std::abs(ss.input.amplitude)))
            return Result<StateSpace>::failure(
                where, QStringLiteral("the sine read from the parameters does not match the tape"));
    }
    return ss;
}

QJsonObject stateSpaceJson(const StateSpace& m)
{
    return QJsonObject {
        { QStringLiteral("experiment"), m.experiment },
        { QStringLiteral("input"),
            QJsonObject { { QStringLiteral("name"), m.inputName }, { QStringLiteral("U0"), m.input.offset },
                { QStringLiteral("U1"), m.input.amplitude }, { QStringLiteral("omega"), m.input.omega },
                { QStringLiteral("phase"), m.input.phase } } },
        { QStringLiteral("output"),
            QJsonObject { { QStringLiteral("name"), m.outputName }, { QStringLiteral("unit"), m.outputUnit },
                { QStringLiteral("scale"), m.outputScale } } },
        { QStringLiteral("states"), QJsonArray::fromStringList(m.stateNames) },
        { QStringLiteral("A"), matrixJson(m.a) },
        { QStringLiteral("B"), matrixJson(m.b) },
        { QStringLiteral("C"), matrixJson(m.c) },
        { QStringLiteral("D"), matrixJson(m.d) },
        { QStringLiteral("e"), vectorJson(m.e) },
        { QStringLiteral("x0"), vectorJson(m.x0) },
        { QStringLiteral("start"), m.start },
        { QStringLiteral("stop"), m.stop },
        { QStringLiteral("outputInterval"), m.outputInterval },
        { QStringLiteral("solver"),
            QJsonObject { { QStringLiteral("method"), m.method }, { QStringLiteral("relTol"), m.relTol },
                { QStringLiteral("absTol"), m.absTol },
                { QStringLiteral("maxSteps"), static_cast<double>(m.maxSteps) },
                { QStringLiteral("maxStep"), m.maxStep } } },
    };
}

Result<StateSpace> stateSpaceFromJson(const QJsonObject& json)
{
    StateSpace m;
    m.experiment = json.value(QStringLiteral("experiment")).toString();
    const QJsonObject input = json.value(QStringLiteral("input")).toObject();
    m.inputName = input.value(QStringLiteral("name")).toString();
    m.input = { input.value(QStringLiteral("U0")).toDouble(), input.value(QStringLiteral("U1")).toDouble(),
        input.value(QStringLiteral("omega")).toDouble(), input.value(QStringLiteral("phase")).toDouble() };
    const QJsonObject output = json.value(QStringLiteral("output")).toObject();
    m.outputName = output.value(QStringLiteral("name")).toString();
    m.outputUnit = output.value(QStringLiteral("unit")).toString();
    m.outputScale = output.value(QStringLiteral("scale")).toDouble(1.0);
    for (const auto& s : json.value(QStringLiteral("states")).toArray())
        m.stateNames << s.toString();
    m.x0 = vectorFrom(json.value(QStringLiteral("x0")));
    const Eigen::Index n = m.x0.size();
    m.a = matrixFrom(json.value(QStringLiteral("A")), n);
    m.b = matrixFrom(json.value(QStringLiteral("B")), 1);
    m.c = matrixFrom(json.value(QStringLiteral("C")), n);
    m.d = matrixFrom(json.value(QStringLiteral("D")), 1);
    m.e = vectorFrom(json.value(QStringLiteral("e")));
    m.start = json.value(QStringLiteral("start")).toDouble();
    m.stop = json.value(QStringLiteral("stop")).toDouble();
    m.outputInterval = json.value(QStringLiteral("outputInterval")).toDouble();
    const QJsonObject solver = json.value(QStringLiteral("solver")).toObject();
    m.method = solver.value(QStringLiteral("method")).toString();
    m.relTol = solver.value(QStringLiteral("relTol")).toDouble();
    m.absTol = solver.value(QStringLiteral("absTol")).toDouble();
    m.maxSteps = static_cast<long>(solver.value(QStringLiteral("maxSteps")).toDouble(100000));
    m.maxStep = solver.value(QStringLiteral("maxStep")).toDouble();
    if (m.a.rows() != n || m.b.rows() != n || m.e.size() != n || m.c.rows() != 1 || !m.a.allFinite())
        return Result<StateSpace>::failure(
            QStringLiteral("state space"), QStringLiteral("inconsistent matrix sizes"));
    return m;
}

std::vector<double> outputTimes(double start, double stop, double interval)
{
    std::vector<double> times;
    const long count = std::lround(std::floor((stop - start) / interval + 1e-9));
    for (long k = 0; k <= count; ++k)
        times.push_back(start + static_cast<double>(k) * interval);
    if (times.back() < stop - 1e-12 * std::max(1.0, std::abs(stop)))
        times.push_back(stop);
    return times;
}

namespace {

    // The reference is computed in long double (64-bit mantissa): the flagship's A is
    // badly conditioned (stiff bridge modes next to the 1 Hz drive, and a zero eigenvalue
    // where a chain of springs runs from ground to ground), so double precision alone
    // would limit the reference to about the accuracy of the solvers it judges.
    using Real = long double;
    using RMatrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
    using RVector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
    using CReal = std::complex<Real>;
    using CMatrix = Eigen::Matrix<CReal, Eigen::Dynamic, Eigen::Dynamic>;
    using CVector = Eigen::Matrix<CReal, Eigen::Dynamic, 1>;

    // z(t_k) for z' = G z, z(start) = z0: exp(G * interval) propagates along the output
    // grid (every mode of a stable model decays or keeps its size, so rounding does not
    // grow); an off-grid last time gets its own exponential.
    std::vector<RVector> propagate(
        const RMatrix& g, const RVector& z0, double start, double interval, const std::vector<double>& times)
    {
        const RMatrix step = (g * static_cast<Real>(interval)).exp();
        std::vector<RVector> out;
        out.reserve(times.size());
        RVector z = z0;
        double previous = start;
        for (double t : times) {
            const double dt = t - previous;
            if (dt == 0.0) {
            } else if (std::abs(dt - interval) <= 1e-9 * interval) {
                z = step * z;
            } else {
                z = (g * static_cast<Real>(dt)).exp() * z;
            }
            out.push_back(z);
            previous = t;
        }
        return out;
    }

    Real sineAt(const SineInput& u, double t)
    {
        return static_cast<Real>(u.offset)
            + static_cast<Real>(u.amplitude)
            * std::sin(static_cast<Real>(u.omega) * t + static_cast<Real>(u.phase));
    }

} // namespace

std::vector<double> exactOutput(const StateSpace& m, const std::vector<double>& times)
{
    const Eigen::Index n = m.a.rows();
    const RMatrix a = m.a.cast<Real>();
    const RVector b = m.b.col(0).cast<Real>();
    const RVector c = m.c.row(0).transpose().cast<Real>();
    const RVector e = m.e.cast<Real>();
    // x_p(t) = x_s + Im(X exp(j (w t + phi))) with (j w I - A) X = B U1 and A x_s = -(B U0 + e);
    // x_s by the minimum-norm solution, since A may be singular (the forcing then lies in
    // its range, which the check below confirms).
    const RVector forcing = -(b * static_cast<Real>(m.input.offset) + e);
    const RVector xs = a.completeOrthogonalDecomposition().solve(forcing);
    const Real residual = (a * xs - forcing).cwiseAbs().maxCoeff();
    const CMatrix shifted
        = CReal(0, static_cast<Real>(m.input.omega)) * CMatrix::Identity(n, n) - a.cast<CReal>();
    const CVector x1 = shifted.fullPivLu().solve((b * static_cast<Real>(m.input.amplitude)).cast<CReal>());
    const auto particular = [&](double t) -> RVector {
        const Real phase = static_cast<Real>(m.input.omega) * t + static_cast<Real>(m.input.phase);
        return xs + (x1 * std::exp(CReal(0, phase))).imag();
    };
    if (!(residual <= 1e-12L * (1 + forcing.cwiseAbs().maxCoeff())))
        return std::vector<double>(
            times.size(), std::nan("")); // no steady state: the input drives a free motion
    const std::vector<RVector> homogeneous
        = propagate(a, m.x0.cast<Real>() - particular(m.start), m.start, m.outputInterval, times);
    std::vector<double> y;
    y.reserve(times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        const RVector x = particular(times[k]) + homogeneous[k];
        y.push_back(static_cast<double>(c.dot(x) + static_cast<Real>(m.d(0, 0)) * sineAt(m.input, times[k])));
    }
    return y;
}

std::vector<double> exactOutputAugmented(const StateSpace& m, const std::vector<double>& times)
{
    const Eigen::Index n = m.a.rows();
    RMatrix aug = RMatrix::Zero(n + 3, n + 3);
    aug.topLeftCorner(n, n) = m.a.cast<Real>();
    aug.block(0, n, n, 1) = (m.b.col(0) * m.input.offset + m.e).cast<Real>();
    aug.block(0, n + 1, n, 1) = (m.b.col(0) * m.input.amplitude).cast<Real>();
    aug(n + 1, n + 2) = static_cast<Real>(m.input.omega); // (sin)' = w cos
    aug(n + 2, n + 1) = -static_cast<Real>(m.input.omega); // (cos)' = -w sin
    RVector z0(n + 3);
    const Real phase0 = static_cast<Real>(m.input.omega) * m.start + static_cast<Real>(m.input.phase);
    z0 << m.x0.cast<Real>(), 1, std::sin(phase0), std::cos(phase0);
    const RVector c = m.c.row(0).transpose().cast<Real>();
    const std::vector<RVector> z = propagate(aug, z0, m.start, m.outputInterval, times);
    std::vector<double> y;
    y.reserve(times.size());
    for (std::size_t k = 0; k < times.size(); ++k)
        y.push_back(static_cast<double>(
            c.dot(z[k].head(n)) + static_cast<Real>(m.d(0, 0)) * sineAt(m.input, times[k])));
    return y;
}

double maxRelativeError(const std::vector<double>& y, const std::vector<double>& exact)
{
    if (y.size() != exact.size() || y.empty())
        return std::nan("");
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        worst = std::max(worst, std::abs(y[i] - exact[i]));
        scale = std::max(scale, std::abs(exact[i]));
    }
    return worst / scale;
}

} // namespace paynter::bench
