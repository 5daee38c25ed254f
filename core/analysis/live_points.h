#pragma once
// Feeds a live view (core/experiment/live_result.h) while a study's children finish: keeps
// every finished child by its index and, at most every LiveResult::publishInterval() and
// always when the last one arrives, publishes the partial result `assemble` makes from the
// children finished so far, in index order. Children finish on worker threads, so add()
// takes a lock; assembling runs under it, so partial results are published in order and
// the last one published is assembled from every child, as the final result is.
#include "core/experiment/live_result.h"

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

namespace paynter::analysis {

template <typename Point> class LivePoints {
public:
    using Assemble
        = std::function<ExperimentResult(const std::vector<int>& indices, const std::vector<Point>& points)>;

    // `live` may be null (nobody watches): then add() does nothing.
    LivePoints(LiveResult* live, const ExperimentResult& shape, int total, Assemble assemble)
        : m_live(live)
        , m_total(total)
        , m_assemble(std::move(assemble))
    {
        if (m_live) {
            m_live->beginStudy(shape, total);
            m_interval = m_live->publishInterval();
        }
    }

    // A sink for ChildRuns::onPoint, or an empty function when nobody watches.
    std::function<void(int, const Point&)> sink()
    {
        if (!m_live)
            return {};
        return [this](int index, const Point& point) { add(index, point); };
    }

    void add(int index, const Point& point)
    {
        if (!m_live)
            return;
        const std::lock_guard lock(m_mutex);
        m_done.insert_or_assign(index, point);
        const auto now = std::chrono::steady_clock::now();
        if (static_cast<int>(m_done.size()) < m_total && m_published && now - m_last < m_interval) {
            m_pending = true;
            return;
        }
        publishLocked(now);
    }

    // Publishes what add() held back (a stopped run keeps every child it finished).
    void flush()
    {
        if (!m_live)
            return;
        const std::lock_guard lock(m_mutex);
        if (m_pending)
            publishLocked(std::chrono::steady_clock::now());
    }

private:
    void publishLocked(std::chrono::steady_clock::time_point now)
    {
        std::vector<int> indices;
        std::vector<Point> points;
        indices.reserve(m_done.size());
        points.reserve(m_done.size());
        for (const auto& [i, p] : m_done) {
            indices.push_back(i);
            points.push_back(p);
        }
        m_live->publish(m_assemble(indices, points), static_cast<int>(m_done.size()));
        m_last = now;
        m_published = true;
        m_pending = false;
    }

    LiveResult* m_live;
    int m_total;
    Assemble m_assemble;
    std::chrono::milliseconds m_interval { 0 };
    std::mutex m_mutex;
    std::map<int, Point> m_done;
    std::chrono::steady_clock::time_point m_last {};
    bool m_published = false;
    bool m_pending = false;
};

} // namespace paynter::analysis
