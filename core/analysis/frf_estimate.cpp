#include "core/analysis/frf_estimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace paynter::analysis {

Complex fourierIntegral(const std::vector<double>& t, const std::vector<double>& x, double frequency)
{
    const double w = 2.0 * std::numbers::pi * frequency;
    const std::size_t n = std::min(t.size(), x.size());
    if (n < 2)
        return 0.0;
    Complex sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        // Trapezoidal weight of sample i: half of each neighbouring interval.
        const double weight = 0.5 * ((i > 0 ? t[i] - t[i - 1] : 0.0) + (i + 1 < n ? t[i + 1] - t[i] : 0.0));
        sum += weight * x[i] * std::polar(1.0, -w * t[i]);
    }
    return sum;
}

Complex transferEstimate(const std::vector<double>& t, const std::vector<double>& x,
    const std::vector<double>& y, double frequency)
{
    return fourierIntegral(t, y, frequency) / fourierIntegral(t, x, frequency);
}

GrowingFourierIntegrals::GrowingFourierIntegrals(std::vector<double> frequencies, std::size_t signals)
    : m_signals(signals)
    , m_sums(frequencies.size() * signals, 0.0)
    , m_lastPhasors(frequencies.size(), 0.0)
    , m_lastValues(signals, 0.0)
{
    for (double f : frequencies)
        m_omega.push_back(2.0 * std::numbers::pi * f);
}

void GrowingFourierIntegrals::append(double t, const std::vector<double>& values)
{
    const std::size_t frequencies = m_omega.size();
    if (m_samples > 0) {
        // The last sample now has both neighbours: its whole trapezoidal weight.
        const double weight = m_lastHalfStep + 0.5 * (t - m_lastTime);
        for (std::size_t s = 0; s < m_signals; ++s)
            for (std::size_t k = 0; k < frequencies; ++k)
                m_sums[s * frequencies + k] += weight * m_lastValues[s] * m_lastPhasors[k];
        m_lastHalfStep = 0.5 * (t - m_lastTime);
    }
    for (std::size_t k = 0; k < frequencies; ++k)
        m_lastPhasors[k] = std::polar(1.0, -m_omega[k] * t);
    for (std::size_t s = 0; s < m_signals; ++s)
        m_lastValues[s] = s < values.size() ? values[s] : 0.0;
    m_lastTime = t;
    ++m_samples;
}

Complex GrowingFourierIntegrals::value(std::size_t signal, std::size_t frequency) const
{
    if (m_samples < 2)
        return 0.0;
    return m_sums[signal * m_omega.size() + frequency]
        + m_lastHalfStep * m_lastValues[signal] * m_lastPhasors[frequency];
}

} // namespace paynter::analysis
