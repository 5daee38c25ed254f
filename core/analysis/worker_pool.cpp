#include "core/analysis/worker_pool.h"

#include <algorithm>

namespace paynter::analysis {

struct WorkerPool::Batch {
    int count = 0;
    const std::function<void(int)>* task = nullptr;
    const std::atomic<bool>* cancel = nullptr;
    int claimed = 0; // tasks handed out so far (the next index)
    int finished = 0; // tasks that ran, or were skipped after a stop
    int ran = 0;
    std::exception_ptr failure {};
    Batch* parent = nullptr; // the call in whose task this one was opened

    // Whether this call was opened, at any depth, inside a task of `ancestor`.
    bool isWithin(const Batch* ancestor) const
    {
        for (const Batch* b = parent; b; b = b->parent)
            if (b == ancestor)
                return true;
        return false;
    }
};

thread_local WorkerPool::Batch* WorkerPool::s_running = nullptr;

WorkerPool::WorkerPool(int threads)
    : m_size(std::max(1, threads))
{
}

WorkerPool::~WorkerPool()
{
    {
        const std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_changed.notify_all();
    for (std::thread& worker : m_workers)
        worker.join();
}

int WorkerPool::workersStarted() const
{
    const std::lock_guard lock(m_mutex);
    return static_cast<int>(m_workers.size());
}

void WorkerPool::startWorkersFor(int count)
{
    // No more workers than the call has tasks besides the caller's own, nor than the pool allows.
    const auto wanted = static_cast<std::size_t>(std::clamp(count - 1, 0, m_size - 1));
    while (m_workers.size() < wanted)
        m_workers.emplace_back([this] { workerLoop(); });
}

WorkerPool::Batch* WorkerPool::claimable(Batch* waitingFor) const
{
    if (!waitingFor)
        return m_open.empty() ? nullptr : m_open.back();
    if (waitingFor->claimed < waitingFor->count)
        return waitingFor;
    for (auto it = m_open.rbegin(); it != m_open.rend(); ++it)
        if ((*it)->isWithin(waitingFor))
            return *it;
    return nullptr;
}

bool WorkerPool::runOneTask(std::unique_lock<std::mutex>& lock, Batch* waitingFor)
{
    Batch* batch = claimable(waitingFor);
    if (!batch)
        return false;
    const int index = batch->claimed++;
    if (batch->claimed == batch->count)
        std::erase(m_open, batch);
    const bool skip = batch->failure || (batch->cancel && batch->cancel->load());
    bool ran = false;
    std::exception_ptr failure;
    if (!skip) {
        lock.unlock();
        Batch* const outer = s_running;
        s_running = batch;
        try {
            (*batch->task)(index);
            ran = true;
        } catch (...) {
            failure = std::current_exception();
        }
        s_running = outer;
        lock.lock();
    }
    if (ran)
        ++batch->ran;
    if (failure && !batch->failure)
        batch->failure = failure;
    ++batch->finished;
    if (batch->finished == batch->count)
        m_changed.notify_all();
    return true;
}

void WorkerPool::workerLoop()
{
    std::unique_lock lock(m_mutex);
    while (!m_stopping)
        if (!runOneTask(lock, nullptr))
            m_changed.wait(lock);
}

bool WorkerPool::parallelFor(int count, const std::function<void(int)>& task, const std::atomic<bool>* cancel)
{
    if (count <= 0)
        return true;
    Batch batch { .count = count, .task = &task, .cancel = cancel, .parent = s_running };
    std::unique_lock lock(m_mutex);
    startWorkersFor(count);
    m_open.push_back(&batch);
    m_changed.notify_all();
    // Run this call's tasks; when they are all handed out, help with the calls nested in its
    // tasks still running elsewhere instead of idling, until the last of ours finishes.
    while (batch.finished < batch.count)
        if (!runOneTask(lock, &batch))
            m_changed.wait(lock);
    lock.unlock();
    if (batch.failure)
        std::rethrow_exception(batch.failure);
    return batch.ran == batch.count;
}

} // namespace paynter::analysis
