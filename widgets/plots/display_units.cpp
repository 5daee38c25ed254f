#include "widgets/plots/display_units.h"

#include "core/units/unit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::widgets {

namespace {

    // The prefixes offered, largest first; the base unit's own prefix is replaced.
    const QStringList kPrefixes { QStringLiteral("G"), QStringLiteral("M"), QStringLiteral("k"), QString(),
        QStringLiteral("m"), QStringLiteral("u"), QStringLiteral("n"), QStringLiteral("p") };
    // Base units a prefix makes sense on (not kg, dB, deg, %, compound units).
    const QStringList kBases { QStringLiteral("m"), QStringLiteral("rad"), QStringLiteral("Hz"),
        QStringLiteral("s"), QStringLiteral("N"), QStringLiteral("V"), QStringLiteral("A"),
        QStringLiteral("W"), QStringLiteral("J"), QStringLiteral("Pa"), QStringLiteral("F"),
        QStringLiteral("C"), QStringLiteral("Ohm"), QStringLiteral("g") };

    // The base of `unit` ("um" -> "m"), or "" when it is not a prefixed base unit.
    QString baseOf(const QString& unit)
    {
        for (const QString& base : kBases)
            for (const QString& prefix : kPrefixes)
                if (unit == prefix + base)
                    return base;
        return {};
    }

    std::vector<double>* axisValues(analysis::PlotSeries& series, bool y, bool horizontalPanelBars)
    {
        const bool valueAxis = y != horizontalPanelBars;
        return valueAxis ? &series.y : &series.x;
    }

} // namespace

QStringList displayUnitChoices(const QString& unit)
{
    const QString base = baseOf(unit);
    if (base.isEmpty())
        return {};
    QStringList choices { unit };
    for (const QString& prefix : kPrefixes) {
        const QString candidate = prefix + base;
        if (candidate == unit || (base == QLatin1String("g") && prefix == QLatin1String("M")))
            continue;
        if (units::parse(candidate))
            choices << candidate;
    }
    return choices;
}

std::optional<double> conversionFactor(const QString& from, const QString& to)
{
    if (from == to)
        return 1.0;
    const auto a = units::parse(from);
    const auto b = units::parse(to);
    if (!a || !b || a->dimension != b->dimension)
        return std::nullopt;
    return a->scale / b->scale;
}

QString readableUnit(const QString& unit, double magnitude)
{
    const QStringList choices = displayUnitChoices(unit);
    if (choices.isEmpty() || !std::isfinite(magnitude) || magnitude == 0.0)
        return unit;
    QString best = unit;
    double bestScore = std::numeric_limits<double>::infinity();
    for (const QString& choice : choices) {
        const auto factor = conversionFactor(unit, choice);
        if (!factor)
            continue;
        // Distance of log10 of the shown number from [0, 3).
        const double shown = std::log10(std::abs(magnitude * *factor));
        const double score = shown < 0.0 ? -shown : shown >= 3.0 ? shown - 2.999 : 0.0;
        if (score < bestScore - 1e-12 || (score <= bestScore + 1e-12 && choice == unit)) {
            bestScore = score;
            best = choice;
        }
    }
    return best;
}

QString formatQuantity(double value, const QString& unit, int digits)
{
    if (!std::isfinite(value))
        return QStringLiteral("-");
    const QString shown = readableUnit(unit, value);
    const double factor = conversionFactor(unit, shown).value_or(1.0);
    const QString number = QString::number(value * factor, 'g', digits);
    if (shown.isEmpty() || shown == QLatin1String("1"))
        return number;
    return number + QLatin1Char(' ') + shown;
}

QString formatMetric(const Metric& metric, int digits)
{
    const QString unit = metric.shownUnit();
    if (unit == metric.unit)
        return formatQuantity(metric.value, metric.unit, digits);
    const double value = metric.shownValue();
    if (!std::isfinite(value))
        return QStringLiteral("-");
    return QString::number(value, 'g', digits) + QLatin1Char(' ') + unit;
}

bool convertAxis(analysis::PlotSpec& spec, const AxisRef& axis, const QString& unit)
{
    if (axis.panel < 0 || axis.panel >= static_cast<int>(spec.panels.size()))
        return false;
    analysis::PlotPanel& panel = spec.panels[static_cast<std::size_t>(axis.panel)];
    analysis::PlotAxis& spot = axis.y ? panel.y : panel.x;
    if (spot.unit == unit)
        return true;
    if (!spot.ticks.empty())
        return false;
    const auto factor = conversionFactor(spot.unit, unit);
    if (!factor)
        return false;
    for (analysis::PlotSeries& series : panel.series) {
        const bool horizontal = series.style == analysis::SeriesStyle::Bars && series.horizontal;
        for (double& v : *axisValues(series, axis.y, horizontal))
            v *= *factor;
        if (series.style == analysis::SeriesStyle::Band && axis.y)
            for (double& v : series.upper)
                v *= *factor;
        if (series.style == analysis::SeriesStyle::Bars && axis.y == horizontal)
            series.width *= *factor; // the bars' width is along their key axis
    }
    spot.unit = unit;
    return true;
}

void useReadableUnits(analysis::PlotSpec& spec)
{
    for (int k = 0; k < static_cast<int>(spec.panels.size()); ++k)
        for (bool y : { false, true }) {
            analysis::PlotPanel& panel = spec.panels[static_cast<std::size_t>(k)];
            const analysis::PlotAxis& spot = y ? panel.y : panel.x;
            if (spot.log || !spot.ticks.empty())
                continue;
            double largest = 0.0;
            for (analysis::PlotSeries& series : panel.series) {
                const bool horizontal = series.style == analysis::SeriesStyle::Bars && series.horizontal;
                for (double v : *axisValues(series, y, horizontal))
                    if (std::isfinite(v))
                        largest = std::max(largest, std::abs(v));
            }
            if (largest == 0.0 || (largest >= 0.1 && largest < 10000.0))
                continue;
            const QString unit = readableUnit(spot.unit, largest);
            if (unit != spot.unit)
                convertAxis(spec, { k, y }, unit);
        }
}

} // namespace paynter::widgets
