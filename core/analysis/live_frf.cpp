#include "core/analysis/live_frf.h"

#include <algorithm>
#include <cmath>

namespace paynter::analysis {

double ChirpSweep::frequencyAt(double t) const
{
    const double swept = std::clamp(t / duration, 0.0, 1.0);
    return logMode ? fStart * std::pow(fStop / fStart, swept) : fStart + (fStop - fStart) * swept;
}

bool ChirpSweep::hasPassed(double f, double t) const
{
    if (t >= duration)
        return true;
    const double reached = frequencyAt(t);
    return fStop >= fStart ? f <= reached : f >= reached;
}

LiveFrf::LiveFrf(LiveResult& live, const ExperimentResult& shape, double start, double stop,
    const ChirpSweep& chirp, std::vector<double> grid, std::vector<FrequencyResponse> responses,
    ResultTable signals)
    : m_live(live)
    , m_throttle(&live)
    , m_shape(shape)
    , m_chirp(chirp)
    , m_grid(std::move(grid))
    , m_responses(std::move(responses))
    , m_signals(std::move(signals))
    , m_integrals(m_grid, 1 + m_responses.size())
    , m_sample(1 + m_responses.size(), 0.0)
{
    m_live.begin(m_shape, start, stop);
}

void LiveFrf::record(const solve::SimulationResult& soFar)
{
    if (soFar.columns.size() != m_sample.size())
        return;
    for (std::size_t row = m_integrals.samples(); row < soFar.times.size(); ++row) {
        for (std::size_t c = 0; c < m_sample.size(); ++c)
            m_sample[c] = soFar.columns[c][row];
        m_integrals.append(soFar.times[row], m_sample);
    }
    if (!soFar.times.empty() && m_throttle.due())
        m_live.publishAt(partial(soFar), soFar.times.back());
}

ExperimentResult LiveFrf::partial(const solve::SimulationResult& soFar) const
{
    ExperimentResult result = m_shape;
    const double reached = soFar.times.back();
    std::vector<std::size_t> passed;
    for (std::size_t k = 0; k < m_grid.size(); ++k)
        if (m_chirp.hasPassed(m_grid[k], reached)) {
            passed.push_back(k);
            result.independent.push_back(m_grid[k]);
        }
    for (std::size_t o = 0; o < m_responses.size(); ++o) {
        FrequencyResponse response = m_responses[o];
        for (std::size_t k : passed)
            response.h.push_back(m_integrals.value(1 + o, k) / m_integrals.value(0, k));
        appendResponseColumns(result, response, false);
    }
    ResultTable signals = m_signals;
    signals.columns[0].values = soFar.times;
    for (std::size_t c = 0; c < soFar.columns.size() && c + 1 < signals.columns.size(); ++c) {
        OutputColumn& column = signals.columns[c + 1];
        column.values = soFar.columns[c];
        for (double& v : column.values)
            v /= column.scale;
    }
    result.tables.push_back(std::move(signals));
    return result;
}

} // namespace paynter::analysis
