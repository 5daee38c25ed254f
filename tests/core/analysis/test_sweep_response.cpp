// The `sweep_response` kind: the FRF estimated from a simulated chirp agrees with the
// `linear` kind's exact FRF (and the closed form) near the resonance of the
// mass-spring-damper, for a linear chirp replacing a step and for a log chirp block.
#include "core/analysis/chirp_response.h"
#include "core/analysis/frf_estimate.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace paynter;
using namespace paynter::analysis;

namespace {

constexpr double kPi = std::numbers::pi;

double metric(const ExperimentResult& r, const char* name)
{
    const auto value = r.metrics.value(QLatin1String(name));
    if (!value)
        qFatal("metric %s missing", name);
    return *value;
}

// Receptance of m = 1 kg, k = 100 N/m, b = 2 N s/m in mm/N.
std::complex<double> receptance(double f)
{
    const double w = 2 * kPi * f;
    return 1000.0 / std::complex<double>(100 - w * w, 2 * w);
}

struct Deviation {
    double magnitude = 0; // relative
    double phase = 0; // degrees
};

// Worst deviation of the estimate from `reference` over the band [lo, hi] Hz.
template <typename F>
Deviation compare(const ExperimentResult& r, const QString& output, double lo, double hi, F reference)
{
    Deviation d;
    const auto& mag = test::column(r, output + QStringLiteral(" |H|")).values;
    const auto& phase = test::column(r, output + QStringLiteral(" phase")).values;
    for (std::size_t i = 0; i < r.independent.size(); ++i) {
        const double f = r.independent[i];
        if (f < lo || f > hi)
            continue;
        const auto [m, p] = reference(i, f);
        d.magnitude = std::max(d.magnitude, std::abs(mag[i] / m - 1));
        d.phase = std::max(d.phase, std::abs(phase[i] - p));
    }
    return d;
}

} // namespace

class TestSweepResponse : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void fourierIntegralOfADecay()
    {
        // integral_0^inf e^{-a t} e^{-j w t} dt = 1 / (a + j w); the record ends at e^{-40}.
        std::vector<double> t, x;
        for (int i = 0; i <= 40000; ++i) {
            t.push_back(i * 1e-3);
            x.push_back(std::exp(-t.back()));
        }
        for (double f : { 0.1, 1.0, 5.0 }) {
            const Complex exact = 1.0 / Complex(1.0, 2 * kPi * f);
            // The trapezoidal rule's error: h^2 / 12 (g'(T) - g'(0)) = h^2 |1 + j w|^2 / 12 relative.
            const double bound = 1.1 * 1e-6 * std::norm(Complex(1.0, 2 * kPi * f)) / 12;
            QVERIFY2(std::abs(fourierIntegral(t, x, f) / exact - 1.0) < bound,
                qPrintable(QStringLiteral("%1 Hz: %2")
                               .arg(f)
                               .arg(std::abs(fourierIntegral(t, x, f) / exact - 1.0))));
        }
    }

    void growingIntegralsFollowTheRecord()
    {
        // Samples at uneven times, appended one by one: after each, the running integrals of
        // both signals equal the trapezoidal integrals of the record so far (to rounding).
        std::vector<double> t, x, y;
        const std::vector<double> frequencies { 0.3, 1.0, 2.5 };
        GrowingFourierIntegrals growing(frequencies, 2);
        for (int i = 0; i < 400; ++i) {
            t.push_back(i * 0.01 + 0.004 * std::sin(i));
            x.push_back(std::cos(3.0 * t.back()));
            y.push_back(std::exp(-t.back()) * std::sin(7.0 * t.back()));
            growing.append(t.back(), { x.back(), y.back() });
            QCOMPARE(growing.samples(), t.size());
            if (i % 37 != 1)
                continue;
            for (std::size_t k = 0; k < frequencies.size(); ++k) {
                const Complex wholeX = fourierIntegral(t, x, frequencies[k]);
                const Complex wholeY = fourierIntegral(t, y, frequencies[k]);
                QVERIFY(std::abs(growing.value(0, k) - wholeX) <= 1e-13 * (1.0 + std::abs(wholeX)));
                QVERIFY(std::abs(growing.value(1, k) - wholeY) <= 1e-13 * (1.0 + std::abs(wholeY)));
            }
        }
        QCOMPARE(GrowingFourierIntegrals(frequencies, 1).value(0, 0), Complex(0.0));
    }

    void gateFallsOnAWholeCycle()
    {
        // The phase, integrated independently from the instantaneous frequency (Simpson),
        // is a whole number of half cycles at the gate time (a zero of the sine), which lies
        // within half a period of f_stop after the sweep's end.
        for (bool logMode : { false, true }) {
            const double f0 = 0.5, f1 = 5, T = 20;
            const double tGate = gateTime(f0, f1, T, logMode);
            const auto frequency
                = [&](double t) { return logMode ? f0 * std::pow(f1 / f0, t / T) : f0 + (f1 - f0) * t / T; };
            const int n = 20000;
            double cycles = 0;
            for (int i = 0; i < n; ++i) {
                const double a = T * i / n, b = T * (i + 1) / n;
                cycles += (b - a) / 6 * (frequency(a) + 4 * frequency(0.5 * (a + b)) + frequency(b));
            }
            cycles += f1 * (tGate - T);
            QVERIFY2(std::abs(2 * cycles - std::round(2 * cycles)) < 1e-9,
                qPrintable(QString::number(cycles, 'g', 15)));
            QVERIFY(tGate >= T && tGate < T + 0.5 / f1);
        }
        QCOMPARE(gateTime(0.5, 5, 30, false), 30.0); // 15 + 67.5 = 82.5 cycles: already a zero
    }

    void linearChirpAgreesWithLinearAnalysis()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        auto sweep = runExperiment(p, *p.experiment(QStringLiteral("sweep")));
        QVERIFY2(sweep.ok(), qPrintable(sweep.errorText()));
        // The linear analysis on the same grid, the same output and input.
        Experiment lin = *p.experiment(QStringLiteral("bode"));
        lin.analysis.insert(QStringLiteral("fmin"), 0.5);
        lin.analysis.insert(QStringLiteral("fmax"), 5.0);
        lin.analysis.insert(QStringLiteral("points"), 200);
        lin.outputs = QStringList { QStringLiteral("displacement") };
        auto bode = runExperiment(p, lin);
        QVERIFY2(bode.ok(), qPrintable(bode.errorText()));
        QCOMPARE(sweep->independent.size(), bode->independent.size());

        // Near the resonance (1.59 Hz, half-power band 1.43-1.75 Hz) the estimate from the
        // chirp with its recorded free decay agrees with the exact FRF to 0.1 % and 0.1 degree
        // (measured: 2e-5 and 0.001 degrees).
        const auto& bodeMag = test::column(bode.value(), QStringLiteral("displacement |H|")).values;
        const auto& bodePhase = test::column(bode.value(), QStringLiteral("displacement phase")).values;
        const Deviation vsLinear
            = compare(sweep.value(), QStringLiteral("displacement"), 1.2, 2.0, [&](std::size_t i, double) {
                  return std::pair { bodeMag[i], bodePhase[i] };
              });
        qInfo("linear chirp vs linear FRF, 1.2-2 Hz: |H| %.2g relative, phase %.2g deg; 0.5-5 Hz vs exact: "
              "computed below",
            vsLinear.magnitude, vsLinear.phase);
        QVERIFY2(vsLinear.magnitude < 1e-3 && vsLinear.phase < 0.1,
            qPrintable(QStringLiteral("%1 %2").arg(vsLinear.magnitude).arg(vsLinear.phase)));
        // Over the whole sweep band: 1 % and 1 degree.
        const Deviation wide
            = compare(sweep.value(), QStringLiteral("displacement"), 0.5, 5.0, [&](std::size_t, double f) {
                  return std::pair { std::abs(receptance(f)), std::arg(receptance(f)) * 180 / kPi };
              });
        qInfo(
            "linear chirp vs exact, 0.5-5 Hz: |H| %.2g relative, phase %.2g deg", wide.magnitude, wide.phase);
        QVERIFY2(wide.magnitude < 1e-2 && wide.phase < 1.0,
            qPrintable(QStringLiteral("%1 %2").arg(wide.magnitude).arg(wide.phase)));

        // The resonance peak both find: omega0 sqrt(1 - 2 zeta^2) = 1.57555 Hz.
        const double exactPeak = 10 * std::sqrt(1 - 2 * 0.01) / (2 * kPi);
        QVERIFY(std::abs(metric(bode.value(), "frf_peak_frequency") - exactPeak) < 1e-7);
        QVERIFY2(std::abs(metric(sweep.value(), "frf_peak_frequency") / exactPeak - 1) < 1e-4,
            qPrintable(QString::number(metric(sweep.value(), "frf_peak_frequency"), 'g', 10)));
        QVERIFY(
            std::abs(
                metric(sweep.value(), "frf_peak_magnitude") / metric(bode.value(), "frf_peak_magnitude") - 1)
            < 1e-3);

        // The time record is kept: time, the gated chirp (0 after 30 s) and the output.
        const ResultTable& signals = sweep->tables.front();
        QCOMPARE(signals.name, QStringLiteral("signals"));
        QCOMPARE(signals.columns.size(), std::size_t(3));
        QCOMPARE(signals.columns[1].values.back(), 0.0);
        double peak = 0;
        for (double v : signals.columns[1].values)
            peak = std::max(peak, std::abs(v));
        QVERIFY(std::abs(peak - 1.0) < 1e-3);
    }

    void logChirpBlockOfTheProject()
    {
        // The project's own chirp block (log mode), its parameters kept, no gate settings given.
        Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        for (auto& [id, element] : p.graph.elements)
            if (element.name == QLatin1String("force")) {
                element.kind = ElementKind::Chirp;
                element.parameters = { { QStringLiteral("amplitude"), QStringLiteral("2") },
                    { QStringLiteral("f_start"), QStringLiteral("0.5") },
                    { QStringLiteral("f_stop"), QStringLiteral("5") },
                    { QStringLiteral("duration"), QStringLiteral("20") } };
                element.settings = { { QStringLiteral("mode"), QStringLiteral("log") } };
            }
        Experiment e;
        e.name = QStringLiteral("logsweep");
        e.kind = QStringLiteral("sweep_response");
        e.stop = 30;
        e.outputInterval = 0.005;
        e.solver.method = SolverMethod::Adams;
        e.solver.relTol = 1e-9;
        e.solver.absTol = 1e-12;
        e.analysis = QJsonObject { { QStringLiteral("input"), QStringLiteral("force") },
            { QStringLiteral("outputs"), QJsonArray { QStringLiteral("displacement") } } };
        auto r = runExperiment(p, e);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->independent.front(), 0.5); // the default grid spans the chirp
        QCOMPARE(r->independent.back(), 5.0);
        // The input has no unit: |H| is in mm per SI unit of the input.
        const Deviation d
            = compare(r.value(), QStringLiteral("displacement"), 1.2, 2.0, [&](std::size_t, double f) {
                  return std::pair { std::abs(receptance(f)), std::arg(receptance(f)) * 180 / kPi };
              });
        qInfo("log chirp vs exact, 1.2-2 Hz: |H| %.2g relative, phase %.2g deg", d.magnitude, d.phase);
        // Measured: 3e-5 and 0.002 degrees (the gate falls on a zero of the sine, so the
        // record has no jump).
        QVERIFY2(d.magnitude < 5e-4 && d.phase < 0.02,
            qPrintable(QStringLiteral("%1 %2").arg(d.magnitude).arg(d.phase)));
        QVERIFY(std::abs(metric(r.value(), "frf_peak_frequency") / (10 * std::sqrt(0.98) / (2 * kPi)) - 1)
            < 1e-3);
    }

    void settingsErrors()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        Experiment e;
        e.name = QStringLiteral("s");
        e.kind = QStringLiteral("sweep_response");
        e.stop = 10;
        e.outputInterval = 0.01;

        e.analysis = QJsonObject { { QStringLiteral("input"), QStringLiteral("F") } };
        auto notSource = runExperiment(p, e);
        QVERIFY(!notSource.ok());
        QCOMPARE(notSource.errors().items()[0].location, QStringLiteral("experiment 's': analysis.input"));
        QCOMPARE(notSource.errors().items()[0].subject,
            Subject::experiment(QStringLiteral("s"), QStringLiteral("analysis.input")));

        e.analysis = QJsonObject { { QStringLiteral("input"), QStringLiteral("force") },
            { QStringLiteral("f_stop"), 5 } };
        auto missing = runExperiment(p, e);
        QVERIFY(!missing.ok());
        QCOMPARE(missing.errors().items()[0].location, QStringLiteral("experiment 's': analysis.f_start"));
        QCOMPARE(missing.errors().items()[1].location, QStringLiteral("experiment 's': analysis.duration"));
        QCOMPARE(missing.errors().items()[1].subject,
            Subject::experiment(QStringLiteral("s"), QStringLiteral("analysis.duration")));

        e.analysis = QJsonObject { { QStringLiteral("input"), QStringLiteral("force") },
            { QStringLiteral("f_start"), 1 }, { QStringLiteral("f_stop"), 80 },
            { QStringLiteral("duration"), 20 } };
        auto tooShort = runExperiment(p, e);
        QVERIFY(!tooShort.ok());
        QVERIFY(tooShort.errorText().contains(QStringLiteral("Nyquist")));
        QVERIFY(tooShort.errorText().contains(QStringLiteral("ends before the chirp")));

        e.analysis.insert(QStringLiteral("mode"), QStringLiteral("exponential"));
        auto badMode = runExperiment(p, e);
        QVERIFY(!badMode.ok());
        QCOMPARE(badMode.errors().items()[0].location, QStringLiteral("experiment 's': analysis.mode"));

        // The grid's bounds and the outputs, checked once the model is built, name their setting as data.
        const QJsonObject chirp { { QStringLiteral("input"), QStringLiteral("force") },
            { QStringLiteral("f_start"), 1 }, { QStringLiteral("f_stop"), 20 },
            { QStringLiteral("duration"), 5 } };
        e.analysis = chirp;
        e.analysis.insert(QStringLiteral("fmax"), QStringLiteral("-k"));
        auto badBound = runExperiment(p, e);
        QVERIFY(!badBound.ok());
        QVERIFY2(badBound.errors().items()[0].message.contains(QStringLiteral("a frequency must be above 0")),
            qPrintable(badBound.errorText()));
        QCOMPARE(badBound.errors().items()[0].subject,
            Subject::experiment(QStringLiteral("s"), QStringLiteral("analysis.fmax")));
        e.analysis = chirp;
        e.analysis.insert(QStringLiteral("outputs"), QJsonArray { QStringLiteral("nope") });
        auto unknownOutput = runExperiment(p, e);
        QVERIFY(!unknownOutput.ok());
        QVERIFY2(unknownOutput.errors().items()[0].message.contains(QStringLiteral("unknown output 'nope'")),
            qPrintable(unknownOutput.errorText()));
        QCOMPARE(unknownOutput.errors().items()[0].subject,
            Subject::experiment(QStringLiteral("s"), QStringLiteral("analysis.outputs")));
    }
};

QTEST_GUILESS_MAIN(TestSweepResponse)
#include "test_sweep_response.moc"
