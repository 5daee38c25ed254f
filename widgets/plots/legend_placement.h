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

// The part of a panel's height a legend of `entries` entries takes, about.
double legendHeight(int entries);

// Top right unless another corner is emptier, for a legend 0.4 of the width and `height`
// (a fraction) of the height.
Qt::Alignment emptiestCorner(
    const analysis::PlotPanel& panel, const AxisView& x, const AxisView& y, double height);

} // namespace paynter::widgets
