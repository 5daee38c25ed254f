#pragma once
// Reruns one experiment again and again as a slider moves: each request (the project, the
// experiment, the parameter overrides of the slider's value) supersedes the one before. A
// run still going when a newer request comes is cancelled at its next solver step, a
// request that never started is dropped, and only the newest request's result is reported,
// on the thread that owns the rerunner, with the clock started when that request was made. A
// request can ask for a baseline too, the run without the overrides before the one with them
// (the window has nothing yet to draw faint under the slider's curve). One worker thread does
// the runs; destroying the rerunner cancels and joins it. While the newest request's run goes,
// newestLive() holds what it has computed so far (rows, or a study's finished points).
#include "core/experiment/live_result.h"
#include "core/experiment/repeated_transient.h"
#include "core/experiment/transient.h"

#include <QElapsedTimer>
#include <QObject>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace paynter::widgets {

class LiveRerun : public QObject {
    Q_OBJECT

public:
    explicit LiveRerun(QObject* parent = nullptr);
    ~LiveRerun() override;

    void request(Project project, const QString& experiment, QMap<QString, QString> overrides,
        const QString& sourceDirectory, bool withBaseline = false);
    // Forgets the newest request: nothing more is reported until the next one.
    void cancel();
    bool isBusy() const { return m_outstanding; }
    // The growing result of the newest request's run (not of its baseline); nullptr before any.
    const LiveResult* newestLive() const { return m_newestLive.get(); }
    int cancelledRuns() const { return m_cancelledRuns; } // superseded while running
    int droppedRequests() const { return m_droppedRequests; } // superseded before they started

Q_SIGNALS:
    // `baseline` is null unless the request asked for one.
    void finished(const QString& experiment, const QMap<QString, QString>& overrides,
        std::shared_ptr<const Result<ExperimentResult>> result,
        std::shared_ptr<const Result<ExperimentResult>> baseline, const QElapsedTimer& sinceRequest);

private:
    struct Request {
        quint64 number = 0;
        Project project;
        QString experiment;
        QMap<QString, QString> overrides;
        QString sourceDirectory;
        bool withBaseline = false;
        QElapsedTimer since;
        std::shared_ptr<LiveResult> live;
    };
    void work();

    // The worker thread's compiled transient, for the project and experiment it was made for.
    std::optional<RepeatedTransient> m_compiled;
    Project m_compiledProject;
    QString m_compiledExperiment;
    QString m_compiledSource;
    QStringList m_compiledNames; // of the overrides it was compiled with

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<Request> m_pending; // guarded by m_mutex
    std::shared_ptr<std::atomic<bool>> m_runningCancel; // of the run going, guarded by m_mutex
    bool m_stopping = false; // guarded by m_mutex
    quint64 m_newest = 0; // the number of the newest request (GUI thread)
    std::shared_ptr<LiveResult> m_newestLive; // of the newest request (GUI thread; its run writes it)
    bool m_outstanding = false; // the newest request is not reported yet (GUI thread)
    std::atomic<int> m_cancelledRuns { 0 };
    int m_droppedRequests = 0; // GUI thread
    std::thread m_worker;
};

} // namespace paynter::widgets
