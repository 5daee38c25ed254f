#include "core/io/modelica_export.h"

#include "core/expression/printer.h"
#include "core/units/unit.h"

#include <QRegularExpression>
#include <QSet>

namespace paynter::io {

namespace {

    using expr::Expr;
    using expr::Func;
    using expr::Op;

    QString number(double v)
    {
        return QString::number(v, 'g', 17);
    }

    // Paynter's unit text ("kg*m/s^2", "m/(N*s)", "1") in Modelica's unit syntax
    // ("kg.m/s2", "m/(N.s)": a denominator of several factors keeps its parentheses).
    QString modelicaUnit(QString unit)
    {
        unit.replace(QLatin1Char('*'), QLatin1Char('.'));
        unit.remove(QLatin1Char('^'));
        return unit;
    }

    QString quoteString(QString text)
    {
        text.replace(QLatin1Char('\\'), QStringLiteral("\\\\"))
            .replace(QLatin1Char('"'), QStringLiteral("\\\""))
            .replace(QLatin1Char('\n'), QLatin1Char(' '));
        return QLatin1Char('"') + text + QLatin1Char('"');
    }

    // Binding strength of Modelica operators (higher binds tighter).
    int precedence(Op op)
    {
        switch (op) {
        case Op::Or:
            return 1;
        case Op::And:
            return 2;
        case Op::Not:
            return 3;
        case Op::Less:
        case Op::LessEqual:
        case Op::Greater:
        case Op::GreaterEqual:
        case Op::Equal:
        case Op::NotEqual:
            return 4;
        case Op::Add:
        case Op::Sub:
            return 5;
        case Op::Neg:
            return 5; // Modelica's unary minus starts a sum: parenthesised anywhere else
        case Op::Mul:
        case Op::Div:
            return 6;
        case Op::Pow:
            return 7;
        case Op::Number:
        case Op::Symbol:
        case Op::Variable:
        case Op::Parameter:
        case Op::If:
        case Op::Call:
            return 9;
        }
        return 9;
    }

    bool isBoolean(Op op)
    {
        return precedence(op) <= 4;
    }

    QString binarySymbol(Op op)
    {
        switch (op) {
        case Op::Add:
            return QStringLiteral(" + ");
        case Op::Sub:
            return QStringLiteral(" - ");
        case Op::Mul:
            return QStringLiteral("*");
        case Op::Div:
            return QStringLiteral("/");
        case Op::Pow:
            return QStringLiteral("^");
        case Op::Less:
            return QStringLiteral(" < ");
        case Op::LessEqual:
            return QStringLiteral(" <= ");
        case Op::Greater:
            return QStringLiteral(" > ");
        case Op::GreaterEqual:
            return QStringLiteral(" >= ");
        case Op::Equal:
            return QStringLiteral(" == ");
        case Op::NotEqual:
            return QStringLiteral(" <> ");
        case Op::And:
            return QStringLiteral(" and ");
        case Op::Or:
            return QStringLiteral(" or ");
        default:
            return QString();
        }
    }

    class Printer {
    public:
        explicit Printer(const expr::LeafNames& names)
            : m_names(names)
        {
        }

        // Real-valued context: a comparison becomes (if c then 1 else 0), as Paynter's 1/0.
        QString real(const Expr& e, int context = 0) const
        {
            if (isBoolean(e->op))
                return QStringLiteral("(if %1 then 1 else 0)").arg(boolean(e));
            const QString text = realBody(e);
            return precedence(e->op) < context ? QLatin1Char('(') + text + QLatin1Char(')') : text;
        }

        // Boolean context: a real value is true when non-zero.
        QString boolean(const Expr& e, int context = 0) const
        {
            if (!isBoolean(e->op))
                return QStringLiteral("%1 <> 0").arg(real(e, 5));
            QString text;
            const int p = precedence(e->op);
            switch (e->op) {
            case Op::Not:
                text = QStringLiteral("not ") + boolean(e->args[0], 4);
                break;
            case Op::And:
            case Op::Or:
                text = boolean(e->args[0], p) + binarySymbol(e->op) + boolean(e->args[1], p + 1);
                break;
            default: // comparisons of reals
                text = real(e->args[0], 5) + binarySymbol(e->op) + real(e->args[1], 5);
                break;
            }
            return p < context ? QLatin1Char('(') + text + QLatin1Char(')') : text;
        }

    private:
        QString realBody(const Expr& e) const
        {
            switch (e->op) {
            case Op::Number:
                return e->number < 0 ? QLatin1Char('(') + number(e->number) + QLatin1Char(')')
                                     : number(e->number);
            case Op::Symbol:
                return modelicaName(e->symbol);
            case Op::Variable:
                return m_names.variable(e->index);
            case Op::Parameter:
                return m_names.parameter(e->index);
            case Op::Neg:
                return QStringLiteral("-") + real(e->args[0], 6);
            // The right operand binds one tighter: Modelica allows a unary minus only at
            // the start of a sum ("a + -b" and "a*-b" are not Modelica).
            case Op::Add:
            case Op::Mul:
            case Op::Sub:
            case Op::Div:
                return real(e->args[0], precedence(e->op)) + binarySymbol(e->op)
                    + real(e->args[1], precedence(e->op) + 1);
            case Op::Pow: // Modelica's ^ is not associative: parenthesise both sides
                return real(e->args[0], 8) + QStringLiteral("^") + real(e->args[1], 8);
            case Op::If:
                return QStringLiteral("(if %1 then %2 else %3)")
                    .arg(boolean(e->args[0]), real(e->args[1]), real(e->args[2]));
            case Op::Call:
                return call(e);
            default:
                return QString();
            }
        }

        QString call(const Expr& e) const
        {
            QStringList args;
            for (const Expr& a : e->args)
                args << real(a);
            if (e->func == Func::Pow)
                return QStringLiteral("(%1)^(%2)").arg(args.value(0), args.value(1));
            // Paynter's sign(0) is 0 as Modelica's; floor/ceil return Reals in both.
            return expr::functionName(e->func) + QLatin1Char('(') + args.join(QStringLiteral(", "))
                + QLatin1Char(')');
        }

        const expr::LeafNames& m_names;
    };

    // target = table(u): Paynter's piecewise-linear lookup, clamped at both ends.
    QString tableExpression(const equations::LookupTable& table, const QString& u)
    {
        const auto& x = table.x;
        const auto& y = table.y;
        if (x.size() == 1)
            return number(y.front());
        QString text = QStringLiteral("if %1 <= %2 then %3").arg(u, number(x.front()), number(y.front()));
        for (std::size_t i = 1; i < x.size(); ++i) {
            const double slope = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
            text += QStringLiteral(" elseif %1 < %2 then %3 + %4*(%1 - %5)")
                        .arg(u, number(x[i]), number(y[i - 1]), number(slope), number(x[i - 1]));
        }
        return text + QStringLiteral(" else ") + number(y.back());
    }

    QString className(const QString& name)
    {
        QString out;
        bool upper = true;
        for (const QChar c : name) {
            if (c.isLetterOrNumber() && c.unicode() < 128) {
                out += upper ? c.toUpper() : c;
                upper = false;
            } else {
                upper = true;
            }
        }
        if (out.isEmpty() || out.front().isDigit())
            out.prepend(QStringLiteral("Model"));
        return out;
    }

} // namespace

QString modelicaName(const QString& name)
{
    static const QRegularExpression ident(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    static const QSet<QString> keywords { QStringLiteral("algorithm"), QStringLiteral("and"),
        QStringLiteral("annotation"), QStringLiteral("block"), QStringLiteral("break"),
        QStringLiteral("class"), QStringLiteral("connect"), QStringLiteral("connector"),
        QStringLiteral("constant"), QStringLiteral("constrainedby"), QStringLiteral("der"),
        QStringLiteral("discrete"), QStringLiteral("each"), QStringLiteral("else"), QStringLiteral("elseif"),
        QStringLiteral("elsewhen"), QStringLiteral("encapsulated"), QStringLiteral("end"),
        QStringLiteral("enumeration"), QStringLiteral("equation"), QStringLiteral("expandable"),
        QStringLiteral("extends"), QStringLiteral("external"), QStringLiteral("false"),
        QStringLiteral("final"), QStringLiteral("flow"), QStringLiteral("for"), QStringLiteral("function"),
        QStringLiteral("if"), QStringLiteral("import"), QStringLiteral("impure"), QStringLiteral("in"),
        QStringLiteral("initial"), QStringLiteral("inner"), QStringLiteral("input"), QStringLiteral("loop"),
        QStringLiteral("model"), QStringLiteral("not"), QStringLiteral("operator"), QStringLiteral("or"),
        QStringLiteral("outer"), QStringLiteral("output"), QStringLiteral("package"),
        QStringLiteral("parameter"), QStringLiteral("partial"), QStringLiteral("protected"),
        QStringLiteral("public"), QStringLiteral("pure"), QStringLiteral("record"),
        QStringLiteral("redeclare"), QStringLiteral("replaceable"), QStringLiteral("return"),
        QStringLiteral("stream"), QStringLiteral("then"), QStringLiteral("time"), QStringLiteral("true"),
        QStringLiteral("type"), QStringLiteral("when"), QStringLiteral("while"), QStringLiteral("within"),
        QStringLiteral("Real"), QStringLiteral("Integer"), QStringLiteral("Boolean"),
        QStringLiteral("String") };
    if (ident.match(name).hasMatch() && !keywords.contains(name))
        return name;
    QString quoted = name;
    quoted.replace(QLatin1Char('\''), QLatin1Char('_')).replace(QLatin1Char('\\'), QLatin1Char('_'));
    return QLatin1Char('\'') + quoted + QLatin1Char('\'');
}

QString modelicaModel(const CompiledModel& model, const QString& modelName, const QString& description)
{
    const auto& system = model.system;
    const auto& table = system.parameters;
    std::vector<int> stateOfDerivative(system.variables.size(), -1);
    std::vector<bool> isState(system.variables.size(), false);
    for (std::size_t k = 0; k < system.states.size(); ++k) {
        stateOfDerivative[std::size_t(system.states[k].derivative)] = system.states[k].variable;
        isState[std::size_t(system.states[k].variable)] = true;
    }
    const expr::LeafNames names {
        [&](int i) -> QString {
            if (i == system.timeVariable)
                return QStringLiteral("time");
            if (const int s = stateOfDerivative[std::size_t(i)]; s >= 0)
                return QStringLiteral("der(%1)").arg(modelicaName(system.variables[std::size_t(s)].name));
            return modelicaName(system.variables[std::size_t(i)].name);
        },
        [&](int i) { return modelicaName(table.parameter(i).name); },
    };
    const Printer print(names);
    const QString name = className(modelName);
    QStringList lines;
    lines << QStringLiteral(
        "// Exported by Paynter from the bond graph '%1'. Values are SI; each description gives")
                 .arg(modelName)
          << QStringLiteral("// the parameter's expression and unit as entered.")
          << QStringLiteral("model %1 %2")
                 .arg(name,
                     quoteString(description.isEmpty() ? QStringLiteral("bond graph model %1").arg(modelName)
                                                       : description));
    for (int i = 0; i < table.size(); ++i) {
        const params::Parameter& p = table.parameter(i);
        const Expr& e = table.resolvedExpression(i);
        QString binding;
        if (expr::isConstant(e))
            binding = number(table.value(i));
        else if (table.scale(i) != 1.0)
            binding = QStringLiteral("(%1)*%2").arg(print.real(e), number(table.scale(i)));
        else
            binding = print.real(e);
        QString modifier;
        const auto dimension = std::size_t(i) < model.dimensions.parameters.size()
            ? model.dimensions.parameters[std::size_t(i)]
            : std::nullopt;
        if (dimension)
            modifier = QStringLiteral("(unit = \"%1\")").arg(modelicaUnit(units::format(*dimension)));
        QString note = p.expression + (p.unit.isEmpty() ? QString() : QLatin1Char(' ') + p.unit);
        if (!p.description.isEmpty())
            note += QStringLiteral(": ") + p.description;
        lines << QStringLiteral("  parameter Real %1%2 = %3 %4;")
                     .arg(modelicaName(p.name), modifier, binding, quoteString(note));
    }
    for (std::size_t k = 0; k < system.states.size(); ++k) {
        const auto& s = system.states[k];
        const auto& v = system.variables[std::size_t(s.variable)];
        lines << QStringLiteral("  Real %1(start = %2, fixed = true) %3;")
                     .arg(modelicaName(v.name), print.real(s.initial),
                         quoteString(QStringLiteral("state of %1").arg(s.origin)));
    }
    for (std::size_t i = 0; i < system.variables.size(); ++i) {
        if (int(i) == system.timeVariable || isState[i] || stateOfDerivative[i] >= 0)
            continue;
        const auto& v = system.variables[i];
        QString modifier;
        if (const auto unit = model.dimensions.quantity(v.name))
            modifier = QStringLiteral("(unit = \"%1\")").arg(modelicaUnit(units::format(unit->dimension)));
        lines << QStringLiteral("  Real %1%2%3;")
                     .arg(modelicaName(v.name), modifier,
                         v.origin.isEmpty()
                             ? QString()
                             : QLatin1Char(' ') + quoteString(QStringLiteral("of %1").arg(v.origin)));
    }
    lines << QStringLiteral("equation");
    // In evaluation order, so the text reads like the listing.
    std::vector<bool> written(system.equations.size(), false);
    const auto writeEquation = [&](std::size_t q) {
        const auto& eq = system.equations[q];
        const QString target = names.variable(eq.target);
        if (eq.table >= 0)
            lines << QStringLiteral("  %1 = %2;")
                         .arg(target,
                             tableExpression(system.tables[std::size_t(eq.table)], print.real(eq.rhs)));
        else if (eq.implicit)
            lines << QStringLiteral("  0 = %1; // solved for %2").arg(print.real(eq.rhs), target);
        else
            lines << QStringLiteral("  %1 = %2;").arg(target, print.real(eq.rhs));
        written[q] = true;
    };
    for (const auto& block : system.blocks)
        for (int q : block.equations)
            if (!written[std::size_t(q)])
                writeEquation(std::size_t(q));
    for (std::size_t q = 0; q < system.equations.size(); ++q)
        if (!written[q])
            writeEquation(q);
    lines << QStringLiteral("end %1;").arg(name);
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

Result<QString> exportModelica(const Project& project, const QString& model, const QString& sourceDirectory)
{
    auto compiled = CompiledModel::build(project, {}, model, sourceDirectory);
    if (!compiled)
        return compiled.errors();
    const QString name
        = model.isEmpty() ? (project.name.isEmpty() ? QStringLiteral("model") : project.name) : model;
    return modelicaModel(compiled.value(), name, model.isEmpty() ? project.description : QString());
}

} // namespace paynter::io
