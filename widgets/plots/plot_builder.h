#pragma once
// Fills a QCustomPlot from a plot definition: one axis rect per panel, stacked, with
// quantity-and-unit axis labels, log axes where the definition says so, and a legend for
// panels with several series. The GUI's plot views and the offscreen export share it.
#include "core/analysis/plot_spec.h"

class QCustomPlot;

namespace paynter::widgets {

void buildPlot(QCustomPlot& plot, const analysis::PlotSpec& spec);

} // namespace paynter::widgets
