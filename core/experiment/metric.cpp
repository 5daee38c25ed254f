#include "core/experiment/metric.h"

#include "core/units/unit.h"

#include <algorithm>

namespace paynter {

namespace {

    // The scale of the display unit to SI when it measures the SI unit's quantity.
    std::optional<double> displayScale(const Metric& metric)
    {
        if (metric.displayUnit.isEmpty() || metric.displayUnit == metric.unit)
            return std::nullopt;
        const auto shown = units::parse(metric.displayUnit);
        const auto si = units::parse(metric.unit);
        if (!shown || !si || shown->dimension != si->dimension || !(shown->scale > 0.0))
            return std::nullopt;
        return shown->scale / si->scale;
    }

} // namespace

double Metric::shownValue() const
{
    const auto scale = displayScale(*this);
    return scale ? value / *scale : value;
}

QString Metric::shownUnit() const
{
    return displayScale(*this) ? displayUnit : unit;
}

void Metrics::set(Metric metric)
{
    const auto at = std::lower_bound(m_metrics.begin(), m_metrics.end(), metric.name,
        [](const Metric& m, const QString& name) { return m.name < name; });
    if (at != m_metrics.end() && at->name == metric.name)
        *at = std::move(metric);
    else
        m_metrics.insert(at, std::move(metric));
}

const Metric* Metrics::find(const QString& name) const
{
    const auto at = std::lower_bound(m_metrics.begin(), m_metrics.end(), name,
        [](const Metric& m, const QString& n) { return m.name < n; });
    return at != m_metrics.end() && at->name == name ? &*at : nullptr;
}

std::optional<double> Metrics::value(const QString& name) const
{
    const Metric* metric = find(name);
    return metric ? std::optional<double>(metric->value) : std::nullopt;
}

QStringList Metrics::names() const
{
    QStringList names;
    for (const Metric& m : m_metrics)
        names << m.name;
    return names;
}

} // namespace paynter
