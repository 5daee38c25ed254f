#pragma once
// What a diagnostic is about, as data: the editor selects the element a message names,
// marks the parameter's row, opens the experiment's setting, without reading the text.
// text() is the location as the CLI prints it ("element 'C1'", "experiment 'step': analysis.fmin").
#include <QString>

namespace paynter {

struct Subject {
    enum class Kind {
        None, // free text (a file and line, a solver time): only `location` says where
        Element, // name: the element; a flattened submodel element is "instance.element"
        Bond, // name: the bond's name or number; part: its ends ("C1 -> one1") where known
        Parameter, // name: the parameter of the table
        Output, // name: the output
        Experiment, // name: the experiment; part: a path in it ("analysis.fmin", "metrics[1]")
    };

    Kind kind = Kind::None;
    QString name {};
    QString part {};

    static Subject element(QString name) { return { Kind::Element, std::move(name), {} }; }
    static Subject bond(QString label, QString ends = {})
    {
        return { Kind::Bond, std::move(label), std::move(ends) };
    }
    static Subject parameter(QString name) { return { Kind::Parameter, std::move(name), {} }; }
    static Subject output(QString name) { return { Kind::Output, std::move(name), {} }; }
    static Subject experiment(QString name, QString part = {})
    {
        return { Kind::Experiment, std::move(name), std::move(part) };
    }

    // A path further in: experiment("E").at("analysis.fmin") is "experiment 'E': analysis.fmin".
    Subject at(const QString& path) const
    {
        Subject further = *this;
        further.part = part.isEmpty() ? path : part + QStringLiteral(": ") + path;
        return further;
    }

    // The element a flattened name belongs to in the drawn graph: "pzt.C_p" -> "pzt".
    QString topLevelName() const { return name.section(QLatin1Char('.'), 0, 0); }

    QString text() const
    {
        switch (kind) {
        case Kind::None:
            return {};
        case Kind::Element:
            return QStringLiteral("element '%1'").arg(name);
        case Kind::Bond:
            return part.isEmpty() ? QStringLiteral("bond %1").arg(name)
                                  : QStringLiteral("bond %1 (%2)").arg(name, part);
        case Kind::Parameter:
            return QStringLiteral("parameter '%1'").arg(name);
        case Kind::Output:
            return QStringLiteral("output '%1'").arg(name);
        case Kind::Experiment:
            return part.isEmpty() ? QStringLiteral("experiment '%1'").arg(name)
                                  : QStringLiteral("experiment '%1': %2").arg(name, part);
        }
        return {};
    }

    bool operator==(const Subject&) const = default;
};

} // namespace paynter
