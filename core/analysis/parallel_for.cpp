#include "core/analysis/parallel_for.h"

#include "core/analysis/worker_pool.h"

#include <QtGlobal>

#include <algorithm>
#include <thread>

namespace paynter::analysis {

int workerCount(const QJsonObject& analysis, QString* note)
{
    const QString fromEnvironment = qEnvironmentVariable("PAYNTER_THREADS");
    if (!fromEnvironment.isEmpty()) {
        bool ok = false;
        const int n = fromEnvironment.trimmed().toInt(&ok);
        if (ok && n > 0)
            return n;
        if (note)
            *note = QStringLiteral("PAYNTER_THREADS='%1' is not a positive integer; ignored")
                        .arg(fromEnvironment);
    }
    const int requested = analysis.value(QStringLiteral("threads")).toInt(0);
    if (requested > 0)
        return requested;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

bool parallelFor(
    int count, int threads, const std::function<void(int)>& task, const std::atomic<bool>* cancel)
{
    WorkerPool pool(threads);
    return pool.parallelFor(count, task, cancel);
}

} // namespace paynter::analysis
