#pragma once
// The unit parser on arbitrary text. A unit that parses has a dimension whose formatted
// name parses back to the same dimension.
#include "fuzz/fuzz_support.h"

#include "core/units/unit.h"

#include <cmath>

namespace paynter::fuzz {

inline void fuzzUnits(const std::uint8_t* data, std::size_t size)
{
    const QString text = QString::fromUtf8(bytes(data, size));
    const auto unit = units::parse(text);
    if (!unit) {
        requireExplained(unit.errors());
        return;
    }
    require(std::isfinite(unit->scale) && unit->scale > 0,
        "a parsed unit has a non-finite or non-positive scale");
    const QString name = units::format(unit->dimension);
    const auto again = units::parse(name);
    require(again.ok(), "the formatted name of a dimension does not parse");
    require(again->dimension == unit->dimension, "format/parse changed the dimension");
}

} // namespace paynter::fuzz
