#include "core/expression/printer.h"

#include <QStringList>

#include <charconv>
#include <cmath>

namespace paynter::expr {

namespace {

    // Binding strength, loosest first; mirrors the grammar in parser.h.
    enum Level : int {
        kOr = 1,
        kAnd,
        kCompare,
        kSum,
        kProduct,
        kUnary,
        kPower,
        kAtom,
    };

    bool isComparison(Op op)
    {
        return op == Op::Less || op == Op::LessEqual || op == Op::Greater || op == Op::GreaterEqual
            || op == Op::Equal || op == Op::NotEqual;
    }

    Level levelOf(const Node& node)
    {
        switch (node.op) {
        case Op::Number:
            // A negative number prints with a leading '-', so it binds like a unary minus.
            return std::signbit(node.number) && std::isfinite(node.number) ? kUnary : kAtom;
        case Op::Neg:
        case Op::Not:
            return kUnary;
        case Op::Add:
        case Op::Sub:
            return kSum;
        case Op::Mul:
        case Op::Div:
            return kProduct;
        case Op::Pow:
            return kPower;
        case Op::And:
            return kAnd;
        case Op::Or:
            return kOr;
        case Op::Less:
        case Op::LessEqual:
        case Op::Greater:
        case Op::GreaterEqual:
        case Op::Equal:
        case Op::NotEqual:
            return kCompare;
        case Op::Symbol:
        case Op::Variable:
        case Op::Parameter:
        case Op::If:
        case Op::Call:
            return kAtom;
        }
        return kAtom;
    }

    bool startsWithMinus(const Node& node)
    {
        return node.op == Op::Neg || (node.op == Op::Number && levelOf(node) == kUnary);
    }

    // Shortest text that reads back to the same double (std::to_chars guarantees it).
    QString shortestNumber(double value)
    {
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
        return QString::fromLatin1(buffer, result.ptr - buffer);
    }

    QString numberText(double value)
    {
        // Non-finite numbers have no literal; these forms at least parse and evaluate back.
        if (std::isnan(value))
            return QStringLiteral("(0/0)");
        if (std::isinf(value))
            return value > 0 ? QStringLiteral("(1/0)") : QStringLiteral("(-1/0)");
        return shortestNumber(value);
    }

    QString leafName(const Node& node, const LeafNames& names)
    {
        if (node.op == Op::Symbol)
            return node.symbol;
        if (node.op == Op::Variable)
            return names.variable ? names.variable(node.index) : QStringLiteral("v%1").arg(node.index);
        return names.parameter ? names.parameter(node.index) : QStringLiteral("p%1").arg(node.index);
    }

    QString operatorText(Op op)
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
            return QStringLiteral(" != ");
        case Op::And:
            return QStringLiteral(" && ");
        case Op::Or:
            return QStringLiteral(" || ");
        default:
            return QString();
        }
    }

    // ---------------------------------------------------------------- plain text

    class TextPrinter {
    public:
        explicit TextPrinter(const LeafNames& names)
            : m_names(names)
        {
        }

        QString print(const Node& node) const
        {
            switch (node.op) {
            case Op::Number:
                return numberText(node.number);
            case Op::Symbol:
            case Op::Variable:
            case Op::Parameter:
                return leafName(node, m_names);
            case Op::Neg:
            case Op::Not: {
                const Node& operand = *node.args[0];
                // "-(-x)" rather than "--x": legal either way, clearer this way.
                const bool wrap = levelOf(operand) <= kUnary;
                return (node.op == Op::Neg ? QStringLiteral("-") : QStringLiteral("!"))
                    + child(operand, wrap);
            }
            case Op::Pow: {
                const Node& base = *node.args[0];
                const Node& exponent = *node.args[1];
                // The grammar takes an atom as base and a unary as exponent; a negative
                // exponent is bracketed anyway because "a^-b" is easy to misread.
                return child(base, levelOf(base) < kAtom) + QStringLiteral("^")
                    + child(exponent, levelOf(exponent) < kPower);
            }
            case Op::If:
                return QStringLiteral("if(%1, %2, %3)")
                    .arg(print(*node.args[0]), print(*node.args[1]), print(*node.args[2]));
            case Op::Call: {
                QStringList args;
                for (const auto& arg : node.args)
                    args << print(*arg);
                return functionName(node.func) + QLatin1Char('(') + args.join(QStringLiteral(", "))
                    + QLatin1Char(')');
            }
            default:
                break;
            }
            // Left-associative binary operators; comparisons do not chain at all.
            const Level level = levelOf(node);
            const Node& left = *node.args[0];
            const Node& right = *node.args[1];
            const bool arithmetic = level == kSum || level == kProduct;
            const bool wrapLeft = isComparison(node.op) ? levelOf(left) <= level : levelOf(left) < level;
            const bool wrapRight = levelOf(right) <= level || (arithmetic && startsWithMinus(right));
            return child(left, wrapLeft) + operatorText(node.op) + child(right, wrapRight);
        }

    private:
        QString child(const Node& node, bool wrap) const
        {
            return wrap ? QLatin1Char('(') + print(node) + QLatin1Char(')') : print(node);
        }

        const LeafNames& m_names;
    };

    // ---------------------------------------------------------------- LaTeX

    QString latexEscape(const QString& text)
    {
        QString out;
        for (const QChar c : text) {
            if (c == u'_' || c == u'#' || c == u'$' || c == u'%' || c == u'&' || c == u'{' || c == u'}')
                out += QLatin1Char('\\');
            out += c;
        }
        return out;
    }

    QString greekLetter(const QString& word)
    {
        static const char* const kGreek[] = { "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta",
            "theta", "iota", "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon",
            "phi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon",
            "Phi", "Psi", "Omega" };
        for (const char* letter : kGreek)
            if (word == QLatin1String(letter))
                return QLatin1Char('\\') + word;
        return QString();
    }

    QString latexWord(const QString& word)
    {
        if (const QString greek = greekLetter(word); !greek.isEmpty())
            return greek;
        if (word.size() == 1)
            return latexEscape(word);
        return QStringLiteral("\\mathrm{%1}").arg(latexEscape(word));
    }

    QString latexNumber(double value)
    {
        if (std::isnan(value))
            return QStringLiteral("\\mathrm{NaN}");
        if (std::isinf(value))
            return value > 0 ? QStringLiteral("\\infty") : QStringLiteral("-\\infty");
        const QString text = shortestNumber(value);
        const qsizetype e = text.indexOf(QLatin1Char('e'));
        if (e < 0)
            return text;
        QString mantissa = text.left(e);
        const int exponent = text.mid(e + 1).toInt();
        const QString power = QStringLiteral("10^{%1}").arg(exponent);
        if (mantissa == QLatin1String("1"))
            return power;
        if (mantissa == QLatin1String("-1"))
            return QLatin1Char('-') + power;
        return mantissa + QStringLiteral(" \\cdot ") + power;
    }

    QString latexFunction(Func func)
    {
        switch (func) {
        case Func::Sin:
            return QStringLiteral("\\sin");
        case Func::Cos:
            return QStringLiteral("\\cos");
        case Func::Tan:
            return QStringLiteral("\\tan");
        case Func::Asin:
            return QStringLiteral("\\arcsin");
        case Func::Acos:
            return QStringLiteral("\\arccos");
        case Func::Atan:
            return QStringLiteral("\\arctan");
        case Func::Sinh:
            return QStringLiteral("\\sinh");
        case Func::Cosh:
            return QStringLiteral("\\cosh");
        case Func::Tanh:
            return QStringLiteral("\\tanh");
        case Func::Exp:
            return QStringLiteral("\\exp");
        case Func::Log:
            return QStringLiteral("\\ln");
        case Func::Log10:
            return QStringLiteral("\\log_{10}");
        case Func::Min:
            return QStringLiteral("\\min");
        case Func::Max:
            return QStringLiteral("\\max");
        default:
            return QStringLiteral("\\operatorname{%1}").arg(functionName(func));
        }
    }

    class LatexPrinter {
    public:
        explicit LatexPrinter(const LeafNames& names)
            : m_names(names)
        {
        }

        QString print(const Node& node) const
        {
            switch (node.op) {
            case Op::Number:
                return latexNumber(node.number);
            case Op::Symbol:
            case Op::Variable:
            case Op::Parameter:
                return latexName(leafName(node, m_names));
            case Op::Neg: {
                const Node& operand = *node.args[0];
                return QLatin1Char('-') + child(operand, level(operand) <= kUnary);
            }
            case Op::Not: {
                const Node& operand = *node.args[0];
                return QStringLiteral("\\lnot ") + child(operand, level(operand) <= kUnary);
            }
            case Op::Div:
                return QStringLiteral("\\frac{%1}{%2}").arg(print(*node.args[0]), print(*node.args[1]));
            case Op::Pow:
                return power(*node.args[0], *node.args[1]);
            case Op::If:
                return QStringLiteral(
                    "\\begin{cases} %1 & \\text{if } %2 \\\\ %3 & \\text{otherwise} \\end{cases}")
                    .arg(print(*node.args[1]), print(*node.args[0]), print(*node.args[2]));
            case Op::Call:
                return function(node);
            default:
                break;
            }
            const Level nodeLevel = level(node);
            const Node& left = *node.args[0];
            const Node& right = *node.args[1];
            // Sums and products are associative in mathematics, so unlike the parsable text
            // the LaTeX needs no brackets for a right operand of the same kind.
            const bool associative = node.op == Op::Add || node.op == Op::Mul;
            const bool wrapLeft = isComparison(node.op) ? level(left) <= nodeLevel : level(left) < nodeLevel;
            const bool wrapRight = (associative ? level(right) < nodeLevel : level(right) <= nodeLevel)
                || ((nodeLevel == kSum || nodeLevel == kProduct) && startsWithMinus(right));
            return child(left, wrapLeft) + latexOperator(node.op) + child(right, wrapRight);
        }

    private:
        // \frac needs no brackets around it except as a base of a power.
        static Level level(const Node& node) { return node.op == Op::Div ? kPower : levelOf(node); }

        static QString latexOperator(Op op)
        {
            switch (op) {
            case Op::Mul:
                return QStringLiteral(" \\cdot ");
            case Op::LessEqual:
                return QStringLiteral(" \\le ");
            case Op::GreaterEqual:
                return QStringLiteral(" \\ge ");
            case Op::Equal:
                return QStringLiteral(" = ");
            case Op::NotEqual:
                return QStringLiteral(" \\ne ");
            case Op::And:
                return QStringLiteral(" \\land ");
            case Op::Or:
                return QStringLiteral(" \\lor ");
            default:
                return operatorText(op);
            }
        }

        QString power(const Node& base, const Node& exponent) const
        {
            if (exponent.op == Op::Number && exponent.number == 0.5)
                return QStringLiteral("\\sqrt{%1}").arg(print(base));
            return child(base, level(base) < kAtom) + QStringLiteral("^{%1}").arg(print(exponent));
        }

        QString function(const Node& node) const
        {
            switch (node.func) {
            case Func::Sqrt:
                return QStringLiteral("\\sqrt{%1}").arg(print(*node.args[0]));
            case Func::Abs:
                return QStringLiteral("\\left|%1\\right|").arg(print(*node.args[0]));
            case Func::Floor:
                return QStringLiteral("\\left\\lfloor %1 \\right\\rfloor").arg(print(*node.args[0]));
            case Func::Ceil:
                return QStringLiteral("\\left\\lceil %1 \\right\\rceil").arg(print(*node.args[0]));
            case Func::Pow:
                return power(*node.args[0], *node.args[1]);
            default:
                break;
            }
            QStringList args;
            for (const auto& arg : node.args)
                args << print(*arg);
            return latexFunction(node.func) + QStringLiteral("\\left(") + args.join(QStringLiteral(", "))
                + QStringLiteral("\\right)");
        }

        QString child(const Node& node, bool wrap) const
        {
            return wrap ? QStringLiteral("\\left(") + print(node) + QStringLiteral("\\right)") : print(node);
        }

        const LeafNames& m_names;
    };

} // namespace

// "k_lh" -> "k_{lh}", "omega_0" -> "\omega_{0}", "C1.q" -> "\mathrm{C1.q}",
// "arm.k_lh" -> "\mathrm{arm.k}_{lh}": the dotted path stays upright with its base name.
QString latexName(const QString& name)
{
    const qsizetype lastDot = name.lastIndexOf(QLatin1Char('.'));
    const QString prefix = lastDot >= 0 ? name.left(lastDot + 1) : QString();
    const QString segment = name.mid(lastDot + 1);
    const qsizetype underscore = segment.indexOf(QLatin1Char('_'));
    const bool hasSubscript = underscore > 0 && underscore + 1 < segment.size();
    const QString base = hasSubscript ? segment.left(underscore) : segment;
    QString text;
    if (prefix.isEmpty())
        text = latexWord(base);
    else if (const QString greek = greekLetter(base); !greek.isEmpty())
        text = QStringLiteral("\\mathrm{%1}").arg(latexEscape(prefix)) + greek;
    else
        text = QStringLiteral("\\mathrm{%1}").arg(latexEscape(prefix + base));
    if (hasSubscript) {
        QStringList subscripts;
        for (const QString& part : segment.mid(underscore + 1).split(QLatin1Char('_'), Qt::SkipEmptyParts)) {
            const QString greek = greekLetter(part);
            subscripts << (greek.isEmpty() ? latexEscape(part) : greek);
        }
        text += QStringLiteral("_{") + subscripts.join(QLatin1Char(',')) + QLatin1Char('}');
    }
    return text;
}

QString toText(const Expr& e, const LeafNames& names)
{
    if (!e)
        return QString();
    return TextPrinter(names).print(*e);
}

QString toLatex(const Expr& e, const LeafNames& names)
{
    if (!e)
        return QString();
    return LatexPrinter(names).print(*e);
}

} // namespace paynter::expr
