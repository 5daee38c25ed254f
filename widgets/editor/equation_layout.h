#pragma once
// Equations set as a reader expects them, not as code: fractions stacked over a bar, powers
// raised, names with their element as a subscript (q with "spring" below for spring.q, k with
// "lb" for k_lb, omega as ω), products with a centred dot, brackets as tall as what they hold.
// A tree of boxes built from an expression (core/expression), measured with a font, painted
// with a QPainter; the Equations dock draws one per equation.
#include "core/expression/expr.h"
#include "core/expression/printer.h"

#include <QFont>
#include <QString>
#include <vector>

class QPainter;
class QPointF;

namespace paynter::widgets {

struct MathBox {
    enum class Kind {
        Text, // `text`, italic for a name
        Row, // children side by side on one baseline
        Fraction, // children[0] over children[1]
        Superscript, // children[0] with children[1] raised
        Subscript, // children[0] with children[1] lowered
        Brackets, // children[0] in round brackets as tall as it
        Bars, // children[0] between vertical bars (abs)
    };
    Kind kind = Kind::Text;
    QString text;
    bool italic = false;
    double scale = 1.0; // of the font's size; scripts are smaller
    std::vector<MathBox> children;
    // Set by measure(), in pixels: the extent left to right, above and below the baseline.
    double width = 0, ascent = 0, descent = 0;

    static MathBox word(QString text, bool italic, double scale);
    static MathBox row(std::vector<MathBox> children, double scale);
};

// The boxes of `e`, leaves named by `names` (as the listing names them).
MathBox layoutExpression(const expr::Expr& e, const expr::LeafNames& names, double scale = 1.0);
// A model name as a reader writes it: "spring.q" -> q with subscript spring; "der(spring.q)"
// -> q with a dot above.
MathBox layoutName(const QString& name, double scale = 1.0);
// "d/dt x" as a stacked fraction.
MathBox layoutDerivative(const QString& stateName);
// `left = right` on one baseline.
MathBox layoutEquation(MathBox left, MathBox right);

// Sets the extents of `box` and of everything in it for `font` at scale 1.
void measure(MathBox& box, const QFont& font);
// Paints a measured box with its baseline starting at `origin`.
void paint(const MathBox& box, QPainter& painter, const QPointF& origin, const QFont& font);

} // namespace paynter::widgets
