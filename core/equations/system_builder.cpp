#include "core/equations/system_builder.h"

#include "core/equations/ordering.h"
#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/model/graph_index.h"
#include "core/model/validation.h"
#include "core/util/text.h"

#include <deque>
#include <map>
#include <numbers>
#include <unordered_map>

namespace paynter::equations {

namespace {

    using causality::End;
    using namespace expr;

    struct PortBond {
        BondId bond;
        End end = End::Tail;
        bool valid() const { return bond.valid(); }
        double inward() const { return end == End::Head ? 1.0 : -1.0; } // +1: power flows into the element
    };

    Expr balancedSum(std::vector<Expr> terms)
    {
        if (terms.empty())
            return number(0.0);
        while (terms.size() > 1) {
            std::vector<Expr> next;
            for (std::size_t i = 0; i + 1 < terms.size(); i += 2)
                next.push_back(add(terms[i], terms[i + 1]));
            if (terms.size() % 2 == 1)
                next.push_back(terms.back());
            terms = std::move(next);
        }
        return terms.front();
    }

    Expr scaled(double sign, Expr e)
    {
        return sign > 0 ? e : neg(std::move(e));
    }

    class Builder {
    public:
        Builder(const Project& project, const causality::Assignment& causality)
            : m_project(project)
            , m_graph(project.graph)
            , m_index(project.graph)
            , m_causality(causality)
        {
        }

        Result<EquationSystem> build(const QMap<QString, QString>& overrides)
        {
            if (!buildParameters(overrides))
                return Result<EquationSystem>(m_errors);
            m_sys.timeVariable = m_sys.addVariable(QStringLiteral("time"), VariableKind::Time, QString());
            m_sys.aliases.insert(QStringLiteral("t"), m_sys.timeVariable);
            createBondVariables();
            for (const auto& [id, element] : m_graph.elements)
                if (isSignalBlock(element.kind))
                    m_signal[id] = m_sys.addVariable(element.name,
                        isSource(element.kind) ? VariableKind::Input : VariableKind::Algebraic, element.name);
            for (const auto& [id, element] : m_graph.elements)
                buildElement(element);
            for (const auto& [id, element] : m_graph.elements)
                if (isSignalBlock(element.kind))
                    buildSignal(element);
            buildPendingDerivatives();
            if (m_errors.hasErrors())
                return Result<EquationSystem>(m_errors);
            if (auto sorted = sortEquations(m_sys); sorted.hasErrors())
                return Result<EquationSystem>(sorted);
            return std::move(m_sys);
        }

    private:
        static bool isSource(ElementKind k)
        {
            using K = ElementKind;
            return k == K::Constant || k == K::Step || k == K::Ramp || k == K::Sine || k == K::CycloidalStep
                || k == K::Chirp || k == K::Table;
        }

        // ---- parameters -------------------------------------------------------------
        bool buildParameters(const QMap<QString, QString>& overrides)
        {
            std::vector<params::Parameter> table = m_project.parameters;
            for (const auto& [id, element] : m_graph.elements) {
                const auto& specs = kindInfo(element.kind).parameters;
                for (auto it = element.parameters.begin(); it != element.parameters.end(); ++it) {
                    const bool known = std::any_of(specs.begin(), specs.end(),
                        [&](const ParameterSpec& s) { return s.name == it.key(); });
                    if (!known) {
                        QStringList names;
                        for (const auto& s : specs)
                            names << s.name;
                        m_errors.error(describeElement(element),
                            QStringLiteral("unknown parameter '%1' (a %2 takes: %3)")
                                .arg(it.key(), kindInfo(element.kind).displayName, text::listOrNone(names)));
                    }
                }
                for (const auto& spec : specs)
                    table.push_back({ element.name + QLatin1Char('.') + spec.name,
                        element.parameterExpression(spec.name), QString(), spec.description });
            }
            for (auto it = overrides.begin(); it != overrides.end(); ++it) {
                auto found = std::find_if(table.begin(), table.end(),
                    [&](const params::Parameter& p) { return p.name == it.key(); });
                if (found == table.end())
                    m_errors.error(
                        Subject::parameter(it.key()), QStringLiteral("cannot set: no such parameter"));
                else
                    found->expression = it.value();
            }
            if (m_errors.hasErrors())
                return false;
            auto built = params::ParameterTable::build(std::move(table));
            if (!built) {
                m_errors.append(built.errors());
                return false;
            }
            m_sys.parameters = std::move(built.value());
            return true;
        }

        Expr param(const Element& element, const QString& name)
        {
            const int index = m_sys.parameters.indexOf(element.name + QLatin1Char('.') + name);
            return parameter(index);
        }

        // ---- bonds ------------------------------------------------------------------
        QString bondBaseName(const Bond& bond) const
        {
            if (!bond.name.isEmpty())
                return bond.name;
            for (const PortRef* ref : { &bond.to, &bond.from }) {
                const Element* e = m_graph.element(ref->element);
                if (e && kindInfo(e->kind).ports == PortArity::OnePort)
                    return e->name;
            }
            for (const PortRef* ref : { &bond.to, &bond.from }) {
                const Element* e = m_graph.element(ref->element);
                if (e && kindInfo(e->kind).ports == PortArity::TwoPort)
                    return e->name + QLatin1Char('.') + ref->port;
            }
            return QStringLiteral("b%1").arg(bond.id.value);
        }

        void createBondVariables()
        {
            for (const auto& [id, bond] : m_graph.bonds) {
                const QString base = bondBaseName(bond);
                m_effort[id] = m_sys.addVariable(base + QStringLiteral(".e"), VariableKind::Algebraic, base);
                m_flow[id] = m_sys.addVariable(base + QStringLiteral(".f"), VariableKind::Algebraic, base);
                for (const PortRef* ref : { &bond.from, &bond.to }) {
                    const Element* e = m_graph.element(ref->element);
                    if (!e || isJunction(e->kind))
                        continue;
                    const QString prefix = kindInfo(e->kind).ports == PortArity::TwoPort
                        ? e->name + QLatin1Char('.') + ref->port
                        : e->name;
                    m_sys.aliases.insert(prefix + QStringLiteral(".e"), m_effort[id]);
                    m_sys.aliases.insert(prefix + QStringLiteral(".f"), m_flow[id]);
                }
                if (!bond.name.isEmpty()) {
                    m_sys.aliases.insert(bond.name + QStringLiteral(".e"), m_effort[id]);
                    m_sys.aliases.insert(bond.name + QStringLiteral(".f"), m_flow[id]);
                }
                m_sys.aliases.insert(QStringLiteral("b%1.e").arg(id.value), m_effort[id]);
                m_sys.aliases.insert(QStringLiteral("b%1.f").arg(id.value), m_flow[id]);
            }
        }

        PortBond portBond(const Element& element, const QString& port) const
        {
            for (BondId id : m_index.bondsOf(element.id)) {
                const Bond& bond = *m_graph.bond(id);
                if (bond.from.element == element.id && bond.from.port == port)
                    return { id, End::Tail };
                if (bond.to.element == element.id && bond.to.port == port)
                    return { id, End::Head };
            }
            return {};
        }

        bool setsEffort(const PortBond& pb) const { return m_causality.setsEffort(pb.bond, pb.end); }
        Expr E(const PortBond& pb) const { return variable(m_effort.at(pb.bond)); }
        Expr F(const PortBond& pb) const { return variable(m_flow.at(pb.bond)); }
        int Evar(const PortBond& pb) const { return m_effort.at(pb.bond); }
        int Fvar(const PortBond& pb) const { return m_flow.at(pb.bond); }

        void define(int target, Expr rhs, const QString& origin)
        {
            m_equationOf.emplace(target, static_cast<int>(m_sys.equations.size()));
            m_sys.equations.push_back({ target, std::move(rhs), false, -1, origin });
        }
        void defineImplicit(int target, Expr residual, const QString& origin)
        {
            m_equationOf.emplace(target, static_cast<int>(m_sys.equations.size()));
            m_sys.equations.push_back({ target, std::move(residual), true, -1, origin });
        }

        Expr signalInput(const Element& element, std::size_t i = 0)
        {
            return variable(m_signal.at(element.inputs.at(i)));
        }

        // ---- constitutive laws ----------------------------------------------------
        struct Law {
            QString output; // the port variable the law gives: "e", "f", "q" or "p"
            Expr rhs; // in Variable leaves -1..-4 placeholders resolved by bind()
            bool ok = false;
        };

        // Parses "e = R*f*abs(f)": symbols e, f, q, p are port variables, the rest are
        // resolved as parameters seen from the element.
        Law parseLaw(
            const Element& element, const QStringList& allowedOutputs, const QStringList& portVariables)
        {
            Law law;
            const QString text = element.law;
            int eq = -1;
            for (int i = 0; i < text.size(); ++i) {
                if (text[i] != QLatin1Char('='))
                    continue;
                const QChar prev = i > 0 ? text[i - 1] : QChar();
                const QChar next = i + 1 < text.size() ? text[i + 1] : QChar();
                if (next == QLatin1Char('=') || prev == QLatin1Char('=') || prev == QLatin1Char('<')
                    || prev == QLatin1Char('>') || prev == QLatin1Char('!'))
                    continue;
                eq = i;
                break;
            }
            const Subject where = describeElement(element);
            if (eq < 0) {
                m_errors.error(where,
                    QStringLiteral("law '%1' must have the form '%2 = expression'")
                        .arg(text, allowedOutputs.join(QStringLiteral("|"))));
                return law;
            }
            law.output = text.left(eq).trimmed();
            if (!allowedOutputs.contains(law.output)) {
                m_errors.error(where,
                    QStringLiteral("law '%1': the left side must be one of %2")
                        .arg(text, allowedOutputs.join(QStringLiteral(", "))));
                return law;
            }
            auto parsed = expr::parse(QStringView(text).mid(eq + 1));
            if (!parsed) {
                m_errors.error(where, QStringLiteral("law '%1': %2").arg(text, parsed.errorText()));
                return law;
            }
            bool fine = true;
            law.rhs = substitute(parsed.value(), [&](const Node& n) -> Expr {
                if (n.op != Op::Symbol)
                    return nullptr;
                const int port = static_cast<int>(portVariables.indexOf(n.symbol));
                if (port >= 0)
                    return std::make_shared<const Node>(
                        Node { Op::Variable, 0.0, n.symbol, -1 - port, Func::Sin, {} });
                if (n.symbol == QLatin1String("pi"))
                    return number(std::numbers::pi);
                const int p = m_sys.parameters.resolve(n.symbol, element.name);
                if (p < 0) {
                    m_errors.error(where, QStringLiteral("law '%1': unknown name '%2'").arg(text, n.symbol));
                    fine = false;
                    return number(0.0);
                }
                return parameter(p);
            });
            const QString self = law.output;
            if (leafIndices(law.rhs, Op::Variable)
                    .count(-1 - static_cast<int>(portVariables.indexOf(self)))) {
                m_errors.error(where, QStringLiteral("law '%1' uses '%2' on both sides").arg(text, self));
                fine = false;
            }
            law.ok = fine;
            return law;
        }

        // Replaces port-variable placeholders by expressions.
        static Expr bind(const Expr& rhs, const std::vector<Expr>& values)
        {
            return substitute(rhs, [&](const Node& n) -> Expr {
                if (n.op == Op::Variable && n.index < 0)
                    return values.at(static_cast<std::size_t>(-1 - n.index));
                return nullptr;
            });
        }

        // ---- elements ---------------------------------------------------------------
        void buildElement(const Element& element)
        {
            using K = ElementKind;
            const QString& o = element.name;
            switch (element.kind) {
            case K::Se:
            case K::MSe: {
                const PortBond pb = portBond(element, QStringLiteral("p"));
                define(Evar(pb),
                    element.kind == K::Se ? param(element, QStringLiteral("effort")) : signalInput(element),
                    o);
                if (element.kind == K::Se)
                    m_sys.variables[Evar(pb)].kind = VariableKind::Input;
                break;
            }
            case K::Sf:
            case K::MSf: {
                // The source value is the flow out of the source.
                const PortBond pb = portBond(element, QStringLiteral("p"));
                const Expr value
                    = element.kind == K::Sf ? param(element, QStringLiteral("flow")) : signalInput(element);
                define(Fvar(pb), scaled(-pb.inward(), value), o);
                if (element.kind == K::Sf)
                    m_sys.variables[Fvar(pb)].kind = VariableKind::Input;
                break;
            }
            case K::C:
                buildCapacitor(element);
                break;
            case K::I:
                buildInertia(element);
                break;
            case K::R:
                buildResistor(element);
                break;
            case K::TF:
            case K::MTF:
                buildTransformer(element);
                break;
            case K::GY:
            case K::MGY:
                buildGyrator(element);
                break;
            case K::ZeroJunction:
            case K::OneJunction:
                buildJunction(element);
                break;
            case K::Constant:
            case K::Step:
            case K::Ramp:
            case K::Sine:
            case K::CycloidalStep:
            case K::Chirp:
            case K::Table:
            case K::Gain:
            case K::Sum:
            case K::Product:
            case K::Integrator:
            case K::Sensor:
            case K::Submodel:
                break;
            }
        }

        // Storage elements share one pattern: the "port" variable the state pairs with
        // (C: flow, I: effort) integrates into the state; the other comes from the law.
        void buildStorage(const Element& element, bool capacitor)
        {
            const QString& o = element.name;
            const PortBond pb = portBond(element, QStringLiteral("p"));
            const QString stateName = capacitor ? QStringLiteral("q") : QStringLiteral("p");
            const QString conjugate = capacitor ? QStringLiteral("e") : QStringLiteral("f");
            const QString modulus = capacitor ? QStringLiteral("C") : QStringLiteral("I");
            // Port flow into the element is inward()*F; efforts do not depend on direction.
            const Expr portFlow = scaled(pb.inward(), F(pb));
            const Expr integrated = capacitor ? portFlow : E(pb); // d(state)/dt
            const Expr coenergyVariable = capacitor ? E(pb) : portFlow; // e for C, f for I
            Law law;
            if (!element.law.isEmpty()) {
                law = parseLaw(element, { conjugate, stateName }, { conjugate, stateName });
                if (!law.ok)
                    return;
            }
            const bool integral = !m_causality.isDerivative(element.id);
            const QString varName = element.name + QLatin1Char('.') + stateName;
            if (integral) {
                const int state = m_sys.addVariable(varName, VariableKind::State, o);
                const int derivative
                    = m_sys.addVariable(QStringLiteral("der(%1)").arg(varName), VariableKind::Algebraic, o);
                define(derivative, integrated, o);
                m_sys.states.push_back(
                    { state, derivative, param(element, stateName + QStringLiteral("0")), o });
                m_stateOf[element.id] = state;
                m_sys.aliases.insert(element.name + QStringLiteral(".state"), state);
                // The element sets its conjugate variable from the state.
                Expr value;
                if (element.law.isEmpty())
                    value = div(variable(state), param(element, modulus));
                else if (law.output == conjugate)
                    value = bind(law.rhs, { nullptr, variable(state) });
                const int target = capacitor ? Evar(pb) : Fvar(pb);
                const double sign = capacitor ? 1.0 : pb.inward();
                if (value) {
                    define(target, scaled(sign, value), o);
                } else {
                    // law gives the state from the conjugate: solve it for the conjugate
                    const Expr conj = scaled(sign, variable(target));
                    defineImplicit(target, sub(variable(state), bind(law.rhs, { conj, nullptr })), o);
                }
            } else {
                // Derivative causality: the state is algebraic, its derivative sets the
                // other port variable.
                const int state = m_sys.addVariable(varName, VariableKind::Algebraic, o);
                m_stateOf[element.id] = state;
                m_sys.aliases.insert(element.name + QStringLiteral(".state"), state);
                if (element.law.isEmpty())
                    define(state, mul(param(element, modulus), coenergyVariable), o);
                else if (law.output == stateName)
                    define(state, bind(law.rhs, { coenergyVariable, nullptr }), o);
                else
                    defineImplicit(
                        state, sub(coenergyVariable, bind(law.rhs, { nullptr, variable(state) })), o);
                const int target = capacitor ? Fvar(pb) : Evar(pb);
                const double sign = capacitor ? pb.inward() : 1.0;
                define(target, scaled(sign, derivativeOf(state)), o);
            }
        }

        void buildCapacitor(const Element& element) { buildStorage(element, true); }
        void buildInertia(const Element& element) { buildStorage(element, false); }

        void buildResistor(const Element& element)
        {
            const QString& o = element.name;
            const PortBond pb = portBond(element, QStringLiteral("p"));
            const Expr portFlow = scaled(pb.inward(), F(pb));
            const bool givesEffort = setsEffort(pb);
            if (element.law.isEmpty()) {
                if (givesEffort)
                    define(Evar(pb), mul(param(element, QStringLiteral("R")), portFlow), o);
                else
                    define(Fvar(pb), scaled(pb.inward(), div(E(pb), param(element, QStringLiteral("R")))), o);
                return;
            }
            const Law law = parseLaw(element, { QStringLiteral("e"), QStringLiteral("f") },
                { QStringLiteral("e"), QStringLiteral("f") });
            if (!law.ok)
                return;
            const bool lawGivesEffort = law.output == QLatin1String("e");
            if (givesEffort && lawGivesEffort)
                define(Evar(pb), bind(law.rhs, { nullptr, portFlow }), o);
            else if (!givesEffort && !lawGivesEffort)
                define(Fvar(pb), scaled(pb.inward(), bind(law.rhs, { E(pb), nullptr })), o);
            else if (givesEffort) // law f = h(e), effort needed: solve h(e) = f for e
                defineImplicit(Evar(pb), sub(portFlow, bind(law.rhs, { E(pb), nullptr })), o);
            else // law e = g(f), flow needed: solve g(f) = e for f
                defineImplicit(Fvar(pb), sub(E(pb), bind(law.rhs, { nullptr, portFlow })), o);
        }

        void buildTransformer(const Element& element)
        {
            // Canonical: power in at p1, out at p2; e1 = n*e2, f2 = n*f1.
            const QString& o = element.name;
            const PortBond p1 = portBond(element, QStringLiteral("p1"));
            const PortBond p2 = portBond(element, QStringLiteral("p2"));
            const Expr n = element.kind == ElementKind::TF ? param(element, QStringLiteral("n"))
                                                           : signalInput(element);
            const double s1 = p1.inward();
            const double s2 = -p2.inward(); // +1 when the p2 bond points away from the TF
            const Expr f1 = scaled(s1, F(p1));
            const Expr f2 = scaled(s2, F(p2));
            if (setsEffort(p1)) {
                define(Evar(p1), mul(n, E(p2)), o);
                define(Fvar(p2), scaled(s2, mul(n, f1)), o);
            } else {
                define(Evar(p2), div(E(p1), n), o);
                define(Fvar(p1), scaled(s1, div(f2, n)), o);
            }
        }

        void buildGyrator(const Element& element)
        {
            // Canonical: power in at p1, out at p2; e1 = r*f2, e2 = r*f1.
            const QString& o = element.name;
            const PortBond p1 = portBond(element, QStringLiteral("p1"));
            const PortBond p2 = portBond(element, QStringLiteral("p2"));
            const Expr r = element.kind == ElementKind::GY ? param(element, QStringLiteral("r"))
                                                           : signalInput(element);
            const double s1 = p1.inward();
            const double s2 = -p2.inward();
            if (setsEffort(p1)) {
                define(Evar(p1), mul(r, scaled(s2, F(p2))), o);
                define(Evar(p2), mul(r, scaled(s1, F(p1))), o);
            } else {
                define(Fvar(p2), scaled(s2, div(E(p1), r)), o);
                define(Fvar(p1), scaled(s1, div(E(p2), r)), o);
            }
        }

        void buildJunction(const Element& element)
        {
            // 0: common effort, set by the one bond whose far side sets it; flows sum to 0.
            // 1: common flow, set by the one bond on which the junction sets the effort.
            const bool zero = element.kind == ElementKind::ZeroJunction;
            std::vector<PortBond> bonds;
            for (BondId id : m_index.bondsOf(element.id)) {
                const Bond& b = *m_graph.bond(id);
                bonds.push_back({ id, b.to.element == element.id ? End::Head : End::Tail });
            }
            const PortBond* source = nullptr;
            for (const auto& pb : bonds)
                if (setsEffort(pb) != zero)
                    source = &pb;
            if (!source)
                return; // causality guarantees one; a broken graph was reported there
            const auto common = [&](const PortBond& pb) { return zero ? E(pb) : F(pb); };
            const auto commonVar = [&](const PortBond& pb) { return zero ? Evar(pb) : Fvar(pb); };
            const auto summed = [&](const PortBond& pb) { return zero ? F(pb) : E(pb); };
            const auto summedVar = [&](const PortBond& pb) { return zero ? Fvar(pb) : Evar(pb); };
            std::vector<Expr> terms;
            for (const auto& pb : bonds) {
                if (&pb == source)
                    continue;
                define(commonVar(pb), common(*source), element.name);
                terms.push_back(scaled(-source->inward() * pb.inward(), summed(pb)));
            }
            define(summedVar(*source), balancedSum(std::move(terms)), element.name);
        }

        // ---- signals ----------------------------------------------------------------
        void buildSignal(const Element& element)
        {
            using K = ElementKind;
            const QString& o = element.name;
            const int out = m_signal.at(element.id);
            const Expr t = variable(m_sys.timeVariable);
            const auto P = [&](const char* name) { return param(element, QString::fromLatin1(name)); };
            const Expr twoPi = number(2.0 * std::numbers::pi);
            switch (element.kind) {
            case K::Constant:
                define(out, P("value"), o);
                break;
            case K::Step:
                define(
                    out, ifThenElse(binary(Op::GreaterEqual, t, P("time")), P("amplitude"), P("initial")), o);
                addBreakpoint(element, QStringLiteral("time"));
                addSource(element, out, SourceSignal::Shape::Step, { "initial", "amplitude", "time" });
                break;
            case K::Ramp:
                define(out,
                    ifThenElse(binary(Op::GreaterEqual, t, P("time")),
                        add(P("initial"), mul(P("slope"), sub(t, P("time")))), P("initial")),
                    o);
                addBreakpoint(element, QStringLiteral("time"));
                addSource(element, out, SourceSignal::Shape::Ramp, { "initial", "slope", "time" });
                break;
            case K::Sine:
                define(out,
                    add(P("offset"),
                        mul(P("amplitude"),
                            call(Func::Sin, { add(mul(mul(twoPi, P("frequency")), t), P("phase")) }))),
                    o);
                addSource(
                    element, out, SourceSignal::Shape::Sine, { "offset", "amplitude", "frequency", "phase" });
                break;
            case K::CycloidalStep: {
                // Eq. 19 of the flagship paper: U0*(t/tr - sin(2*pi*t/tr)/(2*pi)) up to tr.
                const Expr tau = div(t, P("rise_time"));
                const Expr rising
                    = mul(P("amplitude"), sub(tau, div(call(Func::Sin, { mul(twoPi, tau) }), twoPi)));
                define(out,
                    ifThenElse(binary(Op::LessEqual, t, number(0.0)), number(0.0),
                        ifThenElse(binary(Op::LessEqual, t, P("rise_time")), rising, P("amplitude"))),
                    o);
                addBreakpoint(element, QStringLiteral("rise_time"));
                addSource(element, out, SourceSignal::Shape::CycloidalStep, { "amplitude", "rise_time" });
                break;
            }
            case K::Chirp: {
                // Phase-continuous sweep from f_start to f_stop over duration, then f_stop.
                const Expr f0 = P("f_start");
                const Expr f1 = P("f_stop");
                const Expr T = P("duration");
                const Expr tc = call(Func::Min, { t, T });
                const Expr after = sub(t, tc);
                Expr phase;
                if (element.settings.value(QStringLiteral("mode"), QStringLiteral("linear"))
                    == QLatin1String("log")) {
                    const Expr lnRatio = call(Func::Log, { div(f1, f0) });
                    phase = add(mul(div(mul(f0, T), lnRatio),
                                    sub(call(Func::Exp, { mul(div(tc, T), lnRatio) }), number(1.0))),
                        mul(f1, after));
                } else {
                    phase = add(add(mul(f0, tc), div(mul(sub(f1, f0), mul(tc, tc)), mul(number(2.0), T))),
                        mul(f1, after));
                }
                define(out, add(P("offset"), mul(P("amplitude"), call(Func::Sin, { mul(twoPi, phase) }))), o);
                addSource(element, out, SourceSignal::Shape::Chirp,
                    { "offset", "amplitude", "f_start", "f_stop", "duration" });
                break;
            }
            case K::Table: {
                LookupTable table;
                for (const auto& [x, y] : element.table) {
                    table.x.push_back(x);
                    table.y.push_back(y);
                    m_sys.breakpoints.push_back(x);
                    m_sys.breakpointParameters.push_back(-1);
                }
                table.origin = o;
                m_sys.tables.push_back(std::move(table));
                m_equationOf.emplace(out, static_cast<int>(m_sys.equations.size()));
                m_sys.equations.push_back({ out, t, false, static_cast<int>(m_sys.tables.size()) - 1, o });
                m_sys.sources.push_back(
                    { out, SourceSignal::Shape::Table, {}, static_cast<int>(m_sys.tables.size()) - 1 });
                break;
            }
            case K::Gain:
                define(out, mul(P("k"), signalInput(element)), o);
                break;
            case K::Sum: {
                const QString signs = element.settings.value(QStringLiteral("signs"));
                std::vector<Expr> terms;
                for (std::size_t i = 0; i < element.inputs.size(); ++i)
                    terms.push_back(scaled(i < static_cast<std::size_t>(signs.size())
                                && signs[static_cast<int>(i)] == QLatin1Char('-')
                            ? -1.0
                            : 1.0,
                        signalInput(element, i)));
                define(out, balancedSum(std::move(terms)), o);
                break;
            }
            case K::Product: {
                Expr product = number(1.0);
                for (std::size_t i = 0; i < element.inputs.size(); ++i)
                    product = mul(product, signalInput(element, i));
                define(out, product, o);
                break;
            }
            case K::Integrator:
                makeSignalState(element, out, signalInput(element), P("initial"));
                break;
            case K::Sensor:
                buildSensor(element, out);
                break;
            case K::Se:
            case K::Sf:
            case K::MSe:
            case K::MSf:
            case K::C:
            case K::I:
            case K::R:
            case K::TF:
            case K::MTF:
            case K::GY:
            case K::MGY:
            case K::ZeroJunction:
            case K::OneJunction:
            case K::Submodel:
                break;
            }
        }

        void makeSignalState(const Element& element, int out, Expr derivativeValue, Expr initial)
        {
            m_sys.variables[out].kind = VariableKind::State;
            const int derivative = m_sys.addVariable(
                QStringLiteral("der(%1)").arg(element.name), VariableKind::Algebraic, element.name);
            define(derivative, std::move(derivativeValue), element.name);
            m_sys.states.push_back({ out, derivative, std::move(initial), element.name });
        }

        void buildSensor(const Element& element, int out)
        {
            const Subject where = describeElement(element);
            const QString of = element.settings.value(QStringLiteral("of"));
            const QString quantity = element.settings.value(QStringLiteral("quantity"));
            if (quantity == QLatin1String("state")) {
                const Element* target = m_graph.elementByName(of);
                if (!target || !isStorage(target->kind)) {
                    m_errors.error(where,
                        QStringLiteral("'of' must name a C or I element for quantity 'state', got '%1'")
                            .arg(of));
                    return;
                }
                define(out, variable(m_stateOf.at(target->id)), element.name);
                return;
            }
            const int effort = m_sys.findVariable(of + QStringLiteral(".e"));
            const int flow = m_sys.findVariable(of + QStringLiteral(".f"));
            if (effort < 0 || flow < 0) {
                m_errors.error(where,
                    QStringLiteral("'of' = '%1' is not an element, port or bond with effort and flow")
                        .arg(of));
                return;
            }
            const bool measuresEffort = quantity.startsWith(QLatin1String("effort"));
            const Expr measured = variable(measuresEffort ? effort : flow);
            if (quantity.endsWith(QLatin1String("_integral")))
                makeSignalState(element, out, measured, number(0.0));
            else
                define(out, measured, element.name);
        }

        void addSource(const Element& element, int out, SourceSignal::Shape shape,
            std::initializer_list<const char*> names)
        {
            SourceSignal source { out, shape, {}, -1 };
            for (const char* name : names)
                source.parameters.push_back(
                    m_sys.parameters.indexOf(element.name + QLatin1Char('.') + QLatin1String(name)));
            m_sys.sources.push_back(std::move(source));
        }

        void addBreakpoint(const Element& element, const QString& parameterName)
        {
            const int index = m_sys.parameters.indexOf(element.name + QLatin1Char('.') + parameterName);
            if (index >= 0) {
                m_sys.breakpoints.push_back(m_sys.parameters.value(index));
                m_sys.breakpointParameters.push_back(index);
            }
        }

        // ---- time derivatives for derivative causality -------------------------------
        Expr derivativeOf(int var)
        {
            const Variable v = m_sys.variables[var]; // a copy: addVariable() below grows the table
            if (v.kind == VariableKind::Time)
                return number(1.0);
            if (v.kind == VariableKind::State) {
                for (const auto& s : m_sys.states)
                    if (s.variable == var)
                        return variable(s.derivative);
            }
            if (const auto it = m_derivative.find(var); it != m_derivative.end())
                return variable(it->second);
            // The derivative of a source value is one too (a function of time only): the
            // linearisation takes it as an input of its own, the s*u term of H(s).
            const VariableKind kind
                = v.kind == VariableKind::Input ? VariableKind::Input : VariableKind::Algebraic;
            const int d = m_sys.addVariable(QStringLiteral("der(%1)").arg(v.name), kind, v.origin);
            m_derivative[var] = d;
            m_sys.timeDerivatives.emplace(var, d);
            m_pendingDerivatives.push_back(var);
            return variable(d);
        }

        // d/dt of an expression by the chain rule over the variables it uses.
        Expr timeDerivative(const Expr& e)
        {
            std::vector<Expr> terms;
            for (int var : leafIndices(e, Op::Variable))
                if (var >= 0)
                    terms.push_back(mul(differentiate(e, Op::Variable, var), derivativeOf(var)));
            return balancedSum(std::move(terms));
        }

        void buildPendingDerivatives()
        {
            // States may appear late (signal integrators); resolve their derivative
            // variables lazily through derivativeOf() as the worklist grows.
            while (!m_pendingDerivatives.empty()) {
                const int var = m_pendingDerivatives.front();
                m_pendingDerivatives.pop_front();
                const int d = m_derivative.at(var);
                const auto found = m_equationOf.find(var);
                const Equation* eq = found == m_equationOf.end() ? nullptr : &m_sys.equations[found->second];
                const QString origin = m_sys.variables[var].origin; // a copy: derivativeOf() grows the table
                if (!eq) {
                    m_errors.error(Subject::element(origin),
                        QStringLiteral("derivative causality needs d/dt of '%1', which has no equation")
                            .arg(m_sys.variables[var].name));
                    continue;
                }
                if (eq->table >= 0) {
                    m_errors.error(Subject::element(eq->origin),
                        QStringLiteral("derivative causality needs the time derivative of table signal '%1'; "
                                       "use a smooth signal or change the graph so that no storage element "
                                       "is in derivative causality")
                            .arg(m_sys.variables[var].name));
                    continue;
                }
                const Equation copy = *eq;
                if (!copy.implicit) {
                    define(d, timeDerivative(copy.rhs), origin);
                } else {
                    // 0 = r(var, w...): der(var) = -(sum dr/dw * der(w)) / (dr/dvar)
                    std::vector<Expr> terms;
                    for (int w : leafIndices(copy.rhs, Op::Variable))
                        if (w >= 0 && w != var)
                            terms.push_back(mul(differentiate(copy.rhs, Op::Variable, w), derivativeOf(w)));
                    define(d,
                        neg(div(balancedSum(std::move(terms)), differentiate(copy.rhs, Op::Variable, var))),
                        origin);
                }
            }
        }

        const Project& m_project;
        const Graph& m_graph;
        const GraphIndex m_index;
        const causality::Assignment& m_causality;
        EquationSystem m_sys;
        Diagnostics m_errors;
        std::map<BondId, int> m_effort;
        std::map<BondId, int> m_flow;
        std::map<ElementId, int> m_signal;
        std::map<ElementId, int> m_stateOf;
        std::map<int, int> m_derivative;
        std::unordered_map<int, int> m_equationOf; // variable -> its equation
        std::deque<int> m_pendingDerivatives;
    };

} // namespace

Result<EquationSystem> buildSystem(
    const Project& project, const causality::Assignment& causality, const QMap<QString, QString>& overrides)
{
    Builder builder(project, causality);
    return builder.build(overrides);
}

} // namespace paynter::equations
