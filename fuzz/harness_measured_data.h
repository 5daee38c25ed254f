#pragma once
// Measured-data CSV import (core/io/measured_data.h) on arbitrary bytes. Data that imports
// holds finite numbers at strictly increasing times, one source line per point.
#include "fuzz/fuzz_support.h"

#include "core/io/measured_data.h"

#include <cmath>

namespace paynter::fuzz {

inline void fuzzMeasuredData(const std::uint8_t* data, std::size_t size)
{
    const auto series = io::parseMeasuredData(bytes(data, size), QStringLiteral("fuzz.csv"));
    if (!series) {
        requireExplained(series.errors());
        return;
    }
    const auto& d = series.value();
    require(
        d.time.size() == d.value.size() && d.time.size() == d.lines.size(), "columns of different lengths");
    for (std::size_t i = 0; i < d.time.size(); ++i) {
        require(std::isfinite(d.time[i]) && std::isfinite(d.value[i]), "a non-finite number was accepted");
        if (i > 0) {
            require(d.time[i] > d.time[i - 1], "times do not increase strictly");
            require(d.lines[i] > d.lines[i - 1], "line numbers do not increase");
        }
    }
}

} // namespace paynter::fuzz
