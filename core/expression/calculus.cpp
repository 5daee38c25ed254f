#include "core/expression/calculus.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

namespace paynter::expr {

namespace {

    bool isZero(const Expr& e)
    {
        return isNumber(e, 0.0);
    }

    // Rebuilds a node of the same kind over new arguments through the simplifying builders,
    // so that substituted numbers fold.
    Expr rebuild(const Node& node, std::vector<Expr> args)
    {
        switch (node.op) {
        case Op::Neg:
            return neg(std::move(args[0]));
        case Op::Not:
            return logicalNot(std::move(args[0]));
        case Op::If:
            return ifThenElse(std::move(args[0]), std::move(args[1]), std::move(args[2]));
        case Op::Call:
            return call(node.func, std::move(args));
        default:
            return binary(node.op, std::move(args[0]), std::move(args[1]));
        }
    }

    class Differentiator {
    public:
        Differentiator(Op leafOp, int leafIndex)
            : m_leafOp(leafOp)
            , m_leafIndex(leafIndex)
        {
        }

        Expr derivative(const Expr& e)
        {
            // Shared subtrees (frequent in generated equations) are differentiated once.
            if (const auto found = m_memo.find(e.get()); found != m_memo.end())
                return found->second;
            Expr result = compute(e);
            m_memo.emplace(e.get(), result);
            return result;
        }

    private:
        Expr compute(const Expr& e)
        {
            const Node& n = *e;
            switch (n.op) {
            case Op::Number:
            case Op::Symbol:
                return number(0.0);
            case Op::Variable:
            case Op::Parameter:
                return number(n.op == m_leafOp && n.index == m_leafIndex ? 1.0 : 0.0);
            case Op::Neg:
                return neg(derivative(n.args[0]));
            case Op::Add:
                return add(derivative(n.args[0]), derivative(n.args[1]));
            case Op::Sub:
                return sub(derivative(n.args[0]), derivative(n.args[1]));
            case Op::Mul: {
                const Expr& a = n.args[0];
                const Expr& b = n.args[1];
                return add(mul(derivative(a), b), mul(a, derivative(b)));
            }
            case Op::Div: {
                const Expr& a = n.args[0];
                const Expr& b = n.args[1];
                // a'/b - a*b'/b^2 keeps the common case b' = 0 as plain a'/b.
                return sub(div(derivative(a), b), div(mul(a, derivative(b)), pow(b, number(2.0))));
            }
            case Op::Pow:
                return power(n.args[0], n.args[1]);
            case Op::Less:
            case Op::LessEqual:
            case Op::Greater:
            case Op::GreaterEqual:
            case Op::Equal:
            case Op::NotEqual:
            case Op::And:
            case Op::Or:
            case Op::Not:
                return number(0.0);
            case Op::If:
                return ifThenElse(n.args[0], derivative(n.args[1]), derivative(n.args[2]));
            case Op::Call:
                return function(n);
            }
            return number(0.0);
        }

        Expr power(const Expr& base, const Expr& exponent)
        {
            const Expr dBase = derivative(base);
            const Expr dExponent = derivative(exponent);
            if (isZero(dExponent)) // b * a^(b-1) * a'
                return mul(mul(exponent, pow(base, sub(exponent, number(1.0)))), dBase);
            const Expr logBase = call(Func::Log, { base });
            if (isZero(dBase)) // a^b * ln(a) * b'
                return mul(mul(pow(base, exponent), logBase), dExponent);
            // a^b * (b' ln a + b a'/a)
            return mul(pow(base, exponent), add(mul(dExponent, logBase), div(mul(exponent, dBase), base)));
        }

        Expr function(const Node& n)
        {
            const Expr& a = n.args[0];
            const Expr da = derivative(a);
            const auto chain = [&](Expr outer) { return mul(std::move(outer), da); };
            const auto one = [] { return number(1.0); };
            const auto square = [](const Expr& x) { return pow(x, number(2.0)); };
            switch (n.func) {
            case Func::Sin:
                return chain(call(Func::Cos, { a }));
            case Func::Cos:
                return chain(neg(call(Func::Sin, { a })));
            case Func::Tan:
                return div(da, square(call(Func::Cos, { a })));
            case Func::Asin:
                return div(da, call(Func::Sqrt, { sub(one(), square(a)) }));
            case Func::Acos:
                return neg(div(da, call(Func::Sqrt, { sub(one(), square(a)) })));
            case Func::Atan:
                return div(da, add(one(), square(a)));
            case Func::Atan2: {
                // d atan2(y, x) = (x y' - y x') / (x^2 + y^2)
                const Expr& y = a;
                const Expr& x = n.args[1];
                const Expr dx = derivative(x);
                return div(sub(mul(x, da), mul(y, dx)), add(square(x), square(y)));
            }
            case Func::Sinh:
                return chain(call(Func::Cosh, { a }));
            case Func::Cosh:
                return chain(call(Func::Sinh, { a }));
            case Func::Tanh:
                return div(da, square(call(Func::Cosh, { a })));
            case Func::Exp:
                return chain(call(Func::Exp, { a }));
            case Func::Log:
                return div(da, a);
            case Func::Log10:
                return div(da, mul(a, number(std::numbers::ln10)));
            case Func::Sqrt:
                return div(da, mul(number(2.0), call(Func::Sqrt, { a })));
            case Func::Abs:
                return chain(call(Func::Sign, { a }));
            case Func::Sign:
            case Func::Floor:
            case Func::Ceil:
                return number(0.0);
            case Func::Pow:
                return power(a, n.args[1]);
            case Func::Min:
                return ifThenElse(binary(Op::Less, a, n.args[1]), da, derivative(n.args[1]));
            case Func::Max:
                return ifThenElse(binary(Op::Greater, a, n.args[1]), da, derivative(n.args[1]));
            }
            return number(0.0);
        }

        Op m_leafOp;
        int m_leafIndex;
        std::unordered_map<const Node*, Expr> m_memo;
    };

    class Substituter {
    public:
        explicit Substituter(const std::function<Expr(const Node&)>& fn)
            : m_fn(fn)
        {
        }

        Expr apply(const Expr& e)
        {
            // A node held by one pointer (every node of a freshly parsed expression) has one
            // parent, so it is reached once and needs no memo: the memo's hashing was most of
            // the cost of resolving a parameter table's names.
            if (e.use_count() == 1)
                return compute(e);
            if (const auto found = m_memo.find(e.get()); found != m_memo.end())
                return found->second;
            Expr result = compute(e);
            m_memo.emplace(e.get(), result);
            return result;
        }

    private:
        Expr compute(const Expr& e)
        {
            if (e->args.empty()) {
                Expr replacement = m_fn(*e);
                return replacement ? replacement : e;
            }
            std::vector<Expr> args;
            args.reserve(e->args.size());
            bool changed = false;
            for (const auto& arg : e->args) {
                args.push_back(apply(arg));
                changed = changed || args.back() != arg;
            }
            // Unchanged subtrees are shared, not copied.
            return changed ? rebuild(*e, std::move(args)) : e;
        }

        const std::function<Expr(const Node&)>& m_fn;
        std::unordered_map<const Node*, Expr> m_memo;
    };

    // Visits every distinct node once, without recursion.
    template <typename Visit> void forEachNode(const Expr& e, Visit visit)
    {
        // Most parameter expressions are a single number: no work lists for them.
        if (e && e->args.empty()) {
            visit(*e);
            return;
        }
        // Each entry: the node and whether it may be shared (held by more than one pointer);
        // a node held by one pointer has one parent and is reached once, without the set.
        std::vector<std::pair<const Node*, bool>> pending { { e.get(), false } };
        std::unordered_set<const Node*> visited;
        while (!pending.empty()) {
            const auto [node, shared] = pending.back();
            pending.pop_back();
            if (!node || (shared && !visited.insert(node).second))
                continue;
            visit(*node);
            for (const auto& arg : node->args)
                pending.emplace_back(arg.get(), arg.use_count() != 1);
        }
    }

    class Evaluator {
    public:
        explicit Evaluator(const LeafValues& values)
            : m_values(values)
        {
        }

        std::optional<double> evaluate(const Node& n) const
        {
            switch (n.op) {
            case Op::Number:
                return n.number;
            case Op::Symbol:
                return std::nullopt;
            case Op::Variable:
                if (!m_values.variable)
                    return std::nullopt;
                return m_values.variable(n.index);
            case Op::Parameter:
                if (!m_values.parameter)
                    return std::nullopt;
                return m_values.parameter(n.index);
            case Op::If: {
                // Only the taken branch is evaluated, so if(x > 0, 1/x, 0) is harmless at 0.
                const auto condition = evaluate(*n.args[0]);
                if (!condition)
                    return std::nullopt;
                return evaluate(*n.args[*condition != 0.0 ? 1 : 2]);
            }
            case Op::And:
            case Op::Or: {
                const auto left = evaluate(*n.args[0]);
                if (!left)
                    return std::nullopt;
                if ((n.op == Op::And) == (*left == 0.0)) // false && ..., true || ...
                    return n.op == Op::And ? 0.0 : 1.0;
                const auto right = evaluate(*n.args[1]);
                if (!right)
                    return std::nullopt;
                return applyOperator(n.op, *left, *right);
            }
            case Op::Call: {
                const auto first = evaluate(*n.args[0]);
                if (!first)
                    return std::nullopt;
                double second = 0.0;
                if (n.args.size() > 1) {
                    const auto value = evaluate(*n.args[1]);
                    if (!value)
                        return std::nullopt;
                    second = *value;
                }
                return applyFunction(n.func, *first, second);
            }
            default:
                break;
            }
            const auto first = evaluate(*n.args[0]);
            if (!first)
                return std::nullopt;
            if (n.args.size() == 1)
                return applyOperator(n.op, *first);
            const auto second = evaluate(*n.args[1]);
            if (!second)
                return std::nullopt;
            return applyOperator(n.op, *first, *second);
        }

    private:
        const LeafValues& m_values;
    };

} // namespace

namespace {

    constexpr int kShallowDepthBudget = 256;
    constexpr int kShallowDepthLevels = 64;

    // The depth of the tree under `node` at `level`, or -1 once `budget` visits are spent
    // or the levels run out (a shared subtree counts at each visit, so the budget bounds
    // the work).
    int shallowTreeDepth(const Node& node, int level, int& budget)
    {
        if (--budget < 0 || level > kShallowDepthLevels)
            return -1;
        int deepest = 0;
        for (const auto& arg : node.args) {
            const int d = shallowTreeDepth(*arg, level + 1, budget);
            if (d < 0)
                return -1;
            deepest = std::max(deepest, d);
        }
        return deepest + 1;
    }

} // namespace

Expr differentiate(const Expr& e, Op leafOp, int leafIndex)
{
    return Differentiator(leafOp, leafIndex).derivative(e);
}

Expr substitute(const Expr& e, const std::function<Expr(const Node&)>& fn)
{
    return Substituter(fn).apply(e);
}

std::set<int> leafIndices(const Expr& e, Op leafOp)
{
    std::set<int> indices;
    forEachNode(e, [&](const Node& node) {
        if (node.op == leafOp && (leafOp == Op::Variable || leafOp == Op::Parameter))
            indices.insert(node.index);
    });
    return indices;
}

std::set<QString> symbolNames(const Expr& e)
{
    std::set<QString> names;
    forEachNode(e, [&](const Node& node) {
        if (node.op == Op::Symbol)
            names.insert(node.symbol);
    });
    return names;
}

std::optional<double> evaluate(const Expr& e, const LeafValues& values)
{
    if (!e)
        return std::nullopt;
    return Evaluator(values).evaluate(*e);
}

int depth(const Expr& e)
{
    if (!e)
        return 0;
    if (e->args.empty())
        return 1;
    // Small trees (parameter expressions) recursively within a budget of visits; the
    // iterative walk below for anything larger or deeper.
    int budget = kShallowDepthBudget;
    if (const int shallow = shallowTreeDepth(*e, 1, budget); shallow > 0)
        return shallow;
    // Iterative post-order with memoised depths: safe for arbitrarily deep generated trees.
    std::unordered_map<const Node*, int> depthOf;
    std::vector<std::pair<const Node*, bool>> pending { { e.get(), false } };
    while (!pending.empty()) {
        auto [node, childrenDone] = pending.back();
        pending.pop_back();
        if (depthOf.count(node))
            continue;
        if (!childrenDone) {
            pending.push_back({ node, true });
            for (const auto& arg : node->args)
                if (!depthOf.count(arg.get()))
                    pending.push_back({ arg.get(), false });
            continue;
        }
        int deepest = 0;
        for (const auto& arg : node->args)
            deepest = std::max(deepest, depthOf[arg.get()]);
        depthOf[node] = deepest + 1;
    }
    return depthOf[e.get()];
}

} // namespace paynter::expr
