// Result files are replaced atomically without a sync: a rerun replaces NAME.csv and
// NAME.json whole, leaves no temporary file behind, and a failed write names the path and
// keeps the old files.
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
};

QTEST_GUILESS_MAIN(TestResultFiles)
#include "test_result_files.moc"
