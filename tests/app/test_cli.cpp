// paynter-cli driven as a user would: verbs, exit codes, files written, messages.
#include "support/testsupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using paynter::test::sourcePath;

namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run cli(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForFinished(120000))
        qFatal("paynter-cli did not finish");
    return { process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
        QString::fromUtf8(process.readAllStandardError()) };
}

// The most threads the running paynter-cli had (Linux: the entries of /proc/PID/task, sampled
// until it exits), 0 where that cannot be seen.
int peakThreads(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(PAYNTER_CLI_PATH), arguments);
    if (!process.waitForStarted())
        qFatal("paynter-cli did not start");
    const QString tasks = QStringLiteral("/proc/%1/task").arg(process.processId());
    int peak = 0;
    while (!process.waitForFinished(0)) {
        peak = std::max(
            peak, static_cast<int>(QDir(tasks).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size()));
        QThread::usleep(200);
    }
    if (process.exitCode() != 0)
        qFatal("paynter-cli failed: %s", process.readAllStandardError().constData());
    return peak;
}

QString example(const char* name)
{
    return sourcePath(QStringLiteral("projects/examples/") + QLatin1String(name));
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void everyExampleChecksAndRuns()
    {
        QTemporaryDir out;
        const QDir dir(sourcePath(QStringLiteral("projects/examples")));
        const auto files = dir.entryList({ QStringLiteral("*.bgproj") });
        QVERIFY(files.size() >= 6);
        for (const QString& file : files) {
            const QString path = dir.filePath(file);
            const Run checked = cli({ QStringLiteral("check"), path });
            QVERIFY2(checked.exitCode == 0, qPrintable(path + QLatin1Char('\n') + checked.err));
            const Run ran = cli({ QStringLiteral("run"), path, QStringLiteral("--all"),
                QStringLiteral("--out"), out.path() });
            QVERIFY2(ran.exitCode == 0, qPrintable(path + QLatin1Char('\n') + ran.err));
        }
    }

    void runWritesCsvAndJson()
    {
        QTemporaryDir out;
        const Run r = cli({ QStringLiteral("run"), example("rc-circuit.bgproj"),
            QStringLiteral("--experiment"), QStringLiteral("charge"), QStringLiteral("--out"), out.path() });
        QCOMPARE(r.exitCode, 0);
        QFile csv(out.filePath(QStringLiteral("charge.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(csv.readLine()).trimmed(), QStringLiteral("time [s],v_C [V],i [mA]"));
        QCOMPARE(QString::fromUtf8(csv.readLine()).trimmed(), QStringLiteral("0,0,5"));
        QFile json(out.filePath(QStringLiteral("charge.json")));
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(json.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("experiment")).toString(), QStringLiteral("charge"));
        QCOMPARE(root.value(QStringLiteral("kind")).toString(), QStringLiteral("transient"));
        QVERIFY(root.value(QStringLiteral("solver")).toObject().value(QStringLiteral("steps")).toInt() > 0);
        QVERIFY(root.contains(QStringLiteral("metrics")));
    }

    void setOverridesAParameter()
    {
        QTemporaryDir out;
        const Run r = cli({ QStringLiteral("run"), example("rc-circuit.bgproj"), QStringLiteral("--set"),
            QStringLiteral("V0=10"), QStringLiteral("--out"), out.path() });
        QCOMPARE(r.exitCode, 0);
        QFile csv(out.filePath(QStringLiteral("charge.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines
            = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        const double last = lines.last().split(QLatin1Char(',')).at(1).toDouble();
        QVERIFY(std::abs(last - 10 * (1 - std::exp(-5.0))) < 1e-5);
        const Run bad = cli({ QStringLiteral("run"), example("rc-circuit.bgproj"), QStringLiteral("--set"),
            QStringLiteral("nosuch=1"), QStringLiteral("--out"), out.path() });
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(bad.err.contains(QStringLiteral("parameter 'nosuch'")), qPrintable(bad.err));
    }

    void equationsInTextAndLatex()
    {
        const Run text = cli({ QStringLiteral("equations"), example("rc-circuit.bgproj") });
        QCOMPARE(text.exitCode, 0);
        QVERIFY2(text.out.contains(QStringLiteral("d/dt C1.q")), qPrintable(text.out));
        QVERIFY2(text.out.contains(QStringLiteral("C1.e = C1.q/C1.C")), qPrintable(text.out));
        const Run latex = cli({ QStringLiteral("equations"), example("rc-circuit.bgproj"),
            QStringLiteral("--format"), QStringLiteral("latex") });
        QCOMPARE(latex.exitCode, 0);
        QVERIFY(latex.out.contains(QStringLiteral("\\begin{align}")));
        QVERIFY(latex.out.contains(QStringLiteral("\\frac")));
        // Each name formatted once (it was wrapped twice, with its braces escaped).
        QVERIFY2(
            latex.out.contains(QStringLiteral("\\mathrm{C1.e} &= \\frac{\\mathrm{C1.q}}{\\mathrm{C1.C}}")),
            qPrintable(latex.out));
        QVERIFY2(!latex.out.contains(QStringLiteral("\\{")), qPrintable(latex.out));
    }

    void listShowsParametersWithSiValues()
    {
        const Run r = cli({ QStringLiteral("list"), example("rc-circuit.bgproj"), QStringLiteral("--json") });
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out.toUtf8()).object();
        bool found = false;
        for (const auto& p : root.value(QStringLiteral("parameters")).toArray())
            if (p.toObject().value(QStringLiteral("name")).toString() == QLatin1String("C")) {
                QVERIFY(std::abs(p.toObject().value(QStringLiteral("value")).toDouble() - 1e-3) < 1e-15);
                found = true;
            }
        QVERIFY(found);
    }

    void usageErrorsExitWithTwo()
    {
        QCOMPARE(cli({}).exitCode, 2);
        QCOMPARE(cli({ QStringLiteral("frobnicate") }).exitCode, 2);
        QCOMPARE(cli({ QStringLiteral("run") }).exitCode, 2);
        QCOMPARE(cli({ QStringLiteral("run"), example("rc-circuit.bgproj"), QStringLiteral("--experiment"),
                         QStringLiteral("nope") })
                     .exitCode,
            2);
        QCOMPARE(cli({ QStringLiteral("equations"), example("rc-circuit.bgproj"), QStringLiteral("--format"),
                         QStringLiteral("pdf") })
                     .exitCode,
            2);
        for (const char* verb : { "check", "equations", "list", "run" }) {
            const Run help = cli({ QString::fromLatin1(verb), QStringLiteral("--help") });
            QCOMPARE(help.exitCode, 0);
            QVERIFY(help.out.contains(QStringLiteral("PROJECT")));
        }
    }

    void modelErrorsExitWithOneAndNameTheElement()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("conflict.bgproj"));
        QVERIFY(paynter::test::writeFile(path, R"({"formatVersion": 1, "name": "conflict",
            "elements": [
              {"id": 1, "type": "Se", "name": "Va", "parameters": {"effort": "1"}},
              {"id": 2, "type": "Se", "name": "Vb", "parameters": {"effort": "2"}},
              {"id": 3, "type": "0", "name": "node"},
              {"id": 4, "type": "C", "name": "C1"}],
            "bonds": [
              {"id": 1, "from": {"element": 1}, "to": {"element": 3}},
              {"id": 2, "from": {"element": 2}, "to": {"element": 3}},
              {"id": 3, "from": {"element": 3}, "to": {"element": 4}}]})"));
        const Run r = cli({ QStringLiteral("check"), path });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(
            r.err.contains(path + QStringLiteral(": element 'node': causality conflict")), qPrintable(r.err));
        const Run missing = cli({ QStringLiteral("check"), dir.filePath(QStringLiteral("absent.bgproj")) });
        QCOMPARE(missing.exitCode, 1);
        QVERIFY(!missing.err.isEmpty());
    }

    // `check` validates experiments as `run` would: a misspelt key of a sweep's range is an
    // error with its JSON path, an unknown top-level key a warning; nothing is simulated.
    void checkFindsExperimentSettingsErrors()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("typo.bgproj"));
        QVERIFY(paynter::test::writeFile(path, R"({"formatVersion": 1, "name": "typo",
            "parameters": [{"name": "k", "expression": "100"}],
            "elements": [
              {"id": 1, "type": "Se", "name": "F", "parameters": {"effort": "1"}},
              {"id": 2, "type": "C", "name": "spring", "parameters": {"C": "1/k"}}],
            "bonds": [{"id": 1, "from": {"element": 1}, "to": {"element": 2}}],
            "outputs": [{"name": "x", "quantity": "spring.state"}],
            "experiments": [
              {"name": "static", "kind": "transient", "stop": 0.1},
              {"name": "load", "kind": "parameter_sweep", "analysis": {"experiment": "static", "thread": 2,
                "parameters": [{"name": "k", "form": 50, "to": 200, "points": 4}]}}]})"));
        const Run r = cli({ QStringLiteral("check"), path });
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QStringLiteral("experiment 'load': analysis.parameters[0].from: missing")),
            qPrintable(r.err));
        QVERIFY2(r.err.contains(QStringLiteral("experiment 'load': analysis.thread: warning: unknown field")),
            qPrintable(r.err));
        QVERIFY2(r.out.contains(QStringLiteral(": ok: 2 elements")), qPrintable(r.out));
    }

    // run --threads N makes the run's pool: a Monte Carlo run of 200 samples (no threads setting
    // of its own, so the machine's cores) runs on N threads, the main one included.
    void threadsOptionSizesTheRunsPool()
    {
        if (!QDir(QStringLiteral("/proc/self/task")).exists())
            QSKIP("counts threads through /proc/PID/task (Linux)");
        QTemporaryDir out;
        const auto run = [&](const char* experiment, const char* threads) {
            return peakThreads({ QStringLiteral("run"), example("mass-spring-damper.bgproj"),
                QStringLiteral("--experiment"), QLatin1String(experiment), QStringLiteral("--threads"),
                QLatin1String(threads), QStringLiteral("--out"), out.path() });
        };
        const int alone = run("step", "1"); // a transient: no pool threads, whatever Qt starts
        QVERIFY(alone >= 1);
        QCOMPARE(run("tolerance", "1"), alone);
        QCOMPARE(run("tolerance", "3"), alone + 2);

        for (const char* bad : { "0", "-1", "two" })
            QCOMPARE(cli({ QStringLiteral("run"), example("mass-spring-damper.bgproj"),
                             QStringLiteral("--threads"), QLatin1String(bad) })
                         .exitCode,
                2);
        const Run sharded = cli(
            { QStringLiteral("run"), example("mass-spring-damper.bgproj"), QStringLiteral("--experiment"),
                QStringLiteral("tolerance"), QStringLiteral("--shard"), QStringLiteral("1/2"),
                QStringLiteral("--threads"), QStringLiteral("2"), QStringLiteral("--out"), out.path() });
        QCOMPARE(sharded.exitCode, 2);
        QVERIFY2(sharded.err.contains(QStringLiteral("PAYNTER_THREADS")), qPrintable(sharded.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
