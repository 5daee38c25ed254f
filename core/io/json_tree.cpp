#include "core/io/json_tree.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QLocale>

#include <cmath>

namespace paynter::io {

JsonTree JsonTree::ofNumber(double value)
{
    JsonTree tree;
    tree.type = Type::Number;
    tree.number = value;
    return tree;
}

JsonTree JsonTree::ofString(QString value)
{
    JsonTree tree;
    tree.type = Type::String;
    tree.string = std::move(value);
    return tree;
}

JsonTree JsonTree::ofBool(bool value)
{
    JsonTree tree;
    tree.type = Type::Bool;
    tree.boolean = value;
    return tree;
}

JsonTree JsonTree::array()
{
    JsonTree tree;
    tree.type = Type::Array;
    return tree;
}

JsonTree JsonTree::object()
{
    JsonTree tree;
    tree.type = Type::Object;
    return tree;
}

JsonTree JsonTree::fromJson(const QJsonValue& value)
{
    switch (value.type()) {
    case QJsonValue::Bool:
        return ofBool(value.toBool());
    case QJsonValue::Double:
        return ofNumber(value.toDouble());
    case QJsonValue::String:
        return ofString(value.toString());
    case QJsonValue::Array: {
        JsonTree tree = array();
        for (const QJsonValue& item : value.toArray())
            tree.append(fromJson(item));
        return tree;
    }
    case QJsonValue::Object: {
        JsonTree tree = object();
        const QJsonObject object = value.toObject();
        for (auto it = object.constBegin(); it != object.constEnd(); ++it)
            tree.insert(it.key(), fromJson(it.value()));
        return tree;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        return {};
    }
    return {};
}

const JsonTree* JsonTree::member(const QString& key) const
{
    for (const auto& [name, value] : members)
        if (name == key)
            return &value;
    return nullptr;
}

QByteArray formatJsonNumber(double value)
{
    // Integers (ids, coordinates, counts) without a fraction; 2^53 bounds the exact ones.
    constexpr double kExactIntegers = 9007199254740992.0;
    if (std::trunc(value) == value && std::abs(value) < kExactIntegers)
        return QByteArray::number(static_cast<qint64>(value));
    return QByteArray::number(value, 'g', QLocale::FloatingPointShortest);
}

QByteArray formatJsonString(const QString& value)
{
    QByteArray out;
    out.reserve(value.size() + 2);
    out += '"';
    for (const char c : value.toUtf8()) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\b':
            out += "\\b";
            break;
        case '\f':
            out += "\\f";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
                out += QByteArrayLiteral("\\u00")
                    + QByteArray::number(static_cast<unsigned char>(c), 16).rightJustified(2, '0');
            else
                out += c;
        }
    }
    out += '"';
    return out;
}

namespace {

    void write(const JsonTree& value, int indent, bool compact, QByteArray& out)
    {
        switch (value.type) {
        case JsonTree::Type::Null:
            out += "null";
            return;
        case JsonTree::Type::Bool:
            out += value.boolean ? "true" : "false";
            return;
        case JsonTree::Type::Number:
            out += formatJsonNumber(value.number);
            return;
        case JsonTree::Type::String:
            out += formatJsonString(value.string);
            return;
        case JsonTree::Type::Array:
        case JsonTree::Type::Object:
            break;
        }
        const bool isObject = value.type == JsonTree::Type::Object;
        const std::size_t count = isObject ? value.members.size() : value.items.size();
        if (count == 0) {
            out += isObject ? "{}" : "[]";
            return;
        }
        const QByteArray inner(indent + 2, ' ');
        out += isObject ? '{' : '[';
        for (std::size_t i = 0; i < count; ++i) {
            if (i > 0)
                out += ',';
            if (compact)
                out += (isObject || i > 0) ? " " : "";
            else
                out += '\n' + inner;
            if (isObject) {
                out += formatJsonString(value.members[i].first) + ": ";
                write(value.members[i].second, indent + 2, compact, out);
            } else {
                write(value.items[i], indent + 2, compact, out);
            }
        }
        if (compact)
            out += isObject ? " }" : "]";
        else
            out += '\n' + QByteArray(indent, ' ') + (isObject ? '}' : ']');
    }

} // namespace

QByteArray formatJson(const JsonTree& value, int indent, bool compact)
{
    QByteArray out;
    write(value, indent, compact, out);
    return out;
}

} // namespace paynter::io
