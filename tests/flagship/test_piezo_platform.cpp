// Pins the flagship's validated numbers (docs/validation.md) and checks the static ones
// against the closed forms of docs/flagship-model.md, computed here from Tables 1-2.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <Eigen/Dense>
#include <QJsonArray>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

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
    return r->metrics.value(name).value_or(std::nan(""));
}

// Tables 1-2 and eqs. 10-15 in SI.
struct Closed {
    double E = 45e9, lh = 4e-3, ll = 20e-3, th = 0.8e-3, tl = 5e-3, v = 2.2e-3, d = 8e-3, lin = 21.8e-3,
           b = 8e-3;
    double Kp = 60e6, T = 19.167, kloadx = 3251.0;
    double theta = std::atan(v / (lh + ll));
    double kout = 6 * E * (d * th * th * th / 12) / (lh * (lh * lh + 3 * (lh + ll) * (lh + ll)));
    double kin = 48 * E * (b * d * d * d / 12) / (lin * lin * lin);
    double klb = 1 / (2 / (E * d * th / lh) + 1 / (E * d * tl / ll));
    double cs
        = 1 / std::pow(std::tan(theta), 2) * (1 / Kp + 2 / kin) + 1 / (klb * std::pow(std::sin(theta), 2));
    double Y0(double volts) const { return T * volts / Kp / std::tan(theta); }
};

// A bridge as a transformer n, a series spring k_s and a spring k_g to the frame, and the
// static strokes of docs/flagship-model.md for any such bridge: a source n*T*V/K_p behind
// the compliance c_s = n^2 (1/K_p + 2/k_in) + 1/k_s. Z: against k_g + k_loadz = 2 k_g.
// X: per side the own k_g, then the non-driven bridge (k_g) in series; two sides against
// 2 k_loadx.
// Reading R11 (the paper's input ends) puts k_in on the actuator's elongation, in parallel
// with K_p, instead of 2/k_in in series: source n*T*V/(K_p + k_in), c_s = n^2/(K_p + k_in) + 1/k_s.
struct Bridge {
    double n, ks, kg;
    bool parallelInputEnds = false;
};

double inputEndsParallel(const Closed& c, const Bridge& b)
{
    return b.parallelInputEnds ? c.kin : 0.0;
}

double sourceCompliance(const Closed& c, const Bridge& b)
{
    return b.parallelInputEnds ? b.n * b.n / (c.Kp + c.kin) + 1 / b.ks
                               : b.n * b.n * (1 / c.Kp + 2 / c.kin) + 1 / b.ks;
}

double travelZ(const Closed& c, const Bridge& b, double volts)
{
    const double cs = sourceCompliance(c, b);
    return b.n * c.T * volts / (c.Kp + inputEndsParallel(c, b)) / (1 + cs * 2 * b.kg);
}

double travelX(const Closed& c, const Bridge& b, double volts)
{
    const double cs = sourceCompliance(c, b);
    const double y0 = b.n * c.T * volts / (c.Kp + inputEndsParallel(c, b)) / (1 + cs * b.kg);
    const double side = 1 / (cs / (1 + cs * b.kg) + 1 / b.kg);
    return y0 * 2 * side / (2 * side + 2 * c.kloadx);
}

// The stiffness the actuator's elongation sees from its bridge against the output load kL
// (Z: k_out + k_loadz; X: the own k_out and the non-driven bridge's k_out in series with
// this side's k_loadx), for the motional capacitance T^2/(K_p + k_b).
double bridgeInputStiffness(const Closed& c, const Bridge& b, double kL)
{
    const double throughArms = b.n * b.n / (1 / b.ks + 1 / kL);
    return b.parallelInputEnds ? c.kin + throughArms : 1 / (2 / c.kin + 1 / throughArms);
}

double loadX(const Closed& c)
{
    return c.kout + 1 / (1 / c.kout + 1 / c.kloadx);
}

// Largest value over 0 <= t <= stop of the voltage on the stack when the driver applies the
// non-negative sine 60 - 60 cos(2 pi t) (120 V peak, 1 Hz) through R_e, time constant tau,
// from rest: the first-order low-pass in closed form, sampled finely.
double lowPassedPeak(double tau, double stop)
{
    const double w = 2 * std::numbers::pi, wt = w * tau;
    double best = 0.0;
    for (int i = 0; i <= 200000; ++i) {
        const double t = stop * i / 200000.0, decay = std::exp(-t / tau);
        const double u
            = 60 * (1 - decay) - 60 * (std::cos(w * t) + wt * std::sin(w * t) - decay) / (1 + wt * wt);
        best = std::max(best, u);
    }
    return best;
}

// Goldfarb and Celanovic's Maxwell-slip element, quasi-statically and independent of the
// bond graph: elements of stiffness k_i (V/C) on the charge q, each clamped to +-u_b by its
// slider (a play operator). The stack's charge follows q = C_eff*u_t, and the driver's
// voltage V = u_t + u_h. Returns u_t(t) for the 1 Hz, 0-120 V drive on a grid of steps.
std::vector<double> maxwellSlipStackVoltage(
    double Ceff, const std::vector<double>& k, double ub, double stop, int steps)
{
    std::vector<double> slider(k.size(), 0.0), u(static_cast<std::size_t>(steps) + 1, 0.0);
    auto elementVoltage
        = [&](std::size_t i, double q) { return std::clamp(k[i] * (q - slider[i]), -ub, ub); };
    for (int n = 1; n <= steps; ++n) {
        const double t = stop * n / steps, V = 60 - 60 * std::cos(2 * std::numbers::pi * t);
        double lo = -200, hi = 200; // u + u_h(C_eff u) rises with u: bisection
        for (int it = 0; it < 80; ++it) {
            const double mid = 0.5 * (lo + hi);
            double uh = 0;
            for (std::size_t i = 0; i < k.size(); ++i)
                uh += elementVoltage(i, Ceff * mid);
            (mid + uh > V ? hi : lo) = mid;
        }
        const double q = Ceff * 0.5 * (lo + hi);
        for (std::size_t i = 0; i < k.size(); ++i)
            slider[i] = q - elementVoltage(i, q) / k[i];
        u[static_cast<std::size_t>(n)] = 0.5 * (lo + hi);
    }
    return u;
}

Experiment experimentNamed(const QString& name)
{
    static const Project project = flagship();
    const Experiment* e = project.experiment(name);
    if (!e)
        qFatal("no experiment %s", qPrintable(name));
    return *e;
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
        return Matrix3d(
            transport * rotation * segment(axis.norm(), t) * rotation.transpose() * transport.transpose());
    };
    const Matrix3d arm = movedTo(p0, p1, c.th) + movedTo(p1, p2, c.tl) + movedTo(p2, p3, c.th);
    const Matrix2d guided
        = arm.topLeftCorner<2, 2>() - arm.topRightCorner<2, 1>() * arm.bottomLeftCorner<1, 2>() / arm(2, 2);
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
        auto component = io::loadProjectFile(
            test::sourcePath(QStringLiteral("resources/library/bridge-amplifier.bgproj")));
        QVERIFY2(component.ok(), qPrintable(component.errorText()));
        auto table = params::ParameterTable::build(component->parameters);
        QVERIFY2(table.ok(), qPrintable(table.errorText()));
        auto value = [&](const char* name) { return table->value(table->indexOf(QLatin1String(name))); };
        QVERIFY2(test::closeRelative(value("amplification_cm"), expected.n, 1e-10),
            qPrintable(QString::number(expected.n)));
        QVERIFY2(test::closeRelative(value("k_arms_cm"), expected.ks, 1e-10),
            qPrintable(QString::number(expected.ks)));
        QVERIFY2(test::closeRelative(value("k_out_cm"), expected.kg, 1e-10),
            qPrintable(QString::number(expected.kg)));
        // The rigid-link reading, for scale: cot(theta), k_lb sin^2(theta), eq. 15.
        const Bridge rigid { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout };
        QVERIFY(std::abs(expected.n / rigid.n - 1) < 0.02);
        QVERIFY(std::abs(expected.kg / rigid.kg - 1) < 0.01);

        // The variants' strokes against the closed forms with either bridge.
        QVERIFY(test::closeRelative(metric(QStringLiteral("readings-z"), QStringLiteral("as-built.stroke")),
            travelZ(c, rigid, 120), 1e-4));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("readings-z"), QStringLiteral("compliance-matrix.stroke")),
            travelZ(c, expected, 120), 1e-4));
        // readings-x without its C_p variant (600k solver steps; R2 is pinned by travel-x-cp-parallel).
        Experiment readingsX = *flagship().experiment(QStringLiteral("readings-x"));
        QJsonArray variants = readingsX.analysis.value(QStringLiteral("variants")).toArray();
        for (qsizetype i = variants.size() - 1; i >= 0; --i)
            if (variants[i].toObject().value(QStringLiteral("name")).toString()
                == QLatin1String("cp-parallel"))
                variants.removeAt(i);
        QCOMPARE(variants.size(), 3);
        readingsX.analysis.insert(QStringLiteral("variants"), variants);
        auto x
            = runExperiment(flagship(), readingsX, {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(x.ok(), qPrintable(x.errorText()));
        QVERIFY(test::closeRelative(test::metricValue(*x, QStringLiteral("compliance-matrix.stroke")),
            travelX(c, expected, 120), 1e-3));
        QVERIFY(test::closeRelative(test::metricValue(*x, QStringLiteral("as-built.stroke")),
            metric(QStringLiteral("travel-x"), QStringLiteral("stroke")), 1e-12));
    }

    void pinnedDynamics()
    {
        // Pinned from docs/validation.md (linear analysis, exact Jacobian): 0.5 % is far
        // above the analysis' own accuracy and far below any modelling change.
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("frequency-x"), QStringLiteral("natural_frequency")), 60.716, 5e-3));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("frequency-z"), QStringLiteral("natural_frequency")), 240.83, 5e-3));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("frequency-rx"), QStringLiteral("natural_frequency")), 153.96, 5e-3));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("travel-rx"), QStringLiteral("stroke")), 1.9723e-3, 5e-3));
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
        auto p
            = io::loadProjectFile(test::sourcePath(QStringLiteral("tests/data/bridge-tf-as-printed.bgproj")));
        QVERIFY2(p.ok(), qPrintable(p.errorText()));
        auto model = CompiledModel::build(p.value());
        QVERIFY2(model.ok(), qPrintable(model.errorText()));
        QStringList problems;
        for (const auto& d : model->dimensions.problems)
            problems << d.toString();
        const QString text = problems.join(QLatin1Char('\n'));
        QVERIFY2(
            text.contains(QStringLiteral("element 'to_output': parameter n: expected 1")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("element 'to_arm_force': parameter n: expected N*m/N = m")),
            qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("element 'to_torque': parameter n")), qPrintable(text));
    }

    void paperReadingOfTheInputEnds()
    {
        // R11 alone (C_p = c, the drive through R_e): static strokes against the closed forms.
        const Closed c;
        const Bridge paper { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout, true };
        const double z = travelZ(c, paper, 120), x = travelX(c, paper, 120);
        QVERIFY2(
            test::closeRelative(metric(QStringLiteral("travel-z"), QStringLiteral("stroke"),
                                    { { QStringLiteral("bridge_Z.paper_input_ends"), QStringLiteral("1") } }),
                z, 1e-4),
            qPrintable(QString::number(z)));
        QVERIFY2(test::closeRelative(
                     metric(QStringLiteral("travel-x"), QStringLiteral("stroke"),
                         { { QStringLiteral("bridge_I.paper_input_ends"), QStringLiteral("1") },
                             { QStringLiteral("bridge_II.paper_input_ends"), QStringLiteral("1") } }),
                     x, 1e-3),
            qPrintable(QString::number(x)));
        QVERIFY(std::abs(z / 166.7e-6 - 1) < 1e-3); // docs/validation.md
    }

    void paperReadingExperiments()
    {
        // The paper's reading of every open point: R11, C_p = n*c = 900 uF through R_e. At
        // 1 Hz the mechanics is quasi-static, so the stroke is the static stroke per volt
        // times the peak of the low-passed drive, tau = R_e*(C_p + T^2/(K_p + k_b)).
        const Closed c;
        const Bridge paper { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout, true };
        const double Cp = 360 * 2.5e-6, Re = 280;
        const double tauZ = Re * (Cp + c.T * c.T / (c.Kp + bridgeInputStiffness(c, paper, 2 * c.kout)));
        const double z = travelZ(c, paper, 1) * lowPassedPeak(tauZ, 2);
        QVERIFY2(
            test::closeRelative(metric(QStringLiteral("travel-z-paper"), QStringLiteral("stroke")), z, 1e-4),
            qPrintable(QString::number(z)));
        const double tauX = Re * (Cp + c.T * c.T / (c.Kp + bridgeInputStiffness(c, paper, loadX(c))));
        const double x = travelX(c, paper, 1) * lowPassedPeak(tauX, 2);
        QVERIFY2(
            test::closeRelative(metric(QStringLiteral("travel-x-paper"), QStringLiteral("stroke")), x, 5e-4),
            qPrintable(QString::number(x)));
        // The overlays carry the same runs.
        QVERIFY(test::closeRelative(metric(QStringLiteral("readings-z"), QStringLiteral("paper.stroke")),
            metric(QStringLiteral("travel-z-paper"), QStringLiteral("stroke")), 1e-12));

        // Pinned from docs/validation.md (0.5 %, as pinnedDynamics; the overshoot to 0.3 points).
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("travel-rx-paper"), QStringLiteral("stroke")), 0.8274e-3, 5e-3));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("frequency-x-paper"), QStringLiteral("natural_frequency")), 61.652, 5e-3));
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("frequency-z-paper"), QStringLiteral("natural_frequency")), 290.11, 5e-3));
        const double overshoot = metric(QStringLiteral("step-x-paper"), QStringLiteral("overshoot"));
        QVERIFY2(std::abs(overshoot - 0.405) < 0.3, qPrintable(QString::number(overshoot)));
        // load-z-paper: its child with the study's parameters at 0 g (a loaded run rings the
        // 24 kHz input-end mode for 500k steps). The 500 g point of docs/validation.md is this
        // one lowered by the static sag m*g/4 over the bridge's output stiffness 2 k_out + 1/c_s.
        Experiment load = experimentNamed(QStringLiteral("load-z-point"));
        const Experiment sweep = experimentNamed(QStringLiteral("load-z-paper"));
        for (auto it = sweep.parameters.begin(); it != sweep.parameters.end(); ++it)
            load.parameters.insert(it.key(), it.value());
        auto unloaded
            = runExperiment(flagship(), load, {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(unloaded.ok(), qPrintable(unloaded.errorText()));
        const double up0 = test::metricValue(*unloaded, QStringLiteral("stroke_up"));
        QVERIFY(test::closeRelative(up0, 148.39e-6, 5e-3));
        const double sag = 0.5 * 9.80665 / 4 / (2 * c.kout + 1 / sourceCompliance(c, paper));
        QVERIFY2(test::closeRelative(up0 - sag, 142.44e-6, 5e-4), qPrintable(QString::number(up0 - sag)));
    }

    void maxwellSlipHysteresis()
    {
        // travel-x-loop with the hysteresis on both PZTs, to t = 1 s, its loop_stroke (from
        // t = 0.5 s here) the branch from the drive's peak down to 0 V, against the
        // quasi-static play operators above. The element values follow the component's stated construction:
        // U_h from a 12.5 % loop width, breakaway charges q_h*i/4, q_h half a free swing's charge.
        const Closed c;
        const Bridge rigid { 1 / std::tan(c.theta), c.klb * std::pow(std::sin(c.theta), 2), c.kout };
        const double Cp = 2.5e-6, h = 0.125, Uh = h / (2 * (1 + h)) * 120, qh = (Cp + c.T * c.T / c.Kp) * 60;
        std::vector<double> k;
        for (int i = 1; i <= 4; ++i)
            k.push_back(Uh / 4 / (i * qh / 4));
        const double Ceff = Cp + c.T * c.T / (c.Kp + bridgeInputStiffness(c, rigid, loadX(c)));
        const int steps = 10000;
        const auto u = maxwellSlipStackVoltage(Ceff, k, Uh / 4, 1.0, steps);
        const double expectedRatio = (*std::max_element(u.begin() + steps / 2, u.end())
                                         - *std::min_element(u.begin() + steps / 2, u.end()))
            / 120;

        Experiment loop = experimentNamed(QStringLiteral("travel-x-loop"));
        loop.stop = 1.0;
        loop.metrics.back().from = 0.5;
        // Looser than the project's 1e-8: the sliders' switching keeps the 24 kHz input-end
        // mode ringing, which costs 600k steps at 1e-8; the check below is to 1e-3.
        loop.solver.relTol = 1e-6;
        loop.solver.absTol = 1e-10;
        auto linear
            = runExperiment(flagship(), loop, {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        auto slip = runExperiment(flagship(), loop,
            { { QStringLiteral("pzt_I.hysteresis"), QStringLiteral("1") },
                { QStringLiteral("pzt_II.hysteresis"), QStringLiteral("1") } },
            nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(linear.ok() && slip.ok(), qPrintable(linear.errorText() + slip.errorText()));
        const double ratio = test::metricValue(*slip, QStringLiteral("loop_stroke"))
            / test::metricValue(*linear, QStringLiteral("loop_stroke"));
        QVERIFY2(std::abs(ratio - expectedRatio) < 1e-3,
            qPrintable(QStringLiteral("%1 vs %2").arg(ratio).arg(expectedRatio)));
        QVERIFY(ratio < 0.95); // it does something: the loop is narrower than the linear stroke
        // Off by default: the linear loop is travel-x's stroke.
        QVERIFY(test::closeRelative(test::metricValue(*linear, QStringLiteral("stroke")),
            metric(QStringLiteral("travel-x"), QStringLiteral("stroke")), 1e-3));
    }

    void dampingFromMeasuredOvershoot()
    {
        // Eq. 17 with Mp = 0.7839 exactly, and eq. 18's b_c with k_e, m_e.
        const double lnMp = std::log(0.7839);
        const double xi = -lnMp / std::sqrt(std::numbers::pi * std::numbers::pi + lnMp * lnMp);
        QVERIFY(std::abs(xi - 0.0773) < 5e-5);
        QVERIFY(test::closeRelative(
            metric(QStringLiteral("identify-damping"), QStringLiteral("damping_ratio")), xi, 1e-12));
        const Closed c;
        const double ke = c.kout / 4 + 2 * c.kloadx, me = 4 * 0.013 + 2 * 0.021 + 0.140;
        QVERIFY(
            test::closeRelative(metric(QStringLiteral("identify-damping"), QStringLiteral("damping_ratio_b")),
                2 * xi * std::sqrt(ke * me), 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestPiezoPlatform)
#include "test_piezo_platform.moc"
