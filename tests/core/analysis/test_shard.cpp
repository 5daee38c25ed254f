// Shards: K of N parts of a sweep or Monte Carlo run merge into exactly the whole run's
// files; incomplete, duplicated or foreign shards are refused with a reason.
#include "core/analysis/shard.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"

#include <QJsonDocument>
#include <QTest>

using namespace paynter;
using analysis::ShardSpec;

namespace {

const QString kStudies = QStringLiteral(R"({ "name": "load", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "parameters": [ { "name": "F", "from": 0, "to": 9, "points": 10 },
                                                            { "name": "k", "values": [50, 100] } ] } },
    { "name": "mc", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": 23, "seed": 3, "output": "displacement",
        "parameters": [ { "name": "k", "tolerance": "20%" }, { "name": "b", "tolerance": 0.1, "distribution": "normal" } ] } })");

std::vector<std::pair<QString, QByteArray>> shards(
    const Project& p, const QString& name, int count, const QMap<QString, QString>& overrides = {})
{
    std::vector<std::pair<QString, QByteArray>> files;
    for (int k = count; k >= 1; --k) { // merge must not depend on the order of the files
        auto part = analysis::runShard(
            p, *p.experiment(name), overrides, ShardSpec { k, count }, nullptr, QString());
        if (!part)
            qFatal("%s", qPrintable(part.errorText()));
        files.emplace_back(part->baseName + QStringLiteral(".json"), part->json);
    }
    return files;
}

} // namespace

class TestShard : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void shardSpecsAndIndices()
    {
        QCOMPARE(analysis::parseShard(QStringLiteral("3/8"))->index, 3);
        QCOMPARE(analysis::parseShard(QStringLiteral("3/8"))->count, 8);
        QVERIFY(!analysis::parseShard(QStringLiteral("0/8")).ok());
        QVERIFY(!analysis::parseShard(QStringLiteral("9/8")).ok());
        QVERIFY(!analysis::parseShard(QStringLiteral("3")).ok());
        QVERIFY(!analysis::parseShard(QStringLiteral("a/b")).ok());
        // Every point in exactly one shard, in order, the parts differing by at most one.
        for (int n : { 0, 1, 7, 23, 100 })
            for (int count : { 1, 2, 3, 8, 30 }) {
                std::vector<int> all;
                std::size_t low = 1000000, high = 0;
                for (int k = 1; k <= count; ++k) {
                    const auto part = analysis::shardIndices(n, { k, count });
                    all.insert(all.end(), part.begin(), part.end());
                    low = std::min(low, part.size());
                    high = std::max(high, part.size());
                }
                QCOMPARE(all.size(), std::size_t(n));
                for (int i = 0; i < n; ++i)
                    QCOMPARE(all[static_cast<std::size_t>(i)], i);
                QVERIFY(high - low <= 1);
            }
        QCOMPARE(analysis::shardBaseName(QStringLiteral("mc"), { 2, 5 }), QStringLiteral("mc.shard-2-of-5"));
    }

    void mergedShardsGiveTheWholeRunsBytes_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::addColumn<int>("count");
        QTest::newRow("sweep in 3") << QStringLiteral("load") << 3;
        QTest::newRow("sweep in 25 (some empty)") << QStringLiteral("load") << 25;
        QTest::newRow("monte carlo in 4") << QStringLiteral("mc") << 4;
        QTest::newRow("monte carlo in 1") << QStringLiteral("mc") << 1;
    }

    void mergedShardsGiveTheWholeRunsBytes()
    {
        QFETCH(QString, experiment);
        QFETCH(int, count);
        const Project p = test::springProject(kStudies);
        const QMap<QString, QString> set { { QStringLiteral("F"), QStringLiteral("4") } };
        auto whole = runExperiment(p, *p.experiment(experiment), set);
        QVERIFY2(whole.ok(), qPrintable(whole.errorText()));
        auto merged = analysis::mergeShards(p, *p.experiment(experiment), shards(p, experiment, count, set));
        QVERIFY2(merged.ok(), qPrintable(merged.errorText()));
        QCOMPARE(io::resultCsv(merged.value()), io::resultCsv(whole.value()));
        QCOMPARE(io::resultJson(merged.value()), io::resultJson(whole.value()));
        QCOMPARE(merged->tables.size(), whole->tables.size());
        for (std::size_t t = 0; t < whole->tables.size(); ++t)
            QCOMPARE(io::tableCsv(merged->tables[t]), io::tableCsv(whole->tables[t]));
        // Result files keep SI only; the display units (the deflection's mm) come through the
        // shards too, so the merged run reads as the whole one in the run panel.
        QCOMPARE(merged->metrics.names(), whole->metrics.names());
        for (const Metric& m : whole->metrics)
            QCOMPARE(merged->metrics.find(m.name)->displayUnit, m.displayUnit);
        QCOMPARE(whole->metrics.find(QStringLiteral("deflection.max"))->displayUnit, QStringLiteral("mm"));
    }

    void shardCsvHoldsItsRows()
    {
        const Project p = test::springProject(kStudies);
        auto part
            = analysis::runShard(p, *p.experiment(QStringLiteral("load")), {}, { 2, 4 }, nullptr, QString());
        QVERIFY2(part.ok(), qPrintable(part.errorText()));
        // 20 points in 4 shards: shard 2 holds points 6-10, i.e. F = 2, 3, 4 at k = 50 and 100.
        const QList<QByteArray> lines = part->csv.trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QCOMPARE(lines[0], QByteArray("F [N],k [N/m],deflection [m]"));
        QVERIFY(lines[1].startsWith("2,100,"));
        QVERIFY(lines[5].startsWith("4,100,"));
    }

    void badSetsOfShardsAreRefused()
    {
        const Project p = test::springProject(kStudies);
        const Experiment& mc = *p.experiment(QStringLiteral("mc"));
        auto files = shards(p, QStringLiteral("mc"), 3);

        auto missing = files;
        missing.pop_back();
        auto r = analysis::mergeShards(p, mc, missing);
        QVERIFY(!r.ok());
        QVERIFY2(
            r.errorText().contains(QStringLiteral("missing shard(s) 1 of 3")), qPrintable(r.errorText()));

        auto twice = files;
        twice.push_back(files.front());
        r = analysis::mergeShards(p, mc, twice);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("given twice")), qPrintable(r.errorText()));

        auto mixed = files;
        mixed.front() = shards(p, QStringLiteral("mc"), 2).front();
        r = analysis::mergeShards(p, mc, mixed);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("another split")), qPrintable(r.errorText()));

        Project edited = p;
        edited.parameters[1].expression = QStringLiteral("101");
        r = analysis::mergeShards(edited, *edited.experiment(QStringLiteral("mc")), files);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("another version of the project")),
            qPrintable(r.errorText()));

        r = analysis::mergeShards(p, *p.experiment(QStringLiteral("load")), files);
        QVERIFY(!r.ok());
        QVERIFY2(r.errorText().contains(QStringLiteral("not of 'load'")), qPrintable(r.errorText()));

        r = analysis::mergeShards(p, mc, { { QStringLiteral("junk.json"), QByteArray("{}") } });
        QVERIFY(!r.ok());
        QCOMPARE(r.errors().items().front().location, QStringLiteral("junk.json"));

        auto transient = analysis::runShard(
            p, *p.experiment(QStringLiteral("static")), {}, { 1, 2 }, nullptr, QString());
        QVERIFY(!transient.ok());
        QVERIFY(transient.errorText().contains(QStringLiteral("cannot be split")));
    }
};

QTEST_GUILESS_MAIN(TestShard)
#include "test_shard.moc"
