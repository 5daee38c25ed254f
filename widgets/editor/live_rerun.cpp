#include "widgets/editor/live_rerun.h"
#include "core/kinds/run_experiment.h"

#include <QMetaObject>

namespace paynter::widgets {

LiveRerun::LiveRerun(QObject* parent)
    : QObject(parent)
    , m_worker([this] { work(); })
{
}

LiveRerun::~LiveRerun()
{
    {
        const std::lock_guard lock(m_mutex);
        m_stopping = true;
        m_pending.reset();
        if (m_runningCancel)
            *m_runningCancel = true;
    }
    m_wake.notify_one();
    m_worker.join();
}

void LiveRerun::request(Project project, const QString& experiment, QMap<QString, QString> overrides,
    const QString& sourceDirectory, bool withBaseline)
{
    Request r { ++m_newest, std::move(project), experiment, std::move(overrides), sourceDirectory,
        withBaseline, {}, std::make_shared<LiveResult>() };
    r.since.start();
    m_newestLive = r.live; // a fresh one: the run it replaces may still be writing the old
    m_outstanding = true;
    {
        const std::lock_guard lock(m_mutex);
        if (m_pending)
            ++m_droppedRequests;
        m_pending = std::move(r);
        if (m_runningCancel && !*m_runningCancel) {
            *m_runningCancel = true; // its result would be stale
            ++m_cancelledRuns;
        }
    }
    m_wake.notify_one();
}

void LiveRerun::cancel()
{
    ++m_newest; // no request has this number: whatever is going is stale
    m_outstanding = false;
    const std::lock_guard lock(m_mutex);
    m_pending.reset();
    if (m_runningCancel && !*m_runningCancel) {
        *m_runningCancel = true;
        ++m_cancelledRuns;
    }
}

void LiveRerun::work()
{
    for (;;) {
        Request r;
        auto cancelled = std::make_shared<std::atomic<bool>>(false);
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [this] { return m_stopping || m_pending; });
            if (m_stopping)
                return;
            r = std::move(*m_pending);
            m_pending.reset();
            m_runningCancel = cancelled;
        }
        const auto run = [&](const QMap<QString, QString>& overrides, LiveResult* live) {
            if (const Experiment* e = r.project.experiment(r.experiment)) {
                // A transient is compiled once per project state and experiment; a slider's
                // next value then changes only the parameter values (RepeatedTransient).
                if (!(m_compiledProject == r.project) || m_compiledExperiment != r.experiment
                    || m_compiledSource != r.sourceDirectory || m_compiledNames != overrides.keys()) {
                    m_compiled = RepeatedTransient::prepare(r.project, *e, overrides, r.sourceDirectory);
                    m_compiledProject = r.project;
                    m_compiledExperiment = r.experiment;
                    m_compiledSource = r.sourceDirectory;
                    m_compiledNames = overrides.keys();
                }
                if (m_compiled)
                    if (auto reused = m_compiled->run(overrides, cancelled.get(), live))
                        return std::make_shared<const Result<ExperimentResult>>(std::move(*reused));
                return std::make_shared<const Result<ExperimentResult>>(
                    runExperiment(r.project, *e, overrides, cancelled.get(), r.sourceDirectory, live));
            }
            return std::make_shared<const Result<ExperimentResult>>(Result<ExperimentResult>::failure(
                QStringLiteral("experiment '%1'").arg(r.experiment), QStringLiteral("no such experiment")));
        };
        std::shared_ptr<const Result<ExperimentResult>> baseline;
        if (r.withBaseline)
            baseline = run({}, nullptr);
        std::shared_ptr<const Result<ExperimentResult>> result;
        if (!*cancelled)
            result = run(r.overrides, r.live.get());
        {
            const std::lock_guard lock(m_mutex);
            m_runningCancel.reset();
            if (m_stopping)
                return;
        }
        if (*cancelled)
            continue; // a newer request is pending (or none is wanted)
        // Back on the GUI thread; the destructor joins this thread before `this` goes, and a
        // queued call to a destroyed receiver is discarded.
        QMetaObject::invokeMethod(
            this,
            [this, number = r.number, experiment = r.experiment, overrides = r.overrides, result, baseline,
                since = r.since] {
                if (number != m_newest)
                    return; // superseded while it was on its way
                m_outstanding = false;
                Q_EMIT finished(experiment, overrides, result, baseline, since);
            },
            Qt::QueuedConnection);
    }
}

} // namespace paynter::widgets
