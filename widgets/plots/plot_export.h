#pragma once
// Renders a plot definition into a PNG, SVG or PDF file without showing a window (works
// under QT_QPA_PLATFORM=offscreen). Needs a QApplication; without one it returns an error
// instead of aborting.
#include "core/analysis/plot_spec.h"
#include "core/util/diagnostic.h"
#include "core/util/result.h"

#include <QByteArray>

#include <QSize>

#include <optional>

namespace paynter::widgets {

enum class PlotFormat { Png, Svg, Pdf };

std::optional<PlotFormat> plotFormatFromName(const QString& name); // "png", "svg", "pdf"
QString plotFormatSuffix(PlotFormat format); // "png", ...

// 900 px wide (420 px per column beyond two), 120 px plus 260 px per row of panels high.
QSize defaultPlotSize(const analysis::PlotSpec& spec);

// The plot as an SVG document in memory (an HTML report embeds it).
Result<QByteArray> plotSvg(const analysis::PlotSpec& spec, QSize size = {});

// The panels share the size; the default is defaultPlotSize(spec).
Diagnostics exportPlot(
    const analysis::PlotSpec& spec, const QString& path, PlotFormat format, QSize size = {});

} // namespace paynter::widgets
