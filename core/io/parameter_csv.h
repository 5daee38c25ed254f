#pragma once
// The parameter table as text: the tolerance notation shared by the project file and CSV,
// and CSV export/import of a table (columns name, expression, unit, description, tolerance,
// distribution).
//
// Tolerance text: "" = none; "20%" (or "±20%", "+-20%") = relative, stored as the fraction
// 0.2; "0.5" (or "±0.5") = absolute, in the entry's unit like its numbers.
#include "core/parameters/parameter_table.h"
#include "core/util/result.h"

#include <QByteArray>

#include <optional>
#include <vector>

namespace paynter::io {

struct ToleranceValue {
    double tolerance = 0.0;
    bool relative = true;
};

// nullopt and *error set when the text is not a tolerance.
std::optional<ToleranceValue> parseTolerance(const QString& text, QString* error);
// The text parseTolerance reads back to exactly the same value ("" for none).
QString formatTolerance(const params::Parameter& parameter);

QString distributionName(params::Distribution distribution); // "uniform", "normal"
bool distributionFromName(const QString& name, params::Distribution& distribution); // any case

// Header row then one row per parameter, RFC 4180 quoting, UTF-8, '\n' line ends.
QByteArray parametersToCsv(const std::vector<params::Parameter>& parameters);

// Reads what parametersToCsv writes. The header names the columns (any order, any case;
// "name" and "expression" are required, unknown columns are refused). Errors name the row
// as "<sourceName>: row N" (N counts lines from 1, the header is row 1) and the column.
Result<std::vector<params::Parameter>> parametersFromCsv(const QByteArray& csv, const QString& sourceName);

// Merges imported rows into a table: an entry with the same name is replaced, new names
// are appended in the order of the rows.
std::vector<params::Parameter> mergeParameters(
    std::vector<params::Parameter> table, const std::vector<params::Parameter>& imported);

} // namespace paynter::io
