// One worker pool serves a whole run: nested parallel loops (a sweep of Monte Carlo runs) run
// on the threads the outermost level has, never more, and give the results of one thread.
#include "core/analysis/run_pool.h"
#include "core/analysis/worker_pool.h"
#include "core/io/result_files.h"
#include "core/kinds/run_experiment.h"
#include "study_projects.h"
#include "support/testsupport.h"

#include <QDir>
#include <QTest>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

using namespace paynter;

namespace {

// The threads that ran tasks, collected under a lock.
class TaskThreads {
public:
    void record()
    {
        const std::lock_guard lock(m_mutex);
        m_ids.insert(std::this_thread::get_id());
    }
    std::size_t count() const
    {
        const std::lock_guard lock(m_mutex);
        return m_ids.size();
    }

private:
    mutable std::mutex m_mutex;
    std::set<std::thread::id> m_ids;
};

// The threads of this process now (Linux: the entries of /proc/self/task), 0 elsewhere.
int processThreads()
{
    return static_cast<int>(
        QDir(QStringLiteral("/proc/self/task")).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size());
}

// Samples the process's thread count until stopped; peak() is the most it saw.
class ThreadCountWatcher {
public:
    ThreadCountWatcher()
        : m_thread([this] {
            while (!m_stop.load()) {
                m_peak.store(std::max(m_peak.load(), processThreads()));
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            }
        })
    {
    }
    ~ThreadCountWatcher() { stop(); }
    void stop()
    {
        m_stop.store(true);
        if (m_thread.joinable())
            m_thread.join();
    }
    int peak() const { return m_peak.load(); }

private:
    std::atomic<bool> m_stop { false };
    std::atomic<int> m_peak { 0 };
    std::thread m_thread;
};

// The most threads the process had besides the caller while `run` ran (the watcher's own not
// counted).
int peakExtraThreads(const std::function<void()>& run)
{
    const int before = processThreads();
    ThreadCountWatcher watcher;
    run();
    watcher.stop();
    return watcher.peak() - (before + 1);
}

// A sweep of the spring's force over 4 values whose child is a Monte Carlo run of 24 samples
// of the spring's compliance: two levels of studies, both asking for `threads` threads.
Project sweepOfMonteCarloRuns(int threads)
{
    return test::springProject(QStringLiteral(R"({ "name": "mc", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": 24, "seed": 3, "threads": %1,
        "parameters": [ { "name": "spring.C", "tolerance": "10%", "distribution": "normal" } ] } },
    { "name": "sweep", "kind": "parameter_sweep",
      "analysis": { "experiment": "mc", "threads": %1,
        "parameters": [ { "name": "F", "values": [2, 4, 6, 8] } ] } })")
                                   .arg(threads));
}

} // namespace

class TestWorkerPool : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void nestedLoopsRunOnThePoolsThreadsOnly()
    {
        analysis::WorkerPool pool(2);
        TaskThreads threads;
        constexpr int outer = 4, middle = 6, inner = 5;
        std::vector<std::atomic<int>> runs(outer * middle * inner);
        const bool complete = pool.parallelFor(outer, [&](int i) {
            pool.parallelFor(middle, [&](int j) {
                pool.parallelFor(inner, [&](int k) {
                    threads.record();
                    std::this_thread::sleep_for(std::chrono::microseconds(300));
                    runs[static_cast<std::size_t>((i * middle + j) * inner + k)].fetch_add(1);
                });
            });
        });
        QVERIFY(complete);
        for (const auto& r : runs)
            QCOMPARE(r.load(), 1);
        QVERIFY2(
            threads.count() <= 2, qPrintable(QStringLiteral("%1 threads ran tasks").arg(threads.count())));
        QCOMPARE(pool.workersStarted(), 1);
    }

    void aPoolOfOneRunsEverythingOnTheCaller()
    {
        analysis::WorkerPool pool(1);
        TaskThreads threads;
        int ran = 0;
        pool.parallelFor(3, [&](int) {
            pool.parallelFor(4, [&](int) {
                threads.record();
                ++ran;
            });
        });
        QCOMPARE(ran, 12);
        QCOMPARE(threads.count(), std::size_t { 1 });
        QCOMPARE(pool.workersStarted(), 0);
    }

    void noMoreWorkersThanTasks()
    {
        analysis::WorkerPool pool(8);
        std::atomic<int> ran { 0 };
        pool.parallelFor(3, [&](int) { ran.fetch_add(1); });
        QCOMPARE(ran.load(), 3);
        QVERIFY(pool.workersStarted() <= 2);
    }

    void aStopKeepsNewTasksFromStarting()
    {
        analysis::WorkerPool pool(2);
        std::atomic<bool> cancel { false };
        std::atomic<int> ran { 0 };
        const bool complete = pool.parallelFor(
            1000,
            [&](int i) {
                ran.fetch_add(1);
                if (i == 10)
                    cancel.store(true);
            },
            &cancel);
        QVERIFY(!complete);
        QVERIFY2(ran.load() < 1000, qPrintable(QString::number(ran.load())));
    }

    void aTasksExceptionReachesTheCaller()
    {
        analysis::WorkerPool pool(2);
        bool caught = false;
        try {
            pool.parallelFor(20, [&](int i) {
                if (i == 5)
                    throw std::runtime_error("task 5");
            });
        } catch (const std::runtime_error& e) {
            caught = QByteArray(e.what()) == "task 5";
        }
        QVERIFY(caught);
        std::atomic<int> ran { 0 }; // the pool still works
        pool.parallelFor(4, [&](int) { ran.fetch_add(1); });
        QCOMPARE(ran.load(), 4);
    }

    // A sweep of Monte Carlo runs with threads = 2 at both levels: today's per-level threads
    // would run 2 Monte Carlo runs of 2 threads each at once; one pool keeps it at 2.
    void aNestedStudyRunsOnTheOutermostLevelsThreads()
    {
        if (processThreads() == 0)
            QSKIP("counts threads through /proc/self/task (Linux)");
        const Project two = sweepOfMonteCarloRuns(2);
        std::optional<Result<ExperimentResult>> parallel;
        const int extra = peakExtraThreads(
            [&] { parallel = runExperiment(two, *two.experiment(QStringLiteral("sweep"))); });
        QVERIFY2(parallel->ok(), qPrintable(parallel->errorText()));
        QVERIFY2(extra <= 1, qPrintable(QStringLiteral("%1 threads besides the caller").arg(extra)));

        const Project one = sweepOfMonteCarloRuns(1);
        auto serial = runExperiment(one, *one.experiment(QStringLiteral("sweep")));
        QVERIFY2(serial.ok(), qPrintable(serial.errorText()));
        QCOMPARE(io::resultCsv(parallel->value()), io::resultCsv(serial.value()));
        QVERIFY(!serial->columns.empty());
    }

    // The caller's pool (kinds::RunContext::pool) serves the run: a study given one starts no
    // pool of its own, whatever its `threads` setting says.
    void aRunUsesTheCallersPool()
    {
        if (processThreads() == 0)
            QSKIP("counts threads through /proc/self/task (Linux)");
        const Project p = sweepOfMonteCarloRuns(8);
        std::optional<Result<ExperimentResult>> r;
        const int extra = peakExtraThreads([&] {
            analysis::WorkerPool pool(2);
            r = runExperiment(
                kinds::RunContext { .project = p, .pool = &pool }, *p.experiment(QStringLiteral("sweep")));
        });
        QVERIFY2(r->ok(), qPrintable(r->errorText()));
        QVERIFY2(extra <= 1, qPrintable(QStringLiteral("%1 threads besides the caller").arg(extra)));
        const Project serial = sweepOfMonteCarloRuns(1);
        auto s = runExperiment(serial, *serial.experiment(QStringLiteral("sweep")));
        QVERIFY2(s.ok(), qPrintable(s.errorText()));
        QCOMPARE(io::resultCsv(r->value()), io::resultCsv(s.value()));
    }

    // A caller that runs one experiment after another keeps one pool (RunPool): the worker the
    // first run started serves the second, which starts none; a run asking for another size
    // gets a pool of that size.
    void aRunPoolKeepsItsThreadsFromRunToRun()
    {
        if (processThreads() == 0)
            QSKIP("counts threads through /proc/self/task (Linux)");
        const Project p = sweepOfMonteCarloRuns(2);
        const Experiment& sweep = *p.experiment(QStringLiteral("sweep"));
        const int before = processThreads();
        analysis::RunPool pools;
        analysis::WorkerPool* first = &pools.forRun(sweep);
        auto r1 = runExperiment(kinds::RunContext { .project = p, .pool = first }, sweep);
        QVERIFY2(r1.ok(), qPrintable(r1.errorText()));
        QCOMPARE(first->workersStarted(), 1);
        QCOMPARE(processThreads(), before + 1); // the worker waits for the next run
        analysis::WorkerPool* second = &pools.forRun(sweep);
        QCOMPARE(second, first);
        std::optional<Result<ExperimentResult>> r2;
        const int extra = peakExtraThreads(
            [&] { r2 = runExperiment(kinds::RunContext { .project = p, .pool = second }, sweep); });
        QVERIFY2(r2->ok(), qPrintable(r2->errorText()));
        QCOMPARE(extra, 0); // the kept worker was there before; no new one
        QCOMPARE(second->workersStarted(), 1);
        QCOMPARE(io::resultCsv(r2->value()), io::resultCsv(r1.value()));

        const Project three = sweepOfMonteCarloRuns(3);
        QCOMPARE(pools.forRun(*three.experiment(QStringLiteral("sweep"))).size(), 3);
        QCOMPARE(processThreads(), before); // the pool of 2 went with its worker
        analysis::RunPool single(1); // a caller's size comes before the experiment's threads
        QCOMPARE(single.forRun(sweep).size(), 1);
    }
};

QTEST_GUILESS_MAIN(TestWorkerPool)
#include "test_worker_pool.moc"
