// sensitivity: a tornado chart per metric, the parameters ranked by |S| from the top, bars
// of S = d ln(metric) / d ln(p) coloured by sign. Read from details.rankings (each metric's
// own order); a result without it falls back to the S_<metric> columns and the labels.
// A chart shows the kMostBars largest: beyond that the names no longer fit beside their
// bars, and the small ones are the ones a tornado chart is there to rule out (all of them
// are in the CSV).
#include "core/analysis/plots/plot_support.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <limits>

namespace paynter::analysis {

namespace {

    constexpr std::size_t kMostBars = 15;

    struct Ranked {
        QString parameter;
        double s;
    };

    std::vector<std::pair<QString, std::vector<Ranked>>> rankings(const ExperimentResult& result)
    {
        std::vector<std::pair<QString, std::vector<Ranked>>> metrics;
        const QJsonObject object = result.details.value(QStringLiteral("rankings")).toObject();
        for (auto it = object.begin(); it != object.end(); ++it) {
            std::vector<Ranked> list;
            for (const QJsonValue& entry : it.value().toArray()) {
                const QJsonObject e = entry.toObject();
                const QJsonValue s = e.value(QStringLiteral("sensitivity"));
                list.push_back({ e.value(QStringLiteral("parameter")).toString(),
                    s.isDouble() ? s.toDouble() : std::numeric_limits<double>::quiet_NaN() });
            }
            metrics.emplace_back(it.key(), std::move(list));
        }
        if (!metrics.empty())
            return metrics;
        const QString prefix = QStringLiteral("S_");
        for (const OutputColumn& column : result.columns) {
            if (!column.name.startsWith(prefix))
                continue;
            std::vector<Ranked> list;
            for (std::size_t i = 0;
                 i < column.values.size() && i < static_cast<std::size_t>(result.labels.size()); ++i)
                list.push_back({ result.labels[static_cast<qsizetype>(i)], column.values[i] });
            auto key = [](const Ranked& r) { return std::isfinite(r.s) ? std::abs(r.s) : -1.0; };
            std::stable_sort(
                list.begin(), list.end(), [&](const Ranked& a, const Ranked& b) { return key(a) > key(b); });
            metrics.emplace_back(column.name.mid(prefix.size()), std::move(list));
        }
        return metrics;
    }

} // namespace

PlotSpec sensitivityPlot(const ExperimentResult& result)
{
    PlotSpec spec;
    spec.title = plots::plotTitle(result);
    for (const auto& ranked : rankings(result)) {
        const QString& metric = ranked.first;
        const std::vector<Ranked>& all = ranked.second;
        const std::vector<Ranked> list(
            all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(all.size(), kMostBars)));
        PlotPanel panel;
        panel.title = list.size() < all.size() ? QStringLiteral("%1: the %2 largest of %3 parameters")
                                                     .arg(metric)
                                                     .arg(list.size())
                                                     .arg(all.size())
                                               : metric;
        panel.x = { QStringLiteral("S = d ln(%1) / d ln(p)").arg(metric), QStringLiteral("1"), false };
        panel.y.quantity = QStringLiteral("parameter");
        panel.y.reversed = true; // the largest at the top
        // Unnamed: the colours by sign need no legend, which would cover the longest bars.
        PlotSeries raises = plots::seriesOf(SeriesStyle::Bars, QString(), {}, {}, 0); // S > 0
        PlotSeries lowers = plots::seriesOf(SeriesStyle::Bars, QString(), {}, {}, 1); // S < 0
        for (std::size_t r = 0; r < list.size(); ++r) {
            const double rank = static_cast<double>(r + 1);
            panel.y.ticks.emplace_back(rank, list[r].parameter);
            if (!std::isfinite(list[r].s))
                continue; // no bar; the name stays on its rank
            PlotSeries& side = list[r].s < 0.0 ? lowers : raises;
            side.x.push_back(rank);
            side.y.push_back(list[r].s);
        }
        for (PlotSeries* side : { &raises, &lowers })
            if (!side->x.empty()) {
                side->width = 0.6;
                side->horizontal = true;
                panel.series.push_back(std::move(*side));
            }
        spec.panels.push_back(std::move(panel));
    }
    spec.columns = plots::gridColumns(spec.panels.size());
    return spec;
}

} // namespace paynter::analysis
