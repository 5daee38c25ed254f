// Metrics as values: kept in name order with lookup by name, shown in their display unit,
// and written in SI to result files and, with their display unit, to shards.
#include "core/experiment/metric.h"
#include "core/io/metric_json.h"

#include <QJsonDocument>
#include <QTest>

#include <cmath>
#include <limits>

using namespace paynter;

class TestMetric : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void keepsNameOrderAndReplacesByName()
    {
        Metrics metrics;
        metrics.set({ .name = QStringLiteral("stroke"), .value = 2e-4, .unit = QStringLiteral("m") });
        metrics.set({ .name = QStringLiteral("final"), .value = 1e-4, .unit = QStringLiteral("m") });
        metrics.set({ .name = QStringLiteral("overshoot"), .value = 12.5, .unit = QStringLiteral("%") });
        QCOMPARE(metrics.names(),
            QStringList({ QStringLiteral("final"), QStringLiteral("overshoot"), QStringLiteral("stroke") }));
        metrics.set({ .name = QStringLiteral("stroke"), .value = 3e-4, .unit = QStringLiteral("m") });
        QCOMPARE(metrics.size(), std::size_t(3));
        QCOMPARE(metrics.value(QStringLiteral("stroke")).value_or(0.0), 3e-4);
        QCOMPARE(metrics.find(QStringLiteral("overshoot"))->unit, QStringLiteral("%"));
        QVERIFY(metrics.contains(QStringLiteral("final")));
        QVERIFY(!metrics.contains(QStringLiteral("fin")));
        QVERIFY(!metrics.find(QStringLiteral("zzz")));
        QVERIFY(!metrics.value(QStringLiteral("rise_time")));
    }

    void isShownInItsDisplayUnit()
    {
        const Metric stroke { .name = QStringLiteral("stroke"),
            .value = 0.00028982985,
            .unit = QStringLiteral("m"),
            .displayUnit = QStringLiteral("um") };
        QCOMPARE(stroke.shownUnit(), QStringLiteral("um"));
        QVERIFY(std::abs(stroke.shownValue() - 289.82985) < 1e-9);
        const Metric gain { .name = QStringLiteral("frf_peak_magnitude"),
            .value = 2.5e-6,
            .unit = QStringLiteral("m/V"),
            .displayUnit = QStringLiteral("um/V") };
        QCOMPARE(gain.shownUnit(), QStringLiteral("um/V"));
        QVERIFY(std::abs(gain.shownValue() - 2.5) < 1e-12);
        // Without a display unit, or with one of another quantity, it reads in SI.
        const Metric bare { .name = QStringLiteral("stroke"), .value = 0.5, .unit = QStringLiteral("m") };
        QCOMPARE(bare.shownUnit(), QStringLiteral("m"));
        QCOMPARE(bare.shownValue(), 0.5);
        Metric mismatched = stroke;
        mismatched.displayUnit = QStringLiteral("mrad");
        QCOMPARE(mismatched.shownUnit(), QStringLiteral("m"));
        QCOMPARE(mismatched.shownValue(), stroke.value);
    }

    void resultFilesKeepSiWithoutTheDisplayUnit()
    {
        Metrics metrics;
        metrics.set({ .name = QStringLiteral("stroke"),
            .value = 0.25,
            .unit = QStringLiteral("m"),
            .displayUnit = QStringLiteral("um") });
        metrics.set({ .name = QStringLiteral("damping"),
            .value = std::numeric_limits<double>::quiet_NaN(),
            .unit = QStringLiteral("1") });
        const QByteArray json = QJsonDocument(io::resultMetricsJson(metrics)).toJson(QJsonDocument::Compact);
        QCOMPARE(
            json, QByteArray(R"({"damping":{"unit":"1","value":null},"stroke":{"unit":"m","value":0.25}})"));
    }

    void shardsKeepEveryBitAndTheDisplayUnit()
    {
        const Metric metrics[] = {
            { .name = QStringLiteral("stroke"),
                .value = 0.1 + 0.2,
                .unit = QStringLiteral("m"),
                .displayUnit = QStringLiteral("um") },
            { .name = QStringLiteral("S.x.k"),
                .value = -std::numeric_limits<double>::infinity(),
                .unit = QStringLiteral("1") },
        };
        for (const Metric& m : metrics) {
            const QJsonArray json = io::shardMetricJson(m);
            QCOMPARE(json.size(), m.displayUnit.isEmpty() ? 3 : 4);
            const auto back = io::shardMetricFrom(json);
            QVERIFY(back);
            QVERIFY(*back == m);
        }
        Metric nan = metrics[0];
        nan.value = std::numeric_limits<double>::quiet_NaN();
        const auto back = io::shardMetricFrom(io::shardMetricJson(nan));
        QVERIFY(back && std::isnan(back->value) && back->displayUnit == nan.displayUnit);
        // Malformed entries are refused.
        QVERIFY(!io::shardMetricFrom(QJsonArray { QStringLiteral("stroke"), QStringLiteral("m") }));
        QVERIFY(!io::shardMetricFrom(QJsonArray { 1, QStringLiteral("m"), 0.5 }));
        QVERIFY(!io::shardMetricFrom(
            QJsonArray { QStringLiteral("stroke"), QStringLiteral("m"), QStringLiteral("x") }));
        QVERIFY(!io::shardMetricFrom(QJsonArray { QStringLiteral("stroke"), QStringLiteral("m"), 0.5, 7 }));
        QVERIFY(!io::shardMetricFrom(QJsonArray {
            QStringLiteral("stroke"), QStringLiteral("m"), 0.5, QStringLiteral("um"), QStringLiteral("x") }));
    }
};

QTEST_APPLESS_MAIN(TestMetric)
#include "test_metric.moc"
