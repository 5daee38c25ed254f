#include "core/model/flatten_scope.h"

#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/expression/printer.h"

#include <QSet>

namespace paynter {

namespace {

    QString scopeOf(const QString& name)
    {
        const qsizetype dot = name.lastIndexOf(QLatin1Char('.'));
        return dot < 0 ? QString() : name.left(dot);
    }

    // The same lookup as ParameterTable::resolve, over a set of names.
    QString resolve(
        const QSet<QString>& names, const QString& name, const QString& scope, const QString& self)
    {
        QString prefix = scope;
        while (!prefix.isEmpty()) {
            const QString candidate = prefix + QLatin1Char('.') + name;
            if (candidate != self && names.contains(candidate))
                return candidate;
            prefix = scopeOf(prefix);
        }
        return name != self && names.contains(name) ? name : QString();
    }

    // Returns the expression with its names qualified so that, read from the entry's own
    // scope, they mean what they meant where the override was written.
    QString requalify(const QSet<QString>& names, const QString& expression, const QString& written,
        const QString& self, Diagnostics& errors)
    {
        auto parsed = expr::parse(expression);
        if (!parsed)
            return expression; // reported when the table is built
        const QString natural = scopeOf(self);
        QHash<QString, QString> renamed;
        for (const QString& symbol : expr::symbolNames(*parsed)) {
            if (symbol == QLatin1String("pi"))
                continue;
            const QString meant = resolve(names, symbol, written, self);
            if (meant.isEmpty() || resolve(names, symbol, natural, self) == meant)
                continue;
            if (resolve(names, meant, natural, self) != meant) {
                errors.error(Subject::parameter(self),
                    QStringLiteral("the override '%1' uses '%2', meaning '%3' where it is written, but "
                                   "inside the instance "
                                   "that name is hidden by another entry; rename one of them")
                        .arg(expression, symbol, meant));
                continue;
            }
            renamed.insert(symbol, meant);
        }
        if (renamed.isEmpty())
            return expression;
        const expr::Expr rewritten = expr::substitute(*parsed, [&](const expr::Node& node) -> expr::Expr {
            if (node.op == expr::Op::Symbol && renamed.contains(node.symbol))
                return expr::symbol(renamed.value(node.symbol));
            return nullptr;
        });
        return expr::toText(rewritten);
    }

} // namespace

void rewriteOverrideScopes(Graph& graph, std::vector<params::Parameter>& parameters,
    const std::vector<std::optional<QString>>& parameterScope, const ElementScopes& elementScopes,
    Diagnostics& errors)
{
    const bool any = !elementScopes.empty()
        || std::any_of(
            parameterScope.begin(), parameterScope.end(), [](const auto& s) { return s.has_value(); });
    if (!any)
        return;
    QSet<QString> names;
    for (const auto& p : parameters)
        names.insert(p.name);
    for (const auto& [id, element] : graph.elements)
        for (const auto& spec : kindInfo(element.kind).parameters)
            names.insert(element.name + QLatin1Char('.') + spec.name);
    for (std::size_t i = 0; i < parameters.size(); ++i)
        if (parameterScope[i])
            parameters[i].expression
                = requalify(names, parameters[i].expression, *parameterScope[i], parameters[i].name, errors);
    for (const auto& [key, written] : elementScopes) {
        Element& element = graph.elements.at(key.first);
        const auto value = element.parameters.find(key.second);
        if (value != element.parameters.end())
            *value = requalify(names, *value, written, element.name + QLatin1Char('.') + key.second, errors);
    }
}

} // namespace paynter
