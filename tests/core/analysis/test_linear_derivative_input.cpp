// Linearisation with an input in derivative causality: a current source drives an inductor,
// so v = R i + L di/dt has a term in the input's derivative. The `linear` kind keeps it
// (H(s) = C (sI - A)^-1 B(s) + D(s)); checked against the closed forms of a current-driven
// R-L circuit, |Z| = |R + j w L|, and of a current-driven loudspeaker,
// Z = R_e + j w L_e + (Bl)^2 / (R_m + j w m + 1/(j w C_m)).
#include "core/analysis/linear_analysis.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>

using namespace paynter;

namespace {

constexpr double kPi = std::numbers::pi;
// Both sides are exact: only round-off separates them.
constexpr double kRelativeTolerance = 1e-10;
constexpr double kPhaseToleranceDegrees = 1e-8;

const char* const kRl = R"({
  "formatVersion": 1,
  "name": "Current-driven R-L",
  "elements": [
    { "id": 1, "type": "Sf", "name": "Is", "position": [0, 0], "parameters": { "flow": "1" } },
    { "id": 2, "type": "1", "name": "loop", "position": [100, 0] },
    { "id": 3, "type": "R", "name": "R1", "position": [100, -80], "parameters": { "R": "8" } },
    { "id": 4, "type": "I", "name": "L1", "position": [200, 0], "parameters": { "I": "0.0005" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
    { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } }
  ],
  "outputs": [ { "name": "v", "quantity": "Is.e", "unit": "V" } ],
  "experiments": [
    { "name": "z", "kind": "linear", "outputs": ["v"],
      "analysis": { "inputs": ["Is.f"], "fmin": 10, "fmax": 10000, "points": 31 } }
  ]
})";

const char* const kLoudspeaker = R"({
  "formatVersion": 1,
  "name": "Current-driven loudspeaker",
  "elements": [
    { "id": 1, "type": "Sf", "name": "Is", "position": [0, 0], "parameters": { "flow": "1" } },
    { "id": 2, "type": "1", "name": "coil", "position": [100, 0] },
    { "id": 3, "type": "R", "name": "Re", "position": [100, -80], "parameters": { "R": "6" } },
    { "id": 4, "type": "I", "name": "Le", "position": [100, 80], "parameters": { "I": "0.0005" } },
    { "id": 5, "type": "GY", "name": "motor", "position": [200, 0], "parameters": { "r": "7" } },
    { "id": 6, "type": "1", "name": "cone", "position": [300, 0] },
    { "id": 7, "type": "I", "name": "m", "position": [300, -80], "parameters": { "I": "0.015" } },
    { "id": 8, "type": "R", "name": "Rm", "position": [300, 80], "parameters": { "R": "1.5" } },
    { "id": 9, "type": "C", "name": "Cm", "position": [400, 0], "parameters": { "C": "0.001" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
    { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } },
    { "id": 4, "from": { "element": 2 }, "to": { "element": 5, "port": "p1" } },
    { "id": 5, "from": { "element": 5, "port": "p2" }, "to": { "element": 6 } },
    { "id": 6, "from": { "element": 6 }, "to": { "element": 7 } },
    { "id": 7, "from": { "element": 6 }, "to": { "element": 8 } },
    { "id": 8, "from": { "element": 6 }, "to": { "element": 9 } }
  ],
  "outputs": [ { "name": "v", "quantity": "Is.e", "unit": "V" } ],
  "experiments": [
    { "name": "z", "kind": "linear", "outputs": ["v"],
      "analysis": { "inputs": ["Is.f"], "fmin": 10, "fmax": 10000, "points": 61 } }
  ]
})";

Project projectFrom(const char* text, const QTemporaryDir& dir)
{
    const QString path = dir.filePath(QStringLiteral("model.bgproj"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(text) < 0)
        qFatal("cannot write %s", qPrintable(path));
    file.close();
    auto project = io::loadProjectFile(path);
    if (!project)
        qFatal("cannot load the test model: %s", qPrintable(project.errorText()));
    return project.value();
}

// Largest relative error of |H| and largest phase error (degrees) against z(w) on the grid.
template <typename Impedance> std::pair<double, double> deviation(const ExperimentResult& r, Impedance z)
{
    const auto& magnitude = test::column(r, QStringLiteral("v |H|")).values;
    const auto& phase = test::column(r, QStringLiteral("v phase")).values;
    double worstMagnitude = 0.0, worstPhase = 0.0;
    for (std::size_t i = 0; i < r.independent.size(); ++i) {
        const std::complex<double> exact = z(2 * kPi * r.independent[i]);
        worstMagnitude = std::max(worstMagnitude, std::abs(magnitude[i] - std::abs(exact)) / std::abs(exact));
        worstPhase = std::max(worstPhase, std::abs(phase[i] - std::arg(exact) * 180 / kPi));
    }
    return { worstMagnitude, worstPhase };
}

} // namespace

class TestLinearDerivativeInput : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void currentDrivenRl()
    {
        QTemporaryDir dir;
        const Project p = projectFrom(kRl, dir);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("z")));
        QVERIFY2(r, qPrintable(r.errorText()));
        const double R = 8, L = 0.5e-3;
        const auto [magnitude, phase]
            = deviation(*r, [&](double w) { return std::complex<double>(R, w * L); });
        QVERIFY2(magnitude < kRelativeTolerance, qPrintable(QString::number(magnitude)));
        QVERIFY2(phase < kPhaseToleranceDegrees, qPrintable(QString::number(phase)));
        // At 1 kHz the s*L term is 7 % of |Z|: dropping it (the old D = R) would fail above.
        QVERIFY(std::abs(std::complex<double>(R, 2 * kPi * 1000 * L)) > 1.07 * R);
        // The model: no state (the inductor is in derivative causality), D = R, D_1 = L.
        const QJsonObject model = r->details.value(QStringLiteral("linearModel")).toObject();
        QCOMPARE(model.value(QStringLiteral("states")).toArray().size(), 0);
        QCOMPARE(model.value(QStringLiteral("D")).toArray()[0].toArray()[0].toDouble(), R);
        const QJsonArray terms = model.value(QStringLiteral("inputDerivatives")).toArray();
        QCOMPARE(terms.size(), 1);
        QCOMPARE(terms[0].toObject().value(QStringLiteral("order")).toInt(), 1);
        QVERIFY(test::closeRelative(
            terms[0].toObject().value(QStringLiteral("D")).toArray()[0].toArray()[0].toDouble(), L, 1e-15));
    }

    void currentDrivenLoudspeaker()
    {
        QTemporaryDir dir;
        const Project p = projectFrom(kLoudspeaker, dir);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("z")));
        QVERIFY2(r, qPrintable(r.errorText()));
        const double Re = 6, Le = 0.5e-3, Bl = 7, m = 0.015, Rm = 1.5, Cm = 1e-3;
        const auto z = [&](double w) {
            const std::complex<double> jw(0, w);
            return Re + jw * Le + Bl * Bl / (Rm + jw * m + 1.0 / (jw * Cm));
        };
        const auto [magnitude, phase] = deviation(*r, z);
        QVERIFY2(magnitude < kRelativeTolerance, qPrintable(QString::number(magnitude)));
        QVERIFY2(phase < kPhaseToleranceDegrees, qPrintable(QString::number(phase)));
        // The modes are the cone's alone (the inductor has no state): m s^2 + R_m s + 1/C_m,
        // f_s = 1/(2 pi sqrt(m C_m)) = 41.1 Hz, zeta = R_m / (2 sqrt(m/C_m)).
        const double fs = 1 / (2 * kPi * std::sqrt(m * Cm));
        const double zeta = Rm / (2 * std::sqrt(m / Cm));
        QVERIFY(test::closeRelative(test::metricValue(*r, QStringLiteral("natural_frequency")), fs, 1e-12));
        QVERIFY(test::closeRelative(test::metricValue(*r, QStringLiteral("damping_ratio")), zeta, 1e-12));
    }

    void noDerivativeTermsWithoutDerivativeCausality()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/series-rlc.bgproj"));
        Experiment e;
        e.name = QStringLiteral("bode");
        e.kind = QStringLiteral("linear");
        e.analysis = QJsonObject { { QStringLiteral("inputs"), QJsonArray { QStringLiteral("u") } },
            { QStringLiteral("outputs"), QJsonArray { QStringLiteral("v_C") } } };
        auto r = runExperiment(p, e);
        QVERIFY2(r, qPrintable(r.errorText()));
        QVERIFY(!r->details.value(QStringLiteral("linearModel"))
                     .toObject()
                     .contains(QStringLiteral("inputDerivatives")));
    }
};

QTEST_GUILESS_MAIN(TestLinearDerivativeInput)
#include "test_linear_derivative_input.moc"
