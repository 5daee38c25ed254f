#pragma once
// Where a panel's legend hides the least of its data: the corner of the axis rect that
// holds the fewest points of the series (lines and outlines sampled along their segments,
// bands and bars over their area), for the axis ranges the panel is drawn with.
#include "core/analysis/plot_spec.h"

#include <Qt>

namespace paynter::widgets {

struct AxisView {
    double lower = 0.0;
    double upper = 1.0;
    bool log = false;
    bool reversed = false;
};

// Top right unless another corner is emptier; `entries` sizes the legend.
Qt::Alignment emptiestCorner(const analysis::PlotPanel& panel, const AxisView& x, const AxisView& y, int entries);

} // namespace paynter::widgets
