#pragma once
// Metrics in JSON, in the two places they are written:
// - a result file's "metrics": NAME -> {"value": SI number, "unit": SI unit text}. Values
//   stay in SI; the display unit is for people reading the run panel and is not written.
// - a shard's point: [NAME, SI unit, exact SI number] or, when the metric has a display
//   unit, [NAME, SI unit, exact SI number, display unit], so a merged run shows its metrics
//   as the unsharded run does.
#include "core/experiment/metric.h"

#include <QJsonArray>
#include <QJsonObject>

#include <optional>

namespace paynter::io {

QJsonObject resultMetricsJson(const Metrics& metrics);

QJsonArray shardMetricJson(const Metric& metric);
std::optional<Metric> shardMetricFrom(const QJsonValue& value); // nullopt when malformed

} // namespace paynter::io
