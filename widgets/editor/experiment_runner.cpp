#include "widgets/editor/experiment_runner.h"
#include "core/kinds/run_experiment.h"

#include <QMetaObject>

namespace paynter::widgets {

ExperimentRunner::ExperimentRunner(QObject* parent)
    : QObject(parent)
{
}

ExperimentRunner::~ExperimentRunner()
{
    cancel();
    join();
}

bool ExperimentRunner::start(Project project, const QString& experiment, const QString& sourceDirectory)
{
    if (m_running)
        return false;
    join();
    m_running = true;
    m_cancel = false;
    m_live = std::make_shared<LiveResult>(); // a fresh one: the last run's view may still read the old
    m_worker = std::thread([this, live = m_live, project = std::move(project), experiment, sourceDirectory] {
        std::shared_ptr<const Result<ExperimentResult>> result;
        if (const Experiment* e = project.experiment(experiment)) {
            const kinds::RunContext context { .project = project,
                .cancel = &m_cancel,
                .sourceDirectory = sourceDirectory,
                .live = live.get(),
                .pool = &m_pools.forRun(*e) };
            // A stopped run keeps what it computed (marked as stopped), as the live view showed it.
            result = std::make_shared<const Result<ExperimentResult>>(
                keepStopped(runExperiment(context, *e), &m_cancel, *live));
        } else {
            result = std::make_shared<const Result<ExperimentResult>>(Result<ExperimentResult>::failure(
                QStringLiteral("experiment '%1'").arg(experiment), QStringLiteral("no such experiment")));
        }
        // Back on the runner's thread; the destructor joins before `this` goes, so it is alive.
        QMetaObject::invokeMethod(
            this,
            [this, experiment, result] {
                m_running = false;
                Q_EMIT finished(experiment, result);
            },
            Qt::QueuedConnection);
    });
    return true;
}

void ExperimentRunner::cancel()
{
    m_cancel = true;
}

void ExperimentRunner::join()
{
    if (m_worker.joinable())
        m_worker.join();
}

} // namespace paynter::widgets
