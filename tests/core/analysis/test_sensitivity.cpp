// sensitivity: for the static deflection x = F/k (the transient after 0.2 s is exp(-20)
// of it) the normalised sensitivities are +1 (F), -1 (k) and 0 (b); for the 10-90 % rise time (b/k) ln 9 they are +1 (b), -1 (k)
// and 0 (F). Central differences with h = 1e-4 have truncation error h^2 for these power
// laws; the rest is the solver's error divided by h.
#include "core/analysis/sensitivity.h"
#include "core/io/result_files.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QTest>

using namespace paynter;

namespace {

const QString kExperiments = QStringLiteral(R"(
    { "name": "response", "kind": "transient", "stop": 0.2, "outputInterval": 2e-5,
      "solver": { "method": "bdf", "relTol": 1e-11, "absTol": 1e-15 },
      "metrics": [ { "name": "deflection", "kind": "final", "output": "displacement" },
                   { "name": "rise", "kind": "rise_time", "output": "displacement" } ] },
    { "name": "tornado", "kind": "sensitivity", "analysis": { "experiment": "response", "rankBy": "rise" } },
    { "name": "listed", "kind": "sensitivity", "analysis": { "experiment": "static", "parameters": ["k"], "threads": 1 } },
    { "name": "zero", "kind": "sensitivity", "analysis": { "experiment": "static", "parameters": ["spring.q0"] } },
    { "name": "nometric", "kind": "sensitivity", "analysis": { "experiment": "static", "metrics": ["rise"] } })");

double s(const ExperimentResult& r, const QString& metric, const QString& parameter)
{
    const QString key = QStringLiteral("S.%1.%2").arg(metric, parameter);
    if (!r.metrics.contains(key))
        qFatal("no %s", qPrintable(key));
    return r.metrics.value(key).toObject().value(QStringLiteral("value")).toDouble();
}

} // namespace

class TestSensitivity : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void powerLawsGiveTheirExponents()
    {
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("tornado")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        const QString deflection = QStringLiteral("deflection"), rise = QStringLiteral("rise");
        QVERIFY2(std::abs(s(*r, deflection, QStringLiteral("F")) - 1.0) < 1e-5, qPrintable(QString::number(s(*r, deflection, QStringLiteral("F")), 'g', 12)));
        QVERIFY2(std::abs(s(*r, deflection, QStringLiteral("k")) + 1.0) < 1e-5, qPrintable(QString::number(s(*r, deflection, QStringLiteral("k")), 'g', 12)));
        QVERIFY(std::abs(s(*r, deflection, QStringLiteral("b"))) < 1e-4);
        // The rise time is read off samples dt = 20 us apart by linear interpolation; the
        // interpolated crossing's derivative is off by up to about dt / tau = 2e-3.
        QVERIFY2(std::abs(s(*r, rise, QStringLiteral("b")) - 1.0) < 2e-3, qPrintable(QString::number(s(*r, rise, QStringLiteral("b")), 'g', 12)));
        QVERIFY2(std::abs(s(*r, rise, QStringLiteral("k")) + 1.0) < 2e-3, qPrintable(QString::number(s(*r, rise, QStringLiteral("k")), 'g', 12)));
        QVERIFY(std::abs(s(*r, rise, QStringLiteral("F"))) < 2e-3);
        // The default set: the table's independent, non-zero entries (F, k, b); formulas
        // such as spring.C = 1/k and the zero initial state are left out.
        QCOMPARE(r->labels.size(), 3);
        QCOMPARE(r->labels.back(), QStringLiteral("F")); // ranked by the rise time
        QVERIFY(r->labels.contains(QStringLiteral("b")) && r->labels.contains(QStringLiteral("k")));
        QVERIFY(r->details.value(QStringLiteral("skipped")).toArray().contains(QStringLiteral("spring.q0")));
        const QJsonArray byDeflection = r->details.value(QStringLiteral("rankings")).toObject().value(deflection).toArray();
        QCOMPARE(byDeflection.last().toObject().value(QStringLiteral("parameter")).toString(), QStringLiteral("b"));
        const QByteArray csv = io::resultCsv(r.value());
        QVERIFY2(csv.startsWith("parameter,rank [SI],nominal [SI],S_deflection [SI],S_rise [SI]\n"), csv.constData());
        QVERIFY(csv.trimmed().endsWith(QByteArray("F,3,10,") + QByteArray::number(s(*r, deflection, QStringLiteral("F")), 'g', 15) + ','
            + QByteArray::number(s(*r, rise, QStringLiteral("F")), 'g', 15)));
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
        QCOMPARE(zero.errors().items().front().location, QStringLiteral("experiment 'zero': analysis.parameters[0]"));
        QVERIFY(zero.errorText().contains(QStringLiteral("not defined")));
        auto nometric = runExperiment(p, *p.experiment(QStringLiteral("nometric")));
        QVERIFY(!nometric.ok());
        QCOMPARE(nometric.errors().items().front().location, QStringLiteral("experiment 'nometric': analysis.metrics[0]"));
    }
};

QTEST_GUILESS_MAIN(TestSensitivity)
#include "test_sensitivity.moc"
