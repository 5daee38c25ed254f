#pragma once
// Typed, reporting access to parsed JSON for the project reader: each accessor either
// yields a value of the expected type or records an error at the value's JSON path saying
// what was expected and what was found. Internal to core/io.
#include "core/util/diagnostic.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QMap>
#include <QString>

#include <initializer_list>
#include <optional>
#include <utility>

namespace paynter::io {

enum class Presence { Required, Optional };

// "elements[3]" + "parameters" -> "elements[3].parameters"; "" + "name" -> "name".
QString memberPath(const QString& path, const QString& key);
// "bonds" + 2 -> "bonds[2]".
QString itemPath(const QString& path, qsizetype index);
// "a string", "an array", ... for messages.
QString describeJsonType(const QJsonValue& value);

class JsonReader {
public:
    // Errors go to `errors`; warnings (unknown keys) to `notes` if given.
    JsonReader(Diagnostics& errors, Diagnostics* notes)
        : m_errors(errors)
        , m_notes(notes)
    {
    }

    void error(const QString& path, const QString& message) { m_errors.error(path, message); }
    // Warns about keys that the format does not define (likely typos) at `path`.
    void checkKeys(const QJsonObject& object, const QString& path, std::initializer_list<const char*> known);
    void checkKeys(const QJsonObject& object, const QString& path, const QStringList& known);

    // The member `key` of `object`; nullopt if absent, reported if required (`expected`
    // says what should be there).
    std::optional<QJsonValue> lookup(const QJsonObject& object, const QString& path, const QString& key,
        Presence presence, const QString& expected);

    // Conversions of a value found at `path`; nullopt (reported) on a type mismatch.
    std::optional<QJsonObject> asObject(const QJsonValue& value, const QString& path);
    std::optional<QJsonArray> asArray(const QJsonValue& value, const QString& path);
    std::optional<QString> asString(const QJsonValue& value, const QString& path);
    std::optional<double> asNumber(const QJsonValue& value, const QString& path); // finite
    std::optional<qint64> asInteger(const QJsonValue& value, const QString& path, qint64 min, qint64 max);
    // An expression is a string; a number is accepted and written as its shortest exact text.
    std::optional<QString> asExpression(const QJsonValue& value, const QString& path);
    // Two numbers in an array, e.g. a position; `shape` names them for messages ("[x, y]").
    std::optional<std::pair<double, double>> asNumberPair(
        const QJsonValue& value, const QString& path, const QString& shape);

    // Member readers: set `target` if the member is present and well typed, leave it (its
    // default) if an optional member is absent. Return false if something was reported or
    // a required member is missing.
    bool readString(const QJsonObject& object, const QString& path, const QString& key, Presence presence,
        QString& target);
    bool readNumber(const QJsonObject& object, const QString& path, const QString& key, Presence presence,
        double& target);
    bool readInteger(const QJsonObject& object, const QString& path, const QString& key, Presence presence,
        qint64 min, qint64 max, qint64& target);
    // An optional object {name: expression} (element parameters, experiment overrides, metric
    // options); wrong entries and empty names are reported and left out.
    QMap<QString, QString> readExpressionMap(
        const QJsonObject& object, const QString& path, const QString& key);

private:
    void wrongType(const QString& path, const QString& expected, const QJsonValue& found);

    Diagnostics& m_errors;
    Diagnostics* m_notes;
};

} // namespace paynter::io
