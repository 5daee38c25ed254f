// monte_carlo: the percentile bands of the banded output (table "bands": time, then the
// output's p5, p50, p95, mean, p25, p75) and a histogram of every metric of the samples,
// marked at the metric's p5, p50 and p95.
#include "core/analysis/plots/plot_support.h"

#include <algorithm>
#include <cmath>

namespace paynter::analysis {

namespace {

    constexpr int kBandColour = 0;
    constexpr int kMeanColour = 1;

    std::optional<PlotPanel> bandsPanel(const ExperimentResult& result)
    {
        const ResultTable* table = nullptr;
        for (const ResultTable& t : result.tables)
            if (t.name == QLatin1String("bands") && !t.columns.empty())
                table = &t;
        if (!table)
            return std::nullopt;
        const OutputColumn& time = table->columns.front();
        const std::vector<OutputColumn> rest(table->columns.begin() + 1, table->columns.end());
        const OutputColumn* p50 = plots::findColumnEndingWith(rest, QStringLiteral(" p50"));
        if (!p50)
            return std::nullopt;
        const QString output = p50->name.chopped(4);
        auto column
            = [&](const char* suffix) { return plots::findColumn(rest, output + QLatin1String(suffix)); };
        PlotPanel panel;
        panel.title = QStringLiteral("%1: percentiles over the samples").arg(output);
        panel.x = { time.name, time.unit, false };
        panel.y = { output, p50->unit, false };
        auto band = [&](const OutputColumn* low, const OutputColumn* high, const QString& name) {
            if (!low || !high)
                return;
            PlotSeries s = plots::seriesOf(SeriesStyle::Band, name, time.values, low->values, kBandColour);
            s.upper = high->values;
            const std::size_t n = std::min({ s.x.size(), s.y.size(), s.upper.size() });
            s.x.resize(n);
            s.y.resize(n);
            s.upper.resize(n);
            panel.series.push_back(std::move(s));
        };
        band(column(" p5"), column(" p95"), QStringLiteral("p5 - p95"));
        band(column(" p25"), column(" p75"), QStringLiteral("p25 - p75"));
        panel.series.push_back(lineSeries(QStringLiteral("median"), time.values, p50->values));
        panel.series.back().colour = kBandColour;
        if (const OutputColumn* mean = column(" mean")) {
            panel.series.push_back(lineSeries(QStringLiteral("mean"), time.values, mean->values));
            panel.series.back().colour = kMeanColour;
        }
        return panel;
    }

    // Equal bins over [min, max] of the finite values: about sqrt(n) of them, 5 to 40.
    PlotPanel histogramPanel(const ExperimentResult& result, const OutputColumn& column)
    {
        // Metrics are SI: 0.00029 m reads better as 290 um.
        const plots::DisplayScale display = plots::displayScale(column.values, column.unit);
        std::vector<double> values;
        for (double v : column.values)
            if (std::isfinite(v))
                values.push_back(v / display.factor);
        PlotPanel panel;
        panel.title = QStringLiteral("%1 over %2 samples").arg(column.name).arg(values.size());
        panel.x = { column.name, display.unit, false };
        panel.y = { QStringLiteral("samples"), QStringLiteral("1"), false };
        if (values.empty())
            return panel;
        const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
        const double low = *lowest;
        const int bins
            = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(values.size())))), 5, 40);
        double width = (*highest - low) / bins;
        int used = bins;
        if (!(width > 0.0)) {
            // All samples equal: one bar, a few percent of the value wide.
            width = low != 0.0 ? 0.02 * std::abs(low) : 1.0;
            used = 1;
        }
        std::vector<double> centres(static_cast<std::size_t>(used)),
            counts(static_cast<std::size_t>(used), 0.0);
        for (int b = 0; b < used; ++b)
            centres[static_cast<std::size_t>(b)] = used == 1 ? low : low + (b + 0.5) * width;
        for (double v : values) {
            const int b = used == 1 ? 0 : std::min(used - 1, static_cast<int>((v - low) / width));
            counts[static_cast<std::size_t>(b)] += 1.0;
        }
        const double tallest = *std::max_element(counts.begin(), counts.end());
        // The bars unnamed and p5 and p95 under one name: a legend of two entries.
        PlotSeries bars = plots::seriesOf(SeriesStyle::Bars, QString(), centres, counts, kBandColour);
        bars.width = width;
        panel.series.push_back(std::move(bars));
        const std::pair<const char*, const char*> marks[]
            = { { ".p5", "p5, p95" }, { ".p50", "median" }, { ".p95", "" } };
        for (const auto& [suffix, name] : marks)
            if (const auto value = plots::metricSi(result, column.name + QLatin1String(suffix)))
                panel.series.push_back(plots::seriesOf(SeriesStyle::Path, QLatin1String(name),
                    { *value / display.factor, *value / display.factor }, { 0.0, tallest },
                    QLatin1String(suffix) == QLatin1String(".p50") ? kMeanColour : 2));
        return panel;
    }

} // namespace

PlotSpec monteCarloPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    if (auto bands = bandsPanel(result))
        spec.panels.push_back(std::move(*bands));
    // The metrics are the columns summarised as NAME.mean; the others are sampled parameters.
    for (const OutputColumn& column : result.columns)
        if (result.metrics.contains(column.name + QStringLiteral(".mean")))
            spec.panels.push_back(histogramPanel(result, column));
    spec.columns = plots::gridColumns(spec.panels.size());
    return spec;
}

} // namespace paynter::analysis
