#pragma once
// Errors and warnings cross the core boundary as values. Each names where it happened
// (a JSON path, an element, a parameter, a solver time) so the GUI can point at it and
// the CLI can print it: `location` is the text, `subject` the same as data where the
// place is a thing of the project (core/util/subject.h).
#include "core/util/subject.h"

#include <QString>
#include <QStringList>
#include <vector>

namespace paynter {

enum class Severity { Warning, Error };

struct Diagnostic {
    Severity severity = Severity::Error;
    QString location {}; // e.g. "elements[3].parameters.C", "element 'C1'", "parameter 'k_lb'"
    QString message {};
    Subject subject {}; // Kind::None where the location is only text (a path in a file, a line)

    static Diagnostic error(QString location, QString message)
    {
        return { Severity::Error, std::move(location), std::move(message), {} };
    }
    static Diagnostic warning(QString location, QString message)
    {
        return { Severity::Warning, std::move(location), std::move(message), {} };
    }
    static Diagnostic error(Subject subject, QString message)
    {
        QString location = subject.text();
        return { Severity::Error, std::move(location), std::move(message), std::move(subject) };
    }
    static Diagnostic warning(Subject subject, QString message)
    {
        QString location = subject.text();
        return { Severity::Warning, std::move(location), std::move(message), std::move(subject) };
    }

    QString toString() const
    {
        const QString prefix = severity == Severity::Warning ? QStringLiteral("warning: ") : QString();
        return location.isEmpty() ? prefix + message : location + QStringLiteral(": ") + prefix + message;
    }
};

class Diagnostics {
public:
    void add(Diagnostic d) { m_items.push_back(std::move(d)); }
    void error(QString location, QString message)
    {
        add(Diagnostic::error(std::move(location), std::move(message)));
    }
    void warning(QString location, QString message)
    {
        add(Diagnostic::warning(std::move(location), std::move(message)));
    }
    void error(Subject subject, QString message)
    {
        add(Diagnostic::error(std::move(subject), std::move(message)));
    }
    void warning(Subject subject, QString message)
    {
        add(Diagnostic::warning(std::move(subject), std::move(message)));
    }
    void append(const Diagnostics& other)
    {
        m_items.insert(m_items.end(), other.m_items.begin(), other.m_items.end());
    }

    bool hasErrors() const
    {
        for (const auto& d : m_items)
            if (d.severity == Severity::Error)
                return true;
        return false;
    }
    bool empty() const { return m_items.empty(); }
    std::size_t size() const { return m_items.size(); }
    const std::vector<Diagnostic>& items() const { return m_items; }
    auto begin() const { return m_items.begin(); }
    auto end() const { return m_items.end(); }

    QString toString() const
    {
        QStringList lines;
        for (const auto& d : m_items)
            lines << d.toString();
        return lines.join(QLatin1Char('\n'));
    }

private:
    std::vector<Diagnostic> m_items;
};

} // namespace paynter
