#pragma once
// Typed reading of an experiment's kind-specific "analysis" object. Every problem becomes
// a Diagnostic located as "experiment 'NAME': analysis.KEY", so the user finds the
// setting at once; reading goes on after an error so that all problems are reported.
#include "core/model/experiment.h"
#include "core/util/diagnostic.h"

#include <QJsonObject>
#include <QStringList>

#include <optional>

namespace paynter::analysis {

// The key of an experiment's kind-specific settings object.
inline const QString kAnalysisKey = QStringLiteral("analysis");

class SettingsReader {
public:
    explicit SettingsReader(const Experiment& experiment);

    Subject subject(const QString& key) const; // experiment E, part "analysis.KEY"
    Subject experimentSubject() const;
    bool has(const QString& key) const { return m_object.contains(key); }
    QJsonValue value(const QString& key) const { return m_object.value(key); }

    // Each returns the fallback when the key is absent, and records an error (returning the
    // fallback) when it is present with the wrong type or out of range.
    double number(const QString& key, double fallback);
    double positiveNumber(const QString& key, double fallback);
    int integer(const QString& key, int fallback, int minimum);
    bool boolean(const QString& key, bool fallback);
    QString string(const QString& key, const QString& fallback = {});
    QString choice(const QString& key, const QString& fallback, const QStringList& allowed);
    // A number or an expression string over the parameter table ("F0/2"); empty if absent.
    QString expression(const QString& key);
    // An array of strings, or a single string taken as a one-element list.
    QStringList stringList(const QString& key);

    // A warning for every key not in `known` (probably misspelt).
    void warnUnknownKeys(const QStringList& known, Diagnostics& notes) const;

    void error(const QString& key, const QString& message) { m_errors.error(subject(key), message); }
    const Diagnostics& errors() const { return m_errors; }

private:
    QString describe(const QJsonValue& v) const;
    const Experiment& m_experiment;
    QJsonObject m_object;
    Diagnostics m_errors;
};

} // namespace paynter::analysis
