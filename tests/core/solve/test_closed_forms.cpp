// Every example project simulated and compared with its closed-form (or independently
// derived) solution. Tolerances are stated per test; they are far above the solver
// tolerances set in the projects, and far below any modelling error.
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <unsupported/Eigen/MatrixFunctions>

#include <QTest>

#include <cmath>

using namespace paynter;
using test::maxError;

namespace {

ExperimentResult runExample(
    const QString& file, const QString& experiment, const QMap<QString, QString>& overrides = {})
{
    const Project p = test::loadExample(QStringLiteral("projects/examples/") + file);
    const Experiment* e = p.experiment(experiment);
    if (!e)
        qFatal("no experiment %s", qPrintable(experiment));
    auto r = runExperiment(p, *e, overrides);
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return r.value();
}

// Underdamped second-order step response, unit final value, starting at rest.
double secondOrderStep(double t, double omega0, double zeta)
{
    if (t < 0)
        return 0.0;
    const double wd = omega0 * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * omega0 * t) * (std::cos(wd * t) + zeta * omega0 / wd * std::sin(wd * t));
}

} // namespace

class TestClosedForms : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rcStepResponse()
    {
        const auto r = runExample(QStringLiteral("rc-circuit.bgproj"), QStringLiteral("charge"));
        // v_C = V0 (1 - exp(-t/tau)), tau = 1 kOhm * 1000 uF = 1 s; i = V0/R exp(-t/tau).
        QVERIFY(maxError(r, QStringLiteral("v_C"), [](double t) { return 5 * (1 - std::exp(-t)); }) < 1e-6);
        QVERIFY(maxError(r, QStringLiteral("i"), [](double t) { return 5 * std::exp(-t); }) < 1e-6); // mA
        QCOMPARE(r.independent.size(), std::size_t(501));
    }

    void seriesRlcStepResponse()
    {
        const auto r = runExample(QStringLiteral("series-rlc.bgproj"), QStringLiteral("step"));
        const double R = 10, L = 0.1, C = 100e-6, t0 = 0.01;
        const double w0 = 1 / std::sqrt(L * C), zeta = R / 2 * std::sqrt(C / L);
        const double wd = w0 * std::sqrt(1 - zeta * zeta);
        QVERIFY(maxError(r, QStringLiteral("v_C"), [&](double t) {
            return secondOrderStep(t - t0, w0, zeta);
        }) < 1e-6);
        QVERIFY(maxError(r, QStringLiteral("i"), [&](double t) {
            const double tau = t - t0;
            return tau < 0 ? 0.0 : C * std::exp(-zeta * w0 * tau) * w0 * w0 / wd * std::sin(wd * tau);
        }) < 1e-8);
    }

    void massSpringDamperStepResponse()
    {
        const auto r = runExample(QStringLiteral("mass-spring-damper.bgproj"), QStringLiteral("step"));
        // x = F0/k * step response with omega0 = 10 rad/s, zeta = 0.1; in mm.
        const auto exact = [](double t) { return 1000 * 0.1 * secondOrderStep(t, 10, 0.1); };
        QVERIFY(maxError(r, QStringLiteral("displacement"), exact) < 1e-5);
        // The sensor integrates the mass's velocity: the same displacement by another path.
        QVERIFY(maxError(r, QStringLiteral("x_sensor"), exact) < 1e-5);
    }

    void dcMotorAgainstMatrixExponential()
    {
        const auto r = runExample(QStringLiteral("dc-motor.bgproj"), QStringLiteral("start-up"));
        const double U = 12, Ra = 1, La = 0.5e-3, K = 0.05, J = 1e-5, b = 1e-5;
        // Hand-derived: x = [flux linkage, angular momentum]; i = x0/La, w = x1/J.
        Eigen::Matrix2d A;
        A << -Ra / La, -K / J, K / La, -b / J;
        const Eigen::Vector2d B(U, 0);
        const auto state = [&](double t) -> Eigen::Vector2d {
            const Eigen::Matrix2d expAt = (A * t).exp();
            return A.inverse() * (expAt - Eigen::Matrix2d::Identity()) * B;
        };
        // Relative to the peaks (about 240 rad/s and 12 A): 1e-6; the global error of
        // CVODE at rtol = 1e-8 over 1000 time constants measured 1e-7.
        const double speedError
            = maxError(r, QStringLiteral("speed"), [&](double t) { return state(t)[1] / J; });
        const double currentError
            = maxError(r, QStringLiteral("current"), [&](double t) { return state(t)[0] / La; });
        QVERIFY2(speedError < 240 * 1e-6, qPrintable(QString::number(speedError)));
        QVERIFY2(currentError < 12 * 1e-6, qPrintable(QString::number(currentError)));
        // Steady speed K U / (Ra b + K^2) = 239.04 rad/s.
        QVERIFY(test::closeRelative(
            test::column(r, QStringLiteral("speed")).values.back(), K * U / (Ra * b + K * K), 1e-7));
    }

    void derivativeCausalityEqualsOneMass()
    {
        const auto r = runExample(QStringLiteral("coupled-masses.bgproj"), QStringLiteral("push"));
        const double F = 20, b = 10, m1 = 2, m2 = 3, M = m1 + m2;
        // Hand-reduced model: one mass M, v = F/b (1 - exp(-b t / M)); mass 2 feels m2 dv/dt.
        QVERIFY(maxError(r, QStringLiteral("velocity"), [&](double t) {
            return F / b * (1 - std::exp(-b * t / M));
        }) < 1e-7);
        QVERIFY(maxError(r, QStringLiteral("force_on_mass2"), [&](double t) {
            return m2 * F / M * std::exp(-b * t / M);
        }) < 1e-6);
    }

    void algebraicLoopEqualsReducedModel()
    {
        const auto r = runExample(QStringLiteral("resistive-loop.bgproj"), QStringLiteral("charge"));
        const double Vs = 10, R1 = 1000, R2 = 2000, R3 = 500, C = 100e-6;
        const double G = 1 / R1 + 1 / R2 + 1 / R3;
        const double a = (1 / (R3 * G) - 1) / (R3 * C), c = Vs / (R1 * G) / (R3 * C);
        const auto vC = [&](double t) { return c / -a * (1 - std::exp(a * t)); };
        QVERIFY(maxError(r, QStringLiteral("v_C"), vC) < 1e-7);
        QVERIFY(maxError(r, QStringLiteral("v_node"), [&](double t) { return (Vs / R1 + vC(t) / R3) / G; })
            < 1e-7);
    }

    void adamsBdfAndRk4Agree()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        Experiment e = *p.experiment(QStringLiteral("step"));
        std::vector<std::vector<double>> runs;
        for (auto method : { SolverMethod::Adams, SolverMethod::Bdf, SolverMethod::Rk4 }) {
            e.solver.method = method;
            auto r = runExperiment(p, e);
            QVERIFY2(r.ok(), qPrintable(r.errorText()));
            runs.push_back(test::column(r.value(), QStringLiteral("displacement")).values);
        }
        for (std::size_t i = 0; i < runs[0].size(); ++i) {
            QVERIFY(std::abs(runs[0][i] - runs[1][i]) < 1e-5);
            QVERIFY(std::abs(runs[0][i] - runs[2][i]) < 1e-5);
        }
    }

    void setOverrideChangesTheRun()
    {
        // --set k=400 doubles omega0 and quarters the static deflection.
        const auto r = runExample(QStringLiteral("mass-spring-damper.bgproj"), QStringLiteral("step"),
            { { QStringLiteral("k"), QStringLiteral("400") } });
        const double zeta = 2 / (2 * std::sqrt(400.0));
        QVERIFY(maxError(r, QStringLiteral("displacement"), [&](double t) {
            return 1000 * 10.0 / 400 * secondOrderStep(t, 20, zeta);
        }) < 1e-5);
    }
};

QTEST_GUILESS_MAIN(TestClosedForms)
#include "test_closed_forms.moc"
