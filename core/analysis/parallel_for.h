#pragma once
// How many threads an analysis runs on, and a one-off parallel loop for a caller without a
// pool (core/analysis/worker_pool.h serves a whole run). Each task writes only its own slot of
// a result vector, so the results never depend on how many threads ran them or in which order.
#include <QJsonObject>
#include <QString>

#include <atomic>
#include <functional>

namespace paynter::analysis {

// How many worker threads an analysis uses: the environment variable PAYNTER_THREADS when
// it holds a positive integer (so a batch job can match its allotted cores), else the
// analysis setting `threads` when positive, else std::thread::hardware_concurrency()
// (at least 1). A malformed PAYNTER_THREADS is ignored and described in `note`.
int workerCount(const QJsonObject& analysis, QString* note = nullptr);

// Calls task(i) for every i in [0, count) on `threads` threads (the calling thread is one
// of them), on a WorkerPool of its own; inside a run, use the run's pool instead. Tasks are handed out in
// index order; once `cancel` is set no new task starts. Returns false when cancelled before every task ran.
bool parallelFor(
    int count, int threads, const std::function<void(int)>& task, const std::atomic<bool>* cancel = nullptr);

} // namespace paynter::analysis
