#include "core/io/csv.h"

#include <QLocale>

#include <charconv>
#include <cmath>

namespace paynter::io::csv {

QString field(const QString& text)
{
    const bool padded = !text.isEmpty() && (text.front().isSpace() || text.back().isSpace());
    if (!padded && !text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"'))
        && !text.contains(QLatin1Char('\n')) && !text.contains(QLatin1Char('\r')))
        return text;
    QString escaped = text;
    escaped.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + escaped + QLatin1Char('"');
}

QString row(const QStringList& fields)
{
    QStringList quoted;
    quoted.reserve(fields.size());
    for (const QString& f : fields)
        quoted << field(f);
    return quoted.join(QLatin1Char(','));
}

QByteArray number(double value)
{
    return QByteArray::number(value, 'g', 15);
}

QString exactNumber(double value)
{
    if (value == 0.0 && std::signbit(value))
        return QStringLiteral("-0"); // Qt writes it as "0", which reads back as +0
    return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

std::optional<double> parseNumber(QStringView text)
{
    const QByteArray bytes = text.trimmed().toLatin1();
    const char* begin = bytes.constData();
    const char* end = begin + bytes.size();
    if (begin != end && *begin == '+')
        ++begin; // from_chars refuses a leading plus
    if (begin == end)
        return std::nullopt;
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || stop != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

Result<std::vector<Record>> split(const QString& text, const std::function<QString(int line)>& locate)
{
    std::vector<Record> records;
    Record current;
    QString value;
    bool quoted = false;
    bool valueWasQuoted = false;
    int line = 1;
    current.line = line;
    const auto endField = [&] {
        current.fields << (valueWasQuoted ? value : value.trimmed());
        value.clear();
        valueWasQuoted = false;
    };
    // Called at a line break outside quotes: `line` is already the next line's.
    const auto endRecord = [&] {
        endField();
        if (!(current.fields.size() == 1 && current.fields.front().isEmpty()))
            records.push_back(current);
        current = Record {};
        current.line = line;
    };
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        const bool lineBreak = c == QLatin1Char('\n')
            || (c == QLatin1Char('\r') && !(i + 1 < text.size() && text[i + 1] == QLatin1Char('\n')));
        if (lineBreak)
            ++line;
        if (quoted) {
            if (c == QLatin1Char('"')) {
                if (i + 1 < text.size() && text[i + 1] == QLatin1Char('"')) {
                    value += QLatin1Char('"');
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                value += c;
            }
            continue;
        }
        if (c == QLatin1Char('"')) {
            if (!value.trimmed().isEmpty())
                return Result<std::vector<Record>>::failure(
                    locate(line), QStringLiteral("a quote inside an unquoted field; quote the whole field"));
            value.clear();
            quoted = true;
            valueWasQuoted = true;
        } else if (c == QLatin1Char(',')) {
            endField();
        } else if (lineBreak) {
            endRecord();
        } else if (c != QLatin1Char('\r')) { // the CR of a CRLF
            value += c;
        }
    }
    if (quoted)
        return Result<std::vector<Record>>::failure(
            locate(current.line), QStringLiteral("unterminated quoted field"));
    endRecord();
    return records;
}

} // namespace paynter::io::csv
