#include "core/experiment/live_result.h"

namespace paynter {

void LiveResult::begin(const ExperimentResult& shape)
{
    const std::lock_guard lock(m_mutex);
    m_result = shape;
    m_result.independent.clear();
    for (auto& column : m_result.columns)
        column.values.clear();
}

void LiveResult::update(const solve::SimulationResult& soFar)
{
    const std::lock_guard lock(m_mutex);
    const std::size_t have = m_result.independent.size();
    if (soFar.columns.size() != m_result.columns.size())
        return;
    for (std::size_t row = have; row < soFar.times.size(); ++row) {
        m_result.independent.push_back(soFar.times[row]);
        for (std::size_t c = 0; c < m_result.columns.size(); ++c)
            m_result.columns[c].values.push_back(soFar.columns[c][row] / m_result.columns[c].scale);
    }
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

} // namespace paynter
