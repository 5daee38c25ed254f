#pragma once
// Renders a plot definition into a PNG, SVG or PDF file without showing a window (works
// under QT_QPA_PLATFORM=offscreen). Needs a QApplication; without one it returns an error
// instead of aborting.
#include "core/analysis/plot_spec.h"
#include "core/util/diagnostic.h"

#include <QSize>

#include <optional>

namespace paynter::widgets {

enum class PlotFormat { Png, Svg, Pdf };

std::optional<PlotFormat> plotFormatFromName(const QString& name); // "png", "svg", "pdf"
QString plotFormatSuffix(PlotFormat format);                      // "png", ...

// The panels share the height; the default size gives each of three panels ~250 px.
Diagnostics exportPlot(const analysis::PlotSpec& spec, const QString& path, PlotFormat format, QSize size = {});

} // namespace paynter::widgets
