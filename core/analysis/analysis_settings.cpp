#include "core/analysis/analysis_settings.h"

#include <QJsonArray>

#include <cmath>

namespace paynter::analysis {

SettingsReader::SettingsReader(const Experiment& experiment)
    : m_experiment(experiment)
    , m_object(experiment.analysis)
{
}

Subject SettingsReader::experimentSubject() const
{
    return Subject::experiment(m_experiment.name);
}

Subject SettingsReader::subject(const QString& key) const
{
    return Subject::experiment(m_experiment.name, QStringLiteral("analysis.%1").arg(key));
}

QString SettingsReader::describe(const QJsonValue& v) const
{
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("the number %1").arg(v.toDouble());
    case QJsonValue::String:
        return QStringLiteral("the string \"%1\"").arg(v.toString());
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

double SettingsReader::number(const QString& key, double fallback)
{
    if (!has(key))
        return fallback;
    const QJsonValue v = value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble())) {
        error(key, QStringLiteral("expected a number, found %1").arg(describe(v)));
        return fallback;
    }
    return v.toDouble();
}

double SettingsReader::positiveNumber(const QString& key, double fallback)
{
    const double x = number(key, fallback);
    if (has(key) && value(key).isDouble() && !(x > 0.0)) {
        error(key, QStringLiteral("expected a positive number, found %1").arg(x));
        return fallback;
    }
    return x;
}

int SettingsReader::integer(const QString& key, int fallback, int minimum)
{
    if (!has(key))
        return fallback;
    const QJsonValue v = value(key);
    const double x = v.toDouble();
    if (!v.isDouble() || x != std::floor(x) || x < minimum || x > 1e7) {
        error(key,
            QStringLiteral("expected an integer from %1 to 10000000, found %2")
                .arg(minimum)
                .arg(describe(v)));
        return fallback;
    }
    return static_cast<int>(x);
}

bool SettingsReader::boolean(const QString& key, bool fallback)
{
    if (!has(key))
        return fallback;
    const QJsonValue v = value(key);
    if (!v.isBool()) {
        error(key, QStringLiteral("expected true or false, found %1").arg(describe(v)));
        return fallback;
    }
    return v.toBool();
}

QString SettingsReader::string(const QString& key, const QString& fallback)
{
    if (!has(key))
        return fallback;
    const QJsonValue v = value(key);
    if (!v.isString()) {
        error(key, QStringLiteral("expected a string, found %1").arg(describe(v)));
        return fallback;
    }
    return v.toString();
}

QString SettingsReader::choice(const QString& key, const QString& fallback, const QStringList& allowed)
{
    const QString s = string(key, fallback);
    if (!allowed.contains(s)) {
        error(key,
            QStringLiteral("expected one of %1, found \"%2\"").arg(allowed.join(QStringLiteral(", ")), s));
        return fallback;
    }
    return s;
}

QString SettingsReader::expression(const QString& key)
{
    if (!has(key))
        return QString();
    const QJsonValue v = value(key);
    if (v.isDouble() && std::isfinite(v.toDouble()))
        return QString::number(v.toDouble(), 'g', 17);
    if (v.isString() && !v.toString().trimmed().isEmpty())
        return v.toString();
    error(key, QStringLiteral("expected a number or an expression string, found %1").arg(describe(v)));
    return QString();
}

QStringList SettingsReader::stringList(const QString& key)
{
    if (!has(key))
        return {};
    const QJsonValue v = value(key);
    if (v.isString())
        return { v.toString() };
    if (!v.isArray()) {
        error(key, QStringLiteral("expected an array of names, found %1").arg(describe(v)));
        return {};
    }
    QStringList names;
    const QJsonArray array = v.toArray();
    for (int i = 0; i < array.size(); ++i) {
        if (!array[i].isString())
            m_errors.error(subject(key + QStringLiteral("[%1]").arg(i)),
                QStringLiteral("expected a name, found %1").arg(describe(array[i])));
        else
            names << array[i].toString();
    }
    return names;
}

void SettingsReader::warnUnknownKeys(const QStringList& known, Diagnostics& notes) const
{
    for (auto it = m_object.begin(); it != m_object.end(); ++it)
        if (!known.contains(it.key()))
            notes.warning(subject(it.key()),
                QStringLiteral("not a setting of a %1 experiment (known: %2)")
                    .arg(m_experiment.kind, known.join(QStringLiteral(", "))));
}

} // namespace paynter::analysis
