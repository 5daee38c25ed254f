// paynter-cli run --shard K/N and merge, driven as a batch job would: the merged files are
// byte-identical to one whole run, whatever the thread count of each part.
#include "core/analysis/study_projects.h"
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run cli(const QStringList& arguments, const QString& threads = QString())
{
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    if (threads.isEmpty())
        environment.remove(QStringLiteral("PAYNTER_THREADS"));
    else
        environment.insert(QStringLiteral("PAYNTER_THREADS"), threads);
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        qFatal("paynter-cli did not finish");
    return { process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
        QString::fromUtf8(process.readAllStandardError()) };
}

QByteArray contents(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    return file.readAll();
}

const QString kStudies = QStringLiteral(R"({ "name": "load", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "parameters": [ { "name": "F", "from": 0, "to": 20, "points": 9 } ] } },
    { "name": "mc", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": 17, "output": "displacement",
        "parameters": [ { "name": "k", "tolerance": "20%", "distribution": "normal" } ] } })");

} // namespace

class TestCliMerge : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void mergeGivesTheWholeRunsFiles_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::addColumn<QStringList>("files");
        QTest::newRow("parameter sweep") << QStringLiteral(
            "load") << QStringList { QStringLiteral("load.csv"), QStringLiteral("load.json") };
        QTest::newRow("monte carlo") << QStringLiteral("mc")
                                     << QStringList { QStringLiteral("mc.csv"), QStringLiteral("mc.json"),
                                            QStringLiteral("mc_bands.csv") };
    }

    void mergeGivesTheWholeRunsFiles()
    {
        QFETCH(QString, experiment);
        QFETCH(QStringList, files);
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("spring.bgproj"));
        {
            QFile file(project);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(paynter::test::springProjectJson(kStudies));
        }
        const QString whole = dir.filePath(QStringLiteral("whole"));
        const QString parts = dir.filePath(QStringLiteral("parts"));
        const QString merged = dir.filePath(QStringLiteral("merged"));
        const QStringList set { QStringLiteral("--set"), QStringLiteral("b=0.5") };
        Run r = cli(QStringList { QStringLiteral("run"), project, QStringLiteral("--experiment"), experiment,
                        QStringLiteral("--out"), whole }
                + set,
            QStringLiteral("2"));
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (int k = 1; k <= 3; ++k) {
            r = cli(
                QStringList { QStringLiteral("run"), project, QStringLiteral("--experiment"), experiment,
                    QStringLiteral("--shard"), QStringLiteral("%1/3").arg(k), QStringLiteral("--out"), parts }
                    + set,
                QStringLiteral("1"));
            QVERIFY2(r.exitCode == 0, qPrintable(r.err));
            QVERIFY(QFile::exists(
                QDir(parts).filePath(QStringLiteral("%1.shard-%2-of-3.csv").arg(experiment).arg(k))));
        }
        r = cli({ QStringLiteral("merge"), project, QStringLiteral("--experiment"), experiment,
            QStringLiteral("--out"), merged, parts });
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        for (const QString& file : files)
            QVERIFY2(contents(QDir(merged).filePath(file)) == contents(QDir(whole).filePath(file)),
                qPrintable(file));
        // Naming the files instead of their directory gives the same.
        const QString again = dir.filePath(QStringLiteral("again"));
        QStringList named { QStringLiteral("merge"), project, QStringLiteral("--experiment"), experiment,
            QStringLiteral("--out"), again };
        for (int k = 1; k <= 3; ++k)
            named << QDir(parts).filePath(QStringLiteral("%1.shard-%2-of-3.json").arg(experiment).arg(k));
        r = cli(named);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(
            contents(QDir(again).filePath(files.front())), contents(QDir(whole).filePath(files.front())));
    }

    void usageAndIncompleteMerges()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("spring.bgproj"));
        {
            QFile file(project);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(paynter::test::springProjectJson(kStudies));
        }
        Run r = cli({ QStringLiteral("run"), project, QStringLiteral("--shard"), QStringLiteral("1/2") });
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("--shard needs --experiment")));
        r = cli({ QStringLiteral("run"), project, QStringLiteral("--experiment"), QStringLiteral("static"),
            QStringLiteral("--shard"), QStringLiteral("1/2") });
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("only parameter_sweep and monte_carlo")));
        r = cli({ QStringLiteral("run"), project, QStringLiteral("--experiment"), QStringLiteral("load"),
            QStringLiteral("--shard"), QStringLiteral("3/2") });
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains(QStringLiteral("1 <= K <= N")));
        const QString parts = dir.filePath(QStringLiteral("parts"));
        r = cli({ QStringLiteral("run"), project, QStringLiteral("--experiment"), QStringLiteral("load"),
            QStringLiteral("--shard"), QStringLiteral("2/2"), QStringLiteral("--out"), parts });
        QCOMPARE(r.exitCode, 0);
        r = cli({ QStringLiteral("merge"), project, QStringLiteral("--experiment"), QStringLiteral("load"),
            QStringLiteral("--out"), dir.filePath(QStringLiteral("m")), parts });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("missing shard(s) 1 of 2")), qPrintable(r.err));
        r = cli({ QStringLiteral("merge"), project, parts });
        QCOMPARE(r.exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliMerge)
#include "test_cli_merge.moc"
