// The window's runs share one pool of threads: a study's worker starts with the first run
// that needs one and serves the next run too, instead of starting and joining threads per
// run (widgets/editor/experiment_runner, core/analysis/run_pool).
#include "core/analysis/study_projects.h"
#include "support/editor_support.h"
#include "widgets/editor/editor_window.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
using namespace paynter::widgets;

namespace {

// The threads of this process now (Linux: the entries of /proc/self/task), 0 elsewhere.
int processThreads()
{
    return static_cast<int>(
        QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size());
}

// The spring with a sweep of four forces over its transient, on two threads.
QString writeSweepProject(const QTemporaryDir& dir)
{
    const QString path = dir.filePath(QStringLiteral("spring.bgproj"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly)
        || file.write(test::springProjectJson(QStringLiteral(R"({ "name": "sweep", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "threads": 2,
        "parameters": [ { "name": "F", "values": [2, 4, 6, 8] } ] } })")))
            < 0)
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

} // namespace

class TestExperimentRunner : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void runsOfTheWindowShareOnePool()
    {
        if (processThreads() == 0)
            QSKIP("counts threads through /proc/self/task (Linux)");
        QTemporaryDir dir;
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(writeSweepProject(dir)));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        const auto runWithF5 = [&](const char* experiment) {
            test::selectExperiment(window, QLatin1String(experiment));
            finished.clear();
            QTest::keyClick(&window, Qt::Key_F5);
            QVERIFY(finished.wait(60000));
            QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        };
        // A transient first, so whatever the window starts for a run and its plot is there.
        runWithF5("static");
        QTest::qWait(200);
        const int settled = processThreads();
        runWithF5("sweep");
        // The runner's thread ends; the pool's worker stays for the next run.
        QTRY_COMPARE(processThreads(), settled + 1);
        runWithF5("sweep");
        QTest::qWait(200);
        QCOMPARE(processThreads(), settled + 1);
    }
};

QTEST_MAIN(TestExperimentRunner)
#include "test_experiment_runner.moc"
