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

PlotSeries seriesOf(SeriesStyle style, const QString& name, std::vector<double> x, std::vector<double> y, int colour = -1);

} // namespace paynter::analysis::plots
