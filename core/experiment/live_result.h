#pragma once
// The growing result of a run, for a view that plots it while the run goes: the run fills
// it on its own thread(s), the view takes snapshots on another. A transient appends rows;
// a study (sweep, Monte Carlo, workspace, variants, sensitivity) publishes, after each child
// it finishes, the partial result assembled from the children finished so far, shaped like
// the final one (so standardPlot() draws it); so does a fit after each iteration. A sine
// sweep publishes, as its record grows, the estimate from the record so far. A snapshot is
// always consistent; the last one a finished run publishes equals its result value for
// value. progress() says how far the run is, with an estimate of the time left.
#include "core/experiment/transient.h"

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>

namespace paynter {

struct RunProgress {
    int finished = 0; // children finished (a study); 0 for a transient
    int total = 0; // children of the study; 0 for a transient or a kind without children
    QString counted = QStringLiteral("points"); // what a study counts: "points", "iterations"
    bool totalIsLimit = false; // total is an upper bound (a fit's maxIterations): no time-left estimate
    double simulatedTime = std::numeric_limits<double>::quiet_NaN(); // a transient: time reached
    double start = 0.0, stop = 0.0; // a transient: its time span
    double fraction = 0.0; // of the work done, 0 .. 1
    double elapsedSeconds = 0.0; // wall clock since the run began
    double remainingSeconds = std::numeric_limits<double>::quiet_NaN(); // estimate; NaN until known
};

class LiveResult {
public:
    // A transient starts: the columns (names, units, scales) of its result and its time
    // span; clears everything earlier.
    void begin(const ExperimentResult& shape, double start = 0.0, double stop = 0.0);
    // Appends the rows of `soFar` (SI, as the solver records them) not seen yet.
    void update(const solve::SimulationResult& soFar);

    // A study of `total` children (or a fit of at most `total` iterations: `counted` names
    // them, `totalIsLimit` says it may end sooner) starts; clears everything earlier.
    void beginStudy(const ExperimentResult& shape, int total,
        const QString& counted = QStringLiteral("points"), bool totalIsLimit = false);
    // The partial result of a study once `finished` of its children are done.
    void publish(ExperimentResult partial, int finished);
    // After begin(): the partial result of a run that estimates from its growing record (a
    // sine sweep's FRF), from the record simulated up to `simulatedTime`.
    void publishAt(ExperimentResult partial, double simulatedTime);
    // The finished run's result, as the last snapshot, with the progress complete.
    void publishFinal(ExperimentResult result);
    // How often a study assembles a partial result while children finish (the last child
    // always publishes): assembling costs a pass over the finished children.
    void setPublishInterval(std::chrono::milliseconds interval);
    std::chrono::milliseconds publishInterval() const;
    // Called with every partial result a study publishes, on the thread that publishes it
    // and under the lock (so in order; it must not call back into this object): for a
    // logger or a test that follows every step. A view polls snapshot() instead.
    using Observer = std::function<void(const ExperimentResult& partial, const RunProgress& progress)>;
    void setObserver(Observer observer);

    ExperimentResult snapshot() const;
    std::size_t rows() const;
    // Counts every change (a row, a published partial result): a view replots when it moves.
    std::uint64_t version() const;
    RunProgress progress() const;
    bool isStudy() const;

private:
    void notifyLocked();

    mutable std::mutex m_mutex;
    ExperimentResult m_result;
    RunProgress m_progress;
    bool m_study = false;
    std::uint64_t m_version = 0;
    std::chrono::steady_clock::time_point m_began = std::chrono::steady_clock::now();
    std::chrono::milliseconds m_publishInterval { 100 };
    Observer m_observer;
};

// Paces the partial results of a run that refines one result step by step (a fit's
// iterations, a sine sweep's growing record) to one per LiveResult::publishInterval(), the
// first at once. For one thread; a null `live` is never due.
class LiveThrottle {
public:
    explicit LiveThrottle(const LiveResult* live);
    // Whether a partial result is due now; if so, it counts as published now.
    bool due();

private:
    const LiveResult* m_live;
    std::chrono::milliseconds m_interval { 0 };
    std::chrono::steady_clock::time_point m_last {};
    bool m_published = false;
};

// Whether a result is the part of a run that was stopped before it finished.
bool wasStopped(const ExperimentResult& result);

// What a run stopped by the user computed: the live snapshot, marked as stopped
// (details.stopped = true, details.finished / details.total for a study) with a note
// saying how far it went. Returns `result` unchanged unless it failed while `cancel` was
// set and the live view holds something.
Result<ExperimentResult> keepStopped(
    Result<ExperimentResult> result, const std::atomic<bool>* cancel, const LiveResult& live);

} // namespace paynter
