#include "core/solve/linearity.h"

#include "core/expression/calculus.h"

#include <algorithm>
#include <optional>
#include <set>

namespace paynter::solve {

namespace {

    using equations::EquationSystem;
    using equations::Tape;
    using equations::VariableKind;
    using expr::Expr;
    using expr::Op;

    // What an expression depends on, in increasing order: parameters and numbers only; time
    // but no state; states affinely with constant coefficients (plus state-free terms);
    // anything else.
    enum class Dependence { Constant, TimeOnly, Affine, Nonlinear };

    struct Classified {
        Dependence dependence = Dependence::Constant;
        QString why {}; // Nonlinear: the first reason found
    };

    class Analysis {
    public:
        Analysis(const EquationSystem& system, Tape* tape, double start)
            : m_system(system)
            , m_class(system.variables.size())
            , m_blockOf(system.variables.size(), -1)
            , m_atRest(system.variables.size(), false)
        {
            for (std::size_t b = 0; b < m_system.blocks.size(); ++b)
                for (int e : m_system.blocks[b].equations)
                    m_blockOf[static_cast<std::size_t>(
                        m_system.equations[static_cast<std::size_t>(e)].target)]
                        = static_cast<int>(b);
            if (tape) {
                const std::vector<double> x0 = tape->initialState(system);
                m_derivativesAtStart.resize(system.states.size());
                if (tape->derivatives(start, x0.data(), m_derivativesAtStart.data()))
                    m_tape = tape;
            }
        }

        LinearStructure run()
        {
            LinearStructure out = classifyAll();
            if (out.linear || !m_tape)
                return out;
            const std::vector<int> atRest = statesAtRest();
            if (atRest.empty())
                return out;
            for (int k : atRest)
                m_atRest[static_cast<std::size_t>(m_system.states[static_cast<std::size_t>(k)].variable)]
                    = true;
            LinearStructure folded = classifyAll();
            if (!folded.linear)
                return out;
            folded.atRest = atRest;
            return folded;
        }

    private:
        LinearStructure classifyAll()
        {
            LinearStructure out;
            m_frontier.clear();
            const std::vector<bool> needed = neededVariables();
            for (std::size_t i = 0; i < m_system.variables.size(); ++i) {
                const auto kind = m_system.variables[i].kind;
                if (kind == VariableKind::State)
                    m_class[i] = { m_atRest[i] ? Dependence::Constant : Dependence::Affine };
                else if (kind == VariableKind::Time)
                    m_class[i] = { Dependence::TimeOnly };
                else
                    m_class[i] = {};
            }
            for (const auto& block : m_system.blocks) {
                const bool any = std::any_of(block.equations.begin(), block.equations.end(), [&](int e) {
                    return needed[static_cast<std::size_t>(
                        m_system.equations[static_cast<std::size_t>(e)].target)];
                });
                if (any)
                    classifyBlock(block);
            }
            for (const auto& state : m_system.states) {
                const auto& c = m_class[static_cast<std::size_t>(state.derivative)];
                if (c.dependence == Dependence::Nonlinear) {
                    out.reason = c.why;
                    return out;
                }
                // der(x) = u(t): the derivative is a state-free signal itself.
                if (c.dependence == Dependence::TimeOnly)
                    m_frontier.insert(state.derivative);
            }
            if (QString why = resolveSignals(out.signals); !why.isEmpty()) {
                out.reason = why;
                return out;
            }
            out.linear = true;
            return out;
        }

        // The states with a nonlinear derivative and every state their derivatives reach
        // (zero products folded), when these form an autonomous set (they reach no time
        // and no input) at rest at the start; otherwise none.
        std::vector<int> statesAtRest() const
        {
            std::vector<int> held;
            std::vector<bool> isHeld(m_system.variables.size(), false);
            std::vector<int> stack;
            const auto hold = [&](std::size_t k) {
                const auto& state = m_system.states[k];
                if (isHeld[static_cast<std::size_t>(state.variable)])
                    return true;
                if (m_derivativesAtStart[k] != 0.0)
                    return false;
                isHeld[static_cast<std::size_t>(state.variable)] = true;
                held.push_back(static_cast<int>(k));
                stack.push_back(state.derivative);
                return true;
            };
            std::vector<int> stateOf(m_system.variables.size(), -1);
            for (std::size_t k = 0; k < m_system.states.size(); ++k) {
                stateOf[static_cast<std::size_t>(m_system.states[k].variable)] = static_cast<int>(k);
                if (m_class[static_cast<std::size_t>(m_system.states[k].derivative)].dependence
                        == Dependence::Nonlinear
                    && !hold(k))
                    return {};
            }
            std::vector<bool> visited(m_system.variables.size(), false);
            while (!stack.empty()) {
                const int v = stack.back();
                stack.pop_back();
                if (visited[static_cast<std::size_t>(v)])
                    continue;
                visited[static_cast<std::size_t>(v)] = true;
                const auto kind = m_system.variables[static_cast<std::size_t>(v)].kind;
                if (kind == VariableKind::State) {
                    if (!hold(static_cast<std::size_t>(stateOf[static_cast<std::size_t>(v)])))
                        return {};
                    continue;
                }
                const int block = m_blockOf[static_cast<std::size_t>(v)];
                if (kind == VariableKind::Time || block < 0)
                    return {};
                for (int e : m_system.blocks[static_cast<std::size_t>(block)].equations) {
                    const auto& eq = m_system.equations[static_cast<std::size_t>(e)];
                    if (eq.table >= 0
                        && m_class[static_cast<std::size_t>(eq.target)].dependence == Dependence::TimeOnly)
                        return {};
                    foldedLeaves(eq.rhs, stack);
                }
            }
            std::sort(held.begin(), held.end());
            return held;
        }

        // The variables e depends on, leaving out the factors of products with a zero.
        void foldedLeaves(const Expr& e, std::vector<int>& leaves) const
        {
            if (e->op == Op::Variable) {
                leaves.push_back(e->index);
                return;
            }
            if (e->op == Op::Mul && (isZero(e->args[0]) || isZero(e->args[1])))
                return;
            if (e->op == Op::Div && isZero(e->args[0]))
                return;
            for (const auto& arg : e->args)
                foldedLeaves(arg, leaves);
        }

        // A constant sub-expression whose value, with the parameters, is exactly zero.
        bool isZero(const Expr& e) const
        {
            if (!m_tape || !constantExpr(e))
                return false;
            const std::optional<double> value = expr::evaluate(
                e, { [&](int v) { return m_tape->value(v); }, [&](int p) { return m_tape->parameter(p); } });
            return value && *value == 0.0;
        }

        std::vector<bool> neededVariables() const
        {
            std::vector<bool> needed(m_system.variables.size(), false);
            std::vector<int> stack;
            for (const auto& s : m_system.states)
                stack.push_back(s.derivative);
            while (!stack.empty()) {
                const int v = stack.back();
                stack.pop_back();
                if (v < 0 || needed[static_cast<std::size_t>(v)])
                    continue;
                needed[static_cast<std::size_t>(v)] = true;
                if (const auto* eq = m_system.equationFor(v))
                    for (int leaf : expr::leafIndices(eq->rhs, Op::Variable))
                        stack.push_back(leaf);
            }
            return needed;
        }

        QString describe(int target) const
        {
            const auto& v = m_system.variables[static_cast<std::size_t>(target)];
            return v.origin.isEmpty() ? QStringLiteral("'%1'").arg(v.name)
                                      : QStringLiteral("'%1' (element '%2')").arg(v.name, v.origin);
        }

        void classifyBlock(const equations::Block& block)
        {
            if (!block.simultaneous) {
                const auto& eq = m_system.equations[static_cast<std::size_t>(block.equations.front())];
                m_target = eq.target;
                Classified c = classify(eq.rhs);
                if (eq.table >= 0 && c.dependence == Dependence::Affine)
                    c = { Dependence::Nonlinear,
                        QStringLiteral("%1 looks a table up at a state-dependent value")
                            .arg(describe(eq.target)) };
                else if (eq.table >= 0)
                    c.dependence = Dependence::TimeOnly;
                m_class[static_cast<std::size_t>(eq.target)] = c;
                return;
            }
            // A loop (or an implicit equation) is linear when every equation is affine in the
            // unknowns, the states and the signals.
            for (int e : block.equations)
                m_class[static_cast<std::size_t>(m_system.equations[static_cast<std::size_t>(e)].target)]
                    = { Dependence::Affine };
            Classified worst { Dependence::Affine };
            for (int e : block.equations) {
                const auto& eq = m_system.equations[static_cast<std::size_t>(e)];
                m_target = eq.target;
                Classified c = classify(eq.rhs);
                if (eq.table >= 0)
                    c = { Dependence::Nonlinear,
                        QStringLiteral("%1 looks a table up inside an algebraic loop")
                            .arg(describe(eq.target)) };
                if (c.dependence == Dependence::Nonlinear) {
                    worst = c;
                    break;
                }
            }
            for (int e : block.equations)
                m_class[static_cast<std::size_t>(m_system.equations[static_cast<std::size_t>(e)].target)]
                    = worst;
        }

        Classified nonlinear(const QString& what) const
        {
            return { Dependence::Nonlinear, QStringLiteral("%1 %2").arg(describe(m_target), what) };
        }

        // a + b, a - b (and the branches of a switch on a constant): a state-free operand met
        // by a state-dependent one must be an affine combination of signal variables, which
        // then enter B.
        Classified combine(const Expr& a, const Classified& ca, const Expr& b, const Classified& cb)
        {
            for (const Classified* c : { &ca, &cb })
                if (c->dependence == Dependence::Nonlinear)
                    return *c;
            const Dependence top = std::max(ca.dependence, cb.dependence);
            if (top == Dependence::Affine)
                for (const auto& [operand, c] : { std::pair { &a, &ca }, std::pair { &b, &cb } })
                    if (c->dependence == Dependence::TimeOnly && !affineSignalLeaves(*operand, m_frontier))
                        return nonlinear(QStringLiteral(
                            "adds a time-varying expression written inline to a state-dependent one"));
            return { top };
        }

        Classified classify(const Expr& e)
        {
            switch (e->op) {
            case Op::Number:
            case Op::Parameter:
                return { Dependence::Constant };
            case Op::Symbol:
                return nonlinear(QStringLiteral("has an unresolved name"));
            case Op::Variable:
                return m_class[static_cast<std::size_t>(e->index)];
            case Op::Neg:
                return classify(e->args[0]);
            case Op::Add:
            case Op::Sub:
                return combine(e->args[0], classify(e->args[0]), e->args[1], classify(e->args[1]));
            case Op::Mul: {
                const Classified a = classify(e->args[0]);
                const Classified b = classify(e->args[1]);
                if ((a.dependence == Dependence::Constant && isZero(e->args[0]))
                    || (b.dependence == Dependence::Constant && isZero(e->args[1])))
                    return { Dependence::Constant };
                if (a.dependence == Dependence::Nonlinear)
                    return a;
                if (b.dependence == Dependence::Nonlinear)
                    return b;
                if (a.dependence == Dependence::Constant || b.dependence == Dependence::Constant)
                    return { std::max(a.dependence, b.dependence) };
                if (a.dependence == Dependence::TimeOnly && b.dependence == Dependence::TimeOnly)
                    return { Dependence::TimeOnly };
                if (a.dependence == Dependence::Affine && b.dependence == Dependence::Affine)
                    return nonlinear(QStringLiteral("multiplies two state-dependent quantities"));
                return nonlinear(
                    QStringLiteral("multiplies a state-dependent quantity by a time-varying one"));
            }
            case Op::Div: {
                const Classified a = classify(e->args[0]);
                const Classified b = classify(e->args[1]);
                if (a.dependence == Dependence::Constant && isZero(e->args[0]))
                    return { Dependence::Constant };
                if (a.dependence == Dependence::Nonlinear)
                    return a;
                if (b.dependence == Dependence::Nonlinear)
                    return b;
                if (b.dependence == Dependence::Constant)
                    return a;
                if (a.dependence != Dependence::Affine && b.dependence != Dependence::Affine)
                    return { Dependence::TimeOnly };
                return nonlinear(b.dependence == Dependence::Affine
                        ? QStringLiteral("divides by a state-dependent quantity")
                        : QStringLiteral("divides a state-dependent quantity by a time-varying one"));
            }
            case Op::If: {
                const Classified condition = classify(e->args[0]);
                const Classified a = classify(e->args[1]);
                const Classified b = classify(e->args[2]);
                if (condition.dependence == Dependence::Nonlinear)
                    return condition;
                if (condition.dependence == Dependence::Constant)
                    return combine(e->args[1], a, e->args[2], b);
                return stateFree(
                    { condition, a, b }, QStringLiteral("switches between state-dependent quantities"));
            }
            case Op::Call:
                return callOf(e);
            case Op::Pow:
            case Op::Less:
            case Op::LessEqual:
            case Op::Greater:
            case Op::GreaterEqual:
            case Op::Equal:
            case Op::NotEqual:
            case Op::And:
            case Op::Or:
            case Op::Not: {
                std::vector<Classified> args;
                for (const auto& arg : e->args)
                    args.push_back(classify(arg));
                return stateFree(args,
                    e->op == Op::Pow ? QStringLiteral("raises a state-dependent quantity to a power")
                                     : QStringLiteral("compares a state-dependent quantity (a switch)"));
            }
            }
            return nonlinear(QStringLiteral("has an operation the linearity check does not know"));
        }

        Classified callOf(const Expr& e)
        {
            std::vector<Classified> args;
            for (const auto& arg : e->args)
                args.push_back(classify(arg));
            return stateFree(args,
                QStringLiteral("applies %1() to a state-dependent quantity")
                    .arg(expr::functionName(e->func)));
        }

        // Operations that are linear in nothing: fine while no argument depends on a state.
        Classified stateFree(const std::vector<Classified>& args, const QString& otherwise) const
        {
            Dependence top = Dependence::Constant;
            for (const auto& c : args) {
                if (c.dependence == Dependence::Nonlinear)
                    return c;
                top = std::max(top, c.dependence);
            }
            if (top == Dependence::Affine)
                return nonlinear(otherwise);
            return { top };
        }

        // e = sum of constant multiples of state-free variables (and constants): the leaves.
        bool affineSignalLeaves(const Expr& e, std::set<int>& leaves) const
        {
            switch (e->op) {
            case Op::Number:
            case Op::Parameter:
                return true;
            case Op::Variable: {
                const Dependence d = m_class[static_cast<std::size_t>(e->index)].dependence;
                if (d == Dependence::TimeOnly)
                    leaves.insert(e->index);
                return d == Dependence::Constant || d == Dependence::TimeOnly;
            }
            case Op::Neg:
                return affineSignalLeaves(e->args[0], leaves);
            case Op::Add:
            case Op::Sub:
                return affineSignalLeaves(e->args[0], leaves) && affineSignalLeaves(e->args[1], leaves);
            case Op::Mul:
                if (constantExpr(e->args[0]))
                    return affineSignalLeaves(e->args[1], leaves);
                return constantExpr(e->args[1]) && affineSignalLeaves(e->args[0], leaves);
            case Op::Div:
                return constantExpr(e->args[1]) && affineSignalLeaves(e->args[0], leaves);
            default:
                return false;
            }
        }

        bool constantExpr(const Expr& e) const
        {
            if (e->op == Op::Variable)
                return m_class[static_cast<std::size_t>(e->index)].dependence == Dependence::Constant;
            if (e->op == Op::Symbol)
                return false;
            return std::all_of(
                e->args.begin(), e->args.end(), [&](const Expr& a) { return constantExpr(a); });
        }

        bool hasKnownShape(int v) const
        {
            return std::any_of(
                m_system.sources.begin(), m_system.sources.end(), [&](const equations::SourceSignal& s) {
                    return s.variable == v && s.shape != equations::SourceSignal::Shape::Chirp;
                });
        }

        // Pushes the signals back through constant-coefficient blocks (a gain of a step is the
        // step), so that as many as possible are sources the exact solver knows the shape of.
        QString resolveSignals(std::vector<int>& signals) const
        {
            std::set<int> done, pending(m_frontier.begin(), m_frontier.end());
            while (!pending.empty()) {
                const int v = *pending.begin();
                pending.erase(pending.begin());
                if (done.count(v))
                    continue;
                const auto kind = m_system.variables[static_cast<std::size_t>(v)].kind;
                const auto* eq = m_system.equationFor(v);
                std::set<int> leaves;
                if (kind != VariableKind::Time && !hasKnownShape(v) && eq && !eq->implicit && eq->table < 0
                    && m_blockOf[static_cast<std::size_t>(v)] >= 0
                    && !m_system.blocks[static_cast<std::size_t>(m_blockOf[static_cast<std::size_t>(v)])]
                            .simultaneous
                    && affineSignalLeaves(eq->rhs, leaves)) {
                    pending.insert(leaves.begin(), leaves.end());
                    continue;
                }
                if (kind != VariableKind::Time && m_blockOf[static_cast<std::size_t>(v)] >= 0
                    && m_system.blocks[static_cast<std::size_t>(m_blockOf[static_cast<std::size_t>(v)])]
                           .simultaneous)
                    return QStringLiteral("the time-varying signal %1 is part of an algebraic loop")
                        .arg(describe(v));
                done.insert(v);
            }
            signals.assign(done.begin(), done.end());
            return {};
        }

        const EquationSystem& m_system;
        Tape* m_tape = nullptr; // set when the model could be evaluated at the start
        std::vector<double> m_derivativesAtStart;
        std::vector<Classified> m_class;
        std::vector<int> m_blockOf;
        std::vector<bool> m_atRest; // per variable: a state held at its initial value
        std::set<int> m_frontier; // state-free variables met by state-dependent ones
        int m_target = -1; // the equation being classified, for messages
    };

} // namespace

LinearStructure analyseLinearity(const EquationSystem& system)
{
    return Analysis(system, nullptr, 0.0).run();
}

LinearStructure analyseLinearity(const EquationSystem& system, equations::Tape& tape, double start)
{
    return Analysis(system, &tape, start).run();
}

} // namespace paynter::solve
