#pragma once
// CSV as every file of the core writes and reads it (RFC 4180: fields separated by ',',
// records by LF or CRLF, '"' quotes a field in which '""' is a quote), so that quoting and
// number formats are the same in result files, parameter tables and measured data.
#include "core/util/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>
#include <vector>

namespace paynter::io::csv {

// `text` as one field: quoted when it holds a comma, a quote or a line break, or starts or
// ends with white space (which readers trim from unquoted fields); a quote inside is doubled.
QString field(const QString& text);

// The fields, each quoted as needed, joined by commas; no line end.
QString row(const QStringList& fields);

// A computed value as result files write it: 15 significant digits, as many as every double
// holds exactly for any decimal of that length, so the last bits' round-off ("0.30000000000000004")
// is not shown. "nan" and "inf" for values that are not finite; -0 is written "0" (the sign of
// a zero result says nothing).
QByteArray number(double value);

// The shortest text that reads back as exactly `value` (a parameter's tolerance, which an
// import must give back bit for bit).
QString exactNumber(double value);

// A field read as a number: the whole text (surrounding white space aside) a finite number in
// the C locale ("1e-3", "+2", "-0"), else nullopt.
std::optional<double> parseNumber(QStringView text);

struct Record {
    QStringList fields; // unquoted fields trimmed, quoted ones as written
    int line = 0; // 1-based line of the text on which the record starts
};

// The records of `text`; blank records are skipped. A quote inside an unquoted field and an
// unterminated quoted field are errors at `locate(line)`.
Result<std::vector<Record>> split(const QString& text, const std::function<QString(int line)>& locate);

} // namespace paynter::io::csv
