#include "core/io/json_reader.h"

#include "core/model/limits.h"

#include <QLocale>
#include <QStringList>

#include <cmath>
#include <limits>

namespace paynter::io {

QString memberPath(const QString& path, const QString& key)
{
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

QString itemPath(const QString& path, qsizetype index)
{
    return path + QLatin1Char('[') + QString::number(index) + QLatin1Char(']');
}

QString describeJsonType(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return value.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double:
        return QStringLiteral("the number %1").arg(value.toDouble());
    case QJsonValue::String:
        return QStringLiteral("the string \"%1\"").arg(value.toString().left(40));
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

void JsonReader::wrongType(const QString& path, const QString& expected, const QJsonValue& found)
{
    error(path, QStringLiteral("expected %1, found %2").arg(expected, describeJsonType(found)));
}

void JsonReader::checkKeys(
    const QJsonObject& object, const QString& path, std::initializer_list<const char*> known)
{
    QStringList knownKeys;
    for (const char* key : known)
        knownKeys << QString::fromLatin1(key);
    checkKeys(object, path, knownKeys);
}

void JsonReader::checkKeys(const QJsonObject& object, const QString& path, const QStringList& knownKeys)
{
    if (!m_notes)
        return;
    for (auto it = object.constBegin(); it != object.constEnd(); ++it)
        if (!knownKeys.contains(it.key()))
            m_notes->warning(memberPath(path, it.key()),
                QStringLiteral("unknown field ignored; expected one of: %1")
                    .arg(knownKeys.join(QStringLiteral(", "))));
}

std::optional<QJsonValue> JsonReader::lookup(const QJsonObject& object, const QString& path,
    const QString& key, Presence presence, const QString& expected)
{
    const auto it = object.constFind(key);
    if (it == object.constEnd()) {
        if (presence == Presence::Required)
            error(memberPath(path, key), QStringLiteral("missing; expected %1").arg(expected));
        return std::nullopt;
    }
    return it.value();
}

std::optional<QJsonObject> JsonReader::asObject(const QJsonValue& value, const QString& path)
{
    if (!value.isObject()) {
        wrongType(path, QStringLiteral("an object"), value);
        return std::nullopt;
    }
    return value.toObject();
}

std::optional<QJsonArray> JsonReader::asArray(const QJsonValue& value, const QString& path)
{
    if (!value.isArray()) {
        wrongType(path, QStringLiteral("an array"), value);
        return std::nullopt;
    }
    return value.toArray();
}

std::optional<QString> JsonReader::asString(const QJsonValue& value, const QString& path)
{
    if (!value.isString()) {
        wrongType(path, QStringLiteral("a string"), value);
        return std::nullopt;
    }
    return value.toString();
}

std::optional<double> JsonReader::asNumber(const QJsonValue& value, const QString& path)
{
    // JSON has no infinities, but a literal like 1e999 overflows to one when parsed.
    if (!value.isDouble() || !std::isfinite(value.toDouble())) {
        wrongType(path, QStringLiteral("a finite number"), value);
        return std::nullopt;
    }
    return value.toDouble();
}

namespace {

    QString describeIntegerRange(qint64 min, qint64 max)
    {
        // Upper bounds of ids and counts are technical limits nobody needs to read about.
        if (min == 1 && max >= std::numeric_limits<int>::max())
            return QStringLiteral("a positive integer");
        return QStringLiteral("an integer from %1 to %2").arg(min).arg(max);
    }

} // namespace

std::optional<qint64> JsonReader::asInteger(
    const QJsonValue& value, const QString& path, qint64 min, qint64 max)
{
    const QString expected = describeIntegerRange(min, max);
    if (!value.isDouble()) {
        wrongType(path, expected, value);
        return std::nullopt;
    }
    const double number = value.toDouble();
    // Compare as doubles first so that huge or fractional values cannot overflow the cast.
    if (!(number >= static_cast<double>(min) && number <= static_cast<double>(max))
        || std::floor(number) != number) {
        wrongType(path, expected, value);
        return std::nullopt;
    }
    return static_cast<qint64>(number);
}

std::optional<QString> JsonReader::asExpression(const QJsonValue& value, const QString& path)
{
    if (value.isString()) {
        QString text = value.toString();
        if (text.size() > limits::kMaxExpressionLength) {
            error(path,
                QStringLiteral("expression is %1 characters long; the limit is %2")
                    .arg(text.size())
                    .arg(limits::kMaxExpressionLength));
            return std::nullopt;
        }
        return text;
    }
    if (value.isDouble() && std::isfinite(value.toDouble()))
        return QString::number(value.toDouble(), 'g', QLocale::FloatingPointShortest);
    wrongType(path, QStringLiteral("an expression (a string or a number)"), value);
    return std::nullopt;
}

std::optional<std::pair<double, double>> JsonReader::asNumberPair(
    const QJsonValue& value, const QString& path, const QString& shape)
{
    if (!value.isArray() || value.toArray().size() != 2) {
        wrongType(path, QStringLiteral("%1, an array of two numbers").arg(shape), value);
        return std::nullopt;
    }
    const QJsonArray array = value.toArray();
    const auto first = asNumber(array.at(0), itemPath(path, 0));
    const auto second = asNumber(array.at(1), itemPath(path, 1));
    if (!first || !second)
        return std::nullopt;
    return std::pair { *first, *second };
}

bool JsonReader::readString(
    const QJsonObject& object, const QString& path, const QString& key, Presence presence, QString& target)
{
    const auto value = lookup(object, path, key, presence, QStringLiteral("a string"));
    if (!value)
        return presence == Presence::Optional;
    const auto text = asString(*value, memberPath(path, key));
    if (text)
        target = *text;
    return text.has_value();
}

bool JsonReader::readNumber(
    const QJsonObject& object, const QString& path, const QString& key, Presence presence, double& target)
{
    const auto value = lookup(object, path, key, presence, QStringLiteral("a number"));
    if (!value)
        return presence == Presence::Optional;
    const auto number = asNumber(*value, memberPath(path, key));
    if (number)
        target = *number;
    return number.has_value();
}

QMap<QString, QString> JsonReader::readExpressionMap(
    const QJsonObject& object, const QString& path, const QString& key)
{
    QMap<QString, QString> result;
    const auto value = lookup(object, path, key, Presence::Optional, {});
    if (!value)
        return result;
    const QString mapPath = memberPath(path, key);
    const auto map = asObject(*value, mapPath);
    if (!map)
        return result;
    for (auto it = map->constBegin(); it != map->constEnd(); ++it) {
        if (it.key().isEmpty()) {
            error(mapPath, QStringLiteral("a parameter name is empty"));
            continue;
        }
        if (const auto expression = asExpression(it.value(), memberPath(mapPath, it.key())))
            result.insert(it.key(), *expression);
    }
    return result;
}

bool JsonReader::readInteger(const QJsonObject& object, const QString& path, const QString& key,
    Presence presence, qint64 min, qint64 max, qint64& target)
{
    const auto value = lookup(object, path, key, presence, describeIntegerRange(min, max));
    if (!value)
        return presence == Presence::Optional;
    const auto number = asInteger(*value, memberPath(path, key), min, max);
    if (number)
        target = *number;
    return number.has_value();
}

} // namespace paynter::io
