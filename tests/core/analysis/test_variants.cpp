// variants: one child under several named parameter sets. The spring's deflection is F/k
// (study_projects.h), so every variant's number is known; the study's own parameters hold
// for every variant and a variant's values win over them.
#include "core/analysis/plot_spec.h"
#include "core/analysis/variants.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/project_support.h"

#include <QJsonArray>
#include <QTest>

using namespace paynter;

namespace {

const QString kExperiments = QStringLiteral(R"(
    { "name": "compare", "kind": "variants", "parameters": { "F": "20" },
      "analysis": { "experiment": "static", "output": "displacement", "threads": 2, "variants": [
        { "name": "nominal", "description": "as the table says" },
        { "name": "soft", "parameters": { "k": "50" } },
        { "name": "light-load", "parameters": { "F": 5 } } ] } },
    { "name": "numbers", "kind": "variants",
      "analysis": { "experiment": "static", "variants": [ { "name": "a" }, { "name": "b", "parameters": { "k": "400" } } ] } },
    { "name": "typo", "kind": "variants",
      "analysis": { "experiment": "static", "variants": [ { "name": "a", "parameters": { "kk": "1" } } ] } },
    { "name": "no_output", "kind": "variants",
      "analysis": { "experiment": "static", "output": "velocity", "variants": [ { "name": "a" } ] } },
    { "name": "badly_named", "kind": "variants",
      "analysis": { "experiment": "statik", "variants": [ { "name": "a b" }, { "name": "c" }, { "name": "c" } ] } })");

} // namespace

class TestVariants : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void overlaysTheOutputOfEveryVariant()
    {
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("compare")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        // The study's F = 20 N holds for every variant; "light-load" overrides it.
        QVERIFY(test::closeRelative(
            test::metricValue(*r, QStringLiteral("nominal.deflection")), 20.0 / 100, 1e-8));
        QVERIFY(
            test::closeRelative(test::metricValue(*r, QStringLiteral("soft.deflection")), 20.0 / 50, 1e-8));
        QVERIFY(test::closeRelative(
            test::metricValue(*r, QStringLiteral("light-load.deflection")), 5.0 / 100, 1e-8));
        QCOMPARE(r->metrics.find(QStringLiteral("soft.deflection"))->unit, QStringLiteral("m"));
        // The variant's metric reads in the child's output unit, as the child's own does.
        QCOMPARE(r->metrics.find(QStringLiteral("soft.deflection"))->displayUnit, QStringLiteral("mm"));

        QCOMPARE(r->independentName, QStringLiteral("time"));
        QCOMPARE(r->independentUnit, QStringLiteral("s"));
        QCOMPARE(r->independent.size(), std::size_t(51));
        QCOMPARE(r->columns.size(), std::size_t(3));
        QCOMPARE(r->columns[1].name, QStringLiteral("displacement (soft)"));
        QCOMPARE(r->columns[1].unit, QStringLiteral("mm"));
        QVERIFY(test::closeRelative(r->columns[1].values.back(), 400.0, 1e-8)); // mm
        QCOMPARE(r->details.value(QStringLiteral("variants")).toArray().size(), 3);

        const analysis::PlotSpec plot = analysis::standardPlot(r.value());
        QCOMPARE(plot.panels.size(), std::size_t(1));
        QCOMPARE(plot.panels[0].series.size(), std::size_t(3));
        QCOMPARE(plot.panels[0].y.label(), QStringLiteral("displacement [mm]"));
        QVERIFY(!plot.panels[0].x.log);
    }

    void withoutAnOutputTabulatesTheMetrics()
    {
        const Project p = test::springProject(kExperiments);
        auto r = runExperiment(p, *p.experiment(QStringLiteral("numbers")));
        QVERIFY2(r.ok(), qPrintable(r.errorText()));
        QCOMPARE(r->labels, (QStringList { QStringLiteral("a"), QStringLiteral("b") }));
        QCOMPARE(r->columns.size(), std::size_t(1));
        QCOMPARE(r->columns[0].name, QStringLiteral("deflection"));
        QVERIFY(test::closeRelative(r->columns[0].values[1], 10.0 / 400, 1e-8));
    }

    void errorsNameTheVariant()
    {
        const Project p = test::springProject(kExperiments);
        auto typo = runExperiment(p, *p.experiment(QStringLiteral("typo")));
        QVERIFY(!typo.ok());
        QVERIFY2(typo.errorText().contains(QStringLiteral("variant 'a'"))
                && typo.errorText().contains(QStringLiteral("kk")),
            qPrintable(typo.errorText()));
        auto output = runExperiment(p, *p.experiment(QStringLiteral("no_output")));
        QVERIFY(!output.ok());
        QVERIFY2(output.errorText().contains(QStringLiteral("records no output 'velocity'")),
            qPrintable(output.errorText()));
        auto named = runExperiment(p, *p.experiment(QStringLiteral("badly_named")));
        QVERIFY(!named.ok());
        const QString text = named.errorText();
        QVERIFY2(text.contains(QStringLiteral("analysis.variants[0].name")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("variant 'c' is listed twice")), qPrintable(text));
    }

    void unknownChild()
    {
        const Project p = test::springProject(QStringLiteral(R"(
            { "name": "lost", "kind": "variants", "analysis": { "experiment": "statik", "variants": [ { "name": "a" } ] } })"));
        auto r = runExperiment(p, *p.experiment(QStringLiteral("lost")));
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("no experiment 'statik'")), qPrintable(r.errorText()));
    }
};

QTEST_GUILESS_MAIN(TestVariants)
#include "test_variants.moc"
