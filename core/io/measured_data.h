#pragma once
// Measured time series from CSV (for the `fit` analysis): two columns, time and value.
//
// Accepted: comma-separated lines; blank lines and lines starting with '#' are skipped; a
// first line whose cells are not numbers is a header ("time [s],x [mm]"); numbers in C
// notation (1.5, -2e-3), surrounding spaces ignored; a cell may be quoted as in any CSV
// (core/io/csv.h). Times must increase
// strictly. Errors name the file and line ("step.csv:7: column 2: 'abc' is not a number")
// and all bad lines are reported (up to 20), not just the first.
#include "core/util/result.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace paynter::io {

inline constexpr qint64 kMaxMeasuredDataSize = qint64(256) * 1024 * 1024;

struct MeasuredData {
    QString header; // the header line, if there was one
    std::vector<double> time; // s
    std::vector<double> value;
    std::vector<int> lines; // line number of each point, for messages
};

// `sourceName` prefixes the locations ("data.csv:7").
Result<MeasuredData> parseMeasuredData(const QByteArray& text, const QString& sourceName);

// Reads and parses a file; errors name the path.
Result<MeasuredData> loadMeasuredData(const QString& path);

} // namespace paynter::io
