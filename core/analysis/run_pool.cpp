#include "core/analysis/run_pool.h"

#include "core/analysis/parallel_for.h"

namespace paynter::analysis {

RunPool::RunPool(std::optional<int> threads)
    : m_threads(threads)
{
}

WorkerPool& RunPool::forRun(const Experiment& experiment)
{
    const int size = m_threads ? *m_threads : workerCount(experiment.analysis);
    if (!m_pool || m_pool->size() != size) {
        m_pool.reset(); // its workers end before the new pool's start: never more than `size` at once
        m_pool = std::make_unique<WorkerPool>(size);
    }
    return *m_pool;
}

} // namespace paynter::analysis
