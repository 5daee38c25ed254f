#include "core/analysis/plots/plot_support.h"

#include "core/units/unit.h"

#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace paynter::analysis::plots {

QString plotTitle(const ExperimentResult& result)
{
    return QStringLiteral("%1 (%2)").arg(result.experiment, result.kind);
}

const OutputColumn* findColumn(const std::vector<OutputColumn>& columns, const QString& name)
{
    for (const OutputColumn& column : columns)
        if (column.name == name)
            return &column;
    return nullptr;
}

const OutputColumn* findColumnEndingWith(const std::vector<OutputColumn>& columns, const QString& suffix)
{
    for (const OutputColumn& column : columns)
        if (column.name.endsWith(suffix))
            return &column;
    return nullptr;
}

std::optional<double> metricSi(const ExperimentResult& result, const QString& name)
{
    const auto value = result.metrics.value(name);
    if (!value || std::isnan(*value))
        return std::nullopt;
    return value;
}

int gridColumns(std::size_t panels)
{
    return panels > 3 ? 2 : 1;
}

DisplayScale displayScale(const std::vector<double>& values, const QString& siUnit)
{
    double largest = 0.0;
    for (double v : values)
        if (std::isfinite(v))
            largest = std::max(largest, std::abs(v));
    const bool symbol = !siUnit.isEmpty()
        && std::all_of(siUnit.begin(), siUnit.end(), [](QChar c) { return c.isLetter(); });
    if (!symbol || largest == 0.0 || (largest >= 1.0 && largest < 1000.0))
        return { siUnit, 1.0 };
    const auto base = units::parse(siUnit);
    if (!base || base->scale != 1.0)
        return { siUnit, 1.0 };
    const std::pair<const char*, double> prefixes[] = { { "G", 1e9 }, { "M", 1e6 }, { "k", 1e3 }, { "", 1.0 },
        { "m", 1e-3 }, { "u", 1e-6 }, { "n", 1e-9 }, { "p", 1e-12 } };
    for (const auto& [prefix, factor] : prefixes) {
        if (factor > largest && factor > 1e-12)
            continue; // too large a prefix (pico is the last resort)
        const QString name = QLatin1String(prefix) + siUnit;
        const auto unit = units::parse(name);
        // Only a prefix the unit parser reads back as that factor ("mkg" is no unit).
        if (factor != 1.0 && unit && unit->dimension == base->dimension
            && std::abs(unit->scale - factor) <= 1e-9 * factor)
            return { name, factor };
        break;
    }
    return { siUnit, 1.0 };
}

std::vector<double> scaled(std::vector<double> values, double factor)
{
    for (double& v : values)
        v /= factor;
    return values;
}

PlotSeries seriesOf(
    SeriesStyle style, const QString& name, std::vector<double> x, std::vector<double> y, int colour)
{
    PlotSeries s;
    s.name = name;
    s.style = style;
    s.x = std::move(x);
    s.y = std::move(y);
    s.colour = colour;
    return s;
}

} // namespace paynter::analysis::plots
