#pragma once
// One pool of worker threads for a whole run, nested studies included (a sweep of Monte Carlo
// runs, a workspace of sweeps). The outermost study makes it (or the caller, through
// kinds::RunContext::pool) and every level below runs its tasks on it: a parallelFor issued
// from inside a task starts no thread, its tasks are taken by the threads already working (the
// caller among them; a thread that waits for the last tasks of its own call helps with the calls
// nested in them, never with unrelated work, so its stack is no deeper than the nesting), so a
// run never has more threads than the pool's size however deep its studies nest.
//
// Tasks are handed out in index order and each writes only its own slot of a result, so the
// results never depend on the pool's size or on which thread ran which task.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace paynter::analysis {

class WorkerPool {
public:
    // At most `threads` threads run tasks at once: the thread that calls parallelFor and up to
    // threads - 1 workers, started when first needed (a pool that runs nothing starts none).
    explicit WorkerPool(int threads);
    ~WorkerPool(); // joins the workers
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int size() const { return m_size; }
    // Workers started so far (at most size() - 1).
    int workersStarted() const;

    // Calls task(i) for every i in [0, count) and returns when all have finished; the calling
    // thread runs tasks too. Safe to call from inside a task (of this pool). Once `cancel` is
    // set no new task of this call starts. Returns false when cancelled before every task ran.
    // An exception thrown by a task stops the call's remaining tasks and is rethrown here.
    bool parallelFor(
        int count, const std::function<void(int)>& task, const std::atomic<bool>* cancel = nullptr);

private:
    struct Batch; // one parallelFor call

    // Claims and runs one task: for a thread waiting for `waitingFor`, of that call or of the
    // newest call nested in its tasks; for an idle worker (`waitingFor` null), of the newest open
    // call (the most deeply nested, so started studies finish first). Returns false when there
    // is none to claim. `lock` holds m_mutex; released while the task runs.
    bool runOneTask(std::unique_lock<std::mutex>& lock, Batch* waitingFor);
    Batch* claimable(Batch* waitingFor) const; // with m_mutex held
    void startWorkersFor(int count); // with m_mutex held
    void workerLoop();

    const int m_size;
    mutable std::mutex m_mutex;
    std::condition_variable m_changed; // a call opened, a task finished, or the pool stops
    std::vector<Batch*> m_open; // calls with tasks not yet claimed, in the order they opened
    std::vector<std::thread> m_workers;
    bool m_stopping = false;
    // The call whose task this thread is running (null outside tasks): the parent of the calls
    // it opens. Bookkeeping of the thread's own stack, not shared state.
    static thread_local Batch* s_running;
};

} // namespace paynter::analysis
