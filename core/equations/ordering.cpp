#include "core/equations/ordering.h"

#include "core/expression/calculus.h"

#include <algorithm>

namespace paynter::equations {

Diagnostics sortEquations(EquationSystem& system)
{
    Diagnostics errors;
    const int variableCount = static_cast<int>(system.variables.size());
    const int equationCount = static_cast<int>(system.equations.size());
    std::vector<int> definedBy(variableCount, -1);
    for (int i = 0; i < equationCount; ++i) {
        const int target = system.equations[i].target;
        if (definedBy[target] >= 0) {
            errors.error(Subject::element(system.equations[i].origin),
                QStringLiteral("'%1' is determined twice (by '%2' and '%3'); the causality is inconsistent")
                    .arg(system.variables[target].name, system.equations[definedBy[target]].origin,
                        system.equations[i].origin));
            continue;
        }
        definedBy[target] = i;
    }
    for (int v = 0; v < variableCount; ++v) {
        const auto kind = system.variables[v].kind;
        if (kind != VariableKind::State && kind != VariableKind::Time && definedBy[v] < 0)
            errors.error(system.variables[v].origin.isEmpty() ? Subject {}
                                                              : Subject::element(system.variables[v].origin),
                QStringLiteral("no equation determines '%1'").arg(system.variables[v].name));
    }
    if (errors.hasErrors())
        return errors;

    // Edges: equation i depends on equation j if i uses j's target.
    std::vector<std::vector<int>> uses(equationCount);
    std::vector<bool> selfLoop(equationCount, false);
    for (int i = 0; i < equationCount; ++i) {
        for (int v : expr::leafIndices(system.equations[i].rhs, expr::Op::Variable)) {
            if (v < 0 || v >= variableCount || definedBy[v] < 0)
                continue;
            if (definedBy[v] == i)
                selfLoop[i] = true;
            else
                uses[i].push_back(definedBy[v]);
        }
    }

    // Iterative Tarjan. Components come out dependencies-first, which is evaluation order.
    std::vector<int> index(equationCount, -1), low(equationCount, 0);
    std::vector<bool> onStack(equationCount, false);
    std::vector<int> stack;
    std::vector<std::pair<int, std::size_t>> call; // (node, next edge)
    int counter = 0;
    system.blocks.clear();
    for (int root = 0; root < equationCount; ++root) {
        if (index[root] >= 0)
            continue;
        call.push_back({ root, 0 });
        while (!call.empty()) {
            auto& [node, edge] = call.back();
            if (edge == 0 && index[node] < 0) {
                index[node] = low[node] = counter++;
                stack.push_back(node);
                onStack[node] = true;
            }
            if (edge < uses[node].size()) {
                const int next = uses[node][edge++];
                if (index[next] < 0)
                    call.push_back({ next, 0 });
                else if (onStack[next])
                    low[node] = std::min(low[node], index[next]);
                continue;
            }
            if (low[node] == index[node]) {
                Block block;
                int member;
                do {
                    member = stack.back();
                    stack.pop_back();
                    onStack[member] = false;
                    block.equations.push_back(member);
                } while (member != node);
                std::reverse(block.equations.begin(), block.equations.end());
                block.simultaneous
                    = block.equations.size() > 1 || selfLoop[node] || system.equations[node].implicit;
                system.blocks.push_back(std::move(block));
            }
            const int finished = node;
            call.pop_back();
            if (!call.empty())
                low[call.back().first] = std::min(low[call.back().first], low[finished]);
        }
    }
    return errors;
}

} // namespace paynter::equations
