#pragma once
// Dimensional analysis of expression trees: the dimension of a formula from the dimensions
// of what it references.
//
// Rules: numbers are dimensionless; + - min max, the branches of if(), comparisons and
// atan2 need equal dimensions; * and / multiply and divide; x^y needs a dimensionless y,
// and when x has a dimension y must be a constant whose value is a rational p/q (q <= 12)
// that leaves whole exponents (m^2^0.5 is m, m^0.5 is an error); sqrt halves and needs
// even exponents; sin cos tan asin acos atan sinh cosh tanh exp log log10 need a
// dimensionless argument and give a dimensionless value; abs floor ceil keep the
// dimension, sign gives 1; logic (&& || !) gives 1. Angles (rad) are dimensionless.
//
// A leaf may be of unknown dimension (a parameter without a unit, a signal): it is a
// wildcard. A sum with an unknown term takes the other terms' dimension; a product with
// an unknown factor is unknown. Nothing involving an unknown is ever reported.
#include "core/expression/printer.h"
#include "core/units/unit.h"
#include "core/util/result.h"

#include <functional>
#include <optional>

namespace paynter::units {

struct InferredDimension {
    bool known = false; // false: depends on a leaf of unknown dimension
    Dimension dimension;

    static constexpr InferredDimension of(Dimension d) { return { true, d }; }
    static constexpr InferredDimension unknown() { return {}; }
    constexpr bool operator==(const InferredDimension&) const = default;
};

// Dimensions of Parameter and Variable leaves (nullopt = unknown); names print them in messages.
struct LeafDimensions {
    std::function<std::optional<Dimension>(int)> parameter;
    std::function<std::optional<Dimension>(int)> variable;
};

// The dimension of an expression, or errors saying which operation mixes which
// dimensions, e.g. "'+' adds m and s in 'l_h + t'" (location left empty; the caller names
// the parameter).
Result<InferredDimension> inferDimension(
    const expr::Expr& e, const LeafDimensions& dimensions, const expr::LeafNames& names = {});

// p/q (q in 1..12) within rounding of `value`, or nullopt. Exposed for the tests.
struct Rational {
    int numerator = 0;
    int denominator = 1;
};
std::optional<Rational> asSmallRational(double value);

// d^(p/q) if every exponent of d times p is divisible by q.
constexpr std::optional<Dimension> rationalPower(const Dimension& d, Rational r)
{
    Dimension result;
    for (std::size_t i = 0; i < d.exponents.size(); ++i) {
        const int scaled = d.exponents[i] * r.numerator;
        if (r.denominator == 0 || scaled % r.denominator != 0)
            return std::nullopt;
        result.exponents[i] = scaled / r.denominator;
    }
    return result;
}

} // namespace paynter::units
