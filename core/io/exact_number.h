#pragma once
// Doubles in JSON that come back bit for bit: finite numbers as JSON numbers (written in
// their shortest exact form), NaN and the infinities as the texts "nan", "inf", "-inf".
#include <QJsonValue>

#include <optional>

namespace paynter::io {

QJsonValue exactNumber(double value);
std::optional<double> readExactNumber(const QJsonValue& value); // nullopt when not one

} // namespace paynter::io
