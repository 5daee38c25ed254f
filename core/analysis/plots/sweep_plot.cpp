// parameter_sweep: each metric against the first swept parameter; a second parameter gives
// one curve per value. The table's columns are the second parameter (if any) and the
// metrics; details.parameters says which are parameters and how the sweep was spaced.
#include "core/analysis/plots/plot_support.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>

namespace paynter::analysis {

namespace {

    struct Swept {
        QString name;
        QString unit;
        bool log = false;
    };

    std::vector<Swept> sweptParameters(const ExperimentResult& result)
    {
        std::vector<Swept> swept;
        for (const QJsonValue& value : result.details.value(QStringLiteral("parameters")).toArray()) {
            const QJsonObject p = value.toObject();
            swept.push_back(
                { p.value(QStringLiteral("name")).toString(), p.value(QStringLiteral("unit")).toString(),
                    p.value(QStringLiteral("spacing")).toString() == QLatin1String("log") });
        }
        // Without the description (a hand-made result) the independent variable is the one parameter.
        if (swept.empty() || swept.front().name != result.independentName)
            swept = { { result.independentName, result.independentUnit, false } };
        return swept;
    }

    QString valueText(const Swept& parameter, double value)
    {
        return QStringLiteral("%1 = %2%3")
            .arg(parameter.name, QString::number(value, 'g', 6),
                parameter.unit.isEmpty() ? QString() : QLatin1Char(' ') + parameter.unit);
    }

} // namespace

PlotSpec parameterSweepPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    const std::vector<Swept> swept = sweptParameters(result);
    const OutputColumn* second
        = swept.size() > 1 ? plots::findColumn(result.columns, swept[1].name) : nullptr;
    // The second parameter's values in the order of the grid (it varies fastest).
    std::vector<double> levels;
    if (second)
        for (double v : second->values)
            if (std::find(levels.begin(), levels.end(), v) == levels.end())
                levels.push_back(v);
    for (const OutputColumn& column : result.columns) {
        if (&column == second)
            continue;
        // Metrics are SI: 0.00029 m reads better as 290 um.
        const plots::DisplayScale display = plots::displayScale(column.values, column.unit);
        const std::vector<double> values = plots::scaled(column.values, display.factor);
        PlotPanel panel;
        panel.title = column.name;
        panel.x = { swept.front().name, swept.front().unit, swept.front().log };
        panel.y = { column.name, display.unit, false };
        if (!second) {
            panel.series.push_back(lineSeries(column.name, result.independent, values));
            panel.series.back().style = SeriesStyle::LineMarkers;
        } else {
            for (double level : levels) {
                std::vector<double> x, y;
                for (std::size_t i = 0;
                     i < second->values.size() && i < values.size() && i < result.independent.size(); ++i)
                    if (second->values[i] == level) {
                        x.push_back(result.independent[i]);
                        y.push_back(values[i]);
                    }
                panel.series.push_back(
                    plots::seriesOf(SeriesStyle::LineMarkers, valueText(swept[1], level), x, y));
            }
        }
        spec.panels.push_back(std::move(panel));
    }
    spec.columns = plots::gridColumns(spec.panels.size());
    return spec;
}

} // namespace paynter::analysis
