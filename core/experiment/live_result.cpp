#include "core/experiment/live_result.h"

#include <algorithm>
#include <cmath>

namespace paynter {

namespace {

    double secondsSince(std::chrono::steady_clock::time_point began)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    }

} // namespace

void LiveResult::begin(const ExperimentResult& shape, double start, double stop)
{
    const std::lock_guard lock(m_mutex);
    m_result = shape;
    m_result.independent.clear();
    for (auto& column : m_result.columns)
        column.values.clear();
    m_progress = RunProgress {};
    m_progress.start = start;
    m_progress.stop = stop;
    m_study = false;
    m_began = std::chrono::steady_clock::now();
    ++m_version;
}

void LiveResult::update(const solve::SimulationResult& soFar)
{
    const std::lock_guard lock(m_mutex);
    const std::size_t have = m_result.independent.size();
    if (soFar.columns.size() != m_result.columns.size() || soFar.times.size() <= have)
        return;
    for (std::size_t row = have; row < soFar.times.size(); ++row) {
        m_result.independent.push_back(soFar.times[row]);
        for (std::size_t c = 0; c < m_result.columns.size(); ++c)
            m_result.columns[c].values.push_back(soFar.columns[c][row] / m_result.columns[c].scale);
    }
    m_progress.simulatedTime = soFar.times.back();
    const double span = m_progress.stop - m_progress.start;
    if (span > 0.0)
        m_progress.fraction = std::clamp((m_progress.simulatedTime - m_progress.start) / span, 0.0, 1.0);
    ++m_version;
}

void LiveResult::beginStudy(
    const ExperimentResult& shape, int total, const QString& counted, bool totalIsLimit)
{
    const std::lock_guard lock(m_mutex);
    m_result = shape;
    m_progress = RunProgress {};
    m_progress.total = total;
    m_progress.counted = counted;
    m_progress.totalIsLimit = totalIsLimit;
    m_study = true;
    m_began = std::chrono::steady_clock::now();
    ++m_version;
}

void LiveResult::publish(ExperimentResult partial, int finished)
{
    const std::lock_guard lock(m_mutex);
    m_result = std::move(partial);
    m_progress.finished = finished;
    if (m_progress.total > 0)
        m_progress.fraction = std::clamp(static_cast<double>(finished) / m_progress.total, 0.0, 1.0);
    notifyLocked();
}

void LiveResult::publishAt(ExperimentResult partial, double simulatedTime)
{
    const std::lock_guard lock(m_mutex);
    m_result = std::move(partial);
    m_progress.simulatedTime = simulatedTime;
    const double span = m_progress.stop - m_progress.start;
    if (span > 0.0)
        m_progress.fraction = std::clamp((simulatedTime - m_progress.start) / span, 0.0, 1.0);
    notifyLocked();
}

void LiveResult::publishFinal(ExperimentResult result)
{
    const std::lock_guard lock(m_mutex);
    m_result = std::move(result);
    if (!m_study && m_progress.stop > m_progress.start)
        m_progress.simulatedTime = m_progress.stop;
    m_progress.fraction = 1.0;
    notifyLocked();
}

void LiveResult::notifyLocked()
{
    ++m_version;
    if (m_observer) {
        RunProgress p = m_progress;
        p.elapsedSeconds = secondsSince(m_began);
        m_observer(m_result, p);
    }
}

void LiveResult::setObserver(Observer observer)
{
    const std::lock_guard lock(m_mutex);
    m_observer = std::move(observer);
}

void LiveResult::setPublishInterval(std::chrono::milliseconds interval)
{
    const std::lock_guard lock(m_mutex);
    m_publishInterval = interval;
}

std::chrono::milliseconds LiveResult::publishInterval() const
{
    const std::lock_guard lock(m_mutex);
    return m_publishInterval;
}

ExperimentResult LiveResult::snapshot() const
{
    const std::lock_guard lock(m_mutex);
    return m_result;
}

std::size_t LiveResult::rows() const
{
    const std::lock_guard lock(m_mutex);
    return m_result.independent.size();
}

std::uint64_t LiveResult::version() const
{
    const std::lock_guard lock(m_mutex);
    return m_version;
}

RunProgress LiveResult::progress() const
{
    const std::lock_guard lock(m_mutex);
    RunProgress p = m_progress;
    p.elapsedSeconds = secondsSince(m_began);
    // Work so far took elapsed; the rest at the same pace takes elapsed (1 - f) / f. A run
    // that may end before its limit has no such estimate until it ends.
    if (p.fraction > 0.0 && (!p.totalIsLimit || p.fraction >= 1.0))
        p.remainingSeconds = p.elapsedSeconds * (1.0 - p.fraction) / p.fraction;
    return p;
}

bool LiveResult::isStudy() const
{
    const std::lock_guard lock(m_mutex);
    return m_study;
}

LiveThrottle::LiveThrottle(const LiveResult* live)
    : m_live(live)
{
    if (m_live)
        m_interval = m_live->publishInterval();
}

bool LiveThrottle::due()
{
    if (!m_live)
        return false;
    const auto now = std::chrono::steady_clock::now();
    if (m_published && now - m_last < m_interval)
        return false;
    m_last = now;
    m_published = true;
    return true;
}

bool wasStopped(const ExperimentResult& result)
{
    return result.details.value(QStringLiteral("stopped")).toBool(false);
}

Result<ExperimentResult> keepStopped(
    Result<ExperimentResult> result, const std::atomic<bool>* cancel, const LiveResult& live)
{
    if (result || !cancel || !cancel->load())
        return result;
    const RunProgress progress = live.progress();
    ExperimentResult partial = live.snapshot();
    if (partial.experiment.isEmpty() || (partial.independent.empty() && progress.finished == 0))
        return result;
    const Subject where = Subject::experiment(partial.experiment);
    partial.details.insert(QStringLiteral("stopped"), true);
    if (live.isStudy()) {
        partial.details.insert(QStringLiteral("finished"), progress.finished);
        partial.details.insert(QStringLiteral("total"), progress.total);
        partial.notes.warning(where,
            progress.totalIsLimit
                ? QStringLiteral("stopped after %1 of at most %2 %3; the result holds the estimate so far")
                      .arg(progress.finished)
                      .arg(progress.total)
                      .arg(progress.counted)
                : QStringLiteral("stopped after %1 of %2 %3; the result holds the %3 finished")
                      .arg(progress.finished)
                      .arg(progress.total)
                      .arg(progress.counted));
    } else if (partial.independentName != QLatin1String("time")) {
        // An estimate from the record so far (a sine sweep's FRF over the frequencies passed).
        partial.notes.warning(where,
            QStringLiteral("stopped at time = %1 s of %2 s; the result holds the estimate from the record "
                           "so far, no metrics")
                .arg(progress.simulatedTime, 0, 'g', 6)
                .arg(progress.stop, 0, 'g', 6));
    } else {
        partial.notes.warning(where,
            QStringLiteral("stopped at %1 = %2 %3 of %4 %3; the result holds the rows computed, no metrics")
                .arg(partial.independentName)
                .arg(partial.independent.back(), 0, 'g', 6)
                .arg(partial.independentUnit)
                .arg(progress.stop, 0, 'g', 6));
    }
    return partial;
}

} // namespace paynter
