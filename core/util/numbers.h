#pragma once
// Numeric constants the core shares.
#include <limits>

namespace paynter {

// A value not (yet) known: a metric not reached, a sample that failed.
inline constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

} // namespace paynter
