// The exact solver for linear time-invariant models (core/solve/exact_linear): against the
// closed forms of the linear examples and of an RC circuit under every source shape, a stiff
// RC ladder against its eigen-decomposition, CVODE at rtol 1e-12 where no closed form is at
// hand, and the choice between it and CVODE (automatic, forced, refused with a reason).
#include "support/project_support.h"

#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/solve/linearity.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;
using test::column;

namespace {

ExperimentResult run(const Project& p, const Experiment& e, const QMap<QString, QString>& overrides = {})
{
    auto r = runExperiment(p, e, overrides);
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return r.value();
}

ExperimentResult runExample(
    const QString& file, const QString& experiment, SolverMethod method = SolverMethod::Exact)
{
    const Project p = test::loadExample(QStringLiteral("projects/examples/") + file);
    Experiment e = *p.experiment(experiment);
    e.solver.method = method;
    return run(p, e);
}

// Largest |actual - expected(t)| over the run, relative to the largest |expected|.
template <typename Exact> double relativeError(const ExperimentResult& r, const QString& name, Exact exact)
{
    const auto& values = column(r, name).values;
    double worst = 0.0, size = 0.0;
    for (std::size_t i = 0; i < r.independent.size(); ++i) {
        worst = std::max(worst, std::abs(values[i] - exact(r.independent[i])));
        size = std::max(size, std::abs(exact(r.independent[i])));
    }
    return worst / size;
}

double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double worst = 0.0, size = 0.0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        worst = std::max(worst, std::abs(a[i] - b[i]));
        size = std::max(size, std::abs(b[i]));
    }
    return a.size() == b.size() ? worst / size : 1.0;
}

double secondOrderStep(double t, double omega0, double zeta)
{
    if (t < 0)
        return 0.0;
    const double wd = omega0 * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * omega0 * t) * (std::cos(wd * t) + zeta * omega0 / wd * std::sin(wd * t));
}

// u -> MSe -> 1 (R = 1 Ohm, C = 0.1 F): tau = 0.1 s, v_C' = (u - v_C) / tau.
Project rcProject(const QString& source, const QString& solver = QStringLiteral("\"method\": \"auto\""),
    const QString& resistorLaw = {}, double stop = 1.0)
{
    const QString law
        = resistorLaw.isEmpty() ? QString() : QStringLiteral(", \"law\": \"%1\"").arg(resistorLaw);
    const QString json = QStringLiteral(R"({ "formatVersion": 1, "name": "rc",
  "elements": [ %1,
    { "id": 2, "type": "MSe", "name": "Vs", "position": [0, 0], "inputs": [1] },
    { "id": 3, "type": "1", "name": "loop", "position": [100, 0] },
    { "id": 4, "type": "R", "name": "R1", "position": [100, -80], "parameters": { "R": "1" }%2 },
    { "id": 5, "type": "C", "name": "C1", "position": [200, 0], "parameters": { "C": "0.1" } } ],
  "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4 } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5 } } ],
  "outputs": [ { "name": "v_C", "quantity": "C1.e" }, { "name": "u", "quantity": "u" } ],
  "experiments": [ { "name": "run", "stop": %4, "outputInterval": 0.001, "solver": { %3, "relTol": 1e-12, "absTol": 1e-14 } } ] })")
                             .arg(source, law, solver)
                             .arg(stop);
    auto p = io::readProject(json.toUtf8(), QStringLiteral("rc"));
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
}

QString signalBlock(const QString& type, const QString& parameters, const QString& extra = {})
{
    return QStringLiteral(
        R"({ "id": 1, "type": "%1", "name": "u", "position": [-100, 0], "parameters": { %2 }%3 })")
        .arg(type, parameters, extra);
}

constexpr double kTau = 0.1;

// v_C for u = (t - t0)_+ (unit ramp from t0), from rest.
double rampResponse(double t, double t0)
{
    const double s = t - t0;
    return s <= 0 ? 0.0 : s - kTau * (1 - std::exp(-s / kTau));
}

// A stiff ladder: Se -> R1 -> C1 -> R2 -> C2 ... with time constants from 1e-8 s to 1 s.
Project ladderProject(int sections)
{
    QStringList elements, bonds;
    elements << QStringLiteral(
        R"({ "id": 1, "type": "Se", "name": "U", "position": [0, 0], "parameters": { "effort": "1" } })");
    int id = 2, bond = 1, previous = 1;
    for (int k = 0; k < sections; ++k) {
        const double capacitance = std::pow(10.0, -8.0 * k / (sections - 1));
        const int one = id++, r = id++, zero = id++, c = id++;
        elements
            << QStringLiteral(R"({ "id": %1, "type": "1", "name": "s%2", "position": [0, 0] })")
                   .arg(one)
                   .arg(k)
            << QStringLiteral(
                   R"({ "id": %1, "type": "R", "name": "R%2", "position": [0, 0], "parameters": { "R": "1" } })")
                   .arg(r)
                   .arg(k)
            << QStringLiteral(R"({ "id": %1, "type": "0", "name": "n%2", "position": [0, 0] })")
                   .arg(zero)
                   .arg(k)
            << QStringLiteral(
                   R"({ "id": %1, "type": "C", "name": "C%2", "position": [0, 0], "parameters": { "C": "%3" } })")
                   .arg(c)
                   .arg(k)
                   .arg(capacitance, 0, 'g', 17);
        const auto link = [&](int from, int to) {
            bonds << QStringLiteral(R"({ "id": %1, "from": { "element": %2 }, "to": { "element": %3 } })")
                         .arg(bond++)
                         .arg(from)
                         .arg(to);
        };
        link(previous, one);
        link(one, r);
        link(one, zero);
        link(zero, c);
        previous = zero;
    }
    QStringList outputs;
    for (int k = 0; k < sections; ++k)
        outputs << QStringLiteral(R"({ "name": "v%1", "quantity": "C%1.e" })").arg(k);
    const QString json
        = QStringLiteral(R"({ "formatVersion": 1, "name": "ladder", "elements": [ %1 ], "bonds": [ %2 ],
  "outputs": [ %3 ], "experiments": [ { "name": "charge", "stop": 2, "outputInterval": 0.01 } ] })")
              .arg(elements.join(QStringLiteral(",\n")), bonds.join(QStringLiteral(",\n")),
                  outputs.join(QStringLiteral(",\n")));
    auto p = io::readProject(json.toUtf8(), QStringLiteral("ladder"));
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
}

// The RC circuit of rcProject driven by a unit ramp from 0, with a branch across the
// capacitor switched by the parameter `on` (a transformer of ratio `on`): a capacitor Ch in
// series with a slider Rs that sticks below 0.5 V (a dead-zone conductance), the
// Maxwell-slip element of the flagship's PZT hysteresis. The transformer is turned so that
// its ratio multiplies (e1 = n e2, f2 = n f1), as in the flagship. `q0` is Ch's initial charge.
Project switchedBranchProject(const QString& on, const QString& q0)
{
    const QString json = QStringLiteral(R"({ "formatVersion": 1, "name": "switched",
  "parameters": [ { "name": "on", "expression": "%1" } ],
  "elements": [ { "id": 1, "type": "ramp", "name": "u", "position": [-100, 0] },
    { "id": 2, "type": "MSe", "name": "Vs", "position": [0, 0], "inputs": [1] },
    { "id": 3, "type": "1", "name": "loop", "position": [100, 0] },
    { "id": 4, "type": "R", "name": "R1", "position": [100, -80], "parameters": { "R": "1" } },
    { "id": 5, "type": "0", "name": "node", "position": [200, 0] },
    { "id": 6, "type": "C", "name": "C1", "position": [300, 0], "parameters": { "C": "0.1" } },
    { "id": 7, "type": "TF", "name": "sw", "position": [200, 80], "parameters": { "n": "on" } },
    { "id": 8, "type": "1", "name": "hb", "position": [200, 160] },
    { "id": 9, "type": "C", "name": "Ch", "position": [100, 160], "parameters": { "C": "0.01", "q0": "%2" } },
    { "id": 10, "type": "R", "name": "Rs", "position": [300, 160], "parameters": { "R": "0.1" },
      "law": "f = (e - max(-0.5, min(0.5, e)))/R" } ],
  "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4 } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5 } },
    { "id": 4, "from": { "element": 5 }, "to": { "element": 6 } },
    { "id": 5, "from": { "element": 5 }, "to": { "element": 7, "port": "p2" } },
    { "id": 6, "from": { "element": 7, "port": "p1" }, "to": { "element": 8 } },
    { "id": 7, "from": { "element": 8 }, "to": { "element": 9 } },
    { "id": 8, "from": { "element": 8 }, "to": { "element": 10 } } ],
  "outputs": [ { "name": "v_C", "quantity": "C1.e" }, { "name": "q_h", "quantity": "Ch.state" } ],
  "experiments": [ { "name": "run", "stop": 1, "outputInterval": 0.001, "solver": { "relTol": 1e-12, "absTol": 1e-14 } } ] })")
                             .arg(on, q0);
    auto p = io::readProject(json.toUtf8(), QStringLiteral("switched"));
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
}

} // namespace

class TestExactLinear : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rcStep()
    {
        const auto r = runExample(QStringLiteral("rc-circuit.bgproj"), QStringLiteral("charge"));
        QCOMPARE(r.statistics.method, QStringLiteral("exact"));
        QVERIFY(
            relativeError(r, QStringLiteral("v_C"), [](double t) { return 5 * (1 - std::exp(-t)); }) < 1e-10);
        QVERIFY(relativeError(r, QStringLiteral("i"), [](double t) { return 5 * std::exp(-t); }) < 1e-10);
    }

    void seriesRlcStepSplitsAtTheStep()
    {
        // The step at t = 10 ms lies on the output grid; a 0.1 ms grid shifted by a third puts
        // it between two output times, which the solver must split exactly.
        const Project p = test::loadExample(QStringLiteral("projects/examples/series-rlc.bgproj"));
        const double R = 10, L = 0.1, C = 100e-6, t0 = 0.01;
        const double w0 = 1 / std::sqrt(L * C), zeta = R / 2 * std::sqrt(C / L);
        const double wd = w0 * std::sqrt(1 - zeta * zeta);
        for (const double start : { 0.0, 0.0001 / 3 }) {
            Experiment e = *p.experiment(QStringLiteral("step"));
            e.solver.method = SolverMethod::Auto;
            e.start = start;
            const auto r = run(p, e);
            QCOMPARE(r.statistics.method, QStringLiteral("exact"));
            QVERIFY(r.statistics.reason.contains(QStringLiteral("linear time-invariant")));
            const double ev = relativeError(
                r, QStringLiteral("v_C"), [&](double t) { return secondOrderStep(t - t0, w0, zeta); });
            const double ei = relativeError(r, QStringLiteral("i"), [&](double t) {
                const double tau = t - t0;
                return tau < 0 ? 0.0 : C * std::exp(-zeta * w0 * tau) * w0 * w0 / wd * std::sin(wd * tau);
            });
            qInfo("start %g: v_C %.2g, i %.2g", start, ev, ei);
            QVERIFY(ev < 1e-10);
            QVERIFY(ei < 1e-10);
        }
    }

    void massSpringDamperAndItsSensor()
    {
        const auto r = runExample(QStringLiteral("mass-spring-damper.bgproj"), QStringLiteral("step"));
        const auto exact = [](double t) { return 1000 * 0.1 * secondOrderStep(t, 10, 0.1); };
        QVERIFY(relativeError(r, QStringLiteral("displacement"), exact) < 1e-10);
        QVERIFY(relativeError(r, QStringLiteral("x_sensor"), exact) < 1e-10);
    }

    void dcMotorDerivativeCausalityAndLoop()
    {
        {
            const auto r = runExample(QStringLiteral("dc-motor.bgproj"), QStringLiteral("start-up"));
            const double U = 12, Ra = 1, La = 0.5e-3, K = 0.05, J = 1e-5, b = 1e-5;
            Eigen::Matrix2d A;
            A << -Ra / La, -K / J, K / La, -b / J;
            const Eigen::Vector2d B(U, 0);
            const auto state = [&](double t) -> Eigen::Vector2d {
                return A.inverse() * ((A * t).exp() - Eigen::Matrix2d::Identity()) * B;
            };
            QVERIFY(
                relativeError(r, QStringLiteral("speed"), [&](double t) { return state(t)[1] / J; }) < 1e-10);
            QVERIFY(relativeError(r, QStringLiteral("current"), [&](double t) { return state(t)[0] / La; })
                < 1e-10);
        }
        {
            const auto r = runExample(QStringLiteral("coupled-masses.bgproj"), QStringLiteral("push"));
            const double F = 20, b = 10, m2 = 3, M = 5;
            QVERIFY(relativeError(r, QStringLiteral("velocity"), [&](double t) {
                return F / b * (1 - std::exp(-b * t / M));
            }) < 1e-10);
            QVERIFY(relativeError(r, QStringLiteral("force_on_mass2"), [&](double t) {
                return m2 * F / M * std::exp(-b * t / M);
            }) < 1e-10);
        }
        {
            const auto r = runExample(QStringLiteral("resistive-loop.bgproj"), QStringLiteral("charge"));
            const double Vs = 10, R1 = 1000, R2 = 2000, R3 = 500, C = 100e-6;
            const double G = 1 / R1 + 1 / R2 + 1 / R3;
            const double a = (1 / (R3 * G) - 1) / (R3 * C), c = Vs / (R1 * G) / (R3 * C);
            QVERIFY(relativeError(r, QStringLiteral("v_C"), [&](double t) {
                return c / -a * (1 - std::exp(a * t));
            }) < 1e-10);
        }
    }

    void everySourceShapeExactly()
    {
        const double w = 2 * std::numbers::pi * 3; // 3 Hz sine
        struct Case {
            QString block;
            std::function<double(double)> exact;
        };
        const double tr = 0.25; // cycloidal rise time
        // Cycloidal: U0 (t/tr - sin(w t)/(2 pi)) up to tr, U0 after; the response is
        // U0 [ramp(t)/tr - sine response(t)/(2 pi)] up to tr, then continues from there.
        const double wc = 2 * std::numbers::pi / tr;
        const auto sineResponse = [](double t, double omega) { // v_C for u = sin(omega t)
            const double x = omega * kTau;
            return (std::sin(omega * t) - x * std::cos(omega * t) + x * std::exp(-t / kTau)) / (1 + x * x);
        };
        const auto cycloid = [&](double t) {
            const auto rising = [&](double s) {
                return 2.0 * (rampResponse(s, 0.0) / tr - sineResponse(s, wc) / (2 * std::numbers::pi));
            };
            if (t <= tr)
                return rising(t);
            const double v = rising(tr);
            return 2.0 + (v - 2.0) * std::exp(-(t - tr) / kTau);
        };
        // Table (0, 0), (0.2, 1), (0.5, 1), (0.6, -0.5), then -0.5: ramps superposed.
        const auto table = [](double t) {
            return 5 * rampResponse(t, 0) - 5 * rampResponse(t, 0.2) - 15 * rampResponse(t, 0.5)
                + 15 * rampResponse(t, 0.6);
        };
        const std::vector<Case> cases = {
            { signalBlock(QStringLiteral("step"),
                  QStringLiteral(R"("amplitude": "2", "time": "0.3333", "initial": "-1")")),
                [](double t) {
                    return -(1 - std::exp(-t / kTau))
                        + (t < 0.3333 ? 0.0 : 3 * (1 - std::exp(-(t - 0.3333) / kTau)));
                } },
            { signalBlock(QStringLiteral("ramp"), QStringLiteral(R"("slope": "4", "time": "0.1234")")),
                [](double t) { return 4 * rampResponse(t, 0.1234); } },
            { signalBlock(QStringLiteral("sine"),
                  QStringLiteral(R"("amplitude": "2", "frequency": "3", "offset": "0.5")")),
                [&](double t) { return 0.5 * (1 - std::exp(-t / kTau)) + 2 * sineResponse(t, w); } },
            { signalBlock(
                  QStringLiteral("cycloidal"), QStringLiteral(R"("amplitude": "2", "rise_time": "0.25")")),
                cycloid },
            { signalBlock(QStringLiteral("table"), QString(),
                  QStringLiteral(R"(, "table": [[0, 0], [0.2, 1], [0.5, 1], [0.6, -0.5]])")),
                table },
        };
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const Case& c = cases[i];
            const Project p = rcProject(c.block);
            const auto r = run(p, p.experiments.front());
            QCOMPARE(r.statistics.method, QStringLiteral("exact"));
            QVERIFY2(!r.statistics.reason.contains(QStringLiteral("interpolated")),
                qPrintable(r.statistics.reason));
            // Nothing interpolated, so the tape runs once per smooth piece of the input, not
            // at interpolation nodes in every step (it did, 10 times per step, for a sine).
            QVERIFY2(
                r.statistics.rhsEvaluations < 10, qPrintable(QString::number(r.statistics.rhsEvaluations)));
            const double error = relativeError(r, QStringLiteral("v_C"), c.exact);
            qInfo("source %zu: %.2g", i, error);
            QVERIFY2(error < 1e-10, qPrintable(c.block));
        }
    }

    void chirpInterpolatedAgainstCvode()
    {
        // No generator reproduces a chirp: it is interpolated on every step, with the degree
        // stated in the reason; CVODE at rtol 1e-12 is the reference.
        const QString chirp = signalBlock(QStringLiteral("chirp"),
            QStringLiteral(R"("amplitude": "1", "f_start": "1", "f_stop": "40", "duration": "0.8")"));
        const Project p = rcProject(chirp);
        const auto exact = run(p, p.experiments.front());
        QCOMPARE(exact.statistics.method, QStringLiteral("exact"));
        QVERIFY2(exact.statistics.reason.contains(QStringLiteral("interpolated by degree-")),
            qPrintable(exact.statistics.reason));
        qInfo("%s", qPrintable(exact.statistics.reason));
        Experiment e = p.experiments.front();
        e.solver.method = SolverMethod::Bdf;
        const auto cvode = run(p, e);
        QCOMPARE(cvode.statistics.method, QStringLiteral("cvode-bdf"));
        const double difference = relativeDifference(
            column(exact, QStringLiteral("v_C")).values, column(cvode, QStringLiteral("v_C")).values);
        qInfo("chirp: exact vs CVODE rtol 1e-12: %.2g", difference);
        QVERIFY(difference < 1e-9);
    }

    void stiffLadderOverEightDecades()
    {
        const int sections = 5;
        const Project p = ladderProject(sections);
        const auto r = run(p, p.experiments.front());
        QCOMPARE(r.statistics.method, QStringLiteral("exact"));
        // Independent solution: with D = diag(C), D^1/2 A D^-1/2 is symmetric; its
        // eigen-decomposition gives every mode. C_k v_k' = (v_{k-1} - v_k) - (v_k - v_{k+1}).
        // In long double: the eigenvalues' absolute error is eps |A|, which in double would
        // be 2e-8 relative on the slowest mode.
        using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
        using Vector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
        Matrix symmetric = Matrix::Zero(sections, sections);
        Vector c(sections);
        for (int k = 0; k < sections; ++k)
            c[k] = std::pow(10.0L, -8.0L * k / (sections - 1));
        for (int k = 0; k < sections; ++k) {
            symmetric(k, k) = -(k + 1 < sections ? 2.0L : 1.0L) / c[k];
            if (k > 0)
                symmetric(k, k - 1) = 1.0L / std::sqrt(c[k] * c[k - 1]);
            if (k + 1 < sections)
                symmetric(k, k + 1) = 1.0L / std::sqrt(c[k] * c[k + 1]);
        }
        const Eigen::SelfAdjointEigenSolver<Matrix> eigen(symmetric);
        const Vector lambda = eigen.eigenvalues();
        qInfo("ladder eigenvalues from %.3Lg to %.3Lg 1/s", lambda.maxCoeff(), lambda.minCoeff());
        QVERIFY(lambda.minCoeff() / lambda.maxCoeff() > 1e8); // both negative
        // v(t) = 1 - exp(A t) 1 (the steady state is 1 everywhere; v(0) = 0); y = D^1/2 v.
        const Vector s = c.cwiseSqrt();
        const Matrix& v = eigen.eigenvectors();
        const Vector modal = v.transpose() * (-s);
        for (int k = 0; k < sections; ++k) {
            const double error = relativeError(r, QStringLiteral("v%1").arg(k), [&](double t) {
                const Vector y
                    = v * (lambda.array() * static_cast<long double>(t)).exp().matrix().cwiseProduct(modal);
                return static_cast<double>(1.0L + y[k] / s[k]);
            });
            qInfo("v%d: %.2g", k, error);
            QVERIFY(error < 1e-10);
        }
    }

    void nonlinearModelGoesToCvodeWithTheReason()
    {
        const QString step = signalBlock(QStringLiteral("step"), QStringLiteral(R"("amplitude": "1")"));
        const Project p
            = rcProject(step, QStringLiteral("\"method\": \"auto\""), QStringLiteral("e = R*f*abs(f)"));
        const auto r = run(p, p.experiments.front());
        QCOMPARE(r.statistics.method, QStringLiteral("cvode-bdf"));
        QVERIFY2(r.statistics.reason.contains(QStringLiteral("not linear"))
                && r.statistics.reason.contains(QStringLiteral("R1")),
            qPrintable(r.statistics.reason));
        const auto structure = solve::analyseLinearity(CompiledModel::build(p).value().system);
        QVERIFY(!structure.linear);
        QVERIFY2(structure.reason.contains(QStringLiteral("abs()")), qPrintable(structure.reason));
        // Forcing the exact solver on it is an error that says why.
        Experiment e = p.experiments.front();
        e.solver.method = SolverMethod::Exact;
        const auto refused = runExperiment(p, e);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.errorText().contains(QStringLiteral("abs()")), qPrintable(refused.errorText()));
    }

    void branchSwitchedOffByAZeroParameterIsHeldAtRest()
    {
        // on = 0: the branch neither loads the loop nor is driven by it, and Ch starts at
        // rest, so it stays there; the rest is the linear RC circuit under a ramp.
        const Project off = switchedBranchProject(QStringLiteral("0"), QStringLiteral("0"));
        const auto structure = [](const Project& p) {
            auto model = CompiledModel::build(p);
            if (!model)
                qFatal("%s", qPrintable(model.errorText()));
            equations::Tape tape = model->tape;
            return solve::analyseLinearity(model->system, tape, 0.0);
        };
        const auto folded = structure(off);
        QVERIFY2(folded.linear, qPrintable(folded.reason));
        QCOMPARE(folded.atRest.size(), std::size_t(1));
        QVERIFY(!solve::analyseLinearity(CompiledModel::build(off).value().system)
                     .linear); // structure alone cannot tell
        const auto r = run(off, off.experiments.front());
        QCOMPARE(r.statistics.method, QStringLiteral("exact"));
        QVERIFY2(r.statistics.reason.contains(QStringLiteral("held at rest"))
                && r.statistics.reason.contains(QStringLiteral("Ch")),
            qPrintable(r.statistics.reason));
        QVERIFY(
            relativeError(r, QStringLiteral("v_C"), [](double t) { return rampResponse(t, 0.0); }) < 1e-10);
        for (double q : column(r, QStringLiteral("q_h")).values)
            QCOMPARE(q, 0.0);

        // Switched on, the slider acts on the loop: CVODE, with the reason.
        const Project on = switchedBranchProject(QStringLiteral("1"), QStringLiteral("0"));
        QVERIFY(!structure(on).linear);
        const auto cvode = run(on, on.experiments.front());
        QCOMPARE(cvode.statistics.method, QStringLiteral("cvode-bdf"));
        QVERIFY2(
            cvode.statistics.reason.contains(QStringLiteral("min()")), qPrintable(cvode.statistics.reason));

        // Off but charged past breakaway (0.02 C on 0.01 F = 2 V > 0.5 V): the slider slips,
        // the branch moves, nothing can be held.
        const Project moving = switchedBranchProject(QStringLiteral("0"), QStringLiteral("0.02"));
        QVERIFY(!structure(moving).linear);
        const auto slipping = run(moving, moving.experiments.front());
        QCOMPARE(slipping.statistics.method, QStringLiteral("cvode-bdf"));
        QVERIFY(column(slipping, QStringLiteral("q_h")).values.back() < 0.02 * 0.5);
    }

    void timeVaryingCoefficientIsNotLinear()
    {
        // A transformer modulated by a sine between the resistor and the capacitor: linear in
        // the states, but A changes with time. (Between the source and the rest it would only
        // scale the input, which is still time-invariant.)
        const QString json = QStringLiteral(R"({ "formatVersion": 1, "name": "mtf",
  "elements": [ { "id": 1, "type": "sine", "name": "m", "position": [0, 0], "parameters": { "offset": "2" } },
    { "id": 2, "type": "Se", "name": "U", "position": [0, 0], "parameters": { "effort": "1" } },
    { "id": 3, "type": "MTF", "name": "T", "position": [0, 0], "inputs": [1] },
    { "id": 4, "type": "1", "name": "j", "position": [0, 0] },
    { "id": 5, "type": "R", "name": "R1", "position": [0, 0] },
    { "id": 6, "type": "C", "name": "C1", "position": [0, 0] } ],
  "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 4 } },
    { "id": 2, "from": { "element": 4 }, "to": { "element": 5 } },
    { "id": 3, "from": { "element": 4 }, "to": { "element": 3, "port": "p1" } },
    { "id": 4, "from": { "element": 3, "port": "p2" }, "to": { "element": 6 } } ],
  "outputs": [ { "name": "v", "quantity": "C1.e" } ], "experiments": [ { "name": "run", "stop": 0.5 } ] })");
        const auto p = io::readProject(json.toUtf8(), QStringLiteral("mtf"));
        QVERIFY2(p.ok(), qPrintable(p.errorText()));
        const auto r = run(p.value(), p->experiments.front());
        QCOMPARE(r.statistics.method, QStringLiteral("cvode-bdf"));
        QVERIFY2(
            r.statistics.reason.contains(QStringLiteral("time-varying")), qPrintable(r.statistics.reason));
    }

    void forcedMethodsAreHonoured()
    {
        const QString step
            = signalBlock(QStringLiteral("step"), QStringLiteral(R"("amplitude": "1", "time": "0.1")"));
        for (const auto& [name, method] :
            { std::pair { "cvode-bdf", "cvode-bdf" }, std::pair { "bdf", "cvode-bdf" },
                std::pair { "cvode-adams", "cvode-adams" }, std::pair { "rk4", "rk4" },
                std::pair { "exact", "exact" }, std::pair { "auto", "exact" } }) {
            const Project p = rcProject(step, QStringLiteral("\"method\": \"%1\"").arg(QLatin1String(name)));
            const auto r = run(p, p.experiments.front());
            QCOMPARE(r.statistics.method, QLatin1String(method));
            if (QLatin1String(method) != QLatin1String("exact"))
                QVERIFY2(r.statistics.reason.contains(QStringLiteral("requested")),
                    qPrintable(r.statistics.reason));
            // Every method gets the same curve (rk4 with 10 substeps of 0.1 ms: 1e-7).
            const double error = relativeError(r, QStringLiteral("v_C"),
                [](double t) { return t < 0.1 ? 0.0 : 1 - std::exp(-(t - 0.1) / kTau); });
            QVERIFY2(error < (QLatin1String(method) == QLatin1String("exact") ? 1e-10 : 1e-6),
                qPrintable(QString::number(error)));
        }
    }

    void offGridStopIsReachedExactly()
    {
        const QString step = signalBlock(QStringLiteral("step"), QStringLiteral(R"("amplitude": "1")"));
        const Project p = rcProject(step, QStringLiteral("\"method\": \"auto\""), {}, 0.12345);
        const auto r = run(p, p.experiments.front());
        QCOMPARE(r.independent.back(), 0.12345);
        QVERIFY(test::closeRelative(
            column(r, QStringLiteral("v_C")).values.back(), 1 - std::exp(-0.12345 / kTau), 1e-12));
    }

    void sweepChildrenUseTheExactSolver()
    {
        const QString step = signalBlock(QStringLiteral("step"), QStringLiteral(R"("amplitude": "1")"));
        const Project p = rcProject(step);
        Experiment sweep;
        sweep.name = QStringLiteral("sweep");
        sweep.kind = QStringLiteral("parameter_sweep");
        sweep.analysis = QJsonObject { { QStringLiteral("experiment"), QStringLiteral("run") },
            { QStringLiteral("parameters"),
                QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("R1.R") },
                    { QStringLiteral("values"), QJsonArray { 1, 2 } } } } } };
        const auto r = run(p, sweep);
        QCOMPARE(r.statistics.method, QStringLiteral("exact"));
        QVERIFY(r.statistics.reason.contains(QStringLiteral("linear time-invariant")));
    }
};

QTEST_GUILESS_MAIN(TestExactLinear)
#include "test_exact_linear.moc"
