#include "widgets/plots/plot_builder.h"

#include "widgets/plots/qcustomplot_include.h"

#include <QColor>

#include <array>
#include <cmath>

namespace paynter::widgets {

namespace {

    const std::array<QColor, 8> kPalette { QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
        QColor(0xff, 0x7f, 0x0e), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b), QColor(0xe3, 0x77, 0xc2),
        QColor(0x17, 0xbe, 0xcf) };

    void configureAxis(QCPAxis* axis, const analysis::PlotAxis& spec)
    {
        axis->setLabel(spec.label());
        if (spec.log) {
            axis->setScaleType(QCPAxis::stLogarithmic);
            axis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
            axis->setNumberFormat(QStringLiteral("g"));
            axis->setNumberPrecision(4);
        }
    }

    // Finite points only (and positive ones on a log axis), so that one bad value cannot
    // blank a panel's range.
    void addSeries(QCPGraph* graph, const analysis::PlotSeries& series, bool logX, bool logY)
    {
        QVector<double> x, y;
        x.reserve(static_cast<qsizetype>(series.x.size()));
        y.reserve(static_cast<qsizetype>(series.y.size()));
        for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
            const double xi = series.x[i];
            const double yi = series.y[i];
            if (!std::isfinite(xi) || !std::isfinite(yi) || (logX && xi <= 0) || (logY && yi <= 0))
                continue;
            x.push_back(xi);
            y.push_back(yi);
        }
        graph->setData(x, y, true);
    }

} // namespace

void buildPlot(QCustomPlot& plot, const analysis::PlotSpec& spec)
{
    plot.clearGraphs();
    plot.setAutoAddPlottableToLegend(false); // each panel has its own legend
    plot.plotLayout()->clear(); // also removes the default axis rect and its legend
    int row = 0;
    if (!spec.title.isEmpty()) {
        // The layout owns its elements.
        plot.plotLayout()->addElement(row++, 0, new QCPTextElement(&plot, spec.title, QFont(QStringLiteral("sans"), 11, QFont::Bold)));
    }
    // Stacked panels share their left and right margins, so their axes line up.
    auto* margins = new QCPMarginGroup(&plot); // a QObject child of the plot
    for (const analysis::PlotPanel& panel : spec.panels) {
        auto* rect = new QCPAxisRect(&plot); // owned by the layout from the next line on
        plot.plotLayout()->addElement(row++, 0, rect);
        rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
        QCPAxis* xAxis = rect->axis(QCPAxis::atBottom);
        QCPAxis* yAxis = rect->axis(QCPAxis::atLeft);
        configureAxis(xAxis, panel.x);
        configureAxis(yAxis, panel.y);
        QCPLegend* legend = nullptr;
        if (panel.series.size() > 1) {
            legend = new QCPLegend; // owned by the rect's inset layout
            rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
            legend->setLayer(QStringLiteral("legend"));
            legend->setFont(QFont(QStringLiteral("sans"), 8));
        }
        for (std::size_t i = 0; i < panel.series.size(); ++i) {
            QCPGraph* graph = plot.addGraph(xAxis, yAxis);
            graph->setName(panel.series[i].name);
            graph->setPen(QPen(kPalette[i % kPalette.size()], 1.5));
            addSeries(graph, panel.series[i], panel.x.log, panel.y.log);
            if (legend)
                graph->addToLegend(legend);
        }
        xAxis->rescale();
        yAxis->rescale();
        // A flat line would get an empty range: open it a little.
        if (yAxis->range().size() <= 0.0)
            yAxis->setRange(yAxis->range().center() - 1.0, yAxis->range().center() + 1.0);
        else
            yAxis->scaleRange(1.05, yAxis->range().center());
    }
}

} // namespace paynter::widgets
