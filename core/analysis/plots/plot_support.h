#pragma once
// Look-ups the kinds' plots share: columns by name, metrics by name, the plot title and
// the grid a number of panels is laid out in.
#include "core/analysis/plot_spec.h"

#include <optional>

namespace paynter::analysis::plots {

QString plotTitle(const ExperimentResult& result); // "NAME (kind)"

const OutputColumn* findColumn(const std::vector<OutputColumn>& columns, const QString& name);
// The first column whose name ends with `suffix` (" fitted").
const OutputColumn* findColumnEndingWith(const std::vector<OutputColumn>& columns, const QString& suffix);

// A metric's SI value; nullopt when it is missing or not a number.
std::optional<double> metricSi(const ExperimentResult& result, const QString& name);

// Panels per row: one column up to three panels, two beyond.
int gridColumns(std::size_t panels);

// A prefix for an SI unit that brings the largest |value| into [1, 1000): a stroke of
// 0.00029 m reads 290 um. Displayed value = value / factor. Units that are not a plain SI
// symbol ("N*s/m", "1", "%", "mm") keep factor 1.
struct DisplayScale {
    QString unit;
    double factor = 1.0;
};
DisplayScale displayScale(const std::vector<double>& values, const QString& siUnit);
std::vector<double> scaled(std::vector<double> values, double factor);

PlotSeries seriesOf(
    SeriesStyle style, const QString& name, std::vector<double> x, std::vector<double> y, int colour = -1);

} // namespace paynter::analysis::plots
