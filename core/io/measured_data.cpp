#include "core/io/measured_data.h"

#include "core/io/csv.h"

#include <QFile>

namespace paynter::io {

namespace {

    constexpr int kMaxReported = 20;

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
        // One line is one record: a quote left open is an error of that line (located by fail()).
        auto records = csv::split(QString::fromUtf8(line), [](int) { return QString(); });
        if (!records) {
            fail(lineNumber, records.errors().items().front().message);
            continue;
        }
        if (records->empty())
            continue; // a lone "" field
        const QStringList& cells = records->front().fields;
        if (first) {
            first = false;
            if (!csv::parseNumber(cells.front()) && cells.size() == 2 && !csv::parseNumber(cells.back())) {
                data.header = QString::fromUtf8(trimmed);
                continue;
            }
        }
        if (cells.size() != 2) {
            fail(lineNumber, QStringLiteral("expected 2 columns (time, value), found %1").arg(cells.size()));
            continue;
        }
        const auto t = csv::parseNumber(cells[0]);
        const auto v = csv::parseNumber(cells[1]);
        if (!t)
            fail(lineNumber, QStringLiteral("column 1 (time): '%1' is not a number").arg(cells[0].trimmed()));
        if (!v)
            fail(
                lineNumber, QStringLiteral("column 2 (value): '%1' is not a number").arg(cells[1].trimmed()));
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
