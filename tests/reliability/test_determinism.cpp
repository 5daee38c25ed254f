// Results are deterministic: the same project run twice by the CLI gives byte-identical
// CSV and JSON, and an analysis that runs its points in parallel gives byte-identical
// files whatever the number of threads (PAYNTER_THREADS = 1, 2, 4).
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// Runs one experiment of a shipped example into `out`; returns its CSV and JSON.
std::pair<QByteArray, QByteArray> run(const QString& experiment, const QString& out, int threads)
{
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("PAYNTER_THREADS"), QString::number(threads));
    cli.setProcessEnvironment(env);
    cli.start(QStringLiteral(PAYNTER_CLI_PATH),
        { QStringLiteral("run"),
            paynter::test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")),
            QStringLiteral("--experiment"), experiment, QStringLiteral("--out"), out });
    if (!cli.waitForFinished(600000) || cli.exitCode() != 0)
        qWarning("paynter-cli failed: %s", cli.readAllStandardError().constData());
    return { readAll(QDir(out).filePath(experiment + QStringLiteral(".csv"))),
        readAll(QDir(out).filePath(experiment + QStringLiteral(".json"))) };
}

} // namespace

class TestDeterminism : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void sameProjectGivesIdenticalFiles_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::newRow("transient") << QStringLiteral("step");
        QTest::newRow("parameter_sweep") << QStringLiteral("load_curve");
        QTest::newRow("monte_carlo") << QStringLiteral("tolerance");
    }

    void sameProjectGivesIdenticalFiles()
    {
        QFETCH(QString, experiment);
        QTemporaryDir dir;
        const auto first = run(experiment, dir.filePath(QStringLiteral("first")), 1);
        QVERIFY(!first.first.isEmpty() && !first.second.isEmpty());
        QVERIFY(first.first.count('\n') > 2);
        for (const int threads : { 1, 2, 4 }) {
            const auto again
                = run(experiment, dir.filePath(QStringLiteral("threads-%1").arg(threads)), threads);
            QVERIFY2(again.first == first.first,
                qPrintable(QStringLiteral("CSV differs with %1 threads").arg(threads)));
            QVERIFY2(again.second == first.second,
                qPrintable(QStringLiteral("JSON differs with %1 threads").arg(threads)));
        }
    }
};

QTEST_GUILESS_MAIN(TestDeterminism)
#include "test_determinism.moc"
