#pragma once
// Fills a QCustomPlot from a plot definition: one axis rect per panel, in the definition's
// grid, each under its title, with quantity-and-unit axis labels, log axes and labelled
// ticks where the definition says so, and a legend for panels with several series. Lines,
// markers, outlines, filled bands and bars are drawn as the series' style says. A panel
// with an equal scale is fitted to the plot's current size (call again after a resize).
// The GUI's plot views and the offscreen export share it.
#include "core/analysis/plot_spec.h"

class QCustomPlot;

namespace paynter::widgets {

void buildPlot(QCustomPlot& plot, const analysis::PlotSpec& spec);

} // namespace paynter::widgets
