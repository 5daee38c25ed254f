#pragma once
// Runs one experiment of a snapshot of the project on a worker thread, so the window stays
// responsive, and reports the result on the thread that owns the runner; meanwhile live()
// holds the rows computed so far. The same
// runExperiment() as paynter-cli, so the numbers are the CLI's. Cancel stops the solver at
// its next step (a study after the children running); the result is then what was
// computed, marked as stopped (keepStopped); destroying the runner cancels and waits.
// The window's runs share one pool of threads (core/analysis/run_pool.h): a study's workers
// start with the first run that needs them and serve the later ones.
#include "core/analysis/run_pool.h"
#include "core/experiment/live_result.h"
#include "core/experiment/transient.h"

#include <QObject>

#include <atomic>
#include <memory>
#include <thread>

namespace paynter::widgets {

class ExperimentRunner : public QObject {
    Q_OBJECT

public:
    explicit ExperimentRunner(QObject* parent = nullptr);
    ~ExperimentRunner() override;

    bool isRunning() const { return m_running; }
    // What the run has computed so far: a transient's rows, a study's finished points.
    const LiveResult& live() const { return *m_live; }
    // Starts the run; false if one is running already.
    bool start(Project project, const QString& experiment, const QString& sourceDirectory);
    void cancel();

Q_SIGNALS:
    void finished(const QString& experiment, std::shared_ptr<const Result<ExperimentResult>> result);

private:
    void join();

    std::shared_ptr<LiveResult> m_live = std::make_shared<LiveResult>();
    analysis::RunPool m_pools; // used by the worker thread only, one run at a time
    std::thread m_worker;
    std::atomic<bool> m_cancel { false };
    bool m_running = false;
};

} // namespace paynter::widgets
