#pragma once
// The expression parser on arbitrary text. An expression that parses must print to text
// that parses again to the same printed text (the printer's promise), print as LaTeX,
// and survive differentiation, substitution and evaluation without crashing.
#include "fuzz/fuzz_support.h"

#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/expression/printer.h"

#include <QHash>

namespace paynter::fuzz {

inline void fuzzExpression(const std::uint8_t* data, std::size_t size)
{
    const QString text = QString::fromUtf8(bytes(data, size));
    const auto parsed = expr::parse(text);
    if (!parsed) {
        requireExplained(parsed.errors());
        return;
    }
    const QString printed = expr::toText(parsed.value());
    const auto reparsed = expr::parse(printed);
    require(reparsed.ok(), "printed text of a parsed expression does not parse");
    require(expr::toText(reparsed.value()) == printed, "print/parse is not a fixed point");
    expr::toLatex(parsed.value());

    // Symbols become variables 0, 1, ... so the calculus has something to work on.
    QHash<QString, int> indices;
    for (const QString& name : expr::symbolNames(parsed.value()))
        indices.insert(name, static_cast<int>(indices.size()));
    const expr::Expr resolved = expr::substitute(parsed.value(), [&](const expr::Node& node) -> expr::Expr {
        if (node.op != expr::Op::Symbol)
            return nullptr;
        return expr::variable(indices.value(node.symbol));
    });
    const expr::LeafValues values { [](int i) { return 0.5 + i; }, [](int) { return 1.0; } };
    expr::evaluate(resolved, values);
    if (!indices.isEmpty() && expr::depth(resolved) < 64) {
        const expr::Expr derivative = expr::differentiate(resolved, expr::Op::Variable, 0);
        expr::evaluate(derivative, values);
        expr::toText(derivative);
    }
}

} // namespace paynter::fuzz
