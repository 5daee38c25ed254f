#include "core/analysis/plot_spec.h"

#include "core/analysis/plots/plot_support.h"
#include "core/kinds/experiment_kinds.h"

#include <algorithm>

namespace paynter::analysis {

namespace {

    QString trimmedSuffix(const QString& name, const QString& suffix)
    {
        return name.endsWith(suffix) ? name.left(name.size() - suffix.size()) : name;
    }

} // namespace

QString PlotAxis::label() const
{
    if (!ticks.empty())
        return quantity;
    return QStringLiteral("%1 [%2]").arg(quantity, unit.isEmpty() ? QStringLiteral("SI") : unit);
}

PlotSeries lineSeries(const QString& name, const std::vector<double>& x, const std::vector<double>& y)
{
    PlotSeries s;
    s.name = name;
    s.x = x;
    s.y = y;
    s.x.resize(std::min(x.size(), y.size()));
    s.y.resize(s.x.size());
    return s;
}

std::vector<PlotPanel> columnPanels(const QString& xQuantity, const QString& xUnit,
    const std::vector<double>& x, const std::vector<OutputColumn>& columns, bool logX)
{
    std::vector<PlotPanel> panels;
    for (const OutputColumn& column : columns) {
        PlotPanel* panel = nullptr;
        for (auto& p : panels)
            if (p.y.unit == column.unit)
                panel = &p;
        if (!panel) {
            PlotPanel p;
            p.x = { xQuantity, xUnit, logX };
            p.y = { column.name, column.unit, false };
            panels.push_back(std::move(p));
            panel = &panels.back();
        } else {
            // Several quantities share the axis: name it by what they have in common.
            panel->y.quantity = QStringLiteral("value");
        }
        panel->series.push_back(lineSeries(column.name, x, column.values));
    }
    return panels;
}

std::vector<PlotPanel> bodePanels(const ExperimentResult& result)
{
    PlotPanel magnitude;
    magnitude.title = QStringLiteral("magnitude");
    magnitude.x = { result.independentName, result.independentUnit, true };
    magnitude.y = { QStringLiteral("magnitude"), QStringLiteral("dB"), false };
    PlotPanel phase;
    phase.title = QStringLiteral("phase");
    phase.x = magnitude.x;
    phase.y = { QStringLiteral("phase"), QStringLiteral("deg"), false };
    for (const OutputColumn& column : result.columns) {
        if (column.unit == QLatin1String("dB"))
            magnitude.series.push_back(lineSeries(
                trimmedSuffix(column.name, QStringLiteral(" dB")), result.independent, column.values));
        else if (column.unit == QLatin1String("deg"))
            phase.series.push_back(lineSeries(
                trimmedSuffix(column.name, QStringLiteral(" phase")), result.independent, column.values));
    }
    return { magnitude, phase };
}

PlotSpec columnsPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    spec.panels
        = columnPanels(result.independentName, result.independentUnit, result.independent, result.columns);
    return spec;
}

PlotSpec linearPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    spec.panels = bodePanels(result);
    return spec;
}

PlotSpec sweepResponsePlot(const ExperimentResult& result)
{
    PlotSpec spec = linearPlot(result);
    for (const ResultTable& table : result.tables)
        if (table.name == QLatin1String("signals") && !table.columns.empty()) {
            const std::vector<OutputColumn> signals(table.columns.begin() + 1, table.columns.end());
            for (PlotPanel& panel : columnPanels(
                     table.columns[0].name, table.columns[0].unit, table.columns[0].values, signals)) {
                panel.title = QStringLiteral("sweep record");
                spec.panels.push_back(std::move(panel));
            }
        }
    return spec;
}

PlotSpec variantsPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    // The child's independent variable: a frequency axis of a linear child is logarithmic.
    const QString childKind = result.details.value(QStringLiteral("childKind")).toString();
    const bool logX = childKind == QLatin1String("linear") || childKind == QLatin1String("sweep_response");
    spec.panels = columnPanels(
        result.independentName, result.independentUnit, result.independent, result.columns, logX);
    const QString output = result.details.value(QStringLiteral("output")).toString();
    if (!output.isEmpty())
        for (PlotPanel& panel : spec.panels)
            panel.y.quantity = output;
    return spec;
}

PlotSpec standardPlot(const ExperimentResult& result)
{
    const kinds::ExperimentKind* kind = kinds::findExperimentKind(result.kind);
    return kind && kind->plot ? kind->plot(result) : columnsPlot(result);
}

} // namespace paynter::analysis
