#include "core/io/measured_data.h"

#include <QFile>

#include <charconv>
#include <cmath>
#include <optional>

namespace paynter::io {

namespace {

    constexpr int kMaxReported = 20;

    QByteArray cell(QByteArray text)
    {
        text = text.trimmed();
        if (text.size() >= 2 && text.startsWith('"') && text.endsWith('"'))
            text = text.mid(1, text.size() - 2).trimmed();
        return text;
    }

    std::optional<double> number(const QByteArray& text)
    {
        double value = 0.0;
        const char* begin = text.constData();
        const char* end = begin + text.size();
        if (begin != end && *begin == '+')
            ++begin; // from_chars refuses a leading plus
        const auto [stop, error] = std::from_chars(begin, end, value);
        if (error != std::errc() || stop != end || !std::isfinite(value) || begin == end)
            return std::nullopt;
        return value;
    }

} // namespace

Result<MeasuredData> parseMeasuredData(const QByteArray& text, const QString& sourceName)
{
    MeasuredData data;
    Diagnostics errors;
    int reported = 0, more = 0;
    auto fail = [&](int line, const QString& message) {
        if (++reported <= kMaxReported)
            errors.error(QStringLiteral("%1:%2").arg(sourceName).arg(line), message);
        else
            ++more;
    };
    const QList<QByteArray> lines = text.split('\n');
    bool first = true;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const int lineNumber = static_cast<int>(i) + 1;
        QByteArray line = lines[i];
        if (line.endsWith('\r'))
            line.chop(1);
        const QByteArray trimmed = line.trimmed();
        if (trimmed.isEmpty() || trimmed.startsWith('#'))
            continue;
        const QList<QByteArray> cells = line.split(',');
        if (first) {
            first = false;
            if (!number(cell(cells.front())) && cells.size() == 2 && !number(cell(cells.back()))) {
                data.header = QString::fromUtf8(trimmed);
                continue;
            }
        }
        if (cells.size() != 2) {
            fail(lineNumber, QStringLiteral("expected 2 columns (time, value), found %1").arg(cells.size()));
            continue;
        }
        const auto t = number(cell(cells[0]));
        const auto v = number(cell(cells[1]));
        if (!t)
            fail(lineNumber,
                QStringLiteral("column 1 (time): '%1' is not a number")
                    .arg(QString::fromUtf8(cell(cells[0]))));
        if (!v)
            fail(lineNumber,
                QStringLiteral("column 2 (value): '%1' is not a number")
                    .arg(QString::fromUtf8(cell(cells[1]))));
        if (!t || !v)
            continue;
        if (!data.time.empty() && !(*t > data.time.back())) {
            fail(lineNumber,
                QStringLiteral("time %1 does not increase (line %2 has %3)")
                    .arg(*t, 0, 'g', 15)
                    .arg(data.lines.back())
                    .arg(data.time.back(), 0, 'g', 15));
            continue;
        }
        data.time.push_back(*t);
        data.value.push_back(*v);
        data.lines.push_back(lineNumber);
    }
    if (more > 0)
        errors.error(sourceName, QStringLiteral("%1 more bad lines").arg(more));
    if (errors.hasErrors())
        return Result<MeasuredData>(errors);
    if (data.time.empty())
        return Result<MeasuredData>::failure(
            sourceName, QStringLiteral("no data: expected lines of time,value"));
    return data;
}

Result<MeasuredData> loadMeasuredData(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Result<MeasuredData>::failure(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    if (file.size() > kMaxMeasuredDataSize)
        return Result<MeasuredData>::failure(path,
            QStringLiteral("is %1 MiB; measured data files are limited to %2 MiB")
                .arg(file.size() >> 20)
                .arg(kMaxMeasuredDataSize >> 20));
    const QByteArray bytes = file.read(kMaxMeasuredDataSize + 1);
    if (file.error() != QFileDevice::NoError)
        return Result<MeasuredData>::failure(path, QStringLiteral("cannot read: %1").arg(file.errorString()));
    return parseMeasuredData(bytes, path);
}

} // namespace paynter::io
