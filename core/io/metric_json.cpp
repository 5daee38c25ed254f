#include "core/io/metric_json.h"

#include "core/io/exact_number.h"

namespace paynter::io {

QJsonObject resultMetricsJson(const Metrics& metrics)
{
    QJsonObject object;
    for (const Metric& m : metrics)
        object.insert(
            m.name, QJsonObject { { QStringLiteral("value"), m.value }, { QStringLiteral("unit"), m.unit } });
    return object;
}

QJsonArray shardMetricJson(const Metric& metric)
{
    QJsonArray array { metric.name, metric.unit, exactNumber(metric.value) };
    if (!metric.displayUnit.isEmpty())
        array.append(metric.displayUnit);
    return array;
}

std::optional<Metric> shardMetricFrom(const QJsonValue& value)
{
    const QJsonArray array = value.toArray();
    const auto number = readExactNumber(array.at(2));
    if ((array.size() != 3 && array.size() != 4) || !array.at(0).isString() || !number
        || (array.size() == 4 && !array.at(3).isString()))
        return std::nullopt;
    return Metric { .name = array.at(0).toString(),
        .value = *number,
        .unit = array.at(1).toString(),
        .displayUnit = array.at(3).toString() };
}

} // namespace paynter::io
