#include "core/parameters/parameter_tangent.h"

#include "core/expression/calculus.h"

#include <cmath>
#include <unordered_map>

namespace paynter::params {

std::vector<double> tableTangent(const ParameterTable& table, int base)
{
    std::vector<double> tangent(static_cast<std::size_t>(table.size()), 0.0);
    if (base < 0 || base >= table.size())
        return tangent;
    tangent[static_cast<std::size_t>(base)] = 1.0;

    // The entries downstream of the base, ordered among themselves (Kahn over the edges
    // inside the set, which is closed under dependents).
    std::vector<int> affected { base };
    std::unordered_map<int, int> unmet { { base, 0 } };
    for (std::size_t next = 0; next < affected.size(); ++next)
        for (int dependent : table.dependents(affected[next]))
            if (unmet.emplace(dependent, 0).second)
                affected.push_back(dependent);
    for (int member : affected)
        for (int dependent : table.dependents(member))
            ++unmet[dependent];
    std::vector<int> order { base };
    for (std::size_t next = 0; next < order.size(); ++next)
        for (int dependent : table.dependents(order[next]))
            if (--unmet[dependent] == 0)
                order.push_back(dependent);

    const expr::LeafValues values { {}, [&](int index) { return table.value(index); } };
    for (std::size_t k = 1; k < order.size(); ++k) {
        const int i = order[k];
        const expr::Expr& formula = table.resolvedExpression(i);
        double sum = 0.0;
        for (int leaf : expr::leafIndices(formula, expr::Op::Parameter)) {
            const double inner = tangent[static_cast<std::size_t>(leaf)];
            if (inner == 0.0)
                continue;
            const auto partial
                = expr::evaluate(expr::differentiate(formula, expr::Op::Parameter, leaf), values);
            sum += partial.value_or(std::nan("")) * inner;
        }
        tangent[static_cast<std::size_t>(i)] = table.scale(i) * sum;
    }
    return tangent;
}

} // namespace paynter::params
