#pragma once
// An ordered JSON value and its text in the project files' house style. QJsonObject sorts
// its keys, so it cannot write keys in the documented order (docs/file-format.md, "How a save
// writes the file"); the project writer builds a JsonTree instead.
//
// House style (what a new file looks like, and the shipped flagship): two spaces per level,
// one member or item per line, `"key": value`, empty containers as `{}` and `[]`, numbers
// in their shortest round-trip form (integers without a fraction), strings as UTF-8 with
// only `"`, `\` and control characters escaped. The compact form, used where an edit adds
// a value next to one-line neighbours, is `{ "key": value, ... }` and `[a, b]`.
#include <QByteArray>
#include <QJsonValue>
#include <QString>

#include <utility>
#include <vector>

namespace paynter::io {

struct JsonTree {
    enum class Type { Null, Bool, Number, String, Array, Object };
    Type type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    QString string;
    std::vector<JsonTree> items; // Array
    std::vector<std::pair<QString, JsonTree>> members; // Object, in writing order

    static JsonTree ofNumber(double value);
    static JsonTree ofString(QString value);
    static JsonTree ofBool(bool value);
    static JsonTree array();
    static JsonTree object();
    // A QJsonValue's content; object keys in QJsonObject's (alphabetical) order.
    static JsonTree fromJson(const QJsonValue& value);

    void append(JsonTree item) { items.push_back(std::move(item)); }
    void insert(QString key, JsonTree value) { members.emplace_back(std::move(key), std::move(value)); }
    const JsonTree* member(const QString& key) const;
    bool isContainer() const { return type == Type::Array || type == Type::Object; }
    bool isEmptyContainer() const { return items.empty() && members.empty(); }

    bool operator==(const JsonTree&) const = default;
};

// The text of a number or a string as the house style writes it.
QByteArray formatJsonNumber(double value);
QByteArray formatJsonString(const QString& value);

// `value` in the house style, its first line not indented and the following lines indented by
// `indent` spaces plus two per level; `compact` puts it on one line.
QByteArray formatJson(const JsonTree& value, int indent, bool compact = false);

} // namespace paynter::io
