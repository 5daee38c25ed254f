// The exact state Jacobian that CVODE's Newton iteration uses (core/solve/state_jacobian.h),
// checked entry by entry against the tape's linearisation (every column its own AD pass, no
// grouping), dense and banded; and CVODE runs with it on a banded chain reach the static
// deflection of the springs in series.
#include "bench/chain_model.h"
#include "core/experiment/compiled_model.h"
#include "core/solve/simulation.h"
#include "core/solve/state_jacobian.h"

#include <QTest>

#include <random>

using namespace paynter;

namespace {

CompiledModel compiledChain(int modules)
{
    auto model = CompiledModel::build(bench::chainProject(modules));
    if (!model)
        qFatal("%s", qPrintable(model.errorText()));
    return std::move(model.value());
}

// Largest |J(i, j) - A(i, j)| over the band, and largest |A(i, j)| outside it.
std::pair<double, double> compare(const solve::StateJacobian& jacobian, const Eigen::MatrixXd& a)
{
    double inside = 0.0, outside = 0.0;
    for (int j = 0; j < a.cols(); ++j)
        for (int i = 0; i < a.rows(); ++i) {
            if (i >= jacobian.firstRow(j) && i <= jacobian.lastRow(j))
                inside = std::max(inside, std::abs(jacobian.entry(i, j) - a(i, j)));
            else
                outside = std::max(outside, std::abs(a(i, j)));
        }
    return { inside, outside };
}

} // namespace

class TestStateJacobian : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void entriesEqualTheLinearisation_data()
    {
        QTest::addColumn<bool>("band");
        QTest::newRow("dense") << false;
        QTest::newRow("band") << true;
    }
    void entriesEqualTheLinearisation()
    {
        QFETCH(bool, band);
        CompiledModel model = compiledChain(25); // 50 states, half-bandwidths (1, 1)
        const int n = model.tape.stateCount();
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> uniform(-1.0, 1.0);
        std::vector<double> x(static_cast<std::size_t>(n));
        for (double& v : x)
            v = uniform(rng);
        Eigen::MatrixXd a, b, c, d;
        QVERIFY(model.tape.linearise(0.3, x.data(), {}, {}, a, b, c, d));

        solve::StateJacobian jacobian(n, band ? std::optional(solve::HalfBandwidths { 1, 1 }) : std::nullopt);
        QCOMPARE(jacobian.passes(), band ? 3 : n);
        QVERIFY(jacobian.evaluate(model.tape, 0.3, x.data()));
        const auto [inside, outside] = compare(jacobian, a);
        // Both are forward-mode AD of the same instructions: equal to rounding.
        QVERIFY2(inside <= 1e-12 * a.cwiseAbs().maxCoeff(), qPrintable(QString::number(inside)));
        QCOMPARE(outside, 0.0); // the band holds every non-zero
    }

    void bandedRunReachesTheStaticDeflection()
    {
        // 30 modules (60 states): the automatic choice is the band solver. The step force
        // F0 = 1 N on the first mass ends up held by the 30 springs (k = 100 N/m) in series:
        // every spring carries F0 at rest, so the last one is compressed by F0/k = 10 mm.
        // The slowest mode (0.52 rad/s undamped, overdamped by b = 2 N*s/m to ground) decays
        // with a time constant of about b/(m*0.52^2) = 7.4 s: 200 s leave exp(-27) of it.
        CompiledModel model = compiledChain(30);
        solve::SimulationRequest request;
        request.stop = 200.0;
        request.outputInterval = 10.0;
        request.settings.method = SolverMethod::Bdf; // the chain is linear: auto would solve it exactly
        request.settings.relTol = 1e-8;
        request.settings.absTol = 1e-12;
        request.record = { model.resolveQuantity(QStringLiteral("k30.state")) };
        QVERIFY(request.record.front() >= 0);
        auto r = solve::simulate(model.system, model.tape, request);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->statistics.linearSolver, QStringLiteral("band(1,1)"));
        QVERIFY(r->statistics.jacobianEvaluations > 0);
        QCOMPARE(r->statistics.convergenceFailures, 0L);
        QVERIFY2(std::abs(r->columns[0].back() - 0.01) < 1e-7,
            qPrintable(QString::number(r->columns[0].back(), 'g', 12)));
    }
};

QTEST_GUILESS_MAIN(TestStateJacobian)
#include "test_state_jacobian.moc"
