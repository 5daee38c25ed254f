// Signal sources and blocks evaluated through the whole pipeline (no power part: the
// model is algebraic, or has only integrator states), against their defining formulas.
#include "core/experiment/transient.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;

namespace {

struct SignalProject {
    Project project;
    std::uint32_t nextId = 1;

    ElementId add(ElementKind kind, const QString& name, QMap<QString, QString> parameters = {},
        std::vector<ElementId> inputs = {}, QMap<QString, QString> settings = {})
    {
        Element e;
        e.id = ElementId { nextId++ };
        e.kind = kind;
        e.name = name;
        e.parameters = std::move(parameters);
        e.inputs = std::move(inputs);
        e.settings = std::move(settings);
        project.graph.elements[e.id] = e;
        project.outputs.push_back({ name, name, QString() });
        return e.id;
    }

    ExperimentResult run(double stop, double interval)
    {
        Experiment e;
        e.name = QStringLiteral("signals");
        e.stop = stop;
        e.outputInterval = interval;
        e.solver.relTol = 1e-10;
        e.solver.absTol = 1e-12;
        auto r = runExperiment(project, e);
        if (!r)
            qFatal("%s", qPrintable(r.errorText()));
        return r.value();
    }
};

} // namespace

class TestSignals : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void cycloidalStepIsEquation19()
    {
        SignalProject s;
        s.add(ElementKind::CycloidalStep, QStringLiteral("U"),
            { { QStringLiteral("amplitude"), QStringLiteral("50") },
                { QStringLiteral("rise_time"), QStringLiteral("0.1") } });
        const auto r = s.run(0.3, 0.001);
        const double pi = std::numbers::pi;
        const auto eq19 = [&](double t) {
            return t <= 0.1 ? 50 * (t / 0.1 - std::sin(2 * pi * t / 0.1) / (2 * pi)) : 50.0;
        };
        QVERIFY(test::maxError(r, QStringLiteral("U"), eq19) < 1e-9);
        const auto& u = test::column(r, QStringLiteral("U")).values;
        QCOMPARE(u[0], 0.0);
        QVERIFY(std::abs(u[50] - 25.0) < 1e-9); // half way: U0/2
        QCOMPARE(u[100], 50.0);
    }

    void sourcesMatchTheirFormulas()
    {
        SignalProject s;
        const double pi = std::numbers::pi;
        s.add(ElementKind::Sine, QStringLiteral("nonnegative"),
            { { QStringLiteral("amplitude"), QStringLiteral("60") },
                { QStringLiteral("offset"), QStringLiteral("60") },
                { QStringLiteral("frequency"), QStringLiteral("1") },
                { QStringLiteral("phase"), QStringLiteral("-pi/2") } });
        s.add(ElementKind::Step, QStringLiteral("step"),
            { { QStringLiteral("amplitude"), QStringLiteral("2") },
                { QStringLiteral("time"), QStringLiteral("0.5") } });
        s.add(ElementKind::Ramp, QStringLiteral("ramp"),
            { { QStringLiteral("slope"), QStringLiteral("3") },
                { QStringLiteral("time"), QStringLiteral("0.25") } });
        s.add(ElementKind::Chirp, QStringLiteral("sweep"),
            { { QStringLiteral("f_start"), QStringLiteral("1") },
                { QStringLiteral("f_stop"), QStringLiteral("5") },
                { QStringLiteral("duration"), QStringLiteral("1") } });
        s.add(ElementKind::Chirp, QStringLiteral("logsweep"),
            { { QStringLiteral("f_start"), QStringLiteral("1") },
                { QStringLiteral("f_stop"), QStringLiteral("100") },
                { QStringLiteral("duration"), QStringLiteral("1") } },
            {}, { { QStringLiteral("mode"), QStringLiteral("log") } });
        const auto r = s.run(1.0, 0.01);
        QVERIFY(test::maxError(r, QStringLiteral("nonnegative"), [&](double t) {
            return 60 + 60 * std::sin(2 * pi * t - pi / 2);
        }) < 1e-9);
        QCOMPARE(test::column(r, QStringLiteral("nonnegative")).values.front(), 0.0); // starts at 0 V
        QVERIFY(
            test::maxError(r, QStringLiteral("step"), [](double t) { return t >= 0.5 ? 2.0 : 0.0; }) < 1e-12);
        QVERIFY(test::maxError(r, QStringLiteral("ramp"), [](double t) {
            return t >= 0.25 ? 3 * (t - 0.25) : 0.0;
        }) < 1e-12);
        QVERIFY(test::maxError(r, QStringLiteral("sweep"), [&](double t) {
            return std::sin(2 * pi * (t + 2 * t * t));
        }) < 1e-9);
        const double k = std::log(100.0);
        QVERIFY(test::maxError(r, QStringLiteral("logsweep"), [&](double t) {
            return std::sin(2 * pi / k * (std::exp(k * t) - 1));
        }) < 1e-8);
    }

    void blocksCombineSignals()
    {
        SignalProject s;
        const auto a = s.add(
            ElementKind::Constant, QStringLiteral("a"), { { QStringLiteral("value"), QStringLiteral("3") } });
        const auto ramp = s.add(
            ElementKind::Ramp, QStringLiteral("r"), { { QStringLiteral("slope"), QStringLiteral("2") } });
        s.add(ElementKind::Gain, QStringLiteral("g"), { { QStringLiteral("k"), QStringLiteral("-4") } },
            { ramp });
        s.add(ElementKind::Sum, QStringLiteral("difference"), {}, { a, ramp },
            { { QStringLiteral("signs"), QStringLiteral("+-") } });
        s.add(ElementKind::Product, QStringLiteral("prod"), {}, { a, ramp });
        s.add(ElementKind::Integrator, QStringLiteral("area"),
            { { QStringLiteral("initial"), QStringLiteral("1") } }, { ramp });
        const auto r = s.run(2.0, 0.1);
        QVERIFY(test::maxError(r, QStringLiteral("g"), [](double t) { return -8 * t; }) < 1e-12);
        QVERIFY(test::maxError(r, QStringLiteral("difference"), [](double t) { return 3 - 2 * t; }) < 1e-12);
        QVERIFY(test::maxError(r, QStringLiteral("prod"), [](double t) { return 6 * t; }) < 1e-12);
        QVERIFY(test::maxError(r, QStringLiteral("area"), [](double t) { return 1 + t * t; }) < 1e-8);
    }

    void tableInterpolatesLinearly()
    {
        SignalProject s;
        const auto id = s.add(ElementKind::Table, QStringLiteral("profile"));
        s.project.graph.elements[id].table = { { 0.0, 0.0 }, { 1.0, 10.0 }, { 2.0, 10.0 }, { 3.0, -5.0 } };
        const auto r = s.run(4.0, 0.05);
        QVERIFY(test::maxError(r, QStringLiteral("profile"), [](double t) {
            if (t <= 1)
                return 10 * t;
            if (t <= 2)
                return 10.0;
            if (t <= 3)
                return 10 - 15 * (t - 2);
            return -5.0;
        }) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestSignals)
#include "test_signals.moc"
