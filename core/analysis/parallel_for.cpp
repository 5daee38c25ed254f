#include "core/analysis/parallel_for.h"

#include <QtGlobal>

#include <algorithm>
#include <thread>
#include <vector>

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
    std::atomic<int> next { 0 };
    std::atomic<int> done { 0 };
    auto work = [&] {
        for (;;) {
            if (cancel && cancel->load())
                return;
            const int i = next.fetch_add(1);
            if (i >= count)
                return;
            task(i);
            done.fetch_add(1);
        }
    };
    const int extra = std::clamp(threads, 1, std::max(1, count)) - 1;
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(extra));
    for (int t = 0; t < extra; ++t)
        pool.emplace_back(work);
    work();
    pool.clear(); // joins
    return done.load() == count;
}

} // namespace paynter::analysis
