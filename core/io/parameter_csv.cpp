#include "core/io/parameter_csv.h"

#include "core/expression/parser.h"
#include "core/io/csv.h"
#include "core/units/unit.h"

#include <QHash>
#include <QStringList>

#include <cmath>

namespace paynter::io {

namespace {

    const QStringList kColumns
        = { QStringLiteral("name"), QStringLiteral("expression"), QStringLiteral("unit"),
              QStringLiteral("description"), QStringLiteral("tolerance"), QStringLiteral("distribution") };

    // A percentage is read as its decimal text with the exponent lowered by two, so that
    // "20%" is the double nearest to 0.2 (one rounding, not 20 rounded and then divided).
    std::optional<double> parsePercent(QStringView text)
    {
        const QStringView body = text.trimmed();
        qsizetype e = body.indexOf(QLatin1Char('e'), 0, Qt::CaseInsensitive);
        int exponent = 0;
        if (e >= 0) {
            bool ok = false;
            exponent = body.mid(e + 1).toInt(&ok);
            if (!ok)
                return std::nullopt;
        } else {
            e = body.size();
        }
        return csv::parseNumber(body.left(e).toString() + QStringLiteral("e%1").arg(exponent - 2));
    }

    QString shortestPercent(double fraction)
    {
        const QString shortest = csv::exactNumber(fraction * 100.0);
        if (const auto read = parsePercent(shortest); read && *read == fraction)
            return shortest;
        for (int digits = 1; digits <= 17; ++digits) {
            const QString text = QString::number(fraction * 100.0, 'g', digits);
            if (const auto read = parsePercent(text); read && *read == fraction)
                return text;
        }
        // fraction*100 was rounded; shifting the exponent of the fraction's own exact
        // decimal text always reads back.
        const QString text = QString::number(fraction, 'e', 16);
        const qsizetype e = text.indexOf(QLatin1Char('e'));
        return text.left(e) + QStringLiteral("e%1").arg(text.mid(e + 1).toInt() + 2);
    }

} // namespace

std::optional<ToleranceValue> parseTolerance(const QString& text, QString* error)
{
    QString body = text.trimmed();
    if (body.isEmpty())
        return ToleranceValue {};
    if (body.startsWith(QChar(0x00b1)))
        body = body.mid(1).trimmed();
    else if (body.startsWith(QLatin1String("+-")) || body.startsWith(QLatin1String("+/-")))
        body = body.mid(body.indexOf(QLatin1Char('-')) + 1).trimmed();
    ToleranceValue result;
    result.relative = body.endsWith(QLatin1Char('%'));
    if (result.relative)
        body.chop(1);
    const std::optional<double> number = result.relative ? parsePercent(body) : csv::parseNumber(body);
    if (!number || *number < 0.0) {
        if (error)
            *error = QStringLiteral(
                "tolerance '%1' is not a non-negative number or percentage (e.g. \"20%\" or \"0.5\")")
                         .arg(text);
        return std::nullopt;
    }
    result.tolerance = *number;
    return result;
}

QString formatTolerance(const params::Parameter& parameter)
{
    if (parameter.tolerance == 0.0 && parameter.toleranceIsRelative)
        return {};
    if (!parameter.toleranceIsRelative)
        return csv::exactNumber(parameter.tolerance);
    return shortestPercent(parameter.tolerance) + QLatin1Char('%');
}

QString distributionName(params::Distribution distribution)
{
    return distribution == params::Distribution::Normal ? QStringLiteral("normal")
                                                        : QStringLiteral("uniform");
}

bool distributionFromName(const QString& name, params::Distribution& distribution)
{
    for (auto candidate : { params::Distribution::Uniform, params::Distribution::Normal })
        if (distributionName(candidate) == name.trimmed().toLower()) {
            distribution = candidate;
            return true;
        }
    return false;
}

QByteArray parametersToCsv(const std::vector<params::Parameter>& parameters)
{
    QStringList lines { kColumns.join(QLatin1Char(',')) };
    for (const auto& p : parameters) {
        const QString distribution
            = p.distribution == params::Distribution::Uniform ? QString() : distributionName(p.distribution);
        lines << csv::row({ p.name, p.expression, p.unit, p.description, formatTolerance(p), distribution });
    }
    return (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
}

Result<std::vector<params::Parameter>> parametersFromCsv(const QByteArray& csv, const QString& sourceName)
{
    QString text = QString::fromUtf8(csv);
    if (text.startsWith(QChar(0xfeff))) // a byte order mark, as spreadsheets write it
        text.remove(0, 1);
    auto split
        = csv::split(text, [&](int line) { return QStringLiteral("%1: row %2").arg(sourceName).arg(line); });
    if (!split)
        return Result<std::vector<params::Parameter>>(split.errors());
    const std::vector<csv::Record>& records = *split;
    Diagnostics errors;
    if (records.empty())
        return Result<std::vector<params::Parameter>>::failure(sourceName,
            QStringLiteral("empty; expected a header row with the columns %1")
                .arg(kColumns.join(QStringLiteral(", "))));

    const csv::Record& header = records.front();
    const QString headerWhere = QStringLiteral("%1: row %2").arg(sourceName).arg(header.line);
    QHash<QString, int> columnOf;
    for (int i = 0; i < header.fields.size(); ++i) {
        const QString column = header.fields[i].trimmed().toLower();
        if (!kColumns.contains(column))
            errors.error(headerWhere,
                QStringLiteral("unknown column '%1'; expected %2")
                    .arg(header.fields[i], kColumns.join(QStringLiteral(", "))));
        else if (columnOf.contains(column))
            errors.error(headerWhere, QStringLiteral("column '%1' appears twice").arg(column));
        else
            columnOf.insert(column, i);
    }
    for (const char* required : { "name", "expression" })
        if (!columnOf.contains(QLatin1String(required)))
            errors.error(headerWhere, QStringLiteral("missing the column '%1'").arg(QLatin1String(required)));
    if (errors.hasErrors())
        return errors;

    std::vector<params::Parameter> parameters;
    QHash<QString, int> rowOfName;
    for (std::size_t r = 1; r < records.size(); ++r) {
        const csv::Record& record = records[r];
        const QString where = QStringLiteral("%1: row %2").arg(sourceName).arg(record.line);
        if (record.fields.size() != header.fields.size()) {
            errors.error(where,
                QStringLiteral("has %1 fields; the header has %2")
                    .arg(record.fields.size())
                    .arg(header.fields.size()));
            continue;
        }
        const auto cell = [&](const char* column) {
            const int index = columnOf.value(QLatin1String(column), -1);
            return index < 0 ? QString() : record.fields[index];
        };
        params::Parameter p;
        p.name = cell("name").trimmed();
        p.expression = cell("expression").trimmed();
        p.unit = cell("unit").trimmed();
        p.description = cell("description");
        const int before = static_cast<int>(errors.size());
        if (p.name.isEmpty())
            errors.error(where, QStringLiteral("name: empty"));
        else if (rowOfName.contains(p.name))
            errors.error(where,
                QStringLiteral("name: '%1' is already defined in row %2")
                    .arg(p.name)
                    .arg(rowOfName.value(p.name)));
        if (p.expression.isEmpty())
            errors.error(where, QStringLiteral("expression: empty"));
        else if (auto parsed = expr::parse(p.expression); !parsed)
            errors.error(where, QStringLiteral("expression '%1': %2").arg(p.expression, parsed.errorText()));
        if (auto unit = units::parse(p.unit); !unit)
            errors.error(where, QStringLiteral("unit: %1").arg(unit.errorText()));
        QString toleranceError;
        if (const auto tolerance = parseTolerance(cell("tolerance"), &toleranceError)) {
            p.tolerance = tolerance->tolerance;
            p.toleranceIsRelative = tolerance->relative;
        } else {
            errors.error(where, QStringLiteral("tolerance: %1").arg(toleranceError));
        }
        const QString distribution = cell("distribution").trimmed();
        if (!distribution.isEmpty() && !distributionFromName(distribution, p.distribution))
            errors.error(
                where, QStringLiteral("distribution: '%1' is not uniform or normal").arg(distribution));
        if (static_cast<int>(errors.size()) == before) {
            rowOfName.insert(p.name, record.line);
            parameters.push_back(std::move(p));
        }
    }
    if (errors.hasErrors())
        return errors;
    return parameters;
}

std::vector<params::Parameter> mergeParameters(
    std::vector<params::Parameter> table, const std::vector<params::Parameter>& imported)
{
    for (const auto& row : imported) {
        auto existing = std::find_if(
            table.begin(), table.end(), [&](const params::Parameter& p) { return p.name == row.name; });
        if (existing != table.end())
            *existing = row;
        else
            table.push_back(row);
    }
    return table;
}

} // namespace paynter::io
