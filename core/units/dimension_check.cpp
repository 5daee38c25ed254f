#include "core/units/dimension_check.h"

#include "core/expression/calculus.h"

#include <cmath>

namespace paynter::units {

namespace {

    using expr::Func;
    using expr::Op;

    constexpr int kMaxDenominator = 12;

    QString opText(Op op)
    {
        switch (op) {
        case Op::Add:
            return QStringLiteral("'+'");
        case Op::Sub:
            return QStringLiteral("'-'");
        case Op::Less:
            return QStringLiteral("'<'");
        case Op::LessEqual:
            return QStringLiteral("'<='");
        case Op::Greater:
            return QStringLiteral("'>'");
        case Op::GreaterEqual:
            return QStringLiteral("'>='");
        case Op::Equal:
            return QStringLiteral("'=='");
        case Op::NotEqual:
            return QStringLiteral("'!='");
        default:
            return QStringLiteral("the operation");
        }
    }

    class Inference {
    public:
        Inference(const LeafDimensions& dimensions, const expr::LeafNames& names)
            : m_dimensions(dimensions)
            , m_names(names)
        {
        }

        InferredDimension run(const expr::Expr& e) { return infer(e); }
        Diagnostics& errors() { return m_errors; }

    private:
        QString text(const expr::Expr& e) const { return expr::toText(e, m_names); }

        void fail(const QString& message)
        {
            // The first problem explains the rest; later ones are usually consequences.
            if (!m_errors.hasErrors())
                m_errors.error(QString(), message);
        }

        static InferredDimension dimensionless() { return InferredDimension::of(dim::none); }

        // Both sides must agree; an unknown side takes the other's dimension.
        InferredDimension same(const InferredDimension& a, const InferredDimension& b, const QString& what,
            const expr::Expr& whole)
        {
            if (!a.known)
                return b;
            if (!b.known)
                return a;
            if (a.dimension != b.dimension)
                fail(QStringLiteral("%1 mixes %2 and %3 in '%4'")
                         .arg(what, describe(a.dimension), describe(b.dimension), text(whole)));
            return a;
        }

        void requireDimensionless(const InferredDimension& d, const QString& what, const expr::Expr& argument)
        {
            if (d.known && !d.dimension.isDimensionless())
                fail(QStringLiteral("%1 needs a dimensionless argument, got %2 in '%3'")
                         .arg(what, describe(d.dimension), text(argument)));
        }

        InferredDimension power(const expr::Expr& whole, const expr::Expr& base, const expr::Expr& exponent)
        {
            const InferredDimension b = infer(base);
            const InferredDimension x = infer(exponent);
            requireDimensionless(x, QStringLiteral("the exponent of '^'"), exponent);
            if (!b.known)
                return b;
            if (b.dimension.isDimensionless())
                return dimensionless();
            if (!expr::isConstant(exponent)) {
                fail(QStringLiteral("'^' raises %1 to the non-constant power '%2' in '%3'; a dimensioned "
                                    "base needs a constant exponent")
                         .arg(describe(b.dimension), text(exponent), text(whole)));
                return InferredDimension::unknown();
            }
            const std::optional<double> value = expr::evaluate(exponent, {});
            const std::optional<Rational> r = value ? asSmallRational(*value) : std::nullopt;
            const std::optional<Dimension> result = r ? rationalPower(b.dimension, *r) : std::nullopt;
            if (!result) {
                fail(QStringLiteral(
                    "'^' raises %1 to the power %2 in '%3', which leaves a fractional exponent")
                         .arg(describe(b.dimension),
                             value ? QString::number(*value, 'g', 10) : text(exponent), text(whole)));
                return InferredDimension::unknown();
            }
            return InferredDimension::of(*result);
        }

        InferredDimension call(const expr::Expr& e)
        {
            const auto& args = e->args;
            const QString name = QStringLiteral("%1()").arg(expr::functionName(e->func));
            switch (e->func) {
            case Func::Sin:
            case Func::Cos:
            case Func::Tan:
            case Func::Asin:
            case Func::Acos:
            case Func::Atan:
            case Func::Sinh:
            case Func::Cosh:
            case Func::Tanh:
            case Func::Exp:
            case Func::Log:
            case Func::Log10:
                for (const auto& a : args)
                    requireDimensionless(infer(a), name, a);
                return dimensionless();
            case Func::Atan2:
                if (args.size() == 2)
                    same(infer(args[0]), infer(args[1]), name, e);
                return dimensionless();
            case Func::Sqrt: {
                const InferredDimension a = args.empty() ? dimensionless() : infer(args[0]);
                if (!a.known)
                    return a;
                const std::optional<Dimension> root = rationalPower(a.dimension, { 1, 2 });
                if (!root) {
                    fail(QStringLiteral("sqrt() of %1 leaves a fractional exponent in '%2'")
                             .arg(describe(a.dimension), text(e)));
                    return InferredDimension::unknown();
                }
                return InferredDimension::of(*root);
            }
            case Func::Abs:
            case Func::Floor:
            case Func::Ceil:
                return args.empty() ? dimensionless() : infer(args[0]);
            case Func::Sign:
                for (const auto& a : args)
                    infer(a);
                return dimensionless();
            case Func::Pow:
                if (args.size() == 2)
                    return power(e, args[0], args[1]);
                return dimensionless();
            case Func::Min:
            case Func::Max: {
                InferredDimension result = InferredDimension::unknown();
                for (std::size_t i = 0; i < args.size(); ++i)
                    result = i == 0 ? infer(args[i]) : same(result, infer(args[i]), name, e);
                return result;
            }
            }
            return InferredDimension::unknown();
        }

        InferredDimension infer(const expr::Expr& e)
        {
            switch (e->op) {
            case Op::Number:
                return dimensionless();
            case Op::Symbol:
                return InferredDimension::unknown();
            case Op::Parameter:
            case Op::Variable: {
                const auto& lookUp = e->op == Op::Parameter ? m_dimensions.parameter : m_dimensions.variable;
                const std::optional<Dimension> d = lookUp ? lookUp(e->index) : std::nullopt;
                return d ? InferredDimension::of(*d) : InferredDimension::unknown();
            }
            case Op::Neg:
                return infer(e->args[0]);
            case Op::Add:
            case Op::Sub:
                return same(infer(e->args[0]), infer(e->args[1]), opText(e->op), e);
            case Op::Mul:
            case Op::Div: {
                const InferredDimension a = infer(e->args[0]);
                const InferredDimension b = infer(e->args[1]);
                if (!a.known || !b.known)
                    return InferredDimension::unknown();
                return InferredDimension::of(
                    e->op == Op::Mul ? a.dimension * b.dimension : a.dimension / b.dimension);
            }
            case Op::Pow:
                return power(e, e->args[0], e->args[1]);
            case Op::Less:
            case Op::LessEqual:
            case Op::Greater:
            case Op::GreaterEqual:
            case Op::Equal:
            case Op::NotEqual:
                same(infer(e->args[0]), infer(e->args[1]), opText(e->op), e);
                return dimensionless();
            case Op::And:
            case Op::Or:
            case Op::Not:
                for (const auto& a : e->args)
                    infer(a);
                return dimensionless();
            case Op::If:
                infer(e->args[0]);
                return same(infer(e->args[1]), infer(e->args[2]), QStringLiteral("if()"), e);
            case Op::Call:
                return call(e);
            }
            return InferredDimension::unknown();
        }

        const LeafDimensions& m_dimensions;
        const expr::LeafNames& m_names;
        Diagnostics m_errors;
    };

} // namespace

std::optional<Rational> asSmallRational(double value)
{
    if (!std::isfinite(value) || std::abs(value) > 1e6)
        return std::nullopt;
    for (int q = 1; q <= kMaxDenominator; ++q) {
        const double scaled = value * q;
        const double p = std::round(scaled);
        if (std::abs(scaled - p) <= 1e-9 * std::max(1.0, std::abs(scaled)))
            return Rational { static_cast<int>(p), q };
    }
    return std::nullopt;
}

Result<InferredDimension> inferDimension(
    const expr::Expr& e, const LeafDimensions& dimensions, const expr::LeafNames& names)
{
    if (!e)
        return InferredDimension::unknown();
    Inference inference(dimensions, names);
    const InferredDimension result = inference.run(e);
    if (inference.errors().hasErrors())
        return inference.errors();
    return result;
}

} // namespace paynter::units
