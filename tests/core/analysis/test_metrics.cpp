// Transient metrics against closed forms: sampled analytic first- and second-order step
// responses whose overshoot, peak, rise and settling times are known independently
// (closed form, or bisection on the analytic function rather than on the samples).
#include "core/analysis/metrics.h"
#include "core/kinds/run_experiment.h"
#include "core/units/unit.h"
#include "support/project_support.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>

using namespace paynter;
using namespace paynter::analysis;

namespace {

constexpr double kPi = std::numbers::pi;

// Unit step response of w0^2 / (s^2 + 2 zeta w0 s + w0^2).
double secondOrder(double t, double w0, double zeta)
{
    if (t < 0)
        return 0.0;
    const double wd = w0 * std::sqrt(1 - zeta * zeta);
    return 1 - std::exp(-zeta * w0 * t) / std::sqrt(1 - zeta * zeta) * std::sin(wd * t + std::acos(zeta));
}

Trace sample(const std::function<double(double)>& f, double t0, double t1, double dt)
{
    std::vector<double> t, y;
    for (int i = 0; t0 + i * dt <= t1 + 1e-12; ++i) {
        t.push_back(t0 + i * dt);
        y.push_back(f(t.back()));
    }
    return cutWindow(t, y, -INFINITY, INFINITY);
}

// Root of g in [a, b] by bisection (g(a), g(b) of opposite sign).
double bisect(const std::function<double(double)>& g, double a, double b)
{
    double ga = g(a);
    for (int i = 0; i < 200; ++i) {
        const double m = 0.5 * (a + b);
        const double gm = g(m);
        if ((gm > 0) == (ga > 0)) {
            a = m;
            ga = gm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

// Exact settling time of an analytic unit step response: the last crossing of the band,
// found by scanning the analytic function backwards on a fine grid, then bisection.
double exactSettling(const std::function<double(double)>& f, double band, double tEnd)
{
    const double h = 1e-3;
    for (double t = tEnd; t > 0; t -= h)
        if (std::abs(f(t - h) - 1) > band)
            return bisect([&](double s) { return std::abs(f(s) - 1) - band; }, t - h, t);
    return 0.0;
}

} // namespace

class TestMetrics : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void secondOrderStepMetrics()
    {
        const double w0 = 10, zeta = 0.3;
        const auto f = [&](double t) { return secondOrder(t, w0, zeta); };
        const Trace trace = sample(f, 0, 12, 1e-4); // e^{-36}: the final sample is the steady state
        const double wd = w0 * std::sqrt(1 - zeta * zeta);

        const auto overshoot = overshootPercent(trace);
        QVERIFY(overshoot.ok());
        // Sampling at 1e-4 s misses the true peak by y'' dt^2 / 8 = 1e-8 of the step.
        QVERIFY2(
            std::abs(overshoot.value() - 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta))) < 1e-5,
            qPrintable(QString::number(
                overshoot.value() - 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)))));
        const auto peak = peakTime(trace);
        QVERIFY(peak.ok());
        QVERIFY(std::abs(peak.value() - kPi / wd) < 1e-4); // the sample grid

        const double t10 = bisect([&](double t) { return f(t) - 0.1; }, 0, kPi / wd);
        const double t90 = bisect([&](double t) { return f(t) - 0.9; }, 0, kPi / wd);
        const auto rise = riseTime(trace);
        QVERIFY(rise.ok());
        QVERIFY2(std::abs(rise.value() - (t90 - t10)) < 1e-7,
            qPrintable(QString::number(rise.value() - (t90 - t10))));

        for (double band : { 0.02, 0.05 }) {
            const auto settling = settlingTime(trace, band);
            QVERIFY(settling.ok());
            const double exact = exactSettling(f, band, 12);
            QVERIFY2(std::abs(settling.value() - exact) < 1e-6,
                qPrintable(QStringLiteral("band %1: %2 vs %3").arg(band).arg(settling.value()).arg(exact)));
            // And within the envelope estimate: the last band crossing lies within half a
            // damped period before the envelope enters the band.
            const double envelope = -std::log(band * std::sqrt(1 - zeta * zeta)) / (zeta * w0);
            QVERIFY(settling.value() <= envelope && settling.value() >= envelope - kPi / wd);
        }
        QVERIFY(std::abs(finalValue(trace) - 1) < 1e-12);
        QVERIFY(std::abs(maximum(trace) - (1 + overshoot.value() / 100)) < 1e-8);
        QCOMPARE(minimum(trace), 0.0);
        QVERIFY(std::abs(stroke(trace) - maximum(trace)) < 1e-15);
    }

    void firstOrderHasClosedFormTimes()
    {
        const double tau = 0.5;
        const Trace trace = sample([&](double t) { return 1 - std::exp(-t / tau); }, 0, 20 * tau, 1e-4);
        QVERIFY(std::abs(overshootPercent(trace).value()) < 1e-6);
        QVERIFY(std::abs(riseTime(trace).value() - tau * std::log(9.0)) < 1e-7);
        QVERIFY(std::abs(settlingTime(trace, 0.02).value() - tau * std::log(50.0)) < 1e-7);
        QVERIFY(std::abs(settlingTime(trace, 0.05).value() - tau * std::log(20.0)) < 1e-7);
    }

    void fallingStepAndWindowStart()
    {
        // A step down by 2 at t = 1: the metrics measured from the window start at t = 1.
        const double w0 = 20, zeta = 0.2;
        const auto f = [&](double t) { return 3 - 2 * secondOrder(t - 1, w0, zeta); };
        std::vector<double> t, y;
        for (int i = 0; i <= 60000; ++i) {
            t.push_back(i * 1e-4);
            y.push_back(f(t.back()));
        }
        const Trace trace = cutWindow(t, y, 1.0, 6.0);
        QCOMPARE(trace.start, 1.0);
        const double wd = w0 * std::sqrt(1 - zeta * zeta);
        QVERIFY2(std::abs(overshootPercent(trace).value()
                     - 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)))
                < 1e-5,
            qPrintable(QString::number(
                overshootPercent(trace).value() - 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)))));
        QVERIFY(std::abs(peakTime(trace).value() - kPi / wd) < 1e-4);
        const double exact = exactSettling([&](double s) { return secondOrder(s, w0, zeta); }, 0.02, 5);
        QVERIFY(std::abs(settlingTime(trace, 0.02).value() - exact) < 1e-6);
    }

    void rmsAndStrokeOfASine()
    {
        const double a = 3, f = 2;
        const Trace trace = sample([&](double t) { return a * std::sin(2 * kPi * f * t); }, 0, 5, 1e-4);
        QVERIFY(std::abs(rms(trace) - a / std::sqrt(2.0)) < 1e-8);
        QVERIFY(std::abs(stroke(trace) - 2 * a) < 1e-6);
    }

    void noStepIsAnError()
    {
        const Trace flat = sample([](double) { return 1.0; }, 0, 1, 0.1);
        QVERIFY(!overshootPercent(flat).ok());
        QVERIFY(!settlingTime(flat, 0.02).ok());
        QVERIFY(!riseTime(flat).ok());
        const Trace one = sample([](double t) { return t; }, 0, 0, 0.1);
        QVERIFY(!overshootPercent(one).ok());
        QCOMPARE(rms(one), 0.0);
    }

    void equation17()
    {
        // The paper: Mp = 78.39 % gives xi = 0.08 (rounded); the formula gives 0.07727.
        const auto xi = dampingFromOvershoot(78.39);
        QVERIFY(xi.ok());
        QVERIFY2(std::abs(xi.value() - 0.0773) < 5e-5, qPrintable(QString::number(xi.value(), 'g', 8)));
        // It inverts Mp = exp(-pi xi / sqrt(1 - xi^2)).
        for (double zeta : { 0.01, 0.1, 0.5, 0.9 }) {
            const double mp = 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
            QVERIFY(std::abs(dampingFromOvershoot(mp).value() - zeta) < 1e-12);
        }
        QVERIFY(!dampingFromOvershoot(0).ok());
        QVERIFY(!dampingFromOvershoot(-3).ok());
        QVERIFY(!dampingFromOvershoot(150).ok());
    }

    void experimentMetricsUseSiValuesAndUnits()
    {
        ExperimentResult result;
        result.experiment = QStringLiteral("e");
        const double w0 = 10, zeta = 0.1;
        OutputColumn x { QStringLiteral("x"), QStringLiteral("mm"), 1e-3, {} };
        for (int i = 0; i <= 150000; ++i) {
            result.independent.push_back(i * 1e-4);
            x.values.push_back(2.0 * secondOrder(i * 1e-4, w0, zeta)); // 2 mm step
        }
        result.columns.push_back(x);
        auto table = params::ParameterTable::build(
            { { QStringLiteral("k"), QStringLiteral("100"), QStringLiteral("N/m"), {} },
                { QStringLiteral("m"), QStringLiteral("1000"), QStringLiteral("g"), {} } });
        QVERIFY(table.ok());
        Experiment e;
        e.name = QStringLiteral("e");
        const auto metric = [](const char* name, const char* kind, QMap<QString, QString> options = {}) {
            MetricSpec m;
            m.name = QLatin1String(name);
            m.kind = QLatin1String(kind);
            m.output = QStringLiteral("x");
            m.options = std::move(options);
            return m;
        };
        e.metrics = { metric("fin", "final"), metric("os", "overshoot"),
            metric("ts5", "settling_time", { { QStringLiteral("band"), QStringLiteral("5%") } }),
            metric("xi", "damping_from_overshoot",
                { { QStringLiteral("stiffness"), QStringLiteral("k") },
                    { QStringLiteral("mass"), QStringLiteral("m") } }),
            metric("xi2", "damping_from_overshoot",
                { { QStringLiteral("stiffness"), QStringLiteral("4*k") },
                    { QStringLiteral("mass"), QStringLiteral("m") } }) };
        e.metrics[0].from = 1.0; // a window
        QVERIFY(!checkTransientMetrics(e, result, table.value()).hasErrors());
        const Diagnostics d = computeTransientMetrics(e, result, table.value());
        QVERIFY2(!d.hasErrors(), qPrintable(d.toString()));
        const auto value
            = [&](const char* name) { return result.metrics.value(QLatin1String(name)).value_or(0.0); };
        const auto unit = [&](const char* name) {
            const Metric* metric = result.metrics.find(QLatin1String(name));
            return metric ? metric->unit : QString();
        };
        QVERIFY(std::abs(value("fin") - 2e-3) < 1e-9); // e^{-15} of the step is left at 15 s
        QCOMPARE(unit("fin"), units::format(units::dim::length));
        QCOMPARE(unit("os"), QStringLiteral("%"));
        QCOMPARE(unit("ts5"), QStringLiteral("s"));
        QCOMPARE(unit("xi"), QStringLiteral("1"));
        QVERIFY(std::abs(value("xi") - zeta) < 1e-6);
        // b = 2 xi sqrt(k m) recovers the damping of the simulated oscillator, 2 N s/m.
        QVERIFY(std::abs(value("xi_b") - 2.0) < 1e-4);
        QCOMPARE(unit("xi_b"), units::format(units::dim::force / units::dim::velocity));
        // A formula as stiffness: the same xi, b twice as large, unit unknown.
        QVERIFY(std::abs(value("xi2_b") - 4.0) < 2e-4);
        QCOMPARE(unit("xi2_b"), QString());
    }

    void errorsNameTheExperimentAndMetric()
    {
        ExperimentResult result;
        result.columns.push_back({ QStringLiteral("x"), QString(), 1.0, { 0.0, 1.0, 1.0 } });
        result.independent = { 0.0, 1.0, 2.0 };
        auto table = params::ParameterTable::build({});
        Experiment e;
        e.name = QStringLiteral("step");
        MetricSpec unknownOutput { QStringLiteral("os"), QStringLiteral("overshoot"), QStringLiteral("nope"),
            -INFINITY, INFINITY, {} };
        MetricSpec emptyWindow { QStringLiteral("late"), QStringLiteral("max"), QStringLiteral("x"), 5.0, 6.0,
            {} };
        MetricSpec badKind { QStringLiteral("w"), QStringLiteral("wobble"), QStringLiteral("x"), -INFINITY,
            INFINITY, {} };
        MetricSpec badBand { QStringLiteral("ts"), QStringLiteral("settling_time"), QStringLiteral("x"),
            -INFINITY, INFINITY, { { QStringLiteral("band"), QStringLiteral("2") } } };
        MetricSpec halfDamping { QStringLiteral("xi"), QStringLiteral("damping_from_overshoot"),
            QStringLiteral("x"), -INFINITY, INFINITY,
            { { QStringLiteral("stiffness"), QStringLiteral("k") } } };
        e.metrics = { unknownOutput, badKind, badBand, halfDamping };
        const Diagnostics checked = checkTransientMetrics(e, result, table.value());
        QCOMPARE(static_cast<int>(checked.size()), 4);
        QCOMPARE(checked.items()[0].location, QStringLiteral("experiment 'step': metric 'os'"));
        QVERIFY(checked.items()[0].message.contains(QStringLiteral("unknown output 'nope'")));
        QVERIFY(checked.items()[1].message.contains(QStringLiteral("wobble")));
        QVERIFY(checked.items()[2].message.contains(QStringLiteral("band")));
        QVERIFY(checked.items()[3].message.contains(QStringLiteral("'stiffness' and 'mass'")));

        e.metrics = { emptyWindow };
        const Diagnostics computed = computeTransientMetrics(e, result, table.value());
        QVERIFY(computed.hasErrors());
        QCOMPARE(computed.items()[0].location, QStringLiteral("experiment 'step': metric 'late'"));
        QVERIFY(computed.items()[0].message.contains(QStringLiteral("no samples")));
    }

    void massSpringDamperEndToEnd()
    {
        // m = 1 kg, k = 100 N/m, b = 2 N s/m: zeta = 0.1, omega0 = 10 rad/s, 10 N step at t = 0.
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("step")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const Metrics& m = r->metrics;
        const auto value = [&](const char* name) {
            const auto v = m.value(QLatin1String(name));
            if (!v)
                qFatal("metric %s missing", name);
            return *v;
        };
        const double zeta = 0.1, w0 = 10, wd = w0 * std::sqrt(1 - zeta * zeta);
        const double overshoot = 100 * std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)); // 72.92 %
        QVERIFY2(
            std::abs(value("overshoot") - overshoot) < 0.05, qPrintable(QString::number(value("overshoot"))));
        QCOMPARE(m.find(QStringLiteral("overshoot"))->unit, QStringLiteral("%"));
        QVERIFY(std::abs(value("final_displacement") - 0.1) < 1e-5); // F0/k in m (SI)
        QCOMPARE(m.find(QStringLiteral("final_displacement"))->unit, QStringLiteral("m"));
        // A value of the output reads in the output's unit (mm); a percentage or a time in its own.
        QCOMPARE(m.find(QStringLiteral("final_displacement"))->displayUnit, QStringLiteral("mm"));
        QCOMPARE(m.find(QStringLiteral("stroke"))->displayUnit, QStringLiteral("mm"));
        QCOMPARE(m.find(QStringLiteral("overshoot"))->displayUnit, QString());
        QCOMPARE(m.find(QStringLiteral("settling_time"))->displayUnit, QString());
        QCOMPARE(m.find(QStringLiteral("damping"))->displayUnit, QString());
        const double envelope = -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * w0); // 3.92 s
        const double settling = value("settling_time");
        QVERIFY2(
            settling <= envelope && settling >= envelope - kPi / wd, qPrintable(QString::number(settling)));
        const double exact = exactSettling([&](double t) { return secondOrder(t, w0, zeta); }, 0.02, 12);
        QVERIFY2(std::abs(settling - exact) < 1e-3,
            qPrintable(QStringLiteral("%1 vs %2").arg(settling).arg(exact)));
        QVERIFY(std::abs(value("peak_time") - kPi / wd) < 0.005); // the output interval
        QVERIFY(std::abs(value("damping") - zeta) < 1e-4);
        QVERIFY(std::abs(value("damping_b") - 2.0) < 2e-3); // eq. 18 recovers b
        QVERIFY(std::abs(value("stroke") - 0.1 * (1 + overshoot / 100)) < 1e-5);

        // Without a display unit the metric takes the quantity's SI unit from its domain
        // (the spring's state in translation is a displacement).
        Project bare = p;
        for (auto& o : bare.outputs)
            if (o.name == QLatin1String("displacement"))
                o.unit.clear();
        Experiment e = *p.experiment(QStringLiteral("step"));
        e.stop = 1;
        auto unitless = runExperiment(bare, e);
        QVERIFY2(unitless.ok(), qPrintable(unitless.errorText()));
        QCOMPARE(unitless->metrics.find(QStringLiteral("stroke"))->unit, QStringLiteral("m"));
    }
};

QTEST_GUILESS_MAIN(TestMetrics)
#include "test_metrics.moc"
