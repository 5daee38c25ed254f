#include "widgets/plots/plot_export.h"

#include "widgets/plots/plot_builder.h"

#include "widgets/plots/qcustomplot_include.h"

#include <QApplication>
#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QSvgGenerator>

#include <algorithm>

namespace paynter::widgets {

std::optional<PlotFormat> plotFormatFromName(const QString& name)
{
    const QString n = name.toLower();
    if (n == QLatin1String("png"))
        return PlotFormat::Png;
    if (n == QLatin1String("svg"))
        return PlotFormat::Svg;
    if (n == QLatin1String("pdf"))
        return PlotFormat::Pdf;
    return std::nullopt;
}

QString plotFormatSuffix(PlotFormat format)
{
    switch (format) {
    case PlotFormat::Png:
        return QStringLiteral("png");
    case PlotFormat::Svg:
        return QStringLiteral("svg");
    case PlotFormat::Pdf:
        return QStringLiteral("pdf");
    }
    return {};
}

QSize defaultPlotSize(const analysis::PlotSpec& spec)
{
    const int columns = std::max(1, spec.columns);
    const int rows = (static_cast<int>(spec.panels.size()) + columns - 1) / columns;
    return QSize(columns <= 2 ? 900 : 420 * columns, 120 + 260 * std::max(1, rows));
}

Result<QByteArray> plotSvg(const analysis::PlotSpec& spec, QSize size)
{
    if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
        return Result<QByteArray>::failure(
            QStringLiteral("plot"), QStringLiteral("cannot draw a plot: the program has no QApplication"));
    if (spec.panels.empty())
        return Result<QByteArray>::failure(QStringLiteral("plot"), QStringLiteral("nothing to plot"));
    if (!size.isValid())
        size = defaultPlotSize(spec);
    QCustomPlot plot;
    plot.resize(size);
    plot.setViewport(QRect(QPoint(0, 0), size)); // as exportPlot: the layout gets its size now
    buildPlot(plot, spec);
    plot.replot(QCustomPlot::rpImmediateRefresh);
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(spec.title);
    generator.setDescription(QStringLiteral("Paynter plot"));
    QCPPainter painter;
    if (!painter.begin(&generator))
        return Result<QByteArray>::failure(QStringLiteral("plot"), QStringLiteral("cannot draw the SVG"));
    plot.toPainter(&painter, size.width(), size.height());
    painter.end();
    return buffer.data();
}

Diagnostics exportPlot(const analysis::PlotSpec& spec, const QString& path, PlotFormat format, QSize size)
{
    Diagnostics errors;
    if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
        errors.error(path, QStringLiteral("cannot draw a plot: the program has no QApplication"));
        return errors;
    }
    if (spec.panels.empty()) {
        errors.error(path, QStringLiteral("nothing to plot"));
        return errors;
    }
    if (!size.isValid())
        size = defaultPlotSize(spec);
    if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
        errors.error(path, QStringLiteral("cannot create the directory"));
        return errors;
    }
    QCustomPlot plot;
    plot.resize(size);
    // A widget never shown gets no resize event: give the layout its size now, so that the
    // equal scales fitted while building hold in the file.
    plot.setViewport(QRect(QPoint(0, 0), size));
    buildPlot(plot, spec);
    plot.replot(QCustomPlot::rpImmediateRefresh);
    bool ok = false;
    switch (format) {
    case PlotFormat::Png:
        ok = plot.savePng(path, size.width(), size.height(), 1.0, -1, 96);
        break;
    case PlotFormat::Pdf:
        ok = plot.savePdf(
            path, size.width(), size.height(), QCP::epNoCosmetic, QStringLiteral("Paynter"), spec.title);
        break;
    case PlotFormat::Svg: {
        // QCustomPlot has no SVG export of its own; draw it onto an SVG generator.
        QSvgGenerator generator;
        generator.setFileName(path);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(spec.title);
        generator.setDescription(QStringLiteral("Paynter plot"));
        QCPPainter painter;
        if (painter.begin(&generator)) {
            plot.toPainter(&painter, size.width(), size.height());
            ok = painter.end();
        }
        break;
    }
    }
    if (!ok)
        errors.error(path, QStringLiteral("cannot write the %1 file").arg(plotFormatSuffix(format)));
    return errors;
}

} // namespace paynter::widgets
