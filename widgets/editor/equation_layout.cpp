#include "widgets/editor/equation_layout.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace paynter::widgets {

namespace {

    using expr::Node;
    using expr::Op;

    constexpr double kScriptScale = 0.7;
    constexpr double kSmallestScale = 0.5;

    // Binding strength, loosest first, as the parser reads it (core/expression/parser.h).
    enum Level : int { kLogic = 1, kCompare, kSum, kProduct, kUnary, kPower, kAtom };

    Level levelOf(const Node& node)
    {
        switch (node.op) {
        case Op::Number:
            return std::signbit(node.number) ? kUnary : kAtom;
        case Op::Neg:
        case Op::Not:
            return kUnary;
        case Op::Add:
        case Op::Sub:
            return kSum;
        case Op::Mul:
            return kProduct;
        case Op::Div: // a stacked fraction needs no brackets except as the base of a power
        case Op::Pow:
            return kPower;
        case Op::And:
        case Op::Or:
            return kLogic;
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

    QString greek(const QString& word)
    {
        static const char* const kNames[] = { "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta",
            "theta", "iota", "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon",
            "phi", "chi", "psi", "omega" };
        for (std::size_t i = 0; i < std::size(kNames); ++i) {
            if (word == QLatin1String(kNames[i]))
                return QChar(0x03B1 + static_cast<int>(i) + (i >= 17 ? 1 : 0)); // no final sigma
            if (word.size() > 1 && word[0].isUpper() && word.toLower() == QLatin1String(kNames[i]))
                return QChar(0x0391 + static_cast<int>(i) + (i >= 17 ? 1 : 0));
        }
        return {};
    }

    QString shortestNumber(double value)
    {
        char buffer[64];
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
        return QString::fromLatin1(buffer, result.ptr - buffer);
    }

    MathBox numberBox(double value, double scale)
    {
        if (std::isnan(value))
            return MathBox::word(QStringLiteral("NaN"), false, scale);
        if (std::isinf(value))
            return MathBox::word(value > 0 ? QStringLiteral("∞") : QStringLiteral("−∞"), false, scale);
        QString text = shortestNumber(value).replace(QLatin1Char('-'), QChar(0x2212));
        const qsizetype e = text.indexOf(QLatin1Char('e'));
        if (e < 0)
            return MathBox::word(text, false, scale);
        // 1e-09 as 10 with -9 raised, 2.5e6 as 2.5·10 with 6 raised.
        const QString mantissa = text.left(e);
        const int exponent = text.mid(e + 1).replace(QChar(0x2212), QLatin1Char('-')).toInt();
        MathBox power;
        power.kind = MathBox::Kind::Superscript;
        power.scale = scale;
        power.children = { MathBox::word(QStringLiteral("10"), false, scale),
            MathBox::word(QString::number(exponent).replace(QLatin1Char('-'), QChar(0x2212)), false,
                std::max(kSmallestScale, scale * kScriptScale)) };
        if (mantissa == QLatin1String("1"))
            return power;
        return MathBox::row(
            { MathBox::word(mantissa + QStringLiteral("·"), false, scale), std::move(power) }, scale);
    }

    MathBox bracketed(MathBox inner, double scale)
    {
        MathBox box;
        box.kind = MathBox::Kind::Brackets;
        box.scale = scale;
        box.children.push_back(std::move(inner));
        return box;
    }

    class Builder {
    public:
        explicit Builder(const expr::LeafNames& names)
            : m_names(names)
        {
        }

        MathBox build(const Node& node, double scale) const
        {
            switch (node.op) {
            case Op::Number:
                return numberBox(node.number, scale);
            case Op::Symbol:
                return layoutName(node.symbol, scale);
            case Op::Variable:
                return layoutName(
                    m_names.variable ? m_names.variable(node.index) : QStringLiteral("v%1").arg(node.index),
                    scale);
            case Op::Parameter:
                return layoutName(
                    m_names.parameter ? m_names.parameter(node.index) : QStringLiteral("p%1").arg(node.index),
                    scale);
            case Op::Neg:
                return MathBox::row(
                    { MathBox::word(QStringLiteral("−"), false, scale), child(*node.args[0], kUnary, scale) },
                    scale);
            case Op::Not:
                return MathBox::row(
                    { MathBox::word(QStringLiteral("¬"), false, scale), child(*node.args[0], kUnary, scale) },
                    scale);
            case Op::Div: {
                MathBox box;
                box.kind = MathBox::Kind::Fraction;
                box.scale = scale;
                box.children = { build(*node.args[0], scale), build(*node.args[1], scale) };
                return box;
            }
            case Op::Pow: {
                MathBox box;
                box.kind = MathBox::Kind::Superscript;
                box.scale = scale;
                box.children = { child(*node.args[0], kAtom, scale),
                    build(*node.args[1], std::max(kSmallestScale, scale * kScriptScale)) };
                return box;
            }
            case Op::If:
                return MathBox::row(
                    { MathBox::word(QStringLiteral("if "), false, scale), build(*node.args[0], scale),
                        MathBox::word(QStringLiteral(" then "), false, scale), build(*node.args[1], scale),
                        MathBox::word(QStringLiteral(" else "), false, scale), build(*node.args[2], scale) },
                    scale);
            case Op::Call:
                return call(node, scale);
            default:
                return binary(node, scale);
            }
        }

    private:
        // A child that binds looser than `needed` is put in brackets.
        MathBox child(const Node& node, Level needed, double scale) const
        {
            MathBox box = build(node, scale);
            return levelOf(node) < needed ? bracketed(std::move(box), scale) : box;
        }

        MathBox call(const Node& node, double scale) const
        {
            if (node.func == expr::Func::Abs) {
                MathBox bars;
                bars.kind = MathBox::Kind::Bars;
                bars.scale = scale;
                bars.children.push_back(build(*node.args[0], scale));
                return bars;
            }
            std::vector<MathBox> arguments;
            for (std::size_t i = 0; i < node.args.size(); ++i) {
                if (i > 0)
                    arguments.push_back(MathBox::word(QStringLiteral(", "), false, scale));
                arguments.push_back(build(*node.args[i], scale));
            }
            return MathBox::row({ MathBox::word(expr::functionName(node.func), false, scale),
                                    bracketed(MathBox::row(std::move(arguments), scale), scale) },
                scale);
        }

        MathBox binary(const Node& node, double scale) const
        {
            const Level level = levelOf(node);
            const bool associative = node.op == Op::Add || node.op == Op::Mul;
            const Node& left = *node.args[0];
            const Node& right = *node.args[1];
            const bool rightStartsWithMinus
                = right.op == Op::Neg || (right.op == Op::Number && std::signbit(right.number));
            MathBox leftBox = child(left, level, scale);
            MathBox rightBox = build(right, scale);
            if ((associative ? levelOf(right) < level : levelOf(right) <= level)
                || ((level == kSum || level == kProduct) && rightStartsWithMinus))
                rightBox = bracketed(std::move(rightBox), scale);
            return MathBox::row({ std::move(leftBox), MathBox::word(operatorText(node.op), false, scale),
                                    std::move(rightBox) },
                scale);
        }

        static QString operatorText(Op op)
        {
            switch (op) {
            case Op::Add:
                return QStringLiteral(" + ");
            case Op::Sub:
                return QStringLiteral(" − ");
            case Op::Mul:
                return QStringLiteral("·");
            case Op::Less:
                return QStringLiteral(" < ");
            case Op::LessEqual:
                return QStringLiteral(" ≤ ");
            case Op::Greater:
                return QStringLiteral(" > ");
            case Op::GreaterEqual:
                return QStringLiteral(" ≥ ");
            case Op::Equal:
                return QStringLiteral(" = ");
            case Op::NotEqual:
                return QStringLiteral(" ≠ ");
            case Op::And:
                return QStringLiteral(" ∧ ");
            case Op::Or:
                return QStringLiteral(" ∨ ");
            default:
                return QStringLiteral(" ? ");
            }
        }

        const expr::LeafNames& m_names;
    };

    QFont scaled(const QFont& font, double scale)
    {
        QFont f = font;
        f.setPointSizeF(std::max(1.0, font.pointSizeF() * scale));
        return f;
    }

    // The height of the fraction bar and of the centre of + and −, above the baseline.
    double axis(const QFont& font, double scale)
    {
        return QFontMetricsF(scaled(font, scale)).xHeight() * 0.5;
    }

} // namespace

MathBox MathBox::word(QString text, bool italic, double scale)
{
    MathBox box;
    box.kind = Kind::Text;
    box.text = std::move(text);
    box.italic = italic;
    box.scale = scale;
    return box;
}

MathBox MathBox::row(std::vector<MathBox> children, double scale)
{
    MathBox box;
    box.kind = Kind::Row;
    box.scale = scale;
    box.children = std::move(children);
    return box;
}

MathBox layoutExpression(const expr::Expr& e, const expr::LeafNames& names, double scale)
{
    return e ? Builder(names).build(*e, scale) : MathBox::word(QStringLiteral("?"), false, scale);
}

MathBox layoutName(const QString& name, double scale)
{
    // "der(C1.q)", the derivative of a state, is written with a dot above: q̇ with C1 below.
    if (name.startsWith(QLatin1String("der(")) && name.endsWith(QLatin1Char(')'))) {
        MathBox box = layoutName(name.mid(4, name.size() - 5), scale);
        MathBox& base = box.kind == MathBox::Kind::Subscript ? box.children[0] : box;
        base.text += QChar(0x0307); // combining dot above
        return box;
    }
    // "pzt.C_p.e": the quantity e of the element pzt.C_p; "k_lb": k with lb below.
    const qsizetype dot = name.lastIndexOf(QLatin1Char('.'));
    const QString owner = dot >= 0 ? name.left(dot) : QString();
    const QString last = name.mid(dot + 1);
    const qsizetype underscore = last.indexOf(QLatin1Char('_'));
    const bool hasIndex = underscore > 0 && underscore + 1 < last.size();
    const QString base = hasIndex ? last.left(underscore) : last;
    QStringList below;
    if (hasIndex)
        below << last.mid(underscore + 1);
    if (!owner.isEmpty())
        below << owner;
    const QString letter = greek(base);
    MathBox baseBox
        = MathBox::word(letter.isEmpty() ? base : letter, base.size() == 1 || !letter.isEmpty(), scale);
    if (below.isEmpty())
        return baseBox;
    MathBox box;
    box.kind = MathBox::Kind::Subscript;
    box.scale = scale;
    box.children = { std::move(baseBox),
        MathBox::word(
            below.join(QStringLiteral(", ")), false, std::max(kSmallestScale, scale * kScriptScale)) };
    return box;
}

MathBox layoutDerivative(const QString& stateName)
{
    MathBox box;
    box.kind = MathBox::Kind::Fraction;
    box.children
        = { MathBox::row({ MathBox::word(QStringLiteral("d"), false, 1.0), layoutName(stateName) }, 1.0),
              MathBox::row({ MathBox::word(QStringLiteral("d"), false, 1.0),
                               MathBox::word(QStringLiteral("t"), true, 1.0) },
                  1.0) };
    return box;
}

MathBox layoutEquation(MathBox left, MathBox right)
{
    return MathBox::row(
        { std::move(left), MathBox::word(QStringLiteral(" = "), false, 1.0), std::move(right) }, 1.0);
}

void measure(MathBox& box, const QFont& font)
{
    const QFontMetricsF metrics(scaled(font, box.scale));
    const double gap = std::max(1.0, metrics.height() * 0.08);
    switch (box.kind) {
    case MathBox::Kind::Text: {
        QFont f = scaled(font, box.scale);
        f.setItalic(box.italic);
        const QFontMetricsF m(f);
        box.width = m.horizontalAdvance(box.text) + (box.italic ? m.averageCharWidth() * 0.1 : 0.0);
        box.ascent = m.ascent();
        box.descent = m.descent();
        return;
    }
    case MathBox::Kind::Row:
        box.width = 0;
        box.ascent = metrics.ascent();
        box.descent = metrics.descent();
        for (MathBox& c : box.children) {
            measure(c, font);
            box.width += c.width;
            box.ascent = std::max(box.ascent, c.ascent);
            box.descent = std::max(box.descent, c.descent);
        }
        return;
    case MathBox::Kind::Fraction: {
        MathBox& top = box.children[0];
        MathBox& bottom = box.children[1];
        measure(top, font);
        measure(bottom, font);
        const double a = axis(font, box.scale);
        box.width = std::max(top.width, bottom.width) + 2 * gap;
        box.ascent = a + gap + top.descent + top.ascent;
        box.descent = std::max(0.0, gap + bottom.ascent + bottom.descent - a);
        return;
    }
    case MathBox::Kind::Superscript:
    case MathBox::Kind::Subscript: {
        MathBox& base = box.children[0];
        MathBox& script = box.children[1];
        measure(base, font);
        measure(script, font);
        box.width = base.width + script.width + gap * 0.5;
        if (box.kind == MathBox::Kind::Superscript) {
            const double raise = std::max(base.ascent - script.ascent * 0.6, metrics.xHeight() * 0.6);
            box.ascent = std::max(base.ascent, raise + script.ascent);
            box.descent = std::max(base.descent, script.descent - raise);
        } else {
            const double lower = std::max(base.descent, script.ascent * 0.45);
            box.ascent = std::max(base.ascent, script.ascent - lower);
            box.descent = std::max(base.descent, lower + script.descent);
        }
        return;
    }
    case MathBox::Kind::Brackets:
    case MathBox::Kind::Bars: {
        MathBox& inner = box.children[0];
        measure(inner, font);
        const double side = box.kind == MathBox::Kind::Brackets ? metrics.averageCharWidth() * 0.6 : gap * 2;
        box.width = inner.width + 2 * side + gap;
        box.ascent = std::max(inner.ascent, metrics.ascent()) + gap * 0.5;
        box.descent = std::max(inner.descent, metrics.descent()) + gap * 0.5;
        return;
    }
    }
}

void paint(const MathBox& box, QPainter& painter, const QPointF& origin, const QFont& font)
{
    const QFontMetricsF metrics(scaled(font, box.scale));
    const double gap = std::max(1.0, metrics.height() * 0.08);
    const QPen pen(painter.pen().color(), std::max(1.0, metrics.lineWidth()));
    switch (box.kind) {
    case MathBox::Kind::Text: {
        QFont f = scaled(font, box.scale);
        f.setItalic(box.italic);
        painter.setFont(f);
        painter.drawText(origin, box.text);
        return;
    }
    case MathBox::Kind::Row: {
        double x = origin.x();
        for (const MathBox& c : box.children) {
            paint(c, painter, QPointF(x, origin.y()), font);
            x += c.width;
        }
        return;
    }
    case MathBox::Kind::Fraction: {
        const MathBox& top = box.children[0];
        const MathBox& bottom = box.children[1];
        const double barY = origin.y() - axis(font, box.scale);
        painter.save();
        painter.setPen(pen);
        painter.drawLine(
            QPointF(origin.x() + gap * 0.5, barY), QPointF(origin.x() + box.width - gap * 0.5, barY));
        painter.restore();
        paint(
            top, painter, QPointF(origin.x() + (box.width - top.width) / 2, barY - gap - top.descent), font);
        paint(bottom, painter,
            QPointF(origin.x() + (box.width - bottom.width) / 2, barY + gap + bottom.ascent), font);
        return;
    }
    case MathBox::Kind::Superscript:
    case MathBox::Kind::Subscript: {
        const MathBox& base = box.children[0];
        const MathBox& script = box.children[1];
        paint(base, painter, origin, font);
        const double shift = box.kind == MathBox::Kind::Superscript
            ? -std::max(base.ascent - script.ascent * 0.6, metrics.xHeight() * 0.6)
            : std::max(base.descent, script.ascent * 0.45);
        paint(script, painter, QPointF(origin.x() + base.width + gap * 0.5, origin.y() + shift), font);
        return;
    }
    case MathBox::Kind::Brackets:
    case MathBox::Kind::Bars: {
        const MathBox& inner = box.children[0];
        const double side = box.kind == MathBox::Kind::Brackets ? metrics.averageCharWidth() * 0.6 : gap * 2;
        const double top = origin.y() - box.ascent + gap * 0.25;
        const double bottom = origin.y() + box.descent - gap * 0.25;
        painter.save();
        painter.setPen(pen);
        painter.setRenderHint(QPainter::Antialiasing);
        const double leftX = origin.x() + side * 0.8;
        const double rightX = origin.x() + box.width - side * 0.8;
        if (box.kind == MathBox::Kind::Brackets) {
            QPainterPath left(QPointF(leftX, top));
            left.quadTo(QPointF(origin.x() + side * 0.1, (top + bottom) / 2), QPointF(leftX, bottom));
            QPainterPath right(QPointF(rightX, top));
            right.quadTo(
                QPointF(origin.x() + box.width - side * 0.1, (top + bottom) / 2), QPointF(rightX, bottom));
            painter.drawPath(left);
            painter.drawPath(right);
        } else {
            painter.drawLine(QPointF(leftX, top), QPointF(leftX, bottom));
            painter.drawLine(QPointF(rightX, top), QPointF(rightX, bottom));
        }
        painter.restore();
        paint(inner, painter, QPointF(origin.x() + side + gap * 0.5, origin.y()), font);
        return;
    }
    }
}

} // namespace paynter::widgets
