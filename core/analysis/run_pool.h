#pragma once
// The pool of threads a caller keeps from one run to the next (paynter-cli over its
// experiments, the editor window over its runs), so that a run's worker threads start once,
// not per run, and go only when the caller does. Each run still gets the size it asks for:
// `threads` given by the caller (paynter-cli --threads), else the experiment's own
// (workerCount: PAYNTER_THREADS, its `threads` setting, the machine's cores); a run that asks
// for another size than the last replaces the pool. One run at a time.
#include "core/analysis/worker_pool.h"
#include "core/model/experiment.h"

#include <memory>
#include <optional>

namespace paynter::analysis {

class RunPool {
public:
    // `threads`: the size of every run's pool; nullopt: each experiment's own.
    explicit RunPool(std::optional<int> threads = std::nullopt);

    // The pool for a run of `experiment`, to pass in kinds::RunContext::pool.
    WorkerPool& forRun(const Experiment& experiment);

private:
    std::optional<int> m_threads;
    std::unique_ptr<WorkerPool> m_pool;
};

} // namespace paynter::analysis
