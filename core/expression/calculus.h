#pragma once
// Symbolic operations on expression trees: differentiation, substitution, leaf queries,
// and a tree-walking evaluator for set-up time (parameters); the hot path uses the tape.
#include "core/expression/expr.h"

#include <functional>
#include <optional>
#include <set>

namespace paynter::expr {

// d e / d leaf, where leaf is the Variable (or Parameter) with the given index.
// if(c,a,b) differentiates branch-wise; comparisons, sign, floor, ceil have derivative 0;
// abs(x)' = sign(x)*x'; min/max become if-expressions.
Expr differentiate(const Expr& e, Op leafOp, int leafIndex);

// Replaces leaves: fn returns a replacement or nullptr to keep the leaf.
Expr substitute(const Expr& e, const std::function<Expr(const Node&)>& fn);

// Indices of all leaves with the given op (Variable or Parameter), or names of Symbols.
std::set<int> leafIndices(const Expr& e, Op leafOp);
std::set<QString> symbolNames(const Expr& e);

// Evaluates with leaf values supplied by the callbacks. Symbols are an error (nullopt).
struct LeafValues {
    std::function<double(int)> variable;
    std::function<double(int)> parameter;
};
std::optional<double> evaluate(const Expr& e, const LeafValues& values);

// Expression depth (a leaf has depth 1).
int depth(const Expr& e);

} // namespace paynter::expr
