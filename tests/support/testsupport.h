#pragma once
// Shared helpers for Paynter's Qt tests.
#include <QString>
#include <cmath>

namespace paynter::test {

inline QString sourcePath(const QString& relative)
{
    return QStringLiteral(PAYNTER_SOURCE_DIR "/") + relative;
}

inline bool closeRelative(double actual, double expected, double relTol, double absTol = 0.0)
{
    return std::abs(actual - expected) <= absTol + relTol * std::abs(expected);
}

} // namespace paynter::test
