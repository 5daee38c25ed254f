// parameter_sweep: the deflection of a spring under a swept force is the line F/k; the
// table does not depend on the number of threads; settings errors are located.
#include "core/analysis/parameter_sweep.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QTest>

using namespace paynter;

namespace {

Result<ExperimentResult> run(
    const Project& project, const QString& name, const QMap<QString, QString>& overrides = {})
{
    const Experiment* e = project.experiment(name);
    if (!e)
        qFatal("no experiment %s", qPrintable(name));
    return runExperiment(project, *e, overrides);
}

QString sweep(const QString& name, const QString& parameters, int threads = 0)
{
    return QStringLiteral(R"({ "name": "%1", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "threads": %3, "parameters": %2 } })")
        .arg(name, parameters)
        .arg(threads);
}

} // namespace

class TestSweep : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void deflectionIsTheLineFOverK()
    {
        const Project p = test::springProject(sweep(QStringLiteral("load"),
            QStringLiteral(R"([ { "name": "F", "from": 0, "to": 50, "points": 11 } ])")));
        auto r = run(p, QStringLiteral("load"));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->independentName, QStringLiteral("F"));
        QCOMPARE(r->independentUnit, QStringLiteral("N"));
        QCOMPARE(r->independent.size(), std::size_t(11));
        QCOMPARE(r->columns.size(), std::size_t(1));
        QCOMPARE(r->columns[0].name, QStringLiteral("deflection"));
        QCOMPARE(r->columns[0].unit, QStringLiteral("m"));
        const double k = 100.0;
        for (std::size_t i = 0; i < 11; ++i) {
            const double F = 5.0 * static_cast<double>(i);
            QCOMPARE(r->independent[i], F);
            // exp(-50) of transient left and solver tolerance 1e-10: 1e-9 relative is ample.
            QVERIFY2(test::closeRelative(r->columns[0].values[i], F / k, 1e-8, 1e-15),
                qPrintable(QStringLiteral("F = %1: %2").arg(F).arg(r->columns[0].values[i], 0, 'g', 17)));
        }
        QVERIFY(
            test::closeRelative(r->metrics.value(QStringLiteral("deflection.max")).value_or(0.0), 0.5, 1e-8));
        QCOMPARE(r->metrics.find(QStringLiteral("deflection.min"))->unit, QStringLiteral("m"));
        const QJsonObject table = r->details.value(QStringLiteral("table")).toObject();
        QCOMPARE(table.value(QStringLiteral("rows")).toArray().size(), 11);
        QCOMPARE(table.value(QStringLiteral("columns"))
                     .toArray()
                     .at(1)
                     .toObject()
                     .value(QStringLiteral("name"))
                     .toString(),
            QStringLiteral("deflection"));
        QVERIFY(r->statistics.steps > 0);
    }

    void sameBytesWithOneAndTwoThreads()
    {
        const QString grid = QStringLiteral(R"([ { "name": "F", "values": [1, 2, 3.5, 7] },
            { "name": "k", "from": 50, "to": 400, "points": 4, "spacing": "log" } ])");
        const Project p = test::springProject(sweep(QStringLiteral("one"), grid, 1) + QStringLiteral(",\n")
            + sweep(QStringLiteral("two"), grid, 2));
        auto one = run(p, QStringLiteral("one"));
        auto two = run(p, QStringLiteral("two"));
        QVERIFY2(one.ok() && two.ok(), qPrintable(one.errorText() + two.errorText()));
        QCOMPARE(one->independent.size(), std::size_t(16));
        QCOMPARE(io::resultCsv(two.value()), io::resultCsv(one.value()));
        // Grid order: the first parameter varies slowest; log spacing hits both ends exactly.
        const auto& k = one->columns[0].values;
        QCOMPARE(one->columns[0].name, QStringLiteral("k"));
        QCOMPARE(k[0], 50.0);
        QCOMPARE(k[3], 400.0);
        QVERIFY(test::closeRelative(k[1], 100.0, 1e-14));
        QCOMPARE(one->independent[4], 2.0);
        for (std::size_t i = 0; i < 16; ++i)
            QVERIFY(test::closeRelative(one->columns[1].values[i], one->independent[i] / k[i], 1e-8));
    }

    void experimentAndCallerOverridesReachTheChild()
    {
        // The sweep's own parameters and the caller's (--set) apply to every point; the
        // swept parameter wins over both.
        const Project p = test::springProject(QStringLiteral(R"({ "name": "soft", "kind": "parameter_sweep",
            "parameters": { "k": "50" },
            "analysis": { "experiment": "static", "parameters": [ { "name": "F", "values": [2] } ] } })"));
        auto r = run(p, QStringLiteral("soft"));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QVERIFY(test::closeRelative(r->columns[0].values[0], 2.0 / 50.0, 1e-8));
        auto set = run(p, QStringLiteral("soft"),
            { { QStringLiteral("k"), QStringLiteral("80") }, { QStringLiteral("F"), QStringLiteral("99") } });
        QVERIFY2(set.ok(), qPrintable(set.errorText()));
        QVERIFY(test::closeRelative(set->columns[0].values[0], 2.0 / 80.0, 1e-8));
    }

    void settingsErrorsAreLocated()
    {
        const Project p = test::springProject(
            sweep(QStringLiteral("bad"), QStringLiteral(R"([ { "name": "F", "values": [1, "x"] } ])"))
            + QStringLiteral(",\n")
            + sweep(
                QStringLiteral("both"), QStringLiteral(R"([ { "name": "F", "values": [1], "from": 0 } ])"))
            + QStringLiteral(",\n")
            + sweep(QStringLiteral("unknown"), QStringLiteral(R"([ { "name": "kk", "values": [1] } ])"))
            + QStringLiteral(",\n")
            + sweep(QStringLiteral("log"),
                QStringLiteral(R"([ { "name": "F", "from": 0, "to": 1, "points": 3, "spacing": "log" } ])"))
            + QStringLiteral(R"(,
            { "name": "self", "kind": "parameter_sweep", "analysis": { "experiment": "self", "parameters": [ { "name": "F", "values": [1] } ] } })"));
        auto bad = run(p, QStringLiteral("bad"));
        QVERIFY(!bad.ok());
        QCOMPARE(bad.errors().items().front().location,
            QStringLiteral("experiment 'bad': analysis.parameters[0].values[1]"));
        auto both = run(p, QStringLiteral("both"));
        QVERIFY(!both.ok());
        QCOMPARE(both.errors().items().front().location,
            QStringLiteral("experiment 'both': analysis.parameters[0]"));
        auto unknown = run(p, QStringLiteral("unknown"));
        QVERIFY(!unknown.ok());
        QCOMPARE(unknown.errors().items().front().location,
            QStringLiteral("experiment 'unknown': analysis.parameters[0].name"));
        QVERIFY(unknown.errorText().contains(QStringLiteral("no parameter 'kk'")));
        auto log = run(p, QStringLiteral("log"));
        QVERIFY(!log.ok());
        QVERIFY(log.errorText().contains(QStringLiteral("from > 0")));
        auto self = run(p, QStringLiteral("self"));
        QVERIFY(!self.ok());
        QVERIFY2(self.errorText().contains(QStringLiteral("leads back")), qPrintable(self.errorText()));
    }

    void aFailingPointNamesItsValues()
    {
        // k = 0 makes the compliance 1/k infinite: the point fails, and the message says which.
        const Project p = test::springProject(
            sweep(QStringLiteral("zero"), QStringLiteral(R"([ { "name": "k", "values": [100, 0] } ])")));
        auto r = run(p, QStringLiteral("zero"));
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("point 2 (k = 0 N/m)")), qPrintable(r.errorText()));
        QCOMPARE(r.errors().items()[0].subject, Subject::experiment(QStringLiteral("zero"))); // as data too
    }
};

QTEST_GUILESS_MAIN(TestSweep)
#include "test_sweep.moc"
