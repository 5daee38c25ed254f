// Result files are replaced atomically without a sync: a rerun replaces NAME.csv and
// NAME.json whole, leaves no temporary file behind, and a failed write names the path and
// keeps the old files.
#include "core/io/csv.h"
#include "core/io/result_files.h"
#include "support/file_faults.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

namespace {

ExperimentResult resultWith(double value)
{
    ExperimentResult result;
    result.experiment = QStringLiteral("run");
    result.kind = QStringLiteral("transient");
    result.independentName = QStringLiteral("time");
    result.independentUnit = QStringLiteral("s");
    result.independent = { 0.0, 1.0 };
    result.columns.push_back({ QStringLiteral("x"), QStringLiteral("m"), 1.0, { value, 2 * value } });
    return result;
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestResultFiles : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rerunReplacesTheFilesWhole()
    {
        QTemporaryDir dir;
        QVERIFY(io::writeResultFiles(resultWith(1.0), dir.path()).ok());
        const auto second = io::writeResultFiles(resultWith(3.0), dir.path());
        QVERIFY2(second.ok(), qPrintable(second.errorText()));
        QCOMPARE(contents(dir.filePath(QStringLiteral("run.csv"))), io::resultCsv(resultWith(3.0)));
        QCOMPARE(contents(dir.filePath(QStringLiteral("run.json"))), io::resultJson(resultWith(3.0)));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
            (QStringList { QStringLiteral("run.csv"), QStringLiteral("run.json") }));
    }

    void failedWriteNamesThePathAndKeepsTheOldFiles()
    {
        QTemporaryDir dir;
        QVERIFY(io::writeResultFiles(resultWith(1.0), dir.path()).ok());
        const QByteArray before = contents(dir.filePath(QStringLiteral("run.csv")));
        {
            const test::ReadOnlyFolder readOnly(dir.path());
            QVERIFY2(!readOnly.how().isEmpty(), "could not make the folder read-only");
            const auto written = io::writeResultFiles(resultWith(3.0), dir.path());
            QVERIFY(!written.ok());
            QVERIFY2(written.errorText().contains(dir.filePath(QStringLiteral("run.csv"))),
                qPrintable(written.errorText()));
        }
        QCOMPARE(contents(dir.filePath(QStringLiteral("run.csv"))), before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
            (QStringList { QStringLiteral("run.csv"), QStringLiteral("run.json") }));
    }

    // A label or column name with a line break, a quote or surrounding spaces is quoted, so
    // the CSV reads back as the rows and columns written (a line break split the row before).
    void textFieldsReadBackWhole()
    {
        ExperimentResult result = resultWith(1.0);
        result.labelName = QStringLiteral("parameter");
        result.labels = { QStringLiteral("two\nlines"), QStringLiteral(" padded ") };
        result.columns.front().name = QStringLiteral("x, \"the\" output");
        auto records
            = io::csv::split(QString::fromUtf8(io::resultCsv(result)), [](int) { return QString(); });
        QVERIFY2(records.ok(), qPrintable(records.errorText()));
        QCOMPARE(records->size(), std::size_t(3));
        QCOMPARE(records->at(0).fields,
            (QStringList { QStringLiteral("parameter"), QStringLiteral("time [s]"),
                QStringLiteral("x, \"the\" output [m]") }));
        QCOMPARE(records->at(1).fields,
            (QStringList { QStringLiteral("two\nlines"), QStringLiteral("0"), QStringLiteral("1") }));
        QCOMPARE(records->at(2).fields,
            (QStringList { QStringLiteral(" padded "), QStringLiteral("1"), QStringLiteral("2") }));
    }
};

QTEST_GUILESS_MAIN(TestResultFiles)
#include "test_result_files.moc"
