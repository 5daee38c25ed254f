// workspace: the reachable box seen along each pair of axes (XY, XZ, YZ, ...): its outline
// and its corners, in the axes' display units. The result's rows are the box's corners,
// the first axis as the independent variable and one column per further axis.
#include "core/analysis/plots/plot_support.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::analysis {

namespace {

    struct Axis {
        QString name;
        QString unit;
        const std::vector<double>* values;
        double low = std::numeric_limits<double>::infinity();
        double high = -std::numeric_limits<double>::infinity();
    };

    std::vector<Axis> boxAxes(const ExperimentResult& result)
    {
        std::vector<Axis> axes { { result.independentName, result.independentUnit, &result.independent } };
        for (const OutputColumn& column : result.columns)
            axes.push_back({ column.name, column.unit, &column.values });
        for (Axis& axis : axes)
            for (double v : *axis.values)
                if (std::isfinite(v)) {
                    axis.low = std::min(axis.low, v);
                    axis.high = std::max(axis.high, v);
                }
        std::erase_if(axes, [](const Axis& a) { return !(a.low <= a.high); });
        return axes;
    }

    PlotPanel projection(const Axis& a, const Axis& b)
    {
        PlotPanel panel;
        panel.title = QStringLiteral("%1%2 projection").arg(a.name.toUpper(), b.name.toUpper());
        panel.x = { a.name, a.unit, false };
        panel.y = { b.name, b.unit, false };
        panel.equalScale = a.unit == b.unit;
        panel.series.push_back(plots::seriesOf(SeriesStyle::Path, QStringLiteral("reachable box"),
            { a.low, a.high, a.high, a.low, a.low }, { b.low, b.low, b.high, b.high, b.low }, 0));
        // The corners as the result lists them, each projected point once; unnamed, so that
        // no legend covers a corner to say what the outline says.
        std::vector<std::pair<double, double>> corners;
        for (std::size_t i = 0; i < a.values->size() && i < b.values->size(); ++i) {
            const std::pair<double, double> p { (*a.values)[i], (*b.values)[i] };
            if (std::isfinite(p.first) && std::isfinite(p.second)
                && std::find(corners.begin(), corners.end(), p) == corners.end())
                corners.push_back(p);
        }
        PlotSeries marks = plots::seriesOf(SeriesStyle::Markers, QString(), {}, {}, 1);
        for (const auto& p : corners) {
            marks.x.push_back(p.first);
            marks.y.push_back(p.second);
        }
        panel.series.push_back(std::move(marks));
        return panel;
    }

} // namespace

PlotSpec workspacePlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    const std::vector<Axis> axes = boxAxes(result);
    if (axes.size() == 1) {
        // One axis: its interval on a line.
        const Axis& a = axes.front();
        PlotPanel panel;
        panel.title = QStringLiteral("reach along %1").arg(a.name);
        panel.x = { a.name, a.unit, false };
        panel.y = { QStringLiteral("axis"), QString(), false, { { 0.0, a.name } } };
        panel.series.push_back(
            plots::seriesOf(SeriesStyle::Path, QStringLiteral("reach"), { a.low, a.high }, { 0.0, 0.0 }, 0));
        panel.series.push_back(
            plots::seriesOf(SeriesStyle::Markers, QString(), { a.low, a.high }, { 0.0, 0.0 }, 1));
        spec.panels.push_back(std::move(panel));
    }
    // Up to three axes every pair; beyond (translations and rotations), the pairs of a unit,
    // or every pair when no two axes share one.
    for (bool all : { axes.size() <= 3, true }) {
        for (std::size_t i = 0; i < axes.size(); ++i)
            for (std::size_t j = i + 1; j < axes.size(); ++j)
                if (all || axes[i].unit == axes[j].unit)
                    spec.panels.push_back(projection(axes[i], axes[j]));
        if (!spec.panels.empty())
            break;
    }
    spec.columns = static_cast<int>(std::min<std::size_t>(3, std::max<std::size_t>(1, spec.panels.size())));
    return spec;
}

} // namespace paynter::analysis
