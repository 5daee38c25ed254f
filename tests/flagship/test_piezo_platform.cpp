// Pins the flagship's validated numbers (docs/validation.md) and checks the static ones
// against the closed forms of docs/flagship-model.md, computed here from Tables 1-2.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace paynter;

namespace {

const QString kProject = test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"));

Project flagship()
{
    auto p = io::loadProjectFile(kProject);
    if (!p)
        qFatal("%s", qPrintable(p.errorText()));
    return p.value();
}

double metric(const QString& experiment, const QString& name, const QMap<QString, QString>& overrides = {})
{
    static const Project project = flagship();
    const Experiment* e = project.experiment(experiment);
    if (!e)
        qFatal("no experiment %s", qPrintable(experiment));
    auto r = runExperiment(project, *e, overrides, nullptr, test::sourcePath(QStringLiteral("projects")));
    if (!r)
        qFatal("%s", qPrintable(r.errorText()));
    return r->metrics.value(name).toObject().value(QStringLiteral("value")).toDouble(std::nan(""));
}

// Tables 1-2 and eqs. 10-15 in SI.
struct Closed {
    double E = 45e9, lh = 4e-3, ll = 20e-3, th = 0.8e-3, tl = 5e-3, v = 2.2e-3, d = 8e-3, lin = 21.8e-3, b = 8e-3;
    double Kp = 60e6, T = 19.167, kloadx = 3251.0;
    double theta = std::atan(v / (lh + ll));
    double kout = 6 * E * (d * th * th * th / 12) / (lh * (lh * lh + 3 * (lh + ll) * (lh + ll)));
    double kin = 48 * E * (b * d * d * d / 12) / (lin * lin * lin);
    double klb = 1 / (2 / (E * d * th / lh) + 1 / (E * d * tl / ll));
    double cs = 1 / std::pow(std::tan(theta), 2) * (1 / Kp + 2 / kin) + 1 / (klb * std::pow(std::sin(theta), 2));
    double Y0(double volts) const { return T * volts / Kp / std::tan(theta); }
};

} // namespace

class TestPiezoPlatform : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void travelMatchesTheClosedForms()
    {
        const Closed c;
        QVERIFY(std::abs(c.kout - 13211) < 1); // the paper's k_loadz = 13.21 N/mm
        // Z: Y0 / (1 + c_s (k_out + k_loadz)), k_loadz = k_out.
        const double z = c.Y0(120) / (1 + c.cs * 2 * c.kout);
        QVERIFY2(test::closeRelative(metric(QStringLiteral("travel-z"), QStringLiteral("stroke")), z, 1e-4),
            qPrintable(QString::number(z)));
        // X: per side the own hinges, then the non-driven bridge in series; two sides against 2 k_loadx.
        const double y0 = c.Y0(120) / (1 + c.cs * c.kout);
        const double side = 1 / (c.cs / (1 + c.cs * c.kout) + 1 / c.kout);
        const double x = y0 * 2 * side / (2 * side + 2 * c.kloadx);
        // 1e-3: the 1 Hz drive is 1/60.7 of the X mode, a dynamic amplification of 2.7e-4.
        QVERIFY2(test::closeRelative(metric(QStringLiteral("travel-x"), QStringLiteral("stroke")), x, 1e-3),
            qPrintable(QString::number(x)));
    }

    void pinnedDynamics()
    {
        // Pinned from docs/validation.md (linear analysis, exact Jacobian): 0.5 % is far
        // above the analysis' own accuracy and far below any modelling change.
        QVERIFY(test::closeRelative(metric(QStringLiteral("frequency-x"), QStringLiteral("natural_frequency")), 60.716, 5e-3));
        QVERIFY(test::closeRelative(metric(QStringLiteral("frequency-z"), QStringLiteral("natural_frequency")), 240.83, 5e-3));
        QVERIFY(test::closeRelative(metric(QStringLiteral("frequency-rx"), QStringLiteral("natural_frequency")), 153.96, 5e-3));
        QVERIFY(test::closeRelative(metric(QStringLiteral("travel-rx"), QStringLiteral("stroke")), 1.9723e-3, 5e-3));
    }

    void stepAndCycloidalStep()
    {
        const double overshoot = metric(QStringLiteral("step-x"), QStringLiteral("overshoot"));
        QVERIFY2(std::abs(overshoot - 63.42) < 0.5, qPrintable(QString::number(overshoot)));
        // The cycloidal step removes the overshoot (the paper: below 0.5 %).
        QVERIFY(metric(QStringLiteral("cycloidal-x"), QStringLiteral("overshoot")) < 0.5);
    }

    void printedTransformerChainFailsTheUnitCheck()
    {
        // Fig. 7's moduli 1/cos(theta), cos(theta)/v, 1/v between force, hinge torque, arm
        // force and output force: each is reported with the dimension it would need.
        auto p = io::loadProjectFile(test::sourcePath(QStringLiteral("tests/data/bridge-tf-as-printed.bgproj")));
        QVERIFY2(p.ok(), qPrintable(p.errorText()));
        auto model = CompiledModel::build(p.value());
        QVERIFY2(model.ok(), qPrintable(model.errorText()));
        QStringList problems;
        for (const auto& d : model->dimensions.problems)
            problems << d.toString();
        const QString text = problems.join(QLatin1Char('\n'));
        QVERIFY2(text.contains(QStringLiteral("element 'to_output': parameter n: expected 1")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("element 'to_arm_force': parameter n: expected N*m/N = m")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("element 'to_torque': parameter n")), qPrintable(text));
    }

    void dampingFromMeasuredOvershoot()
    {
        // Eq. 17 with Mp = 0.7839 exactly, and eq. 18's b_c with k_e, m_e.
        const double lnMp = std::log(0.7839);
        const double xi = -lnMp / std::sqrt(std::numbers::pi * std::numbers::pi + lnMp * lnMp);
        QVERIFY(std::abs(xi - 0.0773) < 5e-5);
        QVERIFY(test::closeRelative(metric(QStringLiteral("identify-damping"), QStringLiteral("damping_ratio")), xi, 1e-12));
        const Closed c;
        const double ke = c.kout / 4 + 2 * c.kloadx, me = 4 * 0.013 + 2 * 0.021 + 0.140;
        QVERIFY(test::closeRelative(metric(QStringLiteral("identify-damping"), QStringLiteral("damping_ratio_b")),
            2 * xi * std::sqrt(ke * me), 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestPiezoPlatform)
#include "test_piezo_platform.moc"
