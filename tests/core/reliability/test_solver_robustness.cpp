// Solver robustness: stiff models, models that blow up, zero or negative storage
// parameters, non-finite parameter formulas, discontinuous inputs and cancellation each end
// with a correct curve or a clear error naming the element and the time reached -- never a
// hang or a silent wrong curve. Numbers are checked against closed-form solutions.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "core/reliability/random_graphs.h"
#include "core/solve/simulation.h"
#include "support/project_support.h"

#include <QRegularExpression>
#include <QTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace paynter;

namespace {

// Se -> 1 -> (R, C): v_C(t) = V0 (1 - exp(-(t - t0)/(R C))) after the source switches on at
// t0 (t0 = 0: a constant source; t0 > 0: a step block driving an MSe).
Project rcCircuit(const QString& r, const QString& c, double stepTime = -1.0)
{
    Project p;
    p.parameters = { { QStringLiteral("V0"), QStringLiteral("5"), QStringLiteral("V"), {} },
        { QStringLiteral("R"), r, QString(), {} }, { QStringLiteral("C"), c, QString(), {} } };
    test::GraphBuilder g;
    g.project = p;
    ElementId source;
    if (stepTime < 0) {
        source = g.add(
            ElementKind::Se, QStringLiteral("Vs"), { { QStringLiteral("effort"), QStringLiteral("V0") } });
    } else {
        const ElementId step = g.add(ElementKind::Step, QStringLiteral("u"),
            { { QStringLiteral("amplitude"), QStringLiteral("V0") },
                { QStringLiteral("time"), QString::number(stepTime, 'g', 17) } });
        source = g.add(ElementKind::MSe, QStringLiteral("Vs"), {}, { step });
    }
    const ElementId loop = g.add(ElementKind::OneJunction, QStringLiteral("loop"));
    const ElementId resistor
        = g.add(ElementKind::R, QStringLiteral("R1"), { { QStringLiteral("R"), QStringLiteral("R") } });
    const ElementId capacitor
        = g.add(ElementKind::C, QStringLiteral("C1"), { { QStringLiteral("C"), QStringLiteral("C") } });
    g.bond(source, loop);
    g.bond(loop, resistor);
    g.bond(loop, capacitor);
    g.project.outputs = { { QStringLiteral("v"), QStringLiteral("C1.e"), QString() } };
    return g.project;
}

Experiment transient(double stop, double interval, SolverMethod method = SolverMethod::Bdf)
{
    Experiment e;
    e.name = QStringLiteral("run");
    e.stop = stop;
    e.outputInterval = interval;
    e.solver.method = method;
    e.solver.relTol = 1e-9;
    e.solver.absTol = 1e-12;
    return e;
}

// The time in "solver failed at t = X s: ..."; NaN if absent.
double timeReached(const QString& message)
{
    static const QRegularExpression pattern(QStringLiteral("at t = ([-+0-9.eE]+) s"));
    const auto match = pattern.match(message);
    return match.hasMatch() ? match.captured(1).toDouble() : std::nan("");
}

} // namespace

class TestSolverRobustness : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void stiffModelIsSolvedAccurately()
    {
        // Two RC branches on one source, time constants 1 us and 1 s: stiffness ratio 1e6.
        // BDF copes; so does CVODE's Adams here, because it too runs Newton iterations
        // (its order-1 and 2 formulas are A-stable) -- both must give the right curve.
        test::GraphBuilder g;
        g.project.parameters = { { QStringLiteral("V0"), QStringLiteral("5"), QString(), {} } };
        const ElementId source = g.add(
            ElementKind::Se, QStringLiteral("Vs"), { { QStringLiteral("effort"), QStringLiteral("V0") } });
        const ElementId node = g.add(ElementKind::ZeroJunction, QStringLiteral("node"));
        g.bond(source, node);
        for (const auto& [name, tau] :
            { std::pair { QStringLiteral("fast"), 1e-6 }, std::pair { QStringLiteral("slow"), 1.0 } }) {
            const ElementId loop = g.add(ElementKind::OneJunction, name);
            g.bond(node, loop);
            g.bond(loop,
                g.add(ElementKind::R, QStringLiteral("R_") + name,
                    { { QStringLiteral("R"), QStringLiteral("1") } }));
            g.bond(loop,
                g.add(ElementKind::C, QStringLiteral("C_") + name,
                    { { QStringLiteral("C"), QString::number(tau, 'g', 17) } }));
        }
        g.project.outputs = { { QStringLiteral("slow"), QStringLiteral("C_slow.e"), QString() },
            { QStringLiteral("fast"), QStringLiteral("C_fast.e"), QString() } };
        for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Adams }) {
            Experiment e = transient(3.0, 0.1, method);
            e.solver.maxSteps = 2000;
            const auto stiff = runExperiment(g.project, e);
            QVERIFY2(stiff.ok(), qPrintable(stiff.errorText()));
            const double error = test::maxError(
                stiff.value(), QStringLiteral("slow"), [](double t) { return 5.0 * (1.0 - std::exp(-t)); });
            QVERIFY2(error < 1e-6, qPrintable(QString::number(error)));
            const double fast = test::maxError(
                stiff.value(), QStringLiteral("fast"), [](double t) { return t > 0 ? 5.0 : 0.0; });
            QVERIFY2(fast < 1e-5,
                qPrintable(QString::number(fast))); // 2e-6 relative: large steps over the decayed fast mode
            qInfo("stiff model, %s: %ld steps, max error %.2g V", qPrintable(methodName(method)),
                stiff->statistics.steps, error);
        }
    }

    void tooMuchWorkIsReportedWithTheTimeReached()
    {
        // An LC oscillator at 159 kHz needs thousands of steps per 0.1 s output interval.
        test::GraphBuilder g;
        const ElementId source = g.add(
            ElementKind::Se, QStringLiteral("Vs"), { { QStringLiteral("effort"), QStringLiteral("1") } });
        const ElementId loop = g.add(ElementKind::OneJunction, QStringLiteral("loop"));
        g.bond(source, loop);
        g.bond(loop,
            g.add(ElementKind::I, QStringLiteral("L1"), { { QStringLiteral("I"), QStringLiteral("1e-6") } }));
        g.bond(loop,
            g.add(ElementKind::C, QStringLiteral("C1"), { { QStringLiteral("C"), QStringLiteral("1e-6") } }));
        g.project.outputs = { { QStringLiteral("v"), QStringLiteral("C1.e"), QString() } };
        for (const SolverMethod method : { SolverMethod::Adams, SolverMethod::Bdf }) {
            Experiment e = transient(1.0, 0.1, method);
            e.solver.maxSteps = 200;
            const auto failed = runExperiment(g.project, e);
            QVERIFY(!failed.ok());
            const QString message = failed.errorText();
            QVERIFY2(
                message.contains(QStringLiteral("too much work: more than 200 steps in one output interval")),
                qPrintable(message));
            const double reached = timeReached(message);
            QVERIFY2(reached > 0.0 && reached < 0.1, qPrintable(message));
            qInfo("%s: %s", qPrintable(methodName(method)), qPrintable(message));
        }
    }

    void negativeResistanceBlowsUpWithElementAndTime()
    {
        // R C = -1 s: v = V0 (1 - e^t), so q = C v reaches 1e100 at t = ln(1e100 / (C V0) + 1).
        const Project p = rcCircuit(QStringLiteral("-1000"), QStringLiteral("1e-3"));
        const auto compiled = CompiledModel::build(p);
        QVERIFY(compiled.ok());
        QVERIFY2(compiled->notes.toString().contains(
                     QStringLiteral("element 'R1': warning: parameter R = -1000: a negative resistance")),
            qPrintable(compiled->notes.toString()));

        for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Adams, SolverMethod::Rk4 }) {
            Experiment e = transient(1000.0, 0.5, method);
            e.solver.maxSteps = 1000000;
            const auto result = runExperiment(p, e);
            QVERIFY(!result.ok());
            const QString message = result.errorText();
            QVERIFY2(message.contains(QStringLiteral("of element 'C1'"))
                    && message.contains(QStringLiteral("unstable")),
                qPrintable(message));
            const double expected = std::log(1e100 / (1e-3 * 5.0) + 1.0);
            const double reached = timeReached(message);
            QVERIFY2(reached >= expected - 1e-9 && reached <= expected + 0.5 + 1e-9,
                qPrintable(QStringLiteral("%1 (expected just after t = %2)").arg(message).arg(expected)));
        }
    }

    void zeroAndNegativeStorageParametersAreRefusedBeforeSimulation()
    {
        const Project msd = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        Experiment e = msd.experiments.front();
        e.metrics.clear(); // metrics check their own options (a 'mass' option > 0) first
        const struct {
            QMap<QString, QString> overrides;
            QString expected;
        } cases[] = {
            { { { QStringLiteral("m"), QStringLiteral("0") } },
                QStringLiteral("element 'mass': parameter I = 0: an inertance (mass) must be positive") },
            { { { QStringLiteral("mass.I"), QStringLiteral("-2") } },
                QStringLiteral("element 'mass': parameter I = -2: an inertance (mass) must be positive") },
            { { { QStringLiteral("spring.C"), QStringLiteral("0") } },
                QStringLiteral(
                    "element 'spring': parameter C = 0: a capacitance (compliance) must be positive") },
            { { { QStringLiteral("k"), QStringLiteral("-100") } },
                QStringLiteral(
                    "element 'spring': parameter C = -0.01: a capacitance (compliance) must be positive") },
        };
        for (const auto& c : cases) {
            const auto result = runExperiment(msd, e, c.overrides);
            QVERIFY(!result.ok());
            QVERIFY2(result.errorText().contains(c.expected), qPrintable(result.errorText()));
            QVERIFY(
                !result.errorText().contains(QStringLiteral("solver failed"))); // refused before simulating
        }
        QVERIFY(runExperiment(msd, e).ok());
    }

    void nonFiniteParameterFormulasAreRefusedNamingTheParameter()
    {
        const Project msd = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const Experiment e = msd.experiments.front();
        for (const QString& formula : { QStringLiteral("1/0"), QStringLiteral("sqrt(-1)"),
                 QStringLiteral("1e308*10"), QStringLiteral("log(0)"), QStringLiteral("0/0") }) {
            const auto result = runExperiment(msd, e, { { QStringLiteral("b"), formula } });
            QVERIFY2(!result.ok(), qPrintable(formula));
            QVERIFY2(
                result.errorText().contains(QStringLiteral("parameter 'b'")), qPrintable(result.errorText()));
            // Through a dependent parameter, the error still names where it started.
            const auto dependent
                = runExperiment(msd, e, { { QStringLiteral("damper.R"), QStringLiteral("b*") + formula } });
            QVERIFY2(
                !dependent.ok() && dependent.errorText().contains(QStringLiteral("parameter 'damper.R'")),
                qPrintable(dependent.errorText()));
        }
    }

    void stepInputIsResolvedAtItsBreakpoint()
    {
        // A step at t0 inside an output interval: the segmenting integrators must not smear it.
        const double t0 = 0.505, tau = 0.1;
        const Project p = rcCircuit(QStringLiteral("100"), QStringLiteral("1e-3"), t0);
        const auto exact = [&](double t) { return t < t0 ? 0.0 : 5.0 * (1.0 - std::exp(-(t - t0) / tau)); };
        for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Adams, SolverMethod::Rk4 }) {
            const auto result = runExperiment(p, transient(1.0, 0.01, method));
            QVERIFY2(result.ok(), qPrintable(result.errorText()));
            const double error = test::maxError(result.value(), QStringLiteral("v"), exact);
            qInfo("step input, %s: max error %.3g V", qPrintable(methodName(method)), error);
            QVERIFY2(error < 1e-5, qPrintable(QStringLiteral("%1: %2").arg(methodName(method)).arg(error)));
        }
    }

    void rareSolverFlagsAreNamedWithoutLeaking()
    {
        // A flag without words of our own is named by SUNDIALS, whose string the caller must
        // free (the sanitizer suite found it leaking on a mutated random graph).
        const solve::SimulationRequest request;
        QCOMPARE(solve::describeCvodeFlag(-6, request), QStringLiteral("CV_LSETUP_FAIL"));
        QCOMPARE(solve::describeCvodeFlag(-8, request), QStringLiteral("CV_RHSFUNC_FAIL"));
    }

    void tooManyOutputPointsAreRefused()
    {
        const Project p = rcCircuit(QStringLiteral("1"), QStringLiteral("1"));
        const auto result = runExperiment(p, transient(1e6, 1e-6));
        QVERIFY(!result.ok());
        QVERIFY2(result.errorText().contains(QStringLiteral("1e+12 output points")),
            qPrintable(result.errorText()));
    }

    void transientRunsCanBeCancelledFromAnotherThread()
    {
        // Uncancelled, this run would take hours: a tiny maximum step over a long time, and
        // one output interval long enough that only the check inside CVODE can stop it.
        for (const SolverMethod method : { SolverMethod::Bdf, SolverMethod::Rk4 }) {
            const Project p = rcCircuit(QStringLiteral("1"), QStringLiteral("1"));
            Experiment e = transient(1e6, method == SolverMethod::Rk4 ? 1.0 : 1e5, method);
            e.solver.maxStep = 1e-6;
            e.solver.maxSteps = 1L << 50;
            e.solver.rk4Substeps = 1000000;
            std::atomic<bool> cancel { false };
            Result<ExperimentResult> result = Diagnostic::error(QString(), QStringLiteral("not run"));
            std::atomic<bool> started { false };
            std::thread worker([&] {
                started = true;
                result = runExperiment(p, e, {}, &cancel);
            });
            while (!started)
                std::this_thread::yield();
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            cancel = true;
            worker.join();
            QVERIFY(!result.ok());
            QVERIFY2(
                result.errorText().contains(QStringLiteral("cancelled")), qPrintable(result.errorText()));
            QVERIFY(timeReached(result.errorText()) < 1e6);
        }
    }
};

QTEST_GUILESS_MAIN(TestSolverRobustness)
#include "test_solver_robustness.moc"
