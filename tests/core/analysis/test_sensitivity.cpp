// sensitivity: for the static deflection x = F/k (the transient after 0.2 s is exp(-20)
// of it) the normalised sensitivities are +1 (F), -1 (k) and 0 (b); for the 10-90 % rise
// time (b/k) ln 9 they are +1 (b), -1 (k) and 0 (F). Central differences with h = 1e-4
// have truncation error h^2 for these power laws; the rest is the solver's error divided by h.
//
// The exact (CVODES) path against closed forms: the first-order spring b x' = F - k x with
// x(0) = x0 has x(T) = F/k + (x0 - F/k) e^{-kT/b}, differentiated by hand below, through the
// derived compliance spring.C = 1/k and the derived initial state spring.q0 = x0. The
// second-order mass-spring-damper with the derived damping b = 2 zeta sqrt(k m) overshoots
// by Mp = exp(-pi zeta / sqrt(1 - zeta^2)), a function of zeta alone, so S_zeta(overshoot)
// = -pi zeta / (1 - zeta^2)^(3/2) and S_k = S_m = S_F0 = 0.
#include "core/analysis/sensitivity.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/project_support.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QTest>

#include <numbers>

using namespace paynter;

namespace {

const QString kExperiments = QStringLiteral(R"(
    { "name": "response", "kind": "transient", "stop": 0.2, "outputInterval": 2e-5,
      "solver": { "method": "bdf", "relTol": 1e-11, "absTol": 1e-15 },
      "metrics": [ { "name": "deflection", "kind": "final", "output": "displacement" },
                   { "name": "rise", "kind": "rise_time", "output": "displacement" } ] },
    { "name": "tornado", "kind": "sensitivity", "analysis": { "experiment": "response", "rankBy": "rise" } },
    { "name": "tornado_fd", "kind": "sensitivity", "analysis": { "experiment": "response", "rankBy": "rise", "method": "finite-difference" } },
    { "name": "listed", "kind": "sensitivity", "analysis": { "experiment": "static", "parameters": ["k"], "threads": 1 } },
    { "name": "zero", "kind": "sensitivity", "analysis": { "experiment": "static", "parameters": ["spring.q0"] } },
    { "name": "nometric", "kind": "sensitivity", "analysis": { "experiment": "static", "metrics": ["rise"] } },
    { "name": "badmethod", "kind": "sensitivity", "analysis": { "experiment": "static", "method": "adjoint", "check": "yes" } },
    { "name": "rk4", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "solver": { "method": "rk4", "rk4Substeps": 100 },
      "metrics": [ { "name": "deflection", "kind": "final", "output": "displacement" } ] },
    { "name": "on_rk4", "kind": "sensitivity", "analysis": { "experiment": "rk4" } },
    { "name": "on_rk4_strict", "kind": "sensitivity", "analysis": { "experiment": "rk4", "method": "cvodes" } })");

double s(const ExperimentResult& r, const QString& metric, const QString& parameter)
{
    const QString key = QStringLiteral("S.%1.%2").arg(metric, parameter);
    if (!r.metrics.contains(key))
        qFatal("no %s", qPrintable(key));
    return *r.metrics.value(key);
}

double metric(const ExperimentResult& r, const QString& name)
{
    return r.metrics.value(name).value_or(std::nan(""));
}

QString methodOf(const ExperimentResult& r, const QString& metricName)
{
    return r.details.value(QStringLiteral("methods")).toObject().value(metricName).toString();
}

// The text column method_<metric>: the method of the row of `parameter`.
QString methodCell(const ExperimentResult& r, const QString& metricName, const QString& parameter)
{
    for (const auto& [header, cells] : r.textColumns)
        if (header == QStringLiteral("method_") + metricName)
            return cells.value(r.labels.indexOf(parameter));
    return {};
}

// b x' = F - k x, x(0) = x0 = 0.3 m above F/k = 0.1 m; C = 1/k and q0 = x0 are derived.
Project firstOrderProject(const QString& experiments)
{
    const QString json = QStringLiteral(R"json({
  "formatVersion": 1, "name": "first order",
  "parameters": [
    { "name": "F", "expression": "10", "unit": "N" },
    { "name": "k", "expression": "100", "unit": "N/m" },
    { "name": "b", "expression": "1", "unit": "N*s/m" },
    { "name": "x0", "expression": "300", "unit": "mm" }
  ],
  "elements": [
    { "id": 1, "type": "Se", "name": "force", "parameters": { "effort": "F" } },
    { "id": 2, "type": "1", "name": "node" },
    { "id": 3, "type": "C", "name": "spring", "parameters": { "C": "1/k", "q0": "x0" } },
    { "id": 4, "type": "R", "name": "damper", "parameters": { "R": "b" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
    { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } }
  ],
  "outputs": [ { "name": "x", "quantity": "spring.state", "unit": "mm" } ],
  "experiments": [ %1 ]
})json");
    auto project = io::readProject(json.arg(experiments).toUtf8(), QStringLiteral("first-order.bgproj"));
    if (!project)
        qFatal("first-order project: %s", qPrintable(project.errorText()));
    return project.value();
}

// The mass-spring-damper of study_projects.h with b = 2 zeta sqrt(k m), zeta = 0.1.
Project dampedProject(const QString& experiments)
{
    const QString json = QStringLiteral(R"json({
  "formatVersion": 1, "name": "mass-spring-damper by zeta",
  "parameters": [
    { "name": "m", "expression": "1", "unit": "kg" },
    { "name": "k", "expression": "100", "unit": "N/m" },
    { "name": "zeta", "expression": "0.1" },
    { "name": "b", "expression": "2*zeta*sqrt(k*m)", "unit": "N*s/m" },
    { "name": "F0", "expression": "10", "unit": "N" }
  ],
  "elements": [
    { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0", "time": "0" } },
    { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
    { "id": 3, "type": "1", "name": "v_mass" },
    { "id": 4, "type": "I", "name": "mass", "parameters": { "I": "m" } },
    { "id": 5, "type": "C", "name": "spring", "parameters": { "C": "1/k" } },
    { "id": 6, "type": "R", "name": "damper", "parameters": { "R": "b" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4 } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5 } },
    { "id": 4, "from": { "element": 3 }, "to": { "element": 6 } }
  ],
  "outputs": [ { "name": "x", "quantity": "spring.state", "unit": "mm" } ],
  "experiments": [ %1 ]
})json");
    auto project = io::readProject(json.arg(experiments).toUtf8(), QStringLiteral("zeta.bgproj"));
    if (!project)
        qFatal("zeta project: %s", qPrintable(project.errorText()));
    return project.value();
}

} // namespace

class TestSensitivity : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void powerLawsGiveTheirExponents_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::addColumn<QString>("method");
        QTest::newRow("auto (cvodes)") << QStringLiteral("tornado") << QStringLiteral("cvodes");
        QTest::newRow("finite differences")
            << QStringLiteral("tornado_fd") << QStringLiteral("finite-difference");
    }

    void powerLawsGiveTheirExponents()
    {
        QFETCH(QString, experiment);
        QFETCH(QString, method);
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(experiment));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const QString deflection = QStringLiteral("deflection"), rise = QStringLiteral("rise");
        QVERIFY2(std::abs(s(*r, deflection, QStringLiteral("F")) - 1.0) < 1e-5,
            qPrintable(QString::number(s(*r, deflection, QStringLiteral("F")), 'g', 12)));
        QVERIFY2(std::abs(s(*r, deflection, QStringLiteral("k")) + 1.0) < 1e-5,
            qPrintable(QString::number(s(*r, deflection, QStringLiteral("k")), 'g', 12)));
        QVERIFY(std::abs(s(*r, deflection, QStringLiteral("b"))) < 1e-4);
        // The rise time is read off samples dt = 20 us apart by linear interpolation; the
        // interpolated crossing's derivative is off by up to about dt / tau = 2e-3.
        QVERIFY2(std::abs(s(*r, rise, QStringLiteral("b")) - 1.0) < 2e-3,
            qPrintable(QString::number(s(*r, rise, QStringLiteral("b")), 'g', 12)));
        QVERIFY2(std::abs(s(*r, rise, QStringLiteral("k")) + 1.0) < 2e-3,
            qPrintable(QString::number(s(*r, rise, QStringLiteral("k")), 'g', 12)));
        QVERIFY(std::abs(s(*r, rise, QStringLiteral("F"))) < 2e-3);
        QCOMPARE(methodOf(*r, deflection), method);
        QCOMPARE(methodOf(*r, rise), method);
        QCOMPARE(r->details.value(QStringLiteral("method")).toString(), method);
        // The default set: the table's independent, non-zero entries (F, k, b); formulas
        // such as spring.C = 1/k and the zero initial state are left out.
        QCOMPARE(r->labels.size(), 3);
        QCOMPARE(r->labels.back(), QStringLiteral("F")); // ranked by the rise time
        QVERIFY(r->labels.contains(QStringLiteral("b")) && r->labels.contains(QStringLiteral("k")));
        QVERIFY(r->details.value(QStringLiteral("skipped")).toArray().contains(QStringLiteral("spring.q0")));
        const QJsonArray byDeflection
            = r->details.value(QStringLiteral("rankings")).toObject().value(deflection).toArray();
        QCOMPARE(byDeflection.last().toObject().value(QStringLiteral("parameter")).toString(),
            QStringLiteral("b"));
        const QByteArray csv = io::resultCsv(r.value());
        QVERIFY2(csv.startsWith("parameter,rank [SI],nominal [SI],S_deflection [SI],S_rise "
                                "[SI],method_deflection,method_rise\n"),
            csv.constData());
        QVERIFY(csv.trimmed().endsWith(QByteArray("F,3,10,")
            + QByteArray::number(s(*r, deflection, QStringLiteral("F")), 'g', 15) + ','
            + QByteArray::number(s(*r, rise, QStringLiteral("F")), 'g', 15) + ',' + method.toUtf8() + ','
            + method.toUtf8()));
    }

    void exactMatchesTheFirstOrderClosedForm()
    {
        // T = tau = b/k = 10 ms, so both terms of x(T) matter.
        const Project p = firstOrderProject(QStringLiteral(R"(
            { "name": "decay", "kind": "transient", "stop": 0.01, "outputInterval": 1e-4,
              "solver": { "method": "bdf", "relTol": 1e-11, "absTol": 1e-15 },
              "metrics": [ { "name": "final", "kind": "final", "output": "x" },
                           { "name": "max", "kind": "max", "output": "x" },
                           { "name": "rms", "kind": "rms", "output": "x" } ] },
            { "name": "exact", "kind": "sensitivity", "analysis": { "experiment": "decay", "method": "cvodes", "check": true } })"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("exact")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const double F = 10, k = 100, b = 1, x0 = 0.3, T = 0.01;
        const double e = std::exp(-k * T / b);
        const double x = F / k + (x0 - F / k) * e;
        const double dF = (1 - e) / k;
        const double dk = -F / (k * k) + F / (k * k) * e - (x0 - F / k) * (T / b) * e;
        const double db = (x0 - F / k) * e * k * T / (b * b);
        const double dx0 = e;
        const QString final = QStringLiteral("final");
        // The solver's relative error is about relTol = 1e-11; the tolerance leaves room for
        // its growth over the run.
        QVERIFY2(test::closeRelative(s(*r, final, QStringLiteral("F")), dF * F / x, 1e-7),
            qPrintable(QString::number(s(*r, final, QStringLiteral("F")), 'g', 12)));
        QVERIFY2(test::closeRelative(s(*r, final, QStringLiteral("k")), dk * k / x, 1e-7),
            qPrintable(QString::number(s(*r, final, QStringLiteral("k")), 'g', 12)));
        QVERIFY2(test::closeRelative(s(*r, final, QStringLiteral("b")), db * b / x, 1e-7),
            qPrintable(QString::number(s(*r, final, QStringLiteral("b")), 'g', 12)));
        QVERIFY2(test::closeRelative(s(*r, final, QStringLiteral("x0")), dx0 * x0 / x, 1e-7),
            qPrintable(QString::number(s(*r, final, QStringLiteral("x0")), 'g', 12)));
        // The maximum is the initial sample x0: S = 1 for x0 and exactly 0 for the rest.
        QVERIFY(std::abs(s(*r, QStringLiteral("max"), QStringLiteral("x0")) - 1.0) < 1e-12);
        QCOMPARE(s(*r, QStringLiteral("max"), QStringLiteral("k")), 0.0);
        for (const QString& m : { final, QStringLiteral("max"), QStringLiteral("rms") })
            QCOMPARE(methodOf(*r, m), QStringLiteral("cvodes"));
        QCOMPARE(methodCell(*r, QStringLiteral("rms"), QStringLiteral("x0")), QStringLiteral("cvodes"));
        // CVODES against central differences (h = 1e-4): h^2 truncation, relTol / h noise.
        const double diff = metric(*r, QStringLiteral("check.max_rel_diff"));
        QVERIFY2(diff < 1e-6, qPrintable(QString::number(diff, 'g', 6)));
        QVERIFY(r->details.value(QStringLiteral("check")).toObject().contains(QStringLiteral("rms")));
        const QByteArray csv = io::resultCsv(r.value());
        QVERIFY2(csv.startsWith("parameter,rank [SI],nominal [SI],S_final [SI],S_max [SI],S_rms "
                                "[SI],fd_final [SI],fd_max [SI],"
                                "fd_rms [SI],method_final,method_max,method_rms\n"),
            csv.constData());
    }

    void derivedDampingGivesTheOvershootOfZetaAlone()
    {
        const Project p = dampedProject(QStringLiteral(R"(
            { "name": "step", "kind": "transient", "stop": 12, "outputInterval": 1e-3,
              "solver": { "method": "adams", "relTol": 1e-10, "absTol": 1e-13 },
              "metrics": [ { "name": "overshoot", "kind": "overshoot", "output": "x" },
                           { "name": "final", "kind": "final", "output": "x" },
                           { "name": "settling", "kind": "settling_time", "output": "x" } ] },
            { "name": "tornado", "kind": "sensitivity", "analysis": { "experiment": "step", "check": true } })"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("tornado")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const double zeta = 0.1;
        const double expected = -std::numbers::pi * zeta / std::pow(1 - zeta * zeta, 1.5);
        const QString overshoot = QStringLiteral("overshoot");
        // The overshoot is read at the largest sample, up to dt/2 = 0.5 ms from the true peak,
        // where d(x)/d(zeta) differs from its value at the peak by about omega dt / 2 = 5e-3
        // relative; the other parameters' 0 is exact up to that and the solver's error.
        QVERIFY2(std::abs(s(*r, overshoot, QStringLiteral("zeta")) - expected) < 5e-3 * std::abs(expected),
            qPrintable(QString::number(s(*r, overshoot, QStringLiteral("zeta")), 'g', 12)));
        for (const QString& name : { QStringLiteral("k"), QStringLiteral("m"), QStringLiteral("F0") })
            QVERIFY2(std::abs(s(*r, overshoot, name)) < 5e-3,
                qPrintable(name + QStringLiteral(": ") + QString::number(s(*r, overshoot, name), 'g', 12)));
        // final = F0/k after 12 s (the transient is e^-12 of the step).
        QVERIFY(std::abs(s(*r, QStringLiteral("final"), QStringLiteral("k")) + 1.0) < 1e-3);
        QVERIFY(std::abs(s(*r, QStringLiteral("final"), QStringLiteral("F0")) - 1.0) < 1e-6);
        QCOMPARE(methodOf(*r, overshoot), QStringLiteral("cvodes"));
        QCOMPARE(methodOf(*r, QStringLiteral("settling")), QStringLiteral("finite-difference"));
        QCOMPARE(methodCell(*r, QStringLiteral("settling"), QStringLiteral("k")),
            QStringLiteral("finite-difference"));
        QCOMPARE(r->details.value(QStringLiteral("method")).toString(), QStringLiteral("mixed"));
        bool settlingFallback = false;
        for (const QJsonValue& f : r->details.value(QStringLiteral("fallbacks")).toArray())
            settlingFallback = settlingFallback
                || f.toObject().value(QStringLiteral("metric")).toString() == QLatin1String("settling");
        QVERIFY(settlingFallback);
        // Both methods differentiate the same sampled metric: they agree far below the
        // sampling error above.
        const double diff = metric(*r, QStringLiteral("check.max_rel_diff"));
        QVERIFY2(diff < 1e-4, qPrintable(QString::number(diff, 'g', 6)));
    }

    void switchingTimeParameterFallsBack()
    {
        // The step time is a parameter: moving it moves the jump, which the sensitivity
        // equations do not see, so 'auto' takes finite differences for it and 'cvodes' refuses.
        const Project p = dampedProject(QStringLiteral(R"(
            { "name": "late", "kind": "transient", "stop": 3, "outputInterval": 1e-3, "parameters": { "force.time": "t0" },
              "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-13 },
              "metrics": [ { "name": "x_end", "kind": "final", "output": "x" } ] },
            { "name": "auto", "kind": "sensitivity", "analysis": { "experiment": "late" } },
            { "name": "strict", "kind": "sensitivity", "analysis": { "experiment": "late", "method": "cvodes" } })"));
        Project withT0 = p;
        withT0.parameters.push_back({ QStringLiteral("t0"), QStringLiteral("0.5"), QStringLiteral("s"), {} });
        auto r = runExperiment(withT0, *withT0.experiment(QStringLiteral("auto")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(methodCell(*r, QStringLiteral("x_end"), QStringLiteral("t0")),
            QStringLiteral("finite-difference"));
        QCOMPARE(methodCell(*r, QStringLiteral("x_end"), QStringLiteral("k")), QStringLiteral("cvodes"));
        QCOMPARE(methodOf(*r, QStringLiteral("x_end")), QStringLiteral("mixed"));
        auto strict = runExperiment(withT0, *withT0.experiment(QStringLiteral("strict")));
        QVERIFY(!strict.ok());
        QCOMPARE(
            strict.errors().items().front().location, QStringLiteral("experiment 'strict': analysis.method"));
        QVERIFY2(strict.errorText().contains(QStringLiteral("switching condition of element 'force'")),
            qPrintable(strict.errorText()));
    }

    void rk4ChildFallsBackOrIsRefused()
    {
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("on_rk4")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(methodOf(*r, QStringLiteral("deflection")), QStringLiteral("finite-difference"));
        QVERIFY(std::abs(s(*r, QStringLiteral("deflection"), QStringLiteral("k")) + 1.0) < 1e-5);
        QVERIFY(r->details.value(QStringLiteral("fallbacks"))
                    .toArray()
                    .first()
                    .toObject()
                    .value(QStringLiteral("reason"))
                    .toString()
                    .contains(QStringLiteral("rk4")));
        auto strict = runExperiment(p, *p.experiment(QStringLiteral("on_rk4_strict")));
        QVERIFY(!strict.ok());
        QCOMPARE(strict.errors().items().front().location,
            QStringLiteral("experiment 'on_rk4_strict': analysis.method"));
    }

    // A metric that is 0 at the nominal point (no force, no deflection) has no relative
    // sensitivity: a warning of the study, which names it as data.
    void undefinedSensitivityIsAWarningOfTheStudy()
    {
        const Project p = test::springProject(QStringLiteral(R"({ "name": "unloaded", "kind": "sensitivity",
      "parameters": { "F": "0" }, "analysis": { "experiment": "static", "parameters": ["k"] } })"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("unloaded")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const Diagnostic* undefined = nullptr;
        for (const Diagnostic& d : r->notes)
            if (d.message.contains(QStringLiteral("the sensitivity of 'deflection' to 'k' is not defined")))
                undefined = &d;
        QVERIFY2(undefined, qPrintable(r->notes.toString()));
        QCOMPARE(undefined->severity, Severity::Warning);
        QCOMPARE(undefined->subject, Subject::experiment(QStringLiteral("unloaded")));
    }

    void listedParametersAndErrors()
    {
        const Project p = test::springProject(kExperiments);
        auto listed = runExperiment(p, *p.experiment(QStringLiteral("listed")));
        QVERIFY2(listed.ok(), qPrintable(listed.errorText()));
        QCOMPARE(listed->labels, QStringList { QStringLiteral("k") });
        QVERIFY(std::abs(s(*listed, QStringLiteral("deflection"), QStringLiteral("k")) + 1.0) < 1e-5);
        auto zero = runExperiment(p, *p.experiment(QStringLiteral("zero")));
        QVERIFY(!zero.ok());
        QCOMPARE(zero.errors().items().front().location,
            QStringLiteral("experiment 'zero': analysis.parameters[0]"));
        QVERIFY(zero.errorText().contains(QStringLiteral("not defined")));
        auto nometric = runExperiment(p, *p.experiment(QStringLiteral("nometric")));
        QVERIFY(!nometric.ok());
        QCOMPARE(nometric.errors().items().front().location,
            QStringLiteral("experiment 'nometric': analysis.metrics[0]"));
        auto bad = runExperiment(p, *p.experiment(QStringLiteral("badmethod")));
        QVERIFY(!bad.ok());
        QVERIFY2(bad.errorText().contains(QStringLiteral("experiment 'badmethod': analysis.method")),
            qPrintable(bad.errorText()));
        QVERIFY2(bad.errorText().contains(QStringLiteral("experiment 'badmethod': analysis.check")),
            qPrintable(bad.errorText()));
    }

    void flagshipCvodesAgreesWithFiniteDifferences()
    {
        // The flagship's 50 V step (X axis), cut to 0.25 s to keep the Debug suite short,
        // with parameters that reach the model through formulas: E and t_h through
        // k_out = 6 E I_h / (...) and I_h = d t_h^3 / 12, Mp through xi and b_c.
        Project p = test::loadExample(QStringLiteral("projects/piezo-platform.bgproj"));
        Experiment step = *p.experiment(QStringLiteral("step-x"));
        step.name = QStringLiteral("step-x-short");
        step.stop = 0.25;
        p.experiments.push_back(step);
        Experiment tornado;
        tornado.name = QStringLiteral("tornado");
        tornado.kind = QStringLiteral("sensitivity");
        tornado.analysis = QJsonObject { { QStringLiteral("experiment"), step.name },
            { QStringLiteral("parameters"),
                QJsonArray { QStringLiteral("E"), QStringLiteral("t_h"), QStringLiteral("Mp"),
                    QStringLiteral("k_amp") } },
            { QStringLiteral("metrics"),
                QJsonArray { QStringLiteral("overshoot"), QStringLiteral("final") } },
            { QStringLiteral("check"), true } };
        p.experiments.push_back(tornado);
        auto r = runExperiment(
            p, p.experiments.back(), {}, nullptr, test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->details.value(QStringLiteral("method")).toString(), QStringLiteral("cvodes"));
        // relTol 1e-8 enters the differences divided by h = 1e-4, so up to about 1e-4 of the
        // largest S; measured: 2e-8 on the full 1 s step.
        const double diff = metric(*r, QStringLiteral("check.max_rel_diff"));
        qInfo("flagship step-x: CVODES vs finite differences, max relative difference %g", diff);
        QVERIFY2(diff < 1e-4, qPrintable(QString::number(diff, 'g', 6)));
        // The command is divided by k_amp (u_in = V/k_amp) and the PZT multiplies by it again,
        // so the deflection does not depend on it; nor does the damping (Mp) set the statics.
        QVERIFY(std::abs(s(*r, QStringLiteral("final"), QStringLiteral("k_amp"))) < 1e-9);
        QVERIFY(std::abs(s(*r, QStringLiteral("overshoot"), QStringLiteral("k_amp"))) < 1e-9);
        QVERIFY(std::abs(s(*r, QStringLiteral("final"), QStringLiteral("t_h"))) > 0.1);
    }
};

QTEST_GUILESS_MAIN(TestSensitivity)
#include "test_sensitivity.moc"
