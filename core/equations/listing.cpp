#include "core/equations/listing.h"

#include "core/expression/printer.h"

namespace paynter::equations {

QString listing(const EquationSystem& system, ListingFormat format)
{
    const bool latex = format == ListingFormat::Latex;
    // The printers format leaf names themselves; the left-hand sides are formatted alike.
    const auto plainVariable = [&](int i) { return system.variables[static_cast<std::size_t>(i)].name; };
    const auto plainParameter = [&](int i) { return system.parameters.parameter(i).name; };
    const auto variableName
        = [&](int i) { return latex ? expr::latexName(plainVariable(i)) : plainVariable(i); };
    const expr::LeafNames names { plainVariable, plainParameter };
    const auto print
        = [&](const expr::Expr& e) { return latex ? expr::toLatex(e, names) : expr::toText(e, names); };

    QStringList lines;
    const QString comment = latex ? QStringLiteral("% ") : QStringLiteral("// ");
    QStringList stateNames;
    for (const auto& s : system.states)
        stateNames << system.variables[s.variable].name;
    lines << comment
            + QStringLiteral("states (%1): %2")
                  .arg(system.states.size())
                  .arg(stateNames.join(QStringLiteral(", ")));
    if (latex)
        lines << QStringLiteral("\\begin{align}");
    const QString assign = latex ? QStringLiteral(" &= ") : QStringLiteral(" = ");
    const QString lineEnd = latex ? QStringLiteral(" \\\\") : QString();
    for (const auto& s : system.states) {
        const QString derivative = latex ? QStringLiteral("\\frac{d}{dt}%1").arg(variableName(s.variable))
                                         : QStringLiteral("d/dt %1").arg(system.variables[s.variable].name);
        lines << derivative + assign + variableName(s.derivative) + lineEnd;
    }
    for (const auto& block : system.blocks) {
        if (block.simultaneous) {
            QStringList unknowns;
            for (int eq : block.equations)
                unknowns << system.variables[system.equations[eq].target].name;
            lines << (latex ? QStringLiteral("% ") : QStringLiteral("// "))
                    + QStringLiteral("solved simultaneously for %1").arg(unknowns.join(QStringLiteral(", ")));
        }
        for (int index : block.equations) {
            const Equation& eq = system.equations[index];
            QString rhs = print(eq.rhs);
            if (eq.table >= 0)
                rhs = (latex ? QStringLiteral("\\mathrm{table}_{%1}\\left(%2\\right)")
                             : QStringLiteral("table_%1(%2)"))
                          .arg(system.tables[eq.table].origin, rhs);
            if (eq.implicit)
                lines << (latex ? QStringLiteral("0") : QStringLiteral("0")) + assign + rhs
                        + (latex ? QStringLiteral(" \\quad \\text{(for } %1\\text{)}")
                                       .arg(variableName(eq.target))
                                 : QStringLiteral("   // solved for %1").arg(variableName(eq.target)))
                        + lineEnd;
            else
                lines << variableName(eq.target) + assign + rhs + lineEnd;
        }
    }
    if (latex)
        lines << QStringLiteral("\\end{align}");
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

} // namespace paynter::equations
