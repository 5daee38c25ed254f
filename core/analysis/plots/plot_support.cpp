#include "core/analysis/plots/plot_support.h"

#include <QJsonObject>

namespace paynter::analysis::plots {

QString plotTitle(const ExperimentResult& result) { return QStringLiteral("%1 (%2)").arg(result.experiment, result.kind); }

const OutputColumn* findColumn(const std::vector<OutputColumn>& columns, const QString& name)
{
    for (const OutputColumn& column : columns)
        if (column.name == name)
            return &column;
    return nullptr;
}

const OutputColumn* findColumnEndingWith(const std::vector<OutputColumn>& columns, const QString& suffix)
{
    for (const OutputColumn& column : columns)
        if (column.name.endsWith(suffix))
            return &column;
    return nullptr;
}

std::optional<double> metricSi(const ExperimentResult& result, const QString& name)
{
    const QJsonValue value = result.metrics.value(name).toObject().value(QStringLiteral("value"));
    if (!value.isDouble())
        return std::nullopt;
    return value.toDouble();
}

int gridColumns(std::size_t panels) { return panels > 3 ? 2 : 1; }

PlotSeries seriesOf(SeriesStyle style, const QString& name, std::vector<double> x, std::vector<double> y, int colour)
{
    PlotSeries s;
    s.name = name;
    s.style = style;
    s.x = std::move(x);
    s.y = std::move(y);
    s.colour = colour;
    return s;
}

} // namespace paynter::analysis::plots
