#include "widgets/plots/plot_builder.h"

#include "widgets/plots/legend_placement.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QColor>

#include <algorithm>
#include <array>
#include <cmath>

namespace paynter::widgets {

namespace {

    // The first eight are matplotlib's "tab10" order; the ninth, a dark grey, is for data.
    const std::array<QColor, 9> kPalette { QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
        QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e), QColor(0x94, 0x67, 0xbd),
        QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf),
        QColor(0x40, 0x40, 0x40) };

    QColor colourOf(const analysis::PlotSeries& series, std::size_t position)
    {
        const std::size_t index = series.colour >= 0 ? static_cast<std::size_t>(series.colour) : position;
        return kPalette[index % kPalette.size()];
    }

    void configureAxis(QCPAxis* axis, const analysis::PlotAxis& spec)
    {
        axis->setLabel(spec.label());
        if (spec.log) {
            axis->setScaleType(QCPAxis::stLogarithmic);
            axis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
            axis->setNumberFormat(QStringLiteral("g"));
            axis->setNumberPrecision(4);
        }
        if (!spec.ticks.empty()) {
            auto ticker = QSharedPointer<QCPAxisTickerText>::create();
            for (const auto& [position, text] : spec.ticks)
                ticker->addTick(position, text);
            ticker->setSubTickCount(0);
            axis->setTicker(ticker);
        }
        if (spec.whole && !spec.log && spec.ticks.empty()) {
            // Steps of 1, or of a whole multiple of 1 on a long axis: never a tick at 0.5.
            auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
            ticker->setTickStep(1.0);
            ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
            axis->setTicker(ticker);
        }
        axis->setRangeReversed(spec.reversed);
    }

    double barWidth(const analysis::PlotSeries& series)
    {
        return series.width > 0 ? series.width : 0.8;
    }

    bool usable(double v, bool log)
    {
        return std::isfinite(v) && (!log || v > 0);
    }

    // Finite points only (and positive ones on a log axis), so that one bad value cannot
    // blank a panel's range. `upper` is kept in step when the series has one.
    struct Points {
        QVector<double> x, y, upper;
    };

    Points usablePoints(const analysis::PlotSeries& series, bool logX, bool logY)
    {
        Points p;
        const bool band = series.style == analysis::SeriesStyle::Band;
        for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
            if (!usable(series.x[i], logX) || !usable(series.y[i], logY))
                continue;
            if (band && (i >= series.upper.size() || !usable(series.upper[i], logY)))
                continue;
            p.x.push_back(series.x[i]);
            p.y.push_back(series.y[i]);
            if (band)
                p.upper.push_back(series.upper[i]);
        }
        return p;
    }

    QCPGraph* lineGraph(QCustomPlot& plot, QCPAxis* x, QCPAxis* y, const QString& name, const QPen& pen,
        const QVector<double>& xs, const QVector<double>& ys)
    {
        QCPGraph* graph = plot.addGraph(x, y);
        graph->setName(name);
        graph->setPen(pen);
        graph->setData(xs, ys, true);
        return graph;
    }

    // Draws one series; returns what represents it in a legend. The plot owns every plottable.
    QCPAbstractPlottable* addSeries(QCustomPlot& plot, QCPAxis* xAxis, QCPAxis* yAxis,
        const analysis::PlotPanel& panel, const analysis::PlotSeries& series, const QColor& colour)
    {
        using Style = analysis::SeriesStyle;
        const QPen pen(colour, 1.5);
        switch (series.style) {
        case Style::Line: {
            const Points p = usablePoints(series, panel.x.log, panel.y.log);
            return lineGraph(plot, xAxis, yAxis, series.name, pen, p.x, p.y);
        }
        case Style::LineMarkers:
        case Style::Markers: {
            const Points p = usablePoints(series, panel.x.log, panel.y.log);
            QCPGraph* graph = lineGraph(plot, xAxis, yAxis, series.name, pen, p.x, p.y);
            graph->setScatterStyle(QCPScatterStyle(
                QCPScatterStyle::ssCircle, colour, series.style == Style::Markers ? colour : Qt::white, 5));
            if (series.style == Style::Markers)
                graph->setLineStyle(QCPGraph::lsNone);
            return graph;
        }
        case Style::Path: {
            const Points p = usablePoints(series, panel.x.log, panel.y.log);
            auto* curve = new QCPCurve(xAxis, yAxis); // registers with, and is owned by, the plot
            curve->setName(series.name);
            curve->setPen(pen);
            curve->setData(p.x, p.y);
            return curve;
        }
        case Style::Band: {
            const Points p = usablePoints(series, panel.x.log, panel.y.log);
            QColor fill = colour;
            fill.setAlpha(60);
            QCPGraph* lower = lineGraph(plot, xAxis, yAxis, series.name, QPen(Qt::NoPen), p.x, p.y);
            QCPGraph* upper = lineGraph(plot, xAxis, yAxis, series.name, QPen(Qt::NoPen), p.x, p.upper);
            upper->setBrush(fill);
            upper->setChannelFillGraph(lower);
            return upper;
        }
        case Style::Bars: {
            QCPAxis* keyAxis = series.horizontal ? yAxis : xAxis;
            QCPAxis* valueAxis = series.horizontal ? xAxis : yAxis;
            const bool logKey = series.horizontal ? panel.y.log : panel.x.log;
            const bool logValue = series.horizontal ? panel.x.log : panel.y.log;
            const Points p = usablePoints(series, logKey, logValue);
            auto* bars = new QCPBars(keyAxis, valueAxis); // owned by the plot
            bars->setName(series.name);
            bars->setWidth(barWidth(series));
            bars->setPen(QPen(colour.darker(130), 1.0));
            QColor fill = colour;
            fill.setAlpha(170);
            bars->setBrush(fill);
            bars->setData(p.x, p.y, true);
            return bars;
        }
        }
        return nullptr;
    }

    // Room around the data (`factor` times the data's range); an empty range (a flat line,
    // one point) is opened.
    void padRange(QCPAxis* axis, double factor)
    {
        const QCPRange range = axis->range();
        if (range.size() <= 0.0) {
            const double c = range.center();
            if (axis->scaleType() == QCPAxis::stLogarithmic)
                axis->setRange(c / 2, c * 2);
            else
                axis->setRange(
                    c - (c != 0 ? 0.1 * std::abs(c) : 1.0), c + (c != 0 ? 0.1 * std::abs(c) : 1.0));
        } else if (factor != 1.0) {
            axis->scaleRange(factor, range.center());
        }
    }

    // Whole bars: QCustomPlot's rescale stops at their centres.
    void includeBars(QCPAxis* keyAxis, const analysis::PlotSeries& series)
    {
        const double width = barWidth(series);
        QCPRange range = keyAxis->range();
        for (double key : series.x)
            if (std::isfinite(key)) {
                range.expand(key - width / 2);
                range.expand(key + width / 2);
            }
        keyAxis->setRange(range);
    }

    // Gives both axes the same length per unit by widening the range that is too narrow.
    // Needs the laid-out rect size, so it runs after a replot.
    void equaliseScale(QCPAxisRect* rect)
    {
        QCPAxis* x = rect->axis(QCPAxis::atBottom);
        QCPAxis* y = rect->axis(QCPAxis::atLeft);
        if (rect->width() <= 0 || rect->height() <= 0)
            return;
        const double xPerPixel = x->range().size() / rect->width();
        const double yPerPixel = y->range().size() / rect->height();
        if (xPerPixel < yPerPixel)
            x->setScaleRatio(y, 1.0);
        else
            y->setScaleRatio(x, 1.0);
    }

} // namespace

void buildPlot(QCustomPlot& plot, const analysis::PlotSpec& spec)
{
    plot.clearPlottables();
    plot.setAutoAddPlottableToLegend(false); // each panel has its own legend
    plot.plotLayout()->clear(); // also removes the default axis rect and its legend
    int row = 0;
    if (!spec.title.isEmpty()) {
        // The layout owns its elements.
        plot.plotLayout()->addElement(
            row++, 0, new QCPTextElement(&plot, spec.title, QFont(QStringLiteral("sans"), 11, QFont::Bold)));
    }
    auto* grid = new QCPLayoutGrid; // owned by the plot's layout from the next line on
    plot.plotLayout()->addElement(row, 0, grid);
    const int columns = std::max(1, spec.columns);
    // Panels share their margins, so that axes line up along rows and columns.
    auto* margins = new QCPMarginGroup(&plot); // a QObject child of the plot
    std::vector<QCPAxisRect*> equalScale;
    for (std::size_t k = 0; k < spec.panels.size(); ++k) {
        const analysis::PlotPanel& panel = spec.panels[k];
        const int gridRow = 2 * (static_cast<int>(k) / columns);
        const int gridColumn = static_cast<int>(k) % columns;
        // Always a title element (maybe empty), so that every title row has a text's height.
        grid->addElement(
            gridRow, gridColumn, new QCPTextElement(&plot, panel.title, QFont(QStringLiteral("sans"), 9)));
        grid->setRowStretchFactor(gridRow, 0.01);
        auto* rect = new QCPAxisRect(&plot); // owned by the layout from the next line on
        grid->addElement(gridRow + 1, gridColumn, rect);
        rect->setMarginGroup(QCP::msAll, margins);
        QCPAxis* xAxis = rect->axis(QCPAxis::atBottom);
        QCPAxis* yAxis = rect->axis(QCPAxis::atLeft);
        configureAxis(xAxis, panel.x);
        configureAxis(yAxis, panel.y);
        bool onlyLines = true, verticalBars = false;
        int named = 0;
        std::vector<QCPAbstractPlottable*> drawn;
        for (std::size_t i = 0; i < panel.series.size(); ++i) {
            const analysis::PlotSeries& series = panel.series[i];
            onlyLines = onlyLines
                && (series.style == analysis::SeriesStyle::Line
                    || series.style == analysis::SeriesStyle::Band);
            verticalBars
                = verticalBars || (series.style == analysis::SeriesStyle::Bars && !series.horizontal);
            drawn.push_back(addSeries(plot, xAxis, yAxis, panel, series, colourOf(series, i)));
            named += !series.name.isEmpty();
        }
        const bool withLegend = named > 1; // unnamed series (a workspace's corners) stay out of it
        xAxis->rescale();
        yAxis->rescale();
        for (const analysis::PlotSeries& series : panel.series)
            if (series.style == analysis::SeriesStyle::Bars)
                includeBars(series.horizontal ? yAxis : xAxis, series);
        // Curves over time fill the width; points, bars and outlines get room at the edges.
        padRange(xAxis, onlyLines ? 1.0 : 1.12);
        padRange(yAxis, onlyLines ? 1.05 : 1.12);
        if (verticalBars && withLegend) // room above a histogram's bars for the legend
            yAxis->setRangeUpper(yAxis->range().lower + yAxis->range().size() / (1.0 - legendHeight(named)));
        if (withLegend) {
            auto* legend = new QCPLegend; // owned by the rect's inset layout
            const AxisView x { xAxis->range().lower, xAxis->range().upper, panel.x.log, panel.x.reversed };
            const AxisView y { yAxis->range().lower, yAxis->range().upper, panel.y.log, panel.y.reversed };
            rect->insetLayout()->addElement(legend, emptiestCorner(panel, x, y, legendHeight(named)));
            legend->setLayer(QStringLiteral("legend"));
            legend->setFont(QFont(QStringLiteral("sans"), 8));
            legend->setBrush(QColor(255, 255, 255, 210));
            for (std::size_t i = 0; i < drawn.size(); ++i)
                if (drawn[i] && !panel.series[i].name.isEmpty())
                    drawn[i]->addToLegend(legend);
        }
        if (panel.equalScale)
            equalScale.push_back(rect);
    }
    if (!equalScale.empty()) {
        plot.replot(QCustomPlot::rpImmediateRefresh); // lays the rects out
        for (QCPAxisRect* rect : equalScale)
            equaliseScale(rect);
    }
}

} // namespace paynter::widgets
