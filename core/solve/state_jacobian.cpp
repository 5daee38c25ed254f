#include "core/solve/state_jacobian.h"

#include <algorithm>

namespace paynter::solve {

StateJacobian::StateJacobian(int states, std::optional<HalfBandwidths> band)
    : m_states(states)
    , m_band(band)
{
    const int passes = band ? std::min(states, band->upper + band->lower + 1) : states;
    const auto n = static_cast<std::size_t>(states);
    m_seeds.assign(static_cast<std::size_t>(passes), std::vector<double>(n, 0.0));
    m_columns.assign(static_cast<std::size_t>(passes), std::vector<double>(n, 0.0));
    for (int j = 0; j < states; ++j)
        m_seeds[static_cast<std::size_t>(j % passes)][static_cast<std::size_t>(j)] = 1.0;
    for (int k = 0; k < passes; ++k) {
        m_seedPointers.push_back(m_seeds[static_cast<std::size_t>(k)].data());
        m_columnPointers.push_back(m_columns[static_cast<std::size_t>(k)].data());
    }
}

bool StateJacobian::evaluate(equations::Tape& tape, double t, const double* state)
{
    return tape.tangents(t, state, passes(), m_seedPointers.data(), nullptr, m_columnPointers.data());
}

int StateJacobian::firstRow(int column) const
{
    return m_band ? std::max(0, column - m_band->upper) : 0;
}

int StateJacobian::lastRow(int column) const
{
    return m_band ? std::min(m_states - 1, column + m_band->lower) : m_states - 1;
}

} // namespace paynter::solve
