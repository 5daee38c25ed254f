// workspace: strokes of three single-axis experiments become ranges (doubled where the
// design is symmetric) and the eight corners of the box, in each axis's display unit.
#include "core/analysis/workspace.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QJsonArray>
#include <QTest>

using namespace paynter;

namespace {

// Three pushes of the spring: x = 10 N / 100 N/m = 0.1 m (the "static" child), y = 4 N /
// 50 N/m = 0.08 m, z = 1 N / 1000 N/m = 1 mm; each time constant b/k is at most 20 ms,
// so after 0.5 s every stroke is its static value to exp(-25).
const QString kExperiments = QStringLiteral(R"(
    { "name": "push_y", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "parameters": { "F": "4", "k": "50" },
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "stroke", "kind": "stroke", "output": "displacement" } ] },
    { "name": "push_z", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "parameters": { "F": "1", "k": "1000" },
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "stroke", "kind": "stroke", "output": "displacement" } ] },
    { "name": "reach", "kind": "workspace", "parameters": { "b": "0.5" },
      "analysis": { "threads": 2, "axes": [
        { "axis": "x", "experiment": "static", "metric": "deflection", "symmetric": true, "unit": "mm" },
        { "axis": "y", "experiment": "push_y", "unit": "um" },
        { "axis": "z", "experiment": "push_z", "symmetric": true } ] } },
    { "name": "typo", "kind": "workspace",
      "analysis": { "axes": [ { "axis": "x", "experiment": "static", "metric": "strok" } ] } },
    { "name": "wrong_unit", "kind": "workspace",
      "analysis": { "axes": [ { "axis": "x", "experiment": "static", "metric": "deflection", "unit": "ms" } ] } },
    { "name": "twice", "kind": "workspace",
      "analysis": { "axes": [ { "axis": "x", "experiment": "static" }, { "axis": "x", "experiment": "push_y", "symmetric": 1 } ] } })");

} // namespace

class TestWorkspace : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rangesAndCorners()
    {
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("reach")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        auto range = [&](const char* axis) {
            return r->metrics.value(QStringLiteral("range_") + QLatin1String(axis)).value_or(0.0);
        };
        QVERIFY(test::closeRelative(range("x"), 0.2, 1e-8));
        QVERIFY(test::closeRelative(range("y"), 0.08, 1e-8));
        QVERIFY(test::closeRelative(range("z"), 2e-3, 1e-8));
        QCOMPARE(r->metrics.find(QStringLiteral("range_x"))->unit, QStringLiteral("m"));
        QCOMPARE(r->independentName, QStringLiteral("x"));
        QCOMPARE(r->independentUnit, QStringLiteral("mm"));
        QCOMPARE(r->columns.size(), std::size_t(2));
        QCOMPARE(r->columns[0].unit, QStringLiteral("um"));
        QCOMPARE(r->columns[1].unit, QStringLiteral("m"));
        QCOMPARE(r->independent.size(), std::size_t(8));
        // Corner c: bits (x, y, z) of c, most significant first; 0 = low end, 1 = high end.
        for (std::size_t c = 0; c < 8; ++c) {
            const double x = (c & 4) ? 100.0 : -100.0;
            const double y = (c & 2) ? 80000.0 : 0.0;
            const double z = (c & 1) ? 1e-3 : -1e-3;
            QVERIFY(test::closeRelative(r->independent[c], x, 1e-8));
            QVERIFY(test::closeRelative(r->columns[0].values[c], y, 1e-8, 1e-9));
            QVERIFY(test::closeRelative(r->columns[1].values[c], z, 1e-8));
        }
        const QByteArray csv = io::resultCsv(r.value());
        QVERIFY(csv.startsWith("x [mm],y [um],z [m]\n"));
        QCOMPARE(r->details.value(QStringLiteral("axes")).toArray().size(), 3);
    }

    void errorsNameTheAxis()
    {
        const Project p = test::springProject(kExperiments);
        auto typo = runExperiment(p, *p.experiment(QStringLiteral("typo")));
        QVERIFY(!typo.ok());
        QCOMPARE(typo.errors().items().front().location,
            QStringLiteral("experiment 'typo': analysis.axes[0].metric"));
        QVERIFY2(typo.errorText().contains(QStringLiteral("has: deflection")), qPrintable(typo.errorText()));
        auto unit = runExperiment(p, *p.experiment(QStringLiteral("wrong_unit")));
        QVERIFY(!unit.ok());
        QCOMPARE(unit.errors().items().front().location,
            QStringLiteral("experiment 'wrong_unit': analysis.axes[0].unit"));
        auto twice = runExperiment(p, *p.experiment(QStringLiteral("twice")));
        QVERIFY(!twice.ok());
        QVERIFY2(twice.errorText().contains(QStringLiteral("analysis.axes[1].symmetric")),
            qPrintable(twice.errorText()));
    }
};

QTEST_GUILESS_MAIN(TestWorkspace)
#include "test_workspace.moc"
