// ARKODE's L-stable implicit Runge-Kutta methods (core/solve/arkode_solver): against the
// closed form of the series RLC step (a lightly damped mode and an input jump), and against
// CVODE BDF at rtol 1e-12 on a nonlinear model that the exact solver cannot take.
#include "support/project_support.h"

#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"

#include <QTest>

#include <cmath>

using namespace paynter;
using test::column;

namespace {

const SolverMethod kArkodeMethods[]
    = { SolverMethod::ArkodeEsdirk, SolverMethod::ArkodeSdirk, SolverMethod::ArkodeKvaerno };

ExperimentResult run(const Project& p, const Experiment& e)
{
    auto r = runExperiment(p, e);
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return r.value();
}

double secondOrderStep(double t, double omega0, double zeta)
{
    if (t < 0)
        return 0.0;
    const double wd = omega0 * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * omega0 * t) * (std::cos(wd * t) + zeta * omega0 / wd * std::sin(wd * t));
}

// u -> MSe -> 1 -> (R with law e = R f |f|, C = 0.1 F): nonlinear, so "auto" takes CVODE.
Project nonlinearRc()
{
    const QString json = QStringLiteral(R"json({ "formatVersion": 1, "name": "rc",
  "elements": [ { "id": 1, "type": "sine", "name": "u", "position": [-100, 0], "parameters": { "amplitude": "2", "frequency": "3", "offset": "0.5" } },
    { "id": 2, "type": "MSe", "name": "Vs", "position": [0, 0], "inputs": [1] },
    { "id": 3, "type": "1", "name": "loop", "position": [100, 0] },
    { "id": 4, "type": "R", "name": "R1", "position": [100, -80], "parameters": { "R": "1" }, "law": "e = R*f*abs(f)" },
    { "id": 5, "type": "C", "name": "C1", "position": [200, 0], "parameters": { "C": "0.1" } } ],
  "bonds": [ { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4 } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5 } } ],
  "outputs": [ { "name": "v_C", "quantity": "C1.e" } ],
  "experiments": [ { "name": "run", "stop": 1, "outputInterval": 0.001, "solver": { "method": "bdf", "relTol": 1e-12, "absTol": 1e-14 } } ] })json");
    auto p = io::readProject(json.toUtf8(), QStringLiteral("rc"));
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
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

} // namespace

class TestArkodeMethods : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void namesRoundTrip()
    {
        for (SolverMethod m : kArkodeMethods) {
            SolverMethod back = SolverMethod::Bdf;
            QVERIFY(methodFromName(methodName(m), back));
            QVERIFY(back == m);
            QVERIFY(methodName(m).startsWith(QLatin1String("arkode-")));
        }
    }

    void seriesRlcStepAgainstTheClosedForm()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/series-rlc.bgproj"));
        const double R = 10, L = 0.1, C = 100e-6, t0 = 0.01;
        const double w0 = 1 / std::sqrt(L * C), zeta = R / 2 * std::sqrt(C / L);
        for (SolverMethod m : kArkodeMethods) {
            Experiment e = *p.experiment(QStringLiteral("step"));
            e.solver.method = m;
            e.solver.relTol = 1e-10;
            e.solver.absTol = 1e-14;
            const auto r = run(p, e);
            QCOMPARE(r.statistics.method, methodName(m));
            QVERIFY2(r.statistics.reason.contains(QStringLiteral("declared linear")),
                qPrintable(r.statistics.reason));
            QVERIFY(r.statistics.steps > 0);
            const double error = test::maxError(
                r, QStringLiteral("v_C"), [&](double t) { return secondOrderStep(t - t0, w0, zeta); });
            qInfo("%s: %ld steps, %ld Jacobians, max error %.2g V", qPrintable(methodName(m)),
                r.statistics.steps, r.statistics.jacobianEvaluations, error);
            QVERIFY2(error < 1e-7, qPrintable(QString::number(error)));
        }
    }

    void nonlinearModelAgainstCvode()
    {
        const Project p = nonlinearRc();
        const auto cvode = run(p, p.experiments.front());
        QCOMPARE(cvode.statistics.method, QStringLiteral("cvode-bdf"));
        for (SolverMethod m : kArkodeMethods) {
            Experiment e = p.experiments.front();
            e.solver.method = m;
            e.solver.relTol = 1e-10;
            const auto r = run(p, e);
            QCOMPARE(r.statistics.method, methodName(m));
            QVERIFY2(!r.statistics.reason.contains(QStringLiteral("declared linear")),
                qPrintable(r.statistics.reason));
            const double difference = relativeDifference(
                column(r, QStringLiteral("v_C")).values, column(cvode, QStringLiteral("v_C")).values);
            qInfo("%s: %ld steps, vs CVODE BDF rtol 1e-12: %.2g", qPrintable(methodName(m)),
                r.statistics.steps, difference);
            QVERIFY(difference < 1e-7);
        }
    }

    void tooFewStepsIsAnErrorNamingMaxSteps()
    {
        const Project p = nonlinearRc();
        Experiment e = p.experiments.front();
        e.solver.method = SolverMethod::ArkodeEsdirk;
        e.solver.maxSteps = 2;
        const auto r = runExperiment(p, e);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("maxSteps")), qPrintable(r.errorText()));
    }
};

QTEST_GUILESS_MAIN(TestArkodeMethods)
#include "test_arkode_methods.moc"
