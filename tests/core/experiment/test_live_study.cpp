// A live view of a study (sweep, Monte Carlo, variants, workspace, sensitivity) is handed, child by
// child, a partial result shaped like the final one: it grows one point at a time and the
// last one published equals the final result byte for byte (CSV, JSON and tables). A study
// stopped part way keeps the points it finished, marked as stopped; so does a transient.
#include "core/analysis/study_projects.h"
#include "core/experiment/live_result.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"
#include "support/testsupport.h"

#include <QTest>

#include <thread>

using namespace paynter;

namespace {

const QString kStudies = QStringLiteral(R"(
    { "name": "sweep_F", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "threads": 2, "parameters": [ { "name": "F", "values": [1, 2, 3, 4, 5, 6, 7, 8] } ] } },
    { "name": "sweep_one_thread", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "threads": 1, "parameters": [ { "name": "F", "values": [1, 2, 3, 4, 5, 6, 7, 8] } ] } },
    { "name": "tolerance", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": 6, "seed": 3, "threads": 2, "output": "displacement",
                    "parameters": [ { "name": "k", "tolerance": "20%", "distribution": "uniform" } ] } },
    { "name": "compare", "kind": "variants",
      "analysis": { "experiment": "static", "output": "displacement", "threads": 2, "variants": [
        { "name": "nominal" }, { "name": "soft", "parameters": { "k": "50" } }, { "name": "stiff", "parameters": { "k": "400" } } ] } },
    { "name": "push_y", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "parameters": { "F": "4", "k": "50" },
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "stroke", "kind": "stroke", "output": "displacement" } ] },
    { "name": "reach", "kind": "workspace",
      "analysis": { "threads": 1, "axes": [
        { "axis": "x", "experiment": "static", "metric": "deflection", "symmetric": true, "unit": "mm" },
        { "axis": "y", "experiment": "push_y", "metric": "stroke", "unit": "um" } ] } },
    { "name": "tornado", "kind": "sensitivity",
      "analysis": { "experiment": "static", "method": "finite-difference", "threads": 2, "parameters": ["F", "k", "b"] } },
    { "name": "long", "kind": "transient", "stop": 2000, "outputInterval": 0.01,
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 } })");

struct Seen {
    std::vector<ExperimentResult> partials;
    std::vector<RunProgress> progress;
};

// Runs `name` with a live view that keeps every partial result it is handed.
Result<ExperimentResult> runWatched(const Project& project, const QString& name, Seen& seen, LiveResult& live,
    const std::atomic<bool>* cancel = nullptr)
{
    live.setPublishInterval(std::chrono::milliseconds(0)); // every child publishes
    live.setObserver([&seen](const ExperimentResult& partial, const RunProgress& progress) {
        seen.partials.push_back(partial);
        seen.progress.push_back(progress);
    });
    return runExperiment(project, *project.experiment(name), {}, cancel, {}, &live);
}

} // namespace

class TestLiveStudy : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void everyKindGrowsAndEndsAtTheResult_data()
    {
        QTest::addColumn<QString>("experiment");
        QTest::addColumn<int>("children");
        QTest::newRow("parameter_sweep") << QStringLiteral("sweep_F") << 8;
        QTest::newRow("monte_carlo") << QStringLiteral("tolerance") << 6;
        QTest::newRow("variants") << QStringLiteral("compare") << 3;
        QTest::newRow("workspace") << QStringLiteral("reach") << 2;
        QTest::newRow("sensitivity") << QStringLiteral("tornado") << 6; // a pair of runs per parameter
    }

    void everyKindGrowsAndEndsAtTheResult()
    {
        QFETCH(QString, experiment);
        QFETCH(int, children);
        const Project p = test::springProject(kStudies);
        Seen seen;
        LiveResult live;
        auto result = runWatched(p, experiment, seen, live);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        QCOMPARE(static_cast<int>(seen.partials.size()), children);
        for (int i = 0; i < children; ++i) {
            const auto k = static_cast<std::size_t>(i);
            QCOMPARE(seen.progress[k].finished, i + 1);
            QCOMPARE(seen.progress[k].total, children);
            QVERIFY(std::abs(seen.progress[k].fraction - (i + 1.0) / children) < 1e-12);
            QCOMPARE(seen.partials[k].experiment, experiment);
            QCOMPARE(seen.partials[k].kind, result->kind);
        }
        QVERIFY(test::sameResultFiles(seen.partials.back(), result.value()));
        QVERIFY(test::sameResultFiles(live.snapshot(), result.value()));
        QVERIFY(!wasStopped(live.snapshot()));
        const RunProgress end = live.progress();
        QCOMPARE(end.finished, children);
        QCOMPARE(end.fraction, 1.0);
        QCOMPARE(end.remainingSeconds, 0.0);
    }

    void aSweepGrowsPointByPoint()
    {
        // One point per row: each partial has one row more, and its rows are rows of the
        // final table (the points finished, in the sweep's order).
        const Project p = test::springProject(kStudies);
        Seen seen;
        LiveResult live;
        auto result = runWatched(p, QStringLiteral("sweep_F"), seen, live);
        QVERIFY2(result.ok(), qPrintable(result.errorText()));
        for (std::size_t i = 0; i < seen.partials.size(); ++i) {
            const ExperimentResult& partial = seen.partials[i];
            QCOMPARE(partial.independent.size(), i + 1);
            QCOMPARE(partial.columns.size(), result->columns.size());
            for (std::size_t r = 0; r < partial.independent.size(); ++r) {
                const auto at = std::find(
                    result->independent.begin(), result->independent.end(), partial.independent[r]);
                QVERIFY(at != result->independent.end());
                const auto row = static_cast<std::size_t>(at - result->independent.begin());
                for (std::size_t c = 0; c < partial.columns.size(); ++c)
                    QCOMPARE(partial.columns[c].values[r], result->columns[c].values[row]);
                if (r > 0)
                    QVERIFY(partial.independent[r] > partial.independent[r - 1]);
            }
        }
    }

    void aStoppedSweepKeepsTheFinishedPoints()
    {
        // One thread hands out points in order; the observer stops the run as the third
        // finishes, so exactly points 1-3 exist and they are the full run's first three.
        const Project p = test::springProject(kStudies);
        auto full = runExperiment(p, *p.experiment(QStringLiteral("sweep_one_thread")));
        QVERIFY2(full.ok(), qPrintable(full.errorText()));
        std::atomic<bool> cancel { false };
        LiveResult live;
        live.setPublishInterval(std::chrono::milliseconds(0));
        live.setObserver([&cancel](const ExperimentResult&, const RunProgress& progress) {
            if (progress.finished == 3)
                cancel = true;
        });
        auto stopped
            = runExperiment(p, *p.experiment(QStringLiteral("sweep_one_thread")), {}, &cancel, {}, &live);
        QVERIFY(!stopped.ok());
        QVERIFY(stopped.errorText().contains(QStringLiteral("cancelled")));
        auto kept = keepStopped(stopped, &cancel, live);
        QVERIFY2(kept.ok(), qPrintable(kept.errorText()));
        QVERIFY(wasStopped(kept.value()));
        QCOMPARE(kept->details.value(QStringLiteral("finished")).toInt(), 3);
        QCOMPARE(kept->details.value(QStringLiteral("total")).toInt(), 8);
        QVERIFY(kept->notes.toString().contains(QStringLiteral("stopped after 3 of 8 points")));
        QCOMPARE(
            kept->independent, std::vector<double>(full->independent.begin(), full->independent.begin() + 3));
        for (std::size_t c = 0; c < kept->columns.size(); ++c)
            QCOMPARE(kept->columns[c].values,
                std::vector<double>(full->columns[c].values.begin(), full->columns[c].values.begin() + 3));
        // Not stopped by the user: a failure stays a failure.
        std::atomic<bool> notSet { false };
        QVERIFY(!keepStopped(stopped, &notSet, live).ok());
    }

    void aStoppedTransientKeepsItsRows()
    {
        const Project p = test::springProject(kStudies);
        const Experiment& longRun = *p.experiment(QStringLiteral("long"));
        std::atomic<bool> cancel { false };
        LiveResult live;
        std::optional<Result<ExperimentResult>> stopped;
        std::thread worker([&] { stopped = runExperiment(p, longRun, {}, &cancel, {}, &live); });
        while (live.rows() < 200 && !stopped)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const RunProgress midway = live.progress();
        cancel = true;
        worker.join();
        QVERIFY(stopped && !stopped->ok());
        QVERIFY(midway.simulatedTime > 0.0 && midway.simulatedTime < 2000.0);
        QVERIFY(std::abs(midway.fraction - midway.simulatedTime / 2000.0) < 1e-12);
        QVERIFY(midway.remainingSeconds > 0.0);
        auto kept = keepStopped(*stopped, &cancel, live);
        QVERIFY2(kept.ok(), qPrintable(kept.errorText()));
        QVERIFY(wasStopped(kept.value()));
        const std::size_t rows = kept->independent.size();
        QVERIFY(rows >= 200 && rows < 200001);
        QVERIFY(kept->notes.toString().contains(QStringLiteral("stopped at time")));
        // The rows kept are those of an uninterrupted run of the same span.
        Experiment shorter = longRun;
        shorter.stop = kept->independent.back();
        auto reference = runExperiment(p, shorter);
        QVERIFY2(reference.ok(), qPrintable(reference.errorText()));
        QCOMPARE(reference->independent.size(), rows);
        for (std::size_t r = 0; r < rows; r += rows / 10)
            QVERIFY(
                test::closeRelative(kept->columns[0].values[r], reference->columns[0].values[r], 1e-6, 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestLiveStudy)
#include "test_live_study.moc"
