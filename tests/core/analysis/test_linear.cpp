// The `linear` kind against closed forms: the damped oscillator's eigenfrequency and
// damping ratio and its receptance, an RLC circuit's Bode magnitude and phase, the two
// modes of a two-mass system, and the Jacobian of a hardening spring at its steady state.
#include "core/analysis/linear_analysis.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace paynter;
using namespace paynter::analysis;

namespace {

constexpr double kPi = std::numbers::pi;

Experiment linearExperiment(const QString& name, QJsonObject analysis, QStringList outputs = {})
{
    Experiment e;
    e.name = name;
    e.kind = QStringLiteral("linear");
    e.analysis = std::move(analysis);
    e.outputs = std::move(outputs);
    return e;
}

// The first error of a run that must fail, with the message it must contain.
Diagnostic firstError(const Result<ExperimentResult>& r, const char* message)
{
    if (r.ok())
        qFatal("the run succeeded; expected '%s'", message);
    const Diagnostic& d = r.errors().items()[0];
    if (!d.message.contains(QLatin1String(message)))
        qFatal("expected '%s', got: %s", message, qPrintable(r.errorText()));
    return d;
}

double metric(const ExperimentResult& r, const char* name)
{
    const auto value = r.metrics.value(QLatin1String(name));
    if (!value)
        qFatal("metric %s missing", name);
    return *value;
}

// Largest deviation of a column from an exact function of frequency.
template <typename F> double worst(const ExperimentResult& r, const QString& column, F exact)
{
    const auto& values = test::column(r, column).values;
    double w = 0.0;
    for (std::size_t i = 0; i < r.independent.size(); ++i)
        w = std::max(w, std::abs(values[i] - exact(r.independent[i])));
    return w;
}

} // namespace

class TestLinear : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void dampedOscillator()
    {
        // m = 1 kg, k = 100 N/m, b = 2 N s/m: omega0 = 10 rad/s, zeta = 0.1.
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const Experiment e = linearExperiment(QStringLiteral("lin"),
            QJsonObject { { QStringLiteral("inputs"),
                              QJsonArray { QJsonObject { { QStringLiteral("name"), QStringLiteral("force") },
                                  { QStringLiteral("unit"), QStringLiteral("N") } } } },
                { QStringLiteral("fmin"), 0.1 }, { QStringLiteral("fmax"), 10.0 },
                { QStringLiteral("points"), 101 } },
            { QStringLiteral("displacement") });
        auto r = runExperiment(p, e);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const double m = 1, k = 100, b = 2, w0 = 10, zeta = 0.1;
        QVERIFY(std::abs(metric(r.value(), "natural_frequency") - w0 / (2 * kPi)) < 1e-12);
        QVERIFY(std::abs(metric(r.value(), "damping_ratio") - zeta) < 1e-12);
        // The peak of the receptance x/F lies at omega0 sqrt(1 - 2 zeta^2).
        QVERIFY(std::abs(
                    metric(r.value(), "frf_peak_frequency") - w0 * std::sqrt(1 - 2 * zeta * zeta) / (2 * kPi))
            < 1e-7);
        QVERIFY(std::abs(metric(r.value(), "frf_peak_magnitude") - 1 / (b * w0 * std::sqrt(1 - zeta * zeta)))
            < 1e-9);
        QCOMPARE(r->metrics.find(QStringLiteral("frf_peak_magnitude"))->unit, QStringLiteral("m/N"));

        const auto h = [&](double f) {
            const double w = 2 * kPi * f;
            return 1.0 / std::complex<double>(k - m * w * w, b * w);
        };
        QCOMPARE(r->independentUnit, QStringLiteral("Hz"));
        QCOMPARE(test::column(r.value(), QStringLiteral("displacement |H|")).unit, QStringLiteral("mm/N"));
        QVERIFY(worst(r.value(), QStringLiteral("displacement |H|"), [&](double f) {
            return 1000 * std::abs(h(f));
        }) < 1e-12);
        QVERIFY(worst(r.value(), QStringLiteral("displacement dB"), [&](double f) {
            return 20 * std::log10(1000 * std::abs(h(f)));
        }) < 1e-9);
        QVERIFY(worst(r.value(), QStringLiteral("displacement phase"), [&](double f) {
            return std::arg(h(f)) * 180 / kPi;
        }) < 1e-9);

        // The modes table: the oscillator's pair and the sensor's integrator (zero eigenvalue).
        const ResultTable& modes = r->tables.front();
        QCOMPARE(modes.name, QStringLiteral("modes"));
        QCOMPARE(static_cast<int>(modes.columns[0].values.size()), 3);
        QVERIFY(std::isnan(modes.columns[4].values[0])); // the integrator
        QVERIFY(std::abs(modes.columns[1].values[1] - w0 * std::sqrt(1 - zeta * zeta)) < 1e-12);
        QVERIFY(std::abs(modes.columns[0].values[1] + zeta * w0) < 1e-12);
    }

    void rlcBode()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/series-rlc.bgproj"));
        const Experiment e = linearExperiment(QStringLiteral("bode"),
            QJsonObject { { QStringLiteral("inputs"), QJsonArray { QStringLiteral("u") } },
                { QStringLiteral("outputs"), QJsonArray { QStringLiteral("v_C") } },
                { QStringLiteral("fmin"), 10.0 }, { QStringLiteral("fmax"), 1000.0 },
                { QStringLiteral("points"), 201 } });
        auto r = runExperiment(p, e);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const double R = 10, L = 0.1, C = 100e-6;
        const auto h = [&](double f) {
            const double w = 2 * kPi * f;
            return 1.0 / std::complex<double>(1 - L * C * w * w, R * C * w);
        };
        // Chosen frequencies on the grid: 10 Hz, 50.12 Hz (near resonance, 50.33 Hz), 100 Hz, 1 kHz.
        for (int i : { 0, 70, 100, 200 }) {
            const double f = r->independent[static_cast<std::size_t>(i)];
            const double magnitude
                = test::column(r.value(), QStringLiteral("v_C |H|")).values[static_cast<std::size_t>(i)];
            const double decibel
                = test::column(r.value(), QStringLiteral("v_C dB")).values[static_cast<std::size_t>(i)];
            const double phase
                = test::column(r.value(), QStringLiteral("v_C phase")).values[static_cast<std::size_t>(i)];
            // The phase of a second-order low pass runs from 0 to -180 degrees: atan2 gives it
            // directly, so unwrapping must not add a turn.
            const double exactPhase
                = -std::atan2(R * C * 2 * kPi * f, 1 - L * C * std::pow(2 * kPi * f, 2)) * 180 / kPi;
            QVERIFY2(test::closeRelative(magnitude, std::abs(h(f)), 1e-12),
                qPrintable(QStringLiteral("%1 Hz").arg(f)));
            QVERIFY(std::abs(decibel - 20 * std::log10(std::abs(h(f)))) < 1e-10);
            QVERIFY2(std::abs(phase - exactPhase) < 1e-9,
                qPrintable(QStringLiteral("%1 Hz: %2 vs %3").arg(f).arg(phase).arg(exactPhase)));
        }
        QVERIFY(test::column(r.value(), QStringLiteral("v_C phase")).values.back() < -170);
        QVERIFY(std::abs(metric(r.value(), "natural_frequency") - 1 / (2 * kPi * std::sqrt(L * C))) < 1e-9);
        QVERIFY(std::abs(metric(r.value(), "damping_ratio") - R / 2 * std::sqrt(C / L)) < 1e-12);
    }

    void phaseUnwrapsAcrossTurns()
    {
        // A third-order lag's phase passes -180 degrees: unwrapped it goes on to -270.
        std::vector<Complex> h;
        std::vector<double> exact;
        for (int i = 0; i <= 100; ++i) {
            const double w = std::pow(10.0, -2 + 4.0 * i / 100);
            const Complex s(0, w);
            h.push_back(1.0 / ((s + 1.0) * (s + 1.0) * (s + 1.0)));
            exact.push_back(-3 * std::atan(w) * 180 / kPi);
        }
        const auto phase = unwrappedPhaseDegrees(h);
        for (std::size_t i = 0; i < h.size(); ++i)
            QVERIFY(std::abs(phase[i] - exact[i]) < 1e-9);
        QVERIFY(phase.back() < -260);
    }

    void twoMassModes()
    {
        const Project p = test::loadExample(QStringLiteral("tests/data/two-mass-oscillator.bgproj"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("modes")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        // det(K - w^2 M) = 0: w^4 - a w^2 + c = 0.
        const double m1 = 1, m2 = 0.5, k1 = 100, k2 = 50;
        const double a = (k1 + k2) / m1 + k2 / m2, c = k1 * k2 / (m1 * m2);
        const double w1 = std::sqrt(a / 2 - std::sqrt(a * a / 4 - c)),
                     w2 = std::sqrt(a / 2 + std::sqrt(a * a / 4 - c));
        QVERIFY2(std::abs(metric(r.value(), "f1") - w1 / (2 * kPi)) < 1e-10,
            qPrintable(QString::number(metric(r.value(), "f1"))));
        QVERIFY(std::abs(metric(r.value(), "f2") - w2 / (2 * kPi)) < 1e-10);
        QVERIFY(std::abs(metric(r.value(), "zeta2")) < 1e-12);
        QVERIFY(std::abs(metric(r.value(), "natural_frequency") - w1 / (2 * kPi)) < 1e-10);
        // The receptance of m1: (k1 + k2 - m2 w^2 ... ) = (k2 - m2 w^2) / det, in mm/N.
        const auto h = [&](double f) {
            const double w = 2 * kPi * f;
            const double det = (k1 + k2 - m1 * w * w) * (k2 - m2 * w * w) - k2 * k2;
            return (k2 - m2 * w * w) / det;
        };
        QVERIFY(worst(r.value(), QStringLiteral("x1 |H|"), [&](double f) { return 1000 * std::abs(h(f)); })
            < 1e-6);
    }

    void hardeningSpringAtItsSteadyState()
    {
        // e = q/C + a q^3 under F0 = 10 N: the steady deflection solves k q + a q^3 = F0 and
        // the linearised stiffness is k + 3 a q^2. The integrating sensor stays at 0.
        Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        p.parameters.push_back({ QStringLiteral("a"), QStringLiteral("1e4"), QStringLiteral("N/m^3"), {} });
        for (auto& [id, element] : p.graph.elements)
            if (element.name == QLatin1String("spring"))
                element.law = QStringLiteral("e = q/C + a*q^3");
        const Experiment e = linearExperiment(QStringLiteral("lin"),
            QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") },
                { QStringLiteral("operatingPoint"), QStringLiteral("steady") },
                { QStringLiteral("fmin"), 0.1 }, { QStringLiteral("fmax"), 10.0 } },
            { QStringLiteral("displacement") });
        auto r = runExperiment(p, e);
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        double lo = 0, hi = 1;
        for (int i = 0; i < 200; ++i) {
            const double q = 0.5 * (lo + hi);
            (100 * q + 1e4 * q * q * q > 10 ? hi : lo) = q;
        }
        const double q = 0.5 * (lo + hi);
        const QJsonObject states = r->details.value(QStringLiteral("operatingPoint"))
                                       .toObject()
                                       .value(QStringLiteral("states"))
                                       .toObject();
        QVERIFY2(std::abs(states.value(QStringLiteral("spring.q")).toDouble() - q) < 1e-12,
            qPrintable(QJsonDocument(states).toJson()));
        QVERIFY(states.contains(QStringLiteral("x")));
        QCOMPARE(states.value(QStringLiteral("x")).toDouble(), 0.0);
        QVERIFY(std::abs(metric(r.value(), "natural_frequency") - std::sqrt(100 + 3e4 * q * q) / (2 * kPi))
            < 1e-9);
    }

    void steadyStateThatDoesNotExist()
    {
        // A free mass pushed by a constant force accelerates for ever.
        Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        p.graph.elements.erase(ElementId { 5 });
        p.graph.elements.erase(ElementId { 6 });
        p.graph.bonds.erase(BondId { 3 });
        p.graph.bonds.erase(BondId { 4 });
        p.outputs = { { QStringLiteral("velocity"), QStringLiteral("mass.f"), QStringLiteral("m/s") } };
        const Experiment e = linearExperiment(QStringLiteral("free"),
            QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") },
                { QStringLiteral("operatingPoint"), QStringLiteral("steady") } });
        auto r = runExperiment(p, e);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("experiment 'free': no steady state")),
            qPrintable(r.errorText()));
        QVERIFY(r.errorText().contains(QStringLiteral("mass.p")));
    }

    void settingsErrorsAreLocated()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        auto notSource = runExperiment(p,
            linearExperiment(QStringLiteral("e1"),
                QJsonObject { { QStringLiteral("inputs"), QJsonArray { QStringLiteral("F.e") } } }));
        QVERIFY(!notSource.ok());
        QCOMPARE(
            notSource.errors().items()[0].location, QStringLiteral("experiment 'e1': analysis.inputs[0]"));
        QVERIFY(notSource.errorText().contains(QStringLiteral("not a source value")));

        auto missing = runExperiment(p, linearExperiment(QStringLiteral("e2"), QJsonObject {}));
        QVERIFY(!missing.ok());
        QCOMPARE(missing.errors().items()[0].location, QStringLiteral("experiment 'e2': analysis.inputs"));

        auto badPoint = runExperiment(p,
            linearExperiment(QStringLiteral("e3"),
                QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") },
                    { QStringLiteral("operatingPoint"), QStringLiteral("hot") },
                    { QStringLiteral("points"), 1 } }));
        QVERIFY(!badPoint.ok());
        QCOMPARE(badPoint.errors().items()[0].location,
            QStringLiteral("experiment 'e3': analysis.operatingPoint"));
        QCOMPARE(badPoint.errors().items()[1].location, QStringLiteral("experiment 'e3': analysis.points"));

        auto badGrid = runExperiment(p,
            linearExperiment(QStringLiteral("e4"),
                QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") },
                    { QStringLiteral("fmin"), 10.0 }, { QStringLiteral("fmax"), 1.0 } }));
        QVERIFY(!badGrid.ok());
        QVERIFY(badGrid.errorText().contains(QStringLiteral("not below fmax")));

        Experiment badMetric = linearExperiment(
            QStringLiteral("e5"), QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") } });
        badMetric.metrics.push_back({ QStringLiteral("third"), QStringLiteral("natural_frequency"), QString(),
            -INFINITY, INFINITY, { { QStringLiteral("mode"), QStringLiteral("3") } } });
        auto noMode = runExperiment(p, badMetric);
        QVERIFY(!noMode.ok());
        QCOMPARE(noMode.errors().items()[0].location, QStringLiteral("experiment 'e5': metric 'third'"));

        Diagnostics notes;
        const Experiment typo = linearExperiment(QStringLiteral("e6"),
            QJsonObject {
                { QStringLiteral("inputs"), QStringLiteral("force") }, { QStringLiteral("fmni"), 1.0 } });
        QVERIFY(readLinearSettings(typo, notes).ok());
        QCOMPARE(notes.items()[0].location, QStringLiteral("experiment 'e6': analysis.fmni"));
    }

    // The steps after reading the settings (inputs, outputs, grid bounds, grid, linearisation)
    // name what is wrong as data, the experiment and the path of its setting, so the editor can
    // open that setting without reading the text.
    void errorsNameTheirSubjectAsData()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const auto run = [&](const char* name, QJsonObject analysis) {
            if (!analysis.contains(QStringLiteral("inputs")))
                analysis.insert(QStringLiteral("inputs"), QStringLiteral("force"));
            return runExperiment(p, linearExperiment(QLatin1String(name), analysis));
        };
        const auto expectSubject = [](const Diagnostic& d, const char* experiment, const char* part) {
            QCOMPARE(d.subject.kind, Subject::Kind::Experiment);
            QCOMPARE(d.subject.name, QLatin1String(experiment));
            QCOMPARE(d.subject.part, QLatin1String(part));
            QCOMPARE(d.location, d.subject.text());
        };
        const auto sub = [](const QString& key, QJsonValue value) { return QJsonObject { { key, value } }; };

        // resolveInputVariable
        expectSubject(
            firstError(run("unknown_input", sub(QStringLiteral("inputs"), QJsonArray { "nothing" })),
                "unknown input 'nothing'"),
            "unknown_input", "analysis.inputs[0]");
        expectSubject(
            firstError(run("not_a_source", sub(QStringLiteral("inputs"), QJsonArray { "force", "mass.f" })),
                "not a source value"),
            "not_a_source", "analysis.inputs[1]");
        // readInputSpec
        expectSubject(firstError(run("input_unit",
                                     sub(QStringLiteral("inputs"),
                                         QJsonObject { { "name", "force" }, { "unit", "furlong" } })),
                          "furlong"),
            "input_unit", "analysis.inputs.unit");
        // resolveOutputs
        expectSubject(firstError(run("unknown_output", sub(QStringLiteral("outputs"), QJsonArray { "nope" })),
                          "unknown output 'nope'"),
            "unknown_output", "analysis.outputs");
        // evaluateGridBounds: an expression that does not evaluate, a bound not above 0
        expectSubject(firstError(run("bad_fmin", sub(QStringLiteral("fmin"), "k/")), "'k/'"), "bad_fmin",
            "analysis.fmin");
        expectSubject(firstError(run("negative_fmax", sub(QStringLiteral("fmax"), "-k")),
                          "a frequency must be above 0"),
            "negative_fmax", "analysis.fmax");
        // frequencyPoints
        expectSubject(
            firstError(run("empty_grid",
                           QJsonObject { { QStringLiteral("fmin"), "k" }, { QStringLiteral("fmax"), "b" } }),
                "not below fmax"),
            "empty_grid", "analysis.fmin");

        // linearise: no steady state for a free mass pushed by a constant force
        Project free = p;
        free.graph.elements.erase(ElementId { 5 });
        free.graph.elements.erase(ElementId { 6 });
        free.graph.bonds.erase(BondId { 3 });
        free.graph.bonds.erase(BondId { 4 });
        free.outputs = { { QStringLiteral("velocity"), QStringLiteral("mass.f"), QStringLiteral("m/s") } };
        expectSubject(
            firstError(runExperiment(free,
                           linearExperiment(QStringLiteral("free"),
                               QJsonObject { { QStringLiteral("inputs"), QStringLiteral("force") },
                                   { QStringLiteral("operatingPoint"), QStringLiteral("steady") } })),
                "no steady state"),
            "free", "");
    }
};

QTEST_GUILESS_MAIN(TestLinear)
#include "test_linear.moc"
