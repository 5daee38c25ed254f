// Pins the flagship's validated numbers (docs/validation.md) and checks the static ones
// against the closed forms of docs/flagship-model.md, computed here from Tables 1-2.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "support/project_support.h"

#include <Eigen/Dense>
#include <QJsonArray>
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

// A bridge as a transformer n, a series spring k_s and a spring k_g to the frame, and the
// static strokes of docs/flagship-model.md for any such bridge: a source n*T*V/K_p behind
// the compliance c_s = n^2 (1/K_p + 2/k_in) + 1/k_s. Z: against k_g + k_loadz = 2 k_g.
// X: per side the own k_g, then the non-driven bridge (k_g) in series; two sides against
// 2 k_loadx.
struct Bridge {
    double n, ks, kg;
};

double travelZ(const Closed& c, const Bridge& b, double volts)
{
    const double cs = b.n * b.n * (1 / c.Kp + 2 / c.kin) + 1 / b.ks;
    return b.n * c.T * volts / c.Kp / (1 + cs * 2 * b.kg);
}

double travelX(const Closed& c, const Bridge& b, double volts)
{
    const double cs = b.n * b.n * (1 / c.Kp + 2 / c.kin) + 1 / b.ks;
    const double y0 = b.n * c.T * volts / c.Kp / (1 + cs * b.kg);
    const double side = 1 / (cs / (1 + cs * b.kg) + 1 / b.kg);
    return y0 * 2 * side / (2 * side + 2 * c.kloadx);
}

// The compliance-matrix bridge by matrix algebra, independent of the component's scalar
// formulas: eq. 12's in-plane compliance of hinge, link, hinge (corrected C_22), rotated and
// moved to the arm's input end; both ends kept from turning; the four arms assembled over
// (elongation u, input-end height s, output Y) and s condensed out.
Bridge complianceMatrixBridge(const Closed& c)
{
    using Eigen::Matrix2d, Eigen::Matrix3d, Eigen::Vector2d;
    const double G = c.E / (2 * (1 + 0.34));
    auto segment = [&](double l, double t) {
        Matrix3d C = Matrix3d::Zero();
        C(0, 0) = l / (c.E * c.d * t);
        C(1, 1) = 4 * l * l * l / (c.E * c.d * t * t * t) + l / (G * c.d * t);
        C(1, 2) = C(2, 1) = 6 * l * l / (c.E * c.d * t * t * t);
        C(2, 2) = 12 * l / (c.E * c.d * t * t * t);
        return C;
    };
    // Output end at the origin, hinge (horizontal), link (down by v), hinge, input end.
    const Vector2d p0(0, 0), p1(c.lh, 0), p2(c.lh + c.ll, -c.v), p3(2 * c.lh + c.ll, -c.v);
    auto movedTo = [&](const Vector2d& from, const Vector2d& to, double t) {
        const Vector2d axis = to - from;
        const double phi = std::atan2(axis.y(), axis.x());
        Matrix3d rotation = Matrix3d::Identity();
        rotation.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(phi).toRotationMatrix();
        const Vector2d r = p3 - to;
        Matrix3d transport = Matrix3d::Identity(); // end displacements -> input-end displacements
        transport(0, 2) = -r.y();
        transport(1, 2) = r.x();
        return Matrix3d(transport * rotation * segment(axis.norm(), t) * rotation.transpose() * transport.transpose());
    };
    const Matrix3d arm = movedTo(p0, p1, c.th) + movedTo(p1, p2, c.tl) + movedTo(p2, p3, c.th);
    const Matrix2d guided = arm.topLeftCorner<2, 2>() - arm.topRightCorner<2, 1>() * arm.bottomLeftCorner<1, 2>() / arm(2, 2);
    const Matrix2d k = guided.inverse();
    // Upper arms move by (u/2, s - Y), lower arms (mirrored in y) by (u/2, s); two of each.
    Eigen::Matrix<double, 2, 3> upper, lower;
    upper << 0.5, 0, 0, 0, 1, -1;
    lower << 0.5, 0, 0, 0, 1, 0;
    const Matrix2d mirror = Eigen::Vector2d(1, -1).asDiagonal();
    const Matrix3d K = 2 * (upper.transpose() * k * upper + lower.transpose() * mirror * k * mirror * lower);
    auto at = [&](int i, int j) { return K(i, j) - K(i, 1) * K(1, j) / K(1, 1); };
    const double kuu = at(0, 0), kuy = at(0, 2), kyy = at(2, 2);
    // n < 0: spreading the input ends pulls the output ends together; the component counts
    // the output's motion in its own sense, so only |n| matters.
    return { std::abs(kuu / kuy), kuy * kuy / kuu, kyy - kuy * kuy / kuu };
}

} // namespace

class TestPiezoPlatform : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void travelMatchesTheClosedForms()
    {
        const Closed c;
        QVERIFY(std::abs(c.kout - 13211) < 1); // the paper's k_loadz = 13.21 N/mm
        const Bridge rigid { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout };
        QVERIFY(test::closeRelative(rigid.n * rigid.n * (1 / c.Kp + 2 / c.kin) + 1 / rigid.ks, c.cs, 1e-12));
        // Z: Y0 / (1 + c_s (k_out + k_loadz)), k_loadz = k_out.
        const double z = travelZ(c, rigid, 120);
        QVERIFY2(test::closeRelative(metric(QStringLiteral("travel-z"), QStringLiteral("stroke")), z, 1e-4),
            qPrintable(QString::number(z)));
        // X: per side the own hinges, then the non-driven bridge in series; two sides against 2 k_loadx.
        // 1e-3: the 1 Hz drive is 1/60.7 of the X mode, a dynamic amplification of 2.7e-4.
        const double x = travelX(c, rigid, 120);
        QVERIFY2(test::closeRelative(metric(QStringLiteral("travel-x"), QStringLiteral("stroke")), x, 1e-3),
            qPrintable(QString::number(x)));
    }

    void complianceMatrixVariant()
    {
        const Closed c;
        const Bridge expected = complianceMatrixBridge(c);
        auto component = io::loadProjectFile(test::sourcePath(QStringLiteral("resources/library/bridge-amplifier.bgproj")));
        QVERIFY2(component.ok(), qPrintable(component.errorText()));
        auto table = params::ParameterTable::build(component->parameters);
        QVERIFY2(table.ok(), qPrintable(table.errorText()));
        auto value = [&](const char* name) { return table->value(table->indexOf(QLatin1String(name))); };
        QVERIFY2(test::closeRelative(value("amplification_cm"), expected.n, 1e-10), qPrintable(QString::number(expected.n)));
        QVERIFY2(test::closeRelative(value("k_arms_cm"), expected.ks, 1e-10), qPrintable(QString::number(expected.ks)));
        QVERIFY2(test::closeRelative(value("k_out_cm"), expected.kg, 1e-10), qPrintable(QString::number(expected.kg)));
        // The rigid-link reading, for scale: cot(theta), k_lb sin^2(theta), eq. 15.
        const Bridge rigid { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout };
        QVERIFY(std::abs(expected.n / rigid.n - 1) < 0.02);
        QVERIFY(std::abs(expected.kg / rigid.kg - 1) < 0.01);

        // The variants' strokes against the closed forms with either bridge.
        QVERIFY(test::closeRelative(metric(QStringLiteral("readings-z"), QStringLiteral("as-built.stroke")), travelZ(c, rigid, 120), 1e-4));
        QVERIFY(test::closeRelative(metric(QStringLiteral("readings-z"), QStringLiteral("compliance-matrix.stroke")),
            travelZ(c, expected, 120), 1e-4));
        // readings-x without its C_p variant (600k solver steps; R2 is pinned by travel-x-cp-parallel).
        Experiment readingsX = *flagship().experiment(QStringLiteral("readings-x"));
        QJsonArray variants = readingsX.analysis.value(QStringLiteral("variants")).toArray();
        for (qsizetype i = variants.size() - 1; i >= 0; --i)
            if (variants[i].toObject().value(QStringLiteral("name")).toString() == QLatin1String("cp-parallel"))
                variants.removeAt(i);
        QCOMPARE(variants.size(), 2);
        readingsX.analysis.insert(QStringLiteral("variants"), variants);
        auto x = runExperiment(flagship(), readingsX, {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(x.ok(), qPrintable(x.errorText()));
        QVERIFY(test::closeRelative(test::metricValue(*x, QStringLiteral("compliance-matrix.stroke")), travelX(c, expected, 120), 1e-3));
        QVERIFY(test::closeRelative(test::metricValue(*x, QStringLiteral("as-built.stroke")),
            metric(QStringLiteral("travel-x"), QStringLiteral("stroke")), 1e-12));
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
