// The energy balance of a transient: checked on the mass-spring-damper against what the
// plain run says (a force F from rest supplies F x(T); the spring and the mass hold
// k x^2 / 2 and m v^2 / 2), and on the flagship's travel-x, whose residual must be at the
// solver's tolerance (below 1e-6 of the energy supplied).
#include "core/analysis/energy_balance.h"
#include "core/analysis/study_projects.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;
using namespace paynter::analysis;

namespace {

const ElementEnergy& entry(const EnergyBalance& balance, const QString& name)
{
    for (const auto& e : balance.elements)
        if (e.element == name)
            return e;
    qFatal("no element %s", qPrintable(name));
}

} // namespace

class TestElementEnergy : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void simpsonIsExactForQuadratics()
    {
        // Unequal steps: exact for a quadratic (for a cubic only with equal halves); a
        // last odd interval by the trapezoid rule, exact for a line.
        const std::vector<double> t { 0.0, 0.1, 0.35, 0.5, 0.9, 1.0 };
        std::vector<double> quadratic, cubic, line;
        for (double x : t) {
            quadratic.push_back(1.0 + 2.0 * x - 3.0 * x * x);
            cubic.push_back(x * x * x);
            line.push_back(3.0 - x);
        }
        const double a = 0.9;
        const std::vector<double> t5(t.begin(), t.begin() + 5), q5(quadratic.begin(), quadratic.begin() + 5);
        QVERIFY(std::abs(integrate(t5, q5) - (a + a * a - a * a * a)) < 1e-14);
        QVERIFY(std::abs(integrate(t, line) - (3.0 - 0.5)) < 1e-14);
        const std::vector<double> even { 0.0, 0.5, 1.0 }, cube { 0.0, 0.125, 1.0 };
        QVERIFY(std::abs(integrate(even, cube) - 0.25) < 1e-15);
    }

    void massSpringDamperAgreesWithItsStates()
    {
        // m x'' + b x' + k x = F0 from rest; after 3 s: supplied = F0 x(3), stored = k x^2/2 + m v^2/2.
        Project p = test::massSpringDamperProject(QStringLiteral(R"(
            { "name": "fine", "kind": "transient", "start": 0, "stop": 3, "outputInterval": 0.001,
              "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-13 } })"));
        auto balance = computeEnergyBalance(p, *p.experiment(QStringLiteral("fine")));
        QVERIFY2(balance.ok(), qPrintable(balance.errorText()));
        auto plain = runExperiment(p, *p.experiment(QStringLiteral("fine")));
        QVERIFY2(plain.ok(), qPrintable(plain.errorText()));
        const double x = plain->columns[0].values.back() * 1e-3; // mm -> m
        const double F0 = 10.0, k = 100.0;
        QVERIFY(test::closeRelative(entry(*balance, QStringLiteral("F")).supplied, F0 * x, 1e-8));
        QVERIFY(
            test::closeRelative(entry(*balance, QStringLiteral("spring")).storedEnd, 0.5 * k * x * x, 1e-8));
        QCOMPARE(entry(*balance, QStringLiteral("spring")).storedStart, 0.0);
        QVERIFY(entry(*balance, QStringLiteral("damper")).dissipated > 0.0);
        QVERIFY(entry(*balance, QStringLiteral("mass")).fromState);
        // A junction conserves power: nothing goes in net.
        QVERIFY(std::abs(entry(*balance, QStringLiteral("v_mass")).netIn) < 1e-12);
        QVERIFY2(balance->relativeResidual < 1e-8, qPrintable(QString::number(balance->relativeResidual)));
        // Power on the bond into the spring is k x v, so it integrates to the spring's energy.
        QVERIFY(test::closeRelative(entry(*balance, QStringLiteral("spring")).netIn, 0.5 * k * x * x, 1e-7));

        const ExperimentResult table = energyTable(*balance, QStringLiteral("fine"));
        QCOMPARE(table.labels.size(), static_cast<qsizetype>(balance->elements.size()));
        QCOMPARE(table.metrics.value(QStringLiteral("residual")).value_or(0.0), balance->residual);
        QCOMPARE(table.metrics.find(QStringLiteral("residual"))->unit, QStringLiteral("J"));
    }

    void flagshipTravelXBalances()
    {
        auto project
            = io::loadProjectFile(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj")));
        QVERIFY2(project.ok(), qPrintable(project.errorText()));
        auto balance = computeEnergyBalance(*project, *project->experiment(QStringLiteral("travel-x")), {},
            nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(balance.ok(), qPrintable(balance.errorText()));
        QVERIFY(balance->supplied > 0.0);
        qInfo("travel-x: supplied %.10g J, dissipated %.10g J, stored change %.10g J, residual %.3g J (%.3g "
              "of the largest)",
            balance->supplied, balance->dissipated, balance->storedChange, balance->residual,
            balance->relativeResidual);
        QVERIFY2(std::abs(balance->residual) < 1e-6 * balance->supplied,
            qPrintable(QString::number(balance->residual / balance->supplied)));
    }

    void onlyTransients()
    {
        Project p = test::massSpringDamperProject();
        Experiment linear = *p.experiment(QStringLiteral("step"));
        linear.kind = QStringLiteral("linear");
        auto balance = computeEnergyBalance(p, linear);
        QVERIFY(!balance.ok());
        QVERIFY(balance.errorText().contains(QStringLiteral("transient")));
    }
};

QTEST_GUILESS_MAIN(TestElementEnergy)
#include "test_element_energy.moc"
