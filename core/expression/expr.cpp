#include "core/expression/expr.h"

#include <array>
#include <cassert>
#include <cmath>
#include <optional>
#include <unordered_set>

namespace paynter::expr {

namespace {

    struct FunctionInfo {
        Func func;
        const char* name;
        int arity;
    };

    // One table serves name lookup, printing and arity checks.
    constexpr std::array<FunctionInfo, 21> kFunctions { {
        { Func::Sin, "sin", 1 },
        { Func::Cos, "cos", 1 },
        { Func::Tan, "tan", 1 },
        { Func::Asin, "asin", 1 },
        { Func::Acos, "acos", 1 },
        { Func::Atan, "atan", 1 },
        { Func::Atan2, "atan2", 2 },
        { Func::Sinh, "sinh", 1 },
        { Func::Cosh, "cosh", 1 },
        { Func::Tanh, "tanh", 1 },
        { Func::Exp, "exp", 1 },
        { Func::Log, "log", 1 },
        { Func::Log10, "log10", 1 },
        { Func::Sqrt, "sqrt", 1 },
        { Func::Abs, "abs", 1 },
        { Func::Sign, "sign", 1 },
        { Func::Pow, "pow", 2 },
        { Func::Min, "min", 2 },
        { Func::Max, "max", 2 },
        { Func::Floor, "floor", 1 },
        { Func::Ceil, "ceil", 1 },
    } };

    const FunctionInfo& infoOf(Func func)
    {
        for (const auto& info : kFunctions)
            if (info.func == func)
                return info;
        assert(false && "function missing from kFunctions");
        return kFunctions[0];
    }

    Expr makeNode(Op op, std::vector<Expr> args)
    {
        auto node = std::make_shared<Node>();
        node->op = op;
        node->args = std::move(args);
        return node;
    }

    bool asNumber(const Expr& e, double& value)
    {
        if (e && e->op == Op::Number) {
            value = e->number;
            return true;
        }
        return false;
    }

    bool isNegativeNumber(const Expr& e)
    {
        return e && e->op == Op::Number && e->number < 0.0;
    }

    // Folding must not hide a division by zero or a domain error: those stay as trees so
    // the caller's evaluation reports them (the parameter table names the expression).
    std::optional<Expr> foldIfFinite(double value)
    {
        if (std::isfinite(value))
            return number(value);
        return std::nullopt;
    }

    bool truthy(double v)
    {
        return v != 0.0;
    }
    double boolean(bool b)
    {
        return b ? 1.0 : 0.0;
    }

} // namespace

double applyFunction(Func func, double first, double second)
{
    switch (func) {
    case Func::Sin:
        return std::sin(first);
    case Func::Cos:
        return std::cos(first);
    case Func::Tan:
        return std::tan(first);
    case Func::Asin:
        return std::asin(first);
    case Func::Acos:
        return std::acos(first);
    case Func::Atan:
        return std::atan(first);
    case Func::Atan2:
        return std::atan2(first, second);
    case Func::Sinh:
        return std::sinh(first);
    case Func::Cosh:
        return std::cosh(first);
    case Func::Tanh:
        return std::tanh(first);
    case Func::Exp:
        return std::exp(first);
    case Func::Log:
        return std::log(first);
    case Func::Log10:
        return std::log10(first);
    case Func::Sqrt:
        return std::sqrt(first);
    case Func::Abs:
        return std::abs(first);
    case Func::Sign:
        return first > 0.0 ? 1.0 : (first < 0.0 ? -1.0 : (first == 0.0 ? 0.0 : first));
    case Func::Pow:
        return std::pow(first, second);
    case Func::Min:
        return std::fmin(first, second);
    case Func::Max:
        return std::fmax(first, second);
    case Func::Floor:
        return std::floor(first);
    case Func::Ceil:
        return std::ceil(first);
    }
    return std::nan("");
}

double applyOperator(Op op, double first, double second)
{
    switch (op) {
    case Op::Neg:
        return -first;
    case Op::Add:
        return first + second;
    case Op::Sub:
        return first - second;
    case Op::Mul:
        return first * second;
    case Op::Div:
        return first / second;
    case Op::Pow:
        return std::pow(first, second);
    case Op::Less:
        return boolean(first < second);
    case Op::LessEqual:
        return boolean(first <= second);
    case Op::Greater:
        return boolean(first > second);
    case Op::GreaterEqual:
        return boolean(first >= second);
    case Op::Equal:
        return boolean(first == second);
    case Op::NotEqual:
        return boolean(first != second);
    case Op::And:
        return boolean(truthy(first) && truthy(second));
    case Op::Or:
        return boolean(truthy(first) || truthy(second));
    case Op::Not:
        return boolean(!truthy(first));
    case Op::Number:
    case Op::Symbol:
    case Op::Variable:
    case Op::Parameter:
    case Op::If:
    case Op::Call:
        break;
    }
    assert(false && "applyOperator called with a non-operator");
    return std::nan("");
}

Expr number(double value)
{
    auto node = std::make_shared<Node>();
    node->op = Op::Number;
    node->number = value;
    return node;
}

Expr symbol(const QString& name)
{
    auto node = std::make_shared<Node>();
    node->op = Op::Symbol;
    node->symbol = name;
    return node;
}

Expr variable(int index)
{
    auto node = std::make_shared<Node>();
    node->op = Op::Variable;
    node->index = index;
    return node;
}

Expr parameter(int index)
{
    auto node = std::make_shared<Node>();
    node->op = Op::Parameter;
    node->index = index;
    return node;
}

Expr neg(Expr a)
{
    double v = 0.0;
    if (asNumber(a, v))
        return number(-v);
    if (a->op == Op::Neg)
        return a->args[0];
    // -(x - y) reads better as y - x and is the same value.
    if (a->op == Op::Sub)
        return sub(a->args[1], a->args[0]);
    return makeNode(Op::Neg, { std::move(a) });
}

Expr add(Expr a, Expr b)
{
    double va = 0.0, vb = 0.0;
    const bool na = asNumber(a, va), nb = asNumber(b, vb);
    if (na && nb)
        if (auto folded = foldIfFinite(va + vb))
            return *folded;
    if (na && va == 0.0)
        return b;
    if (nb && vb == 0.0)
        return a;
    // x + (-y) and x + (-2) are written as subtractions.
    if (b->op == Op::Neg)
        return sub(std::move(a), b->args[0]);
    if (isNegativeNumber(b))
        return sub(std::move(a), number(-vb));
    return makeNode(Op::Add, { std::move(a), std::move(b) });
}

Expr sub(Expr a, Expr b)
{
    double va = 0.0, vb = 0.0;
    const bool na = asNumber(a, va), nb = asNumber(b, vb);
    if (na && nb)
        if (auto folded = foldIfFinite(va - vb))
            return *folded;
    if (nb && vb == 0.0)
        return a;
    if (na && va == 0.0)
        return neg(std::move(b));
    if (b->op == Op::Neg)
        return add(std::move(a), b->args[0]);
    if (isNegativeNumber(b))
        return add(std::move(a), number(-vb));
    return makeNode(Op::Sub, { std::move(a), std::move(b) });
}

Expr mul(Expr a, Expr b)
{
    double va = 0.0, vb = 0.0;
    const bool na = asNumber(a, va), nb = asNumber(b, vb);
    if (na && nb)
        if (auto folded = foldIfFinite(va * vb))
            return *folded;
    // x*0 -> 0 deliberately ignores inf*0: symbolic zeros (derivatives) must vanish.
    if ((na && va == 0.0) || (nb && vb == 0.0))
        return number(0.0);
    if (na && va == 1.0)
        return b;
    if (nb && vb == 1.0)
        return a;
    if (na && va == -1.0)
        return neg(std::move(b));
    if (nb && vb == -1.0)
        return neg(std::move(a));
    if (a->op == Op::Neg && b->op == Op::Neg)
        return mul(a->args[0], b->args[0]);
    return makeNode(Op::Mul, { std::move(a), std::move(b) });
}

Expr div(Expr a, Expr b)
{
    double va = 0.0, vb = 0.0;
    const bool na = asNumber(a, va), nb = asNumber(b, vb);
    if (na && nb) {
        if (auto folded = foldIfFinite(va / vb))
            return *folded;
        return makeNode(Op::Div, { std::move(a), std::move(b) }); // keep 1/0 visible
    }
    if (nb && vb == 1.0)
        return a;
    if (nb && vb == -1.0)
        return neg(std::move(a));
    if (na && va == 0.0)
        return number(0.0);
    if (a->op == Op::Neg && b->op == Op::Neg)
        return div(a->args[0], b->args[0]);
    return makeNode(Op::Div, { std::move(a), std::move(b) });
}

Expr pow(Expr a, Expr b)
{
    double va = 0.0, vb = 0.0;
    const bool na = asNumber(a, va), nb = asNumber(b, vb);
    if (na && nb)
        if (auto folded = foldIfFinite(std::pow(va, vb)))
            return *folded;
    if (nb && vb == 0.0)
        return number(1.0);
    if (nb && vb == 1.0)
        return a;
    if (na && va == 1.0)
        return number(1.0);
    return makeNode(Op::Pow, { std::move(a), std::move(b) });
}

Expr binary(Op op, Expr a, Expr b)
{
    switch (op) {
    case Op::Add:
        return add(std::move(a), std::move(b));
    case Op::Sub:
        return sub(std::move(a), std::move(b));
    case Op::Mul:
        return mul(std::move(a), std::move(b));
    case Op::Div:
        return div(std::move(a), std::move(b));
    case Op::Pow:
        return pow(std::move(a), std::move(b));
    case Op::Less:
    case Op::LessEqual:
    case Op::Greater:
    case Op::GreaterEqual:
    case Op::Equal:
    case Op::NotEqual:
    case Op::And:
    case Op::Or: {
        double va = 0.0, vb = 0.0;
        if (asNumber(a, va) && asNumber(b, vb))
            return number(applyOperator(op, va, vb));
        return makeNode(op, { std::move(a), std::move(b) });
    }
    default:
        break;
    }
    assert(false && "binary() called with a non-binary op");
    return makeNode(op, { std::move(a), std::move(b) });
}

Expr logicalNot(Expr a)
{
    double v = 0.0;
    if (asNumber(a, v))
        return number(applyOperator(Op::Not, v));
    if (a->op == Op::Not)
        // !!x is a boolean, not x itself, so it is only removable around a comparison.
        switch (a->args[0]->op) {
        case Op::Less:
        case Op::LessEqual:
        case Op::Greater:
        case Op::GreaterEqual:
        case Op::Equal:
        case Op::NotEqual:
        case Op::And:
        case Op::Or:
        case Op::Not:
            return a->args[0];
        default:
            break;
        }
    return makeNode(Op::Not, { std::move(a) });
}

Expr ifThenElse(Expr condition, Expr thenValue, Expr elseValue)
{
    double v = 0.0;
    if (asNumber(condition, v))
        return truthy(v) ? thenValue : elseValue;
    if (thenValue == elseValue)
        return thenValue;
    double vt, ve;
    if (asNumber(thenValue, vt) && asNumber(elseValue, ve) && vt == ve)
        return thenValue;
    return makeNode(Op::If, { std::move(condition), std::move(thenValue), std::move(elseValue) });
}

Expr call(Func func, std::vector<Expr> args)
{
    assert(static_cast<int>(args.size()) == infoOf(func).arity);
    if (func == Func::Pow && args.size() == 2)
        return pow(std::move(args[0]), std::move(args[1]));
    bool allNumbers = true;
    for (const auto& arg : args)
        allNumbers = allNumbers && arg && arg->op == Op::Number;
    if (allNumbers && !args.empty()) {
        const double second = args.size() > 1 ? args[1]->number : 0.0;
        if (auto folded = foldIfFinite(applyFunction(func, args[0]->number, second)))
            return *folded;
    }
    auto node = std::make_shared<Node>();
    node->op = Op::Call;
    node->func = func;
    node->args = std::move(args);
    return node;
}

bool isNumber(const Expr& e, double value)
{
    return e && e->op == Op::Number && e->number == value;
}

bool isConstant(const Expr& e)
{
    // A leaf (most parameter expressions are one number) needs no work lists.
    if (e && e->args.empty())
        return e->op != Op::Symbol && e->op != Op::Variable && e->op != Op::Parameter;
    // Iterative so that very deep generated trees cannot exhaust the stack; the visited
    // set keeps shared subtrees (common after differentiation) from being walked twice.
    // A node held by one pointer has one parent and is reached once: only nodes that may
    // be shared go through the visited set.
    std::vector<std::pair<const Node*, bool>> pending { { e.get(), false } };
    std::unordered_set<const Node*> visited;
    while (!pending.empty()) {
        const auto [node, shared] = pending.back();
        pending.pop_back();
        if (!node || (shared && !visited.insert(node).second))
            continue;
        if (node->op == Op::Symbol || node->op == Op::Variable || node->op == Op::Parameter)
            return false;
        for (const auto& arg : node->args)
            pending.emplace_back(arg.get(), arg.use_count() != 1);
    }
    return true;
}

bool functionByName(const QString& name, Func& func, int& arity)
{
    for (const auto& info : kFunctions) {
        if (name == QLatin1String(info.name)) {
            func = info.func;
            arity = info.arity;
            return true;
        }
    }
    return false;
}

QString functionName(Func func)
{
    return QLatin1String(infoOf(func).name);
}

} // namespace paynter::expr
