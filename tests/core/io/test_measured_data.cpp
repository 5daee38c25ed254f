// Measured data CSV: what is accepted, and a clear message per bad line.
#include "core/io/measured_data.h"

#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

class TestMeasuredData : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void readsHeaderCommentsAndNumbers()
    {
        const QByteArray text
            = "# bench test 3\r\n\"time [s]\", \"x [mm]\"\r\n0,0\r\n\r\n0.5, +1.5e-3\r\n 1 , -2 \r\n";
        auto data = io::parseMeasuredData(text, QStringLiteral("bench.csv"));
        QVERIFY2(data.ok(), qPrintable(data.errorText()));
        QCOMPARE(data->header, QStringLiteral("\"time [s]\", \"x [mm]\""));
        QCOMPARE(data->time, (std::vector<double> { 0.0, 0.5, 1.0 }));
        QCOMPARE(data->value, (std::vector<double> { 0.0, 1.5e-3, -2.0 }));
        QCOMPARE(data->lines, (std::vector<int> { 3, 5, 6 }));
        // No header at all is fine too.
        QVERIFY(io::parseMeasuredData("0,1\n1,2\n", QStringLiteral("x.csv")).ok());
    }

    void everyBadLineIsReported()
    {
        const QByteArray text = "time,value\n0,1\n0.1,abc\n0.2,1,2\n0.3\n0,4\nx1,5\n0.4,nan\n0.5,6\n";
        auto data = io::parseMeasuredData(text, QStringLiteral("step.csv"));
        QVERIFY(!data.ok());
        const auto& items = data.errors().items();
        QCOMPARE(items.size(), std::size_t(6));
        QCOMPARE(items[0].toString(), QStringLiteral("step.csv:3: column 2 (value): 'abc' is not a number"));
        QCOMPARE(
            items[1].toString(), QStringLiteral("step.csv:4: expected 2 columns (time, value), found 3"));
        QCOMPARE(
            items[2].toString(), QStringLiteral("step.csv:5: expected 2 columns (time, value), found 1"));
        QCOMPARE(items[3].toString(), QStringLiteral("step.csv:6: time 0 does not increase (line 2 has 0)"));
        QCOMPARE(items[4].toString(), QStringLiteral("step.csv:7: column 1 (time): 'x1' is not a number"));
        QCOMPARE(items[5].toString(), QStringLiteral("step.csv:8: column 2 (value): 'nan' is not a number"));
    }

    void repeatedTimeAndEmptyFiles()
    {
        auto repeated = io::parseMeasuredData("0,1\n0.1,2\n0.1,3\n", QStringLiteral("r.csv"));
        QVERIFY(!repeated.ok());
        QCOMPARE(
            repeated.errorText(), QStringLiteral("r.csv:3: time 0.1 does not increase (line 2 has 0.1)"));
        auto empty = io::parseMeasuredData("# nothing\n\n", QStringLiteral("e.csv"));
        QVERIFY(!empty.ok());
        QVERIFY(empty.errorText().contains(QStringLiteral("no data")));
        auto missing = io::loadMeasuredData(QStringLiteral("/nonexistent/dir/data.csv"));
        QVERIFY(!missing.ok());
        QCOMPARE(missing.errors().items().front().location, QStringLiteral("/nonexistent/dir/data.csv"));
    }

    void manyBadLinesAreCapped()
    {
        QByteArray text;
        for (int i = 0; i < 30; ++i)
            text += "a,b\n";
        auto data = io::parseMeasuredData(text, QStringLiteral("bad.csv"));
        QVERIFY(!data.ok());
        // The first line of two non-numbers is a header; 29 lines with 2 errors each follow.
        QCOMPARE(data.errors().size(), std::size_t(21));
        QCOMPARE(data.errors().items().back().message, QStringLiteral("38 more bad lines"));
    }
};

QTEST_GUILESS_MAIN(TestMeasuredData)
#include "test_measured_data.moc"
