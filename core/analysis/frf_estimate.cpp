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

} // namespace paynter::analysis
