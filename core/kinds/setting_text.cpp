#include "core/kinds/setting_text.h"

#include "core/expression/parser.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace paynter::kinds {

namespace {

    QString numberText(double v)
    {
        return QString::number(v, 'g', 15);
    }

    QStringList parts(const QString& text, QChar separator)
    {
        QStringList out;
        for (const QString& part : text.split(separator))
            if (!part.trimmed().isEmpty())
                out << part.trimmed();
        return out;
    }

    QString rangeProblem(const SettingField& field, double v)
    {
        if (v < field.minimum)
            return QStringLiteral("must be at least %1").arg(field.minimum);
        if (v > field.maximum)
            return QStringLiteral("must be at most %1").arg(field.maximum);
        return {};
    }

    // "force" or "force [N]".
    QJsonValue inputValue(const QString& text)
    {
        const qsizetype open = text.indexOf(QLatin1Char('['));
        if (open < 0 || !text.endsWith(QLatin1Char(']')))
            return text.trimmed();
        return QJsonObject { { QStringLiteral("name"), text.left(open).trimmed() },
            { QStringLiteral("unit"), text.mid(open + 1, text.size() - open - 2).trimmed() } };
    }

    QString inputText(const QJsonValue& value)
    {
        if (!value.isObject())
            return value.toString();
        const QJsonObject o = value.toObject();
        const QString unit = o.value(QStringLiteral("unit")).toString();
        const QString name = o.value(QStringLiteral("name")).toString();
        return unit.isEmpty() ? name : QStringLiteral("%1 [%2]").arg(name, unit);
    }

    // What a form cannot show as text of its kind (a hand-written value of another shape)
    // is shown as compact JSON, so that nothing the file holds is hidden.
    QString jsonText(const QJsonValue& value)
    {
        if (value.isArray())
            return QString::fromUtf8(QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact));
        if (value.isObject())
            return QString::fromUtf8(QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact));
        return value.toVariant().toString();
    }

} // namespace

QString settingText(const SettingField& field, const QJsonValue& value)
{
    if (value.isUndefined() || value.isNull())
        return {};
    switch (field.type) {
    case SettingType::Number:
    case SettingType::Integer:
        return value.isDouble() ? numberText(value.toDouble()) : jsonText(value);
    case SettingType::Boolean:
        return value.isBool() ? (value.toBool() ? QStringLiteral("true") : QStringLiteral("false"))
                              : jsonText(value);
    case SettingType::Choice:
    case SettingType::Text:
    case SettingType::Experiment:
    case SettingType::Output:
        return value.isString() ? value.toString() : jsonText(value);
    case SettingType::TextList:
        if (value.isString())
            return value.toString();
        if (value.isArray()) {
            QStringList names;
            for (const QJsonValue& v : value.toArray())
                names << v.toString();
            return names.join(QStringLiteral(", "));
        }
        return jsonText(value);
    case SettingType::NumberList:
        if (value.isArray()) {
            QStringList numbers;
            for (const QJsonValue& v : value.toArray())
                numbers << (v.isDouble() ? numberText(v.toDouble()) : jsonText(v));
            return numbers.join(QStringLiteral(", "));
        }
        return jsonText(value);
    case SettingType::Assignments:
        if (value.isObject()) {
            QStringList assignments;
            const QJsonObject o = value.toObject();
            for (auto it = o.begin(); it != o.end(); ++it)
                assignments << QStringLiteral("%1 = %2").arg(
                    it.key(), it.value().isString() ? it.value().toString() : jsonText(it.value()));
            return assignments.join(QStringLiteral("; "));
        }
        return jsonText(value);
    case SettingType::Input:
        return value.isString() || value.isObject() ? inputText(value) : jsonText(value);
    case SettingType::Inputs:
        if (value.isArray()) {
            QStringList inputs;
            for (const QJsonValue& v : value.toArray())
                inputs << inputText(v);
            return inputs.join(QStringLiteral(", "));
        }
        return inputText(value);
    case SettingType::Records:
        return jsonText(value);
    }
    return jsonText(value);
}

ParsedSetting parseSetting(const SettingField& field, const QString& rawText)
{
    const QString text = rawText.trimmed();
    if (text.isEmpty()) {
        if (field.required)
            return { QJsonValue::Undefined, QStringLiteral("required") };
        return {};
    }
    switch (field.type) {
    case SettingType::Number: {
        bool ok = false;
        const double v = text.toDouble(&ok);
        if (ok && std::isfinite(v)) {
            const QString range = rangeProblem(field, v);
            return { v, range };
        }
        if (!field.expression)
            return { QJsonValue::Undefined, QStringLiteral("expected a number") };
        const auto parsed = expr::parse(text);
        if (!parsed)
            return { QJsonValue::Undefined, parsed.errorText() };
        return { text, {} };
    }
    case SettingType::Integer: {
        bool ok = false;
        const qint64 v = text.toLongLong(&ok);
        if (!ok)
            return { QJsonValue::Undefined, QStringLiteral("expected a whole number") };
        return { static_cast<double>(v), rangeProblem(field, static_cast<double>(v)) };
    }
    case SettingType::Boolean:
        if (text == QLatin1String("true") || text == QLatin1String("false"))
            return { text == QLatin1String("true"), {} };
        return { QJsonValue::Undefined, QStringLiteral("expected true or false") };
    case SettingType::Choice:
        if (field.choices.contains(text))
            return { text, {} };
        return { QJsonValue::Undefined,
            QStringLiteral("expected one of: %1").arg(field.choices.join(QStringLiteral(", "))) };
    case SettingType::Text:
    case SettingType::Experiment:
    case SettingType::Output:
        return { text, {} };
    case SettingType::TextList: {
        QJsonArray names;
        for (const QString& name : parts(text, QLatin1Char(',')))
            names.append(name);
        return { names, {} };
    }
    case SettingType::NumberList: {
        QJsonArray numbers;
        for (const QString& part : parts(text, QLatin1Char(','))) {
            bool ok = false;
            const double v = part.toDouble(&ok);
            if (!ok || !std::isfinite(v))
                return { QJsonValue::Undefined, QStringLiteral("'%1' is not a number").arg(part) };
            if (const QString range = rangeProblem(field, v); !range.isEmpty())
                return { QJsonValue::Undefined, QStringLiteral("%1 %2").arg(part, range) };
            numbers.append(v);
        }
        return { numbers, {} };
    }
    case SettingType::Assignments: {
        QJsonObject assignments;
        for (const QString& part : parts(text, QLatin1Char(';'))) {
            const qsizetype eq = part.indexOf(QLatin1Char('='));
            const QString name = eq > 0 ? part.left(eq).trimmed() : QString();
            const QString expression = eq > 0 ? part.mid(eq + 1).trimmed() : QString();
            if (name.isEmpty() || expression.isEmpty())
                return { QJsonValue::Undefined,
                    QStringLiteral("expected name = expression, separated by ';' (found '%1')").arg(part) };
            if (const auto parsed = expr::parse(expression); !parsed)
                return { QJsonValue::Undefined, QStringLiteral("%1: %2").arg(name, parsed.errorText()) };
            assignments.insert(name, expression);
        }
        return { assignments, {} };
    }
    case SettingType::Input:
        return { inputValue(text), {} };
    case SettingType::Inputs: {
        QJsonArray inputs;
        for (const QString& part : parts(text, QLatin1Char(',')))
            inputs.append(inputValue(part));
        return { inputs, {} };
    }
    case SettingType::Records: {
        QJsonParseError error {};
        const QJsonDocument parsed = QJsonDocument::fromJson(text.toUtf8(), &error);
        if (error.error != QJsonParseError::NoError || !parsed.isArray())
            return { QJsonValue::Undefined, QStringLiteral("expected a JSON list of objects") };
        return { parsed.array(), {} };
    }
    }
    return { QJsonValue::Undefined, QStringLiteral("unknown setting type") };
}

} // namespace paynter::kinds
