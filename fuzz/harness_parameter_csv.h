#pragma once
// Parameter-table CSV import (core/io/parameter_csv.h) on arbitrary bytes. Rows that import
// must export to CSV that imports to the same rows (the format's promise), and every
// tolerance must print to text that parses back to the same value. The imported rows then
// go through the parameter table, which may refuse them only with explained errors.
#include "fuzz/fuzz_support.h"

#include "core/io/parameter_csv.h"

namespace paynter::fuzz {

inline void fuzzParameterCsv(const std::uint8_t* data, std::size_t size)
{
    const auto rows = io::parametersFromCsv(bytes(data, size), QStringLiteral("fuzz.csv"));
    if (!rows) {
        requireExplained(rows.errors());
        return;
    }
    const QByteArray written = io::parametersToCsv(rows.value());
    const auto again = io::parametersFromCsv(written, QStringLiteral("rewritten.csv"));
    require(again.ok(), "exported parameters do not import");
    require(again.value() == rows.value(), "CSV export/import changed the parameters");
    for (const params::Parameter& p : rows.value()) {
        QString error;
        const auto tolerance = io::parseTolerance(io::formatTolerance(p), &error);
        require(tolerance.has_value(), "a formatted tolerance does not parse");
        require(tolerance->tolerance == p.tolerance
                && (p.tolerance == 0.0 || tolerance->relative == p.toleranceIsRelative),
            "format/parse changed a tolerance");
    }
    if (rows->size() <= 256) {
        const auto table = params::ParameterTable::build(io::mergeParameters({}, rows.value()));
        if (!table)
            requireExplained(table.errors());
    }
}

} // namespace paynter::fuzz
