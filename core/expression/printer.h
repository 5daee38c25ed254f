#pragma once
// Expression trees back to text, with the fewest parentheses that keep the meaning:
// plain text (re-parsable by parse()) and LaTeX for the equation listing.
#include "core/expression/expr.h"

#include <functional>

namespace paynter::expr {

// Names for Variable and Parameter leaves (Symbol leaves print their own name).
struct LeafNames {
    std::function<QString(int)> variable;
    std::function<QString(int)> parameter;
};

QString toText(const Expr& e, const LeafNames& names = {});
QString toLatex(const Expr& e, const LeafNames& names = {});
// A name as toLatex prints it: "k_lh" -> "k_{lh}", "omega_0" -> "\omega_{0}", "C1.q" -> "\mathrm{C1.q}".
QString latexName(const QString& name);

} // namespace paynter::expr
