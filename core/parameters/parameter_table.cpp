#include "core/parameters/parameter_table.h"

#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/expression/printer.h"
#include "core/units/unit.h"

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

namespace paynter::params {

namespace {

    constexpr QLatin1String kPi("pi");

    Subject locationOf(const QString& name)
    {
        return Subject::parameter(name);
    }

    // The scope of "a.b.x" is "a.b"; of a global "x" it is "".
    QString scopeOf(const QString& name)
    {
        const qsizetype lastDot = name.lastIndexOf(QLatin1Char('.'));
        return lastDot < 0 ? QString() : name.left(lastDot);
    }

    // The names tried for 'name' from 'scope', innermost first, for the error message.
    QStringList candidatesFor(const QString& name, const QString& scope)
    {
        QStringList candidates;
        QString prefix = scope;
        while (!prefix.isEmpty()) {
            candidates << QStringLiteral("'%1.%2'").arg(prefix, name);
            const qsizetype lastDot = prefix.lastIndexOf(QLatin1Char('.'));
            prefix.truncate(lastDot < 0 ? 0 : lastDot);
        }
        candidates << QStringLiteral("'%1'").arg(name);
        return candidates;
    }

    // Parses an entry's expression and replaces its symbols by Parameter leaves (or pi).
    // Errors are added under the entry's location; returns nullptr if there were any.
    expr::Expr parseAndResolve(
        const ParameterTable& table, const QString& entryName, const QString& text, Diagnostics& errors)
    {
        const Subject location = locationOf(entryName);
        Result<expr::Expr> parsed = expr::parse(text);
        if (!parsed) {
            for (const Diagnostic& error : parsed.errors())
                errors.error(location, error.message);
            return nullptr;
        }
        // A plain number (most entries) has no names to resolve: substitution would return
        // the same node.
        if ((*parsed)->op == expr::Op::Number)
            return *parsed;
        const QString scope = scopeOf(entryName);
        // (name, entry) of each distinct symbol, sorted by name: a handful per expression.
        std::vector<std::pair<QString, int>> indexOfSymbol;
        bool unknown = false;
        for (const QString& name : expr::symbolNames(*parsed)) {
            if (name == kPi)
                continue;
            const int index = table.resolve(name, scope, table.indexOf(entryName));
            if (index < 0) {
                unknown = true;
                QString message = QStringLiteral("unknown name '%1'").arg(name);
                if (!scope.isEmpty())
                    message += QStringLiteral(" (looked for %1)")
                                   .arg(candidatesFor(name, scope).join(QStringLiteral(", ")));
                errors.error(location, message);
                continue;
            }
            indexOfSymbol.emplace_back(name, index);
        }
        if (unknown)
            return nullptr;
        const auto entryOf = [&](const QString& symbol) {
            const auto found = std::lower_bound(indexOfSymbol.begin(), indexOfSymbol.end(), symbol,
                [](const std::pair<QString, int>& known, const QString& name) { return known.first < name; });
            return found != indexOfSymbol.end() && found->first == symbol ? found->second : 0;
        };
        return expr::substitute(*parsed, [&](const expr::Node& node) -> expr::Expr {
            if (node.op != expr::Op::Symbol)
                return nullptr;
            if (node.symbol == kPi)
                return expr::number(std::numbers::pi);
            return expr::parameter(entryOf(node.symbol));
        });
    }

    std::vector<int> dependenciesOf(const expr::Expr& resolved)
    {
        const std::set<int> indices = expr::leafIndices(resolved, expr::Op::Parameter);
        return { indices.begin(), indices.end() };
    }

    QString nonFiniteMessage(const QString& expression)
    {
        return QStringLiteral("division by zero or non-finite value in '%1'").arg(expression);
    }

} // namespace

int ParameterTable::resolve(const QString& name, const QString& scope, int exclude) const
{
    if (name == kPi)
        return -1;
    QString prefix = scope;
    while (!prefix.isEmpty()) {
        const auto found = m_index.constFind(prefix + QLatin1Char('.') + name);
        if (found != m_index.constEnd() && *found != exclude)
            return *found;
        const qsizetype lastDot = prefix.lastIndexOf(QLatin1Char('.'));
        prefix.truncate(lastDot < 0 ? 0 : lastDot);
    }
    const int global = m_index.value(name, -1);
    return global == exclude ? -1 : global;
}

int ParameterTable::indexOf(const QString& name) const
{
    return m_index.value(name, -1);
}

Result<ParameterTable> ParameterTable::build(std::vector<Parameter> parameters)
{
    ParameterTable table;
    const int count = static_cast<int>(parameters.size());
    Diagnostics errors;

    table.m_index.reserve(count);
    for (int i = 0; i < count; ++i) {
        const QString& name = parameters[i].name;
        if (name.isEmpty())
            errors.error(QStringLiteral("parameters[%1]").arg(i), QStringLiteral("parameter without a name"));
        else if (name == kPi)
            errors.error(locationOf(name), QStringLiteral("'pi' is reserved for the constant"));
        else if (table.m_index.contains(name))
            errors.error(locationOf(name), QStringLiteral("defined more than once"));
        else
            table.m_index.insert(name, i);
    }
    if (errors.hasErrors())
        return errors;
    table.m_parameters = std::move(parameters);

    // Parse, apply units and resolve names; every entry is checked so that all such
    // errors are reported at once.
    table.m_scales.assign(count, 1.0);
    table.m_resolved.assign(count, nullptr);
    // The flattened flagship has 296 entries in a dozen units: each text is parsed once.
    QHash<QString, double> scaleOfUnit;
    for (int i = 0; i < count; ++i) {
        const Parameter& entry = table.m_parameters[i];
        if (const auto known = scaleOfUnit.constFind(entry.unit); known != scaleOfUnit.constEnd()) {
            table.m_scales[i] = *known;
        } else if (Result<units::Unit> unit = units::parse(entry.unit)) {
            table.m_scales[i] = unit->scale;
            scaleOfUnit.insert(entry.unit, unit->scale);
        } else {
            for (const Diagnostic& error : unit.errors())
                errors.error(locationOf(entry.name), error.message);
        }
        table.m_resolved[i] = parseAndResolve(table, entry.name, entry.expression, errors);
    }
    if (errors.hasErrors())
        return errors;

    // Dependency graph and Kahn's algorithm: linear in entries plus references.
    std::vector<std::vector<int>> dependencies(count);
    table.m_dependents.assign(count, {});
    std::vector<int> unmetDependencies(count, 0);
    for (int i = 0; i < count; ++i) {
        dependencies[i] = dependenciesOf(table.m_resolved[i]);
        unmetDependencies[i] = static_cast<int>(dependencies[i].size());
        for (int dependency : dependencies[i])
            table.m_dependents[dependency].push_back(i); // ascending, since i ascends
    }
    table.m_order.reserve(count);
    for (int i = 0; i < count; ++i)
        if (unmetDependencies[i] == 0)
            table.m_order.push_back(i);
    for (std::size_t next = 0; next < table.m_order.size(); ++next)
        for (int dependent : table.m_dependents[table.m_order[next]])
            if (--unmetDependencies[dependent] == 0)
                table.m_order.push_back(dependent);

    if (static_cast<int>(table.m_order.size()) < count) {
        // Every entry left over waits on another left-over entry, so following those
        // dependencies from any of them must come back round: that loop is the cycle.
        int start = 0;
        while (unmetDependencies[start] == 0)
            ++start;
        std::vector<int> positionInWalk(count, -1);
        std::vector<int> walk;
        int current = start;
        while (positionInWalk[current] < 0) {
            positionInWalk[current] = static_cast<int>(walk.size());
            walk.push_back(current);
            for (int dependency : dependencies[current])
                if (unmetDependencies[dependency] > 0) {
                    current = dependency;
                    break;
                }
        }
        std::vector<int> cycle(walk.begin() + positionInWalk[current], walk.end());
        std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
        QStringList names;
        for (int member : cycle)
            names << table.m_parameters[member].name;
        names << table.m_parameters[cycle.front()].name;
        errors.error(
            locationOf(names.front()), QStringLiteral("cycle %1").arg(names.join(QStringLiteral(" -> "))));
        return errors;
    }

    // Evaluate in dependency order. An entry whose inputs already failed is skipped
    // silently: the first failure is the one worth reading.
    table.m_values.assign(count, std::nan(""));
    std::vector<char> failed(count, 0);
    const expr::LeafValues values { {}, [&](int index) { return table.m_values[index]; } };
    for (int i : table.m_order) {
        if (std::any_of(
                dependencies[i].begin(), dependencies[i].end(), [&](int d) { return failed[d] != 0; })) {
            failed[i] = 1;
            continue;
        }
        const std::optional<double> value = expr::evaluate(table.m_resolved[i], values);
        const double si = value ? *value * table.m_scales[i] : std::nan("");
        if (!std::isfinite(si)) {
            failed[i] = 1;
            errors.error(
                locationOf(table.m_parameters[i].name), nonFiniteMessage(table.m_parameters[i].expression));
            continue;
        }
        table.m_values[i] = si;
    }
    if (errors.hasErrors())
        return errors;
    return table;
}

Diagnostics ParameterTable::setExpression(int index, const QString& expression)
{
    Diagnostics errors;
    if (index < 0 || index >= size()) {
        errors.error(QStringLiteral("parameters"), QStringLiteral("no parameter with index %1").arg(index));
        return errors;
    }
    const QString& name = m_parameters[index].name;
    const expr::Expr resolved = parseAndResolve(*this, name, expression, errors);
    if (!resolved)
        return errors;
    const std::vector<int> newDependencies = dependenciesOf(resolved);

    // Everything downstream of the entry, breadth first; 'usedBy' remembers through which
    // entry each one was reached, which is the path a new cycle would take.
    std::unordered_map<int, int> usedBy;
    std::vector<int> affected { index };
    for (std::size_t next = 0; next < affected.size(); ++next)
        for (int dependent : m_dependents[affected[next]])
            if (usedBy.emplace(dependent, affected[next]).second)
                affected.push_back(dependent);

    for (int dependency : newDependencies) {
        if (dependency != index && !usedBy.count(dependency))
            continue;
        // index uses dependency, which (through usedBy) uses ... uses index.
        QStringList names { name };
        for (int member = dependency; member != index; member = usedBy.at(member))
            names << m_parameters[member].name;
        names << name;
        errors.error(locationOf(name), QStringLiteral("cycle %1").arg(names.join(QStringLiteral(" -> "))));
        return errors;
    }

    // Order the affected entries among themselves (Kahn over the edges inside the set;
    // the set is closed under dependents, so those are all of its dependents' edges).
    std::unordered_map<int, int> unmet;
    for (int member : affected)
        unmet.emplace(member, 0);
    for (int member : affected)
        for (int dependent : m_dependents[member])
            ++unmet[dependent];
    std::vector<int> localOrder { index };
    localOrder.reserve(affected.size());
    for (std::size_t next = 0; next < localOrder.size(); ++next)
        for (int dependent : m_dependents[localOrder[next]])
            if (--unmet[dependent] == 0)
                localOrder.push_back(dependent);

    // Evaluate into a side table so that an error leaves the table untouched.
    std::unordered_map<int, double> pending;
    const expr::LeafValues values { {}, [&](int j) {
                                       const auto found = pending.find(j);
                                       return found != pending.end() ? found->second : m_values[j];
                                   } };
    for (int member : localOrder) {
        const expr::Expr& formula = member == index ? resolved : m_resolved[member];
        const std::optional<double> value = expr::evaluate(formula, values);
        const double si = value ? *value * m_scales[member] : std::nan("");
        if (!std::isfinite(si)) {
            const QString& text = member == index ? expression : m_parameters[member].expression;
            errors.error(locationOf(m_parameters[member].name), nonFiniteMessage(text));
            return errors;
        }
        pending[member] = si;
    }

    // Commit.
    const std::vector<int> oldDependencies = dependenciesOf(m_resolved[index]);
    for (int old : oldDependencies)
        if (!std::binary_search(newDependencies.begin(), newDependencies.end(), old)) {
            auto& list = m_dependents[old];
            list.erase(std::remove(list.begin(), list.end(), index), list.end());
        }
    for (int added : newDependencies)
        if (!std::binary_search(oldDependencies.begin(), oldDependencies.end(), added)) {
            auto& list = m_dependents[added];
            list.insert(std::lower_bound(list.begin(), list.end(), index), index);
        }
    m_resolved[index] = resolved;
    m_parameters[index].expression = expression;
    for (const auto& [member, value] : pending)
        m_values[member] = value;
    // Nothing outside the affected set depends on it, so the unaffected entries in their
    // old order followed by the affected ones in their new order is a valid order.
    const std::unordered_set<int> affectedSet(affected.begin(), affected.end());
    std::erase_if(m_order, [&](int member) { return affectedSet.count(member) != 0; });
    m_order.insert(m_order.end(), localOrder.begin(), localOrder.end());
    return errors;
}

} // namespace paynter::params
