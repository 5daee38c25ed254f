#pragma once
// Units a person reads: 289.8 um rather than 0.00028982985 m. Offers the units an axis can
// be shown in (the same quantity with another SI prefix: m, mm, um, nm; rad, mrad, urad;
// Hz, kHz), picks the one that puts a range's numbers between 1 and 1000, and converts a
// plot definition's axes to chosen units. Units that units::parse cannot read, dB, deg
// and dimensionless axes stay as they are.
#include "core/analysis/plot_spec.h"
#include "core/experiment/metric.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace paynter::widgets {

// The units `unit` can be shown in, itself first; empty when it has no prefixed forms.
QStringList displayUnitChoices(const QString& unit);

// Factor from `from` to `to` (value in `to` = value in `from` * factor); nullopt when
// they are not units of one quantity.
std::optional<double> conversionFactor(const QString& from, const QString& to);

// The choice for `unit` in which `magnitude` (a typical absolute value, in `unit`) reads
// between 1 and 1000; `unit` itself when there is no choice.
QString readableUnit(const QString& unit, double magnitude);

// "289.8 um": a value in `unit` in its readable unit with `digits` significant digits.
QString formatQuantity(double value, const QString& unit, int digits = 4);

// A metric as a person reads it: in its display unit when it has one ("289.8 um" for a
// stroke of an output in um, "12.5 um/V"), else as formatQuantity() of its SI value.
QString formatMetric(const Metric& metric, int digits = 4);

// Which axis of which panel.
struct AxisRef {
    int panel = 0;
    bool y = true;
    bool operator<(const AxisRef& o) const { return panel != o.panel ? panel < o.panel : y < o.y; }
};

// Converts the series on one axis of one panel to `unit` (a choice of the axis's unit);
// false when the unit does not fit. Bars on a horizontal panel follow their axes.
bool convertAxis(analysis::PlotSpec& spec, const AxisRef& axis, const QString& unit);

// Gives every linear axis whose numbers would read badly (all below 0.1 or above 10000 in
// magnitude) its readable unit.
void useReadableUnits(analysis::PlotSpec& spec);

} // namespace paynter::widgets
