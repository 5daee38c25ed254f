// fit: the measured data (markers) against the fitted curve and the initial model, and the
// residuals (fitted - measured) over the same independent variable. Columns: measured,
// "<output> fitted", residual, "<output> initial", all in the data's unit. A fit still
// running carries the table "iterations": its residual RMS falls iteration by iteration in
// a third panel (log scale while every value is above zero).
#include "core/analysis/plots/plot_support.h"

#include <algorithm>

namespace paynter::analysis {

namespace {

    std::optional<PlotPanel> iterationsPanel(const ExperimentResult& result)
    {
        const ResultTable* history = nullptr;
        for (const ResultTable& table : result.tables)
            if (table.name == QLatin1String("iterations") && table.columns.size() >= 2)
                history = &table;
        if (!history)
            return std::nullopt;
        const OutputColumn& iteration = history->columns[0];
        const OutputColumn& rms = history->columns[1];
        PlotPanel panel;
        panel.title = QStringLiteral("residual RMS per iteration");
        panel.x = { QStringLiteral("iteration"), iteration.unit, false };
        panel.x.whole = true;
        const bool positive = !rms.values.empty()
            && std::all_of(rms.values.begin(), rms.values.end(), [](double v) { return v > 0.0; });
        panel.y = { QStringLiteral("residual RMS"), rms.unit, positive };
        panel.series.push_back(plots::seriesOf(
            SeriesStyle::LineMarkers, QStringLiteral("residual RMS"), iteration.values, rms.values, 0));
        return panel;
    }

} // namespace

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
    if (auto history = iterationsPanel(result))
        spec.panels.push_back(std::move(*history));
    return spec;
}

} // namespace paynter::analysis
