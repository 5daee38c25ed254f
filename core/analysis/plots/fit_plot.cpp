// fit: the measured data (markers) against the fitted curve and the initial model, and the
// residuals (fitted - measured) over the same independent variable. Columns: measured,
// "<output> fitted", residual, "<output> initial", all in the data's unit.
#include "core/analysis/plots/plot_support.h"

namespace paynter::analysis {

PlotSpec fitPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    const OutputColumn* measured = plots::findColumn(result.columns, QStringLiteral("measured"));
    const OutputColumn* fitted = plots::findColumnEndingWith(result.columns, QStringLiteral(" fitted"));
    const OutputColumn* initial = plots::findColumnEndingWith(result.columns, QStringLiteral(" initial"));
    const OutputColumn* residual = plots::findColumn(result.columns, QStringLiteral("residual"));
    if (!measured || !fitted) {
        spec.panels = columnPanels(
            result.independentName, result.independentUnit, result.independent, result.columns);
        return spec;
    }
    const QString output = fitted->name.chopped(7);
    PlotPanel data;
    data.title = QStringLiteral("%1: measured and fitted").arg(output);
    data.x = { result.independentName, result.independentUnit, false };
    data.y = { output, measured->unit, false };
    data.series.push_back(plots::seriesOf(
        SeriesStyle::Markers, QStringLiteral("measured"), result.independent, measured->values, 8));
    data.series.push_back(
        plots::seriesOf(SeriesStyle::Line, QStringLiteral("fitted"), result.independent, fitted->values, 1));
    if (initial)
        data.series.push_back(plots::seriesOf(
            SeriesStyle::Line, QStringLiteral("initial model"), result.independent, initial->values, 2));
    spec.panels.push_back(std::move(data));
    if (residual) {
        PlotPanel panel;
        panel.title = QStringLiteral("residuals (fitted - measured)");
        panel.x = spec.panels.front().x;
        panel.y = { QStringLiteral("residual"), residual->unit, false };
        panel.series.push_back(plots::seriesOf(
            SeriesStyle::Markers, QStringLiteral("residual"), result.independent, residual->values, 8));
        if (!result.independent.empty())
            panel.series.push_back(
                plots::seriesOf(SeriesStyle::Line, QString(), // the zero line needs no legend
                    { result.independent.front(), result.independent.back() }, { 0.0, 0.0 }, 5));
        spec.panels.push_back(std::move(panel));
    }
    return spec;
}

} // namespace paynter::analysis
