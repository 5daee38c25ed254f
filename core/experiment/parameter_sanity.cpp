#include "core/experiment/parameter_sanity.h"

#include "core/model/validation.h"

#include <QRegularExpression>

namespace paynter {

namespace {

    // A nonlinear law may not use the linear parameter at all ("e = a*q^3").
    bool lawUses(const Element& element, const QString& parameter)
    {
        if (element.law.trimmed().isEmpty())
            return true;
        const QRegularExpression word(QStringLiteral("\\b%1\\b").arg(QRegularExpression::escape(parameter)));
        return word.match(element.law).hasMatch();
    }

} // namespace

Diagnostics checkParameterValues(const Graph& graph, const equations::EquationSystem& system)
{
    Diagnostics out;
    const auto valueOf = [&](const Element& element, const QString& parameter, double& value) {
        const int index = system.parameters.indexOf(element.name + QLatin1Char('.') + parameter);
        if (index < 0)
            return false;
        value = system.parameters.value(index);
        return true;
    };
    for (const auto& [id, element] : graph.elements) {
        double value = 0.0;
        if (element.kind == ElementKind::C || element.kind == ElementKind::I) {
            const bool capacitance = element.kind == ElementKind::C;
            const QString name = capacitance ? QStringLiteral("C") : QStringLiteral("I");
            if (valueOf(element, name, value) && !(value > 0.0) && lawUses(element, name))
                out.error(describeElement(element),
                    QStringLiteral("parameter %1 = %2: %3 must be positive")
                        .arg(name, QString::number(value, 'g', 10),
                            capacitance ? QStringLiteral("a capacitance (compliance)")
                                        : QStringLiteral("an inertance (mass)")));
        } else if (element.kind == ElementKind::R) {
            if (valueOf(element, QStringLiteral("R"), value) && value < 0.0
                && lawUses(element, QStringLiteral("R")))
                out.warning(describeElement(element),
                    QStringLiteral("parameter R = %1: a negative resistance supplies energy instead of "
                                   "dissipating it; the model may be unstable")
                        .arg(QString::number(value, 'g', 10)));
        }
    }
    return out;
}

} // namespace paynter
