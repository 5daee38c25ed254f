#include "core/model/domain_check.h"

#include "core/expression/calculus.h"
#include "core/expression/parser.h"
#include "core/units/dimension_check.h"

#include <cmath>
#include <map>
#include <numbers>

namespace paynter {

namespace {

    using units::Dimension;
    namespace dim = units::dim;

    QString wrapped(const QString& unit)
    {
        return unit.contains(QLatin1Char('/')) || unit.contains(QLatin1Char('*'))
            ? QLatin1Char('(') + unit + QLatin1Char(')')
            : unit;
    }

    struct Required {
        Dimension dimension;
        QString unit; // how to write it
        QString context; // "translation", "p1 electrical, p2 translation", ""
    };

    struct ElementParameter {
        const Element* element = nullptr;
        QString parameter;
    };

    class Checker {
    public:
        Checker(const Project& flat, const params::ParameterTable& table)
            : m_flat(flat)
            , m_graph(flat.graph)
            , m_table(table)
        {
            for (const auto& [id, bond] : m_graph.bonds) {
                m_portBond[{ bond.from.element, bond.from.port }] = id;
                m_portBond[{ bond.to.element, bond.to.port }] = id;
            }
            for (const auto& [id, element] : m_graph.elements)
                for (const auto& spec : kindInfo(element.kind).parameters) {
                    const int index = table.indexOf(element.name + QLatin1Char('.') + spec.name);
                    if (index >= 0)
                        m_elementParameter[index] = { &element, spec.name };
                }
            orderTable();
            summariseEntries();
        }

        ModelDimensions run()
        {
            ModelDimensions result;
            // Pass 1 without what elements need: the dimensions formulas imply, from which
            // unstated domains are inferred.
            Diagnostics ignored;
            infer(nullptr, ignored);
            auto domains = assignDomains(
                m_graph, [&](const Element& element, const QString& parameter) -> std::optional<Dimension> {
                    const int index = m_table.indexOf(element.name + QLatin1Char('.') + parameter);
                    if (index < 0 || m_constant[static_cast<std::size_t>(index)])
                        return std::nullopt;
                    return m_dimensions[index];
                });
            if (!domains) {
                result.problems = domains.errors();
                return result;
            }
            m_domains = std::move(domains.value());
            result.problems.append(m_domains.problems);
            result.notes.append(m_domains.notes);
            // Pass 2 knows the domains: constants take what their element needs, and every
            // mismatch is reported.
            infer(&m_domains, result.problems);
            checkLaws(result.problems);
            buildQuantities(result.quantities);
            checkOutputs(result.quantities, result.problems);
            result.domains = std::move(m_domains);
            result.parameters = std::move(m_dimensions);
            return result;
        }

    private:
        void orderTable()
        {
            const int n = m_table.size();
            // An entry's distinct dependencies, counted from the table's dependents lists
            // (each dependency lists the entry once) instead of walking every expression.
            std::vector<int> unmet(n, 0);
            for (int i = 0; i < n; ++i)
                for (int dependent : m_table.dependents(i))
                    ++unmet[dependent];
            for (int i = 0; i < n; ++i)
                if (unmet[i] == 0)
                    m_order.push_back(i);
            for (std::size_t next = 0; next < m_order.size(); ++next)
                for (int dependent : m_table.dependents(m_order[next]))
                    if (--unmet[dependent] == 0)
                        m_order.push_back(dependent);
        }

        // What both passes of infer() ask of every entry, found once: whether its expression
        // is constant, and its declared unit (each distinct unit text parsed once).
        void summariseEntries()
        {
            const int n = m_table.size();
            m_constant.resize(static_cast<std::size_t>(n));
            m_declared.resize(static_cast<std::size_t>(n));
            QHash<QString, std::optional<units::Unit>> parsedUnits;
            for (int i = 0; i < n; ++i) {
                m_constant[static_cast<std::size_t>(i)] = expr::isConstant(m_table.resolvedExpression(i));
                const QString& text = m_table.parameter(i).unit;
                if (text.trimmed().isEmpty())
                    continue;
                auto known = parsedUnits.constFind(text);
                if (known == parsedUnits.constEnd()) {
                    auto unit = units::parse(text);
                    known = parsedUnits.insert(text, unit ? std::optional<units::Unit>(*unit) : std::nullopt);
                }
                m_declared[static_cast<std::size_t>(i)] = *known;
            }
        }

        std::optional<Domain> domainAt(ElementId element, const QString& port) const
        {
            const auto bond = m_portBond.find({ element, port });
            return bond == m_portBond.end() ? std::nullopt : m_domains.of(bond->second);
        }

        std::optional<Required> required(const Element& element, const QString& parameter) const
        {
            using K = ElementKind;
            const auto oneSided = [&](Dimension (DomainInfo::*which)() const,
                                      const char* DomainInfo::*unit) -> std::optional<Required> {
                const auto d = domainAt(element.id, QStringLiteral("p"));
                if (!d)
                    return std::nullopt;
                const DomainInfo& info = domainInfo(*d);
                return Required { (info.*which)(), QLatin1String(info.*unit), QLatin1String(info.name) };
            };
            const auto signal = [](Dimension d, const char* unit) {
                return Required { d, QLatin1String(unit), QString() };
            };
            const bool lawful = !element.law.isEmpty();
            switch (element.kind) {
            case K::Se:
                if (parameter == QLatin1String("effort")) {
                    const auto d = domainAt(element.id, QStringLiteral("p"));
                    if (!d)
                        return std::nullopt;
                    return Required { domainInfo(*d).effort, QLatin1String(domainInfo(*d).effortUnit),
                        QLatin1String(domainInfo(*d).name) };
                }
                break;
            case K::Sf:
                if (parameter == QLatin1String("flow")) {
                    const auto d = domainAt(element.id, QStringLiteral("p"));
                    if (!d)
                        return std::nullopt;
                    return Required { domainInfo(*d).flow, QLatin1String(domainInfo(*d).flowUnit),
                        QLatin1String(domainInfo(*d).name) };
                }
                break;
            case K::C:
                if (parameter == QLatin1String("C") && !lawful)
                    return oneSided(&DomainInfo::compliance, &DomainInfo::complianceUnit);
                if (parameter == QLatin1String("q0"))
                    return oneSided(&DomainInfo::displacement, &DomainInfo::displacementUnit);
                break;
            case K::I:
                if (parameter == QLatin1String("I") && !lawful)
                    return oneSided(&DomainInfo::inertance, &DomainInfo::inertanceUnit);
                if (parameter == QLatin1String("p0"))
                    return oneSided(&DomainInfo::momentum, &DomainInfo::momentumUnit);
                break;
            case K::R:
                if (parameter == QLatin1String("R") && !lawful)
                    return oneSided(&DomainInfo::resistance, &DomainInfo::resistanceUnit);
                break;
            case K::TF:
            case K::GY: {
                const auto d1 = domainAt(element.id, QStringLiteral("p1"));
                const auto d2 = domainAt(element.id, QStringLiteral("p2"));
                if (!d1 || !d2)
                    return std::nullopt;
                const DomainInfo& a = domainInfo(*d1);
                const DomainInfo& b = domainInfo(*d2);
                const QString context
                    = QStringLiteral("p1 %1, p2 %2").arg(QLatin1String(a.name), QLatin1String(b.name));
                // TF: e1 = n*e2; GY: e1 = r*f2. Written as the ratio of the two sides' units,
                // and simplified where that reads differently ("N/(N*m) = 1/m").
                const bool tf = element.kind == K::TF;
                const Dimension d = tf ? a.effort / b.effort : a.effort / b.flow;
                QString unit = d.isDimensionless() ? QStringLiteral("1")
                                                   : QLatin1String(a.effortUnit) + QLatin1Char('/')
                        + wrapped(QLatin1String(tf ? b.effortUnit : b.flowUnit));
                if (units::describe(d) != unit)
                    unit += QStringLiteral(" = ") + units::describe(d);
                return Required { d, unit, context };
            }
            case K::Sine:
                if (parameter == QLatin1String("frequency"))
                    return signal(dim::none / dim::time, "Hz");
                if (parameter == QLatin1String("phase"))
                    return signal(dim::none, "rad");
                break;
            case K::Chirp:
                if (parameter == QLatin1String("f_start") || parameter == QLatin1String("f_stop"))
                    return signal(dim::none / dim::time, "Hz");
                if (parameter == QLatin1String("duration"))
                    return signal(dim::time, "s");
                break;
            case K::Step:
            case K::Ramp:
                if (parameter == QLatin1String("time"))
                    return signal(dim::time, "s");
                break;
            case K::CycloidalStep:
                if (parameter == QLatin1String("rise_time"))
                    return signal(dim::time, "s");
                break;
            case K::MSe:
            case K::MSf:
            case K::MTF:
            case K::MGY:
            case K::ZeroJunction:
            case K::OneJunction:
            case K::Constant:
            case K::Table:
            case K::Gain:
            case K::Sum:
            case K::Product:
            case K::Integrator:
            case K::Sensor:
            case K::Submodel:
                break;
            }
            return std::nullopt;
        }

        // Dimensions of every entry in dependency order. With domains, constants of element
        // parameters take what their element needs and mismatches go to `problems`.
        void infer(const DomainAssignment* domains, Diagnostics& problems)
        {
            m_dimensions.assign(m_table.size(), std::nullopt);
            const units::LeafDimensions leaves { [&](int i) { return m_dimensions[i]; }, {} };
            const expr::LeafNames names { {}, [&](int i) { return m_table.parameter(i).name; } };
            for (int i : m_order) {
                const params::Parameter& entry = m_table.parameter(i);
                const expr::Expr& e = m_table.resolvedExpression(i);
                const auto element = m_elementParameter.find(i);
                std::optional<Required> needed;
                if (domains && element != m_elementParameter.end())
                    needed = required(*element->second.element, element->second.parameter);
                const std::optional<units::Unit>& declared = m_declared[static_cast<std::size_t>(i)];
                if (m_constant[static_cast<std::size_t>(i)]) {
                    if (declared)
                        m_dimensions[i] = declared->dimension;
                    else if (needed)
                        m_dimensions[i] = needed->dimension;
                    continue;
                }
                const auto inferred = units::inferDimension(e, leaves, names);
                // Written only for a problem: most entries have none. The subject lets the
                // editor mark the parameter's row.
                const auto location = [&] {
                    return element != m_elementParameter.end()
                        ? Subject::element(element->second.element->name)
                        : Subject::parameter(entry.name);
                };
                const auto what = [&] {
                    return element != m_elementParameter.end()
                        ? QStringLiteral("parameter %1: ").arg(element->second.parameter)
                        : QString();
                };
                if (!inferred) {
                    for (const auto& d : inferred.errors())
                        problems.error(location(), what() + d.message);
                } else if (declared) {
                    if (inferred->known && inferred->dimension != declared->dimension)
                        problems.error(location(),
                            QStringLiteral("expected %1, got %2 (expression '%3')")
                                .arg(units::describe(declared->dimension),
                                    units::describe(inferred->dimension), entry.expression));
                    else if (std::abs(declared->scale - 1.0) > 1e-12)
                        problems.error(location(),
                            QStringLiteral("the unit '%1' would scale the formula's SI value by %2 "
                                           "(expression '%3'); formulas give SI "
                                           "values, so write the unit as '%4' or leave it empty")
                                .arg(entry.unit)
                                .arg(declared->scale, 0, 'g', 6)
                                .arg(entry.expression, units::describe(declared->dimension)));
                } else if (needed && inferred->known && inferred->dimension != needed->dimension) {
                    problems.error(location(),
                        QStringLiteral("%1expected %2%3, got %4 (expression '%5')")
                            .arg(what(), needed->unit,
                                needed->context.isEmpty() ? QString()
                                                          : QStringLiteral(" (%1)").arg(needed->context),
                                units::describe(inferred->dimension), entry.expression));
                }
                if (declared)
                    m_dimensions[i] = declared->dimension;
                else if (needed)
                    m_dimensions[i] = needed->dimension;
                else if (inferred && inferred->known)
                    m_dimensions[i] = inferred->dimension;
            }
        }

        void checkLaws(Diagnostics& problems) const
        {
            for (const auto& entry : m_graph.elements) {
                // Not a structured binding: clang 14 cannot capture one in the lambdas below.
                const auto& id = entry.first;
                const Element& element = entry.second;
                if (element.law.isEmpty())
                    continue;
                const auto d = domainAt(id, QStringLiteral("p"));
                if (!d)
                    continue;
                const DomainInfo& info = domainInfo(*d);
                QStringList variables;
                std::vector<std::pair<Dimension, QString>> dims;
                if (element.kind == ElementKind::C) {
                    variables = { QStringLiteral("e"), QStringLiteral("q") };
                    dims = { { info.effort, QLatin1String(info.effortUnit) },
                        { info.displacement(), QLatin1String(info.displacementUnit) } };
                } else if (element.kind == ElementKind::I) {
                    variables = { QStringLiteral("f"), QStringLiteral("p") };
                    dims = { { info.flow, QLatin1String(info.flowUnit) },
                        { info.momentum(), QLatin1String(info.momentumUnit) } };
                } else if (element.kind == ElementKind::R) {
                    variables = { QStringLiteral("e"), QStringLiteral("f") };
                    dims = { { info.effort, QLatin1String(info.effortUnit) },
                        { info.flow, QLatin1String(info.flowUnit) } };
                } else {
                    continue;
                }
                const qsizetype eq = lawEquals(element.law);
                if (eq < 0)
                    continue; // the equation builder reports the form
                const qsizetype output = variables.indexOf(element.law.left(eq).trimmed());
                auto parsed = expr::parse(QStringView(element.law).mid(eq + 1));
                if (output < 0 || !parsed)
                    continue;
                bool resolvable = true;
                QHash<int, QString> written; // messages show the law's own names
                const expr::Expr bound = expr::substitute(*parsed, [&](const expr::Node& n) -> expr::Expr {
                    if (n.op != expr::Op::Symbol)
                        return nullptr;
                    const qsizetype v = variables.indexOf(n.symbol);
                    if (v >= 0)
                        return expr::variable(static_cast<int>(v));
                    if (n.symbol == QLatin1String("pi"))
                        return expr::number(std::numbers::pi);
                    const int p = m_table.resolve(n.symbol, element.name);
                    if (p < 0)
                        resolvable = false;
                    written.insert(p, n.symbol);
                    return expr::parameter(std::max(p, 0));
                });
                if (!resolvable)
                    continue;
                const units::LeafDimensions leaves { [&](int i) { return m_dimensions[i]; },
                    [&](int v) -> std::optional<Dimension> {
                        return dims[static_cast<std::size_t>(v)].first;
                    } };
                const expr::LeafNames names { [&](int v) { return variables[v]; },
                    [&](int i) { return written.value(i); } };
                const auto inferred = units::inferDimension(bound, leaves, names);
                const Subject where = Subject::element(element.name);
                if (!inferred) {
                    for (const auto& e : inferred.errors())
                        problems.error(where, QStringLiteral("law '%1': %2").arg(element.law, e.message));
                } else if (inferred->known
                    && inferred->dimension != dims[static_cast<std::size_t>(output)].first) {
                    problems.error(where,
                        QStringLiteral("law '%1': expected %2 for %3 (%4), got %5")
                            .arg(element.law, dims[static_cast<std::size_t>(output)].second,
                                variables[output], QLatin1String(info.name),
                                units::describe(inferred->dimension)));
                }
            }
        }

        // The '=' of "e = ...", not one of '==', '<=', '>=', '!='.
        static qsizetype lawEquals(const QString& text)
        {
            for (qsizetype i = 0; i < text.size(); ++i) {
                if (text[i] != QLatin1Char('='))
                    continue;
                const QChar prev = i > 0 ? text[i - 1] : QChar();
                const QChar next = i + 1 < text.size() ? text[i + 1] : QChar();
                if (next == QLatin1Char('=') || prev == QLatin1Char('=') || prev == QLatin1Char('<')
                    || prev == QLatin1Char('>') || prev == QLatin1Char('!'))
                    continue;
                return i;
            }
            return -1;
        }

        void buildQuantities(QHash<QString, QuantityUnit>& out) const
        {
            out.insert(QStringLiteral("t"), { dim::time, QStringLiteral("s") });
            out.insert(QStringLiteral("time"), { dim::time, QStringLiteral("s") });
            const auto bondQuantities = [&](const QString& prefix, const DomainInfo& info) {
                out.insert(prefix + QStringLiteral(".e"), { info.effort, QLatin1String(info.effortUnit) });
                out.insert(prefix + QStringLiteral(".f"), { info.flow, QLatin1String(info.flowUnit) });
            };
            for (const auto& [id, bond] : m_graph.bonds) {
                const auto d = m_domains.of(id);
                if (!d)
                    continue;
                const DomainInfo& info = domainInfo(*d);
                bondQuantities(QStringLiteral("b%1").arg(id.value), info);
                if (!bond.name.isEmpty())
                    bondQuantities(bond.name, info);
                for (const PortRef* end : { &bond.from, &bond.to }) {
                    const Element* e = m_graph.element(end->element);
                    if (!e || isJunction(e->kind))
                        continue;
                    bondQuantities(
                        isTwoPort(e->kind) ? e->name + QLatin1Char('.') + end->port : e->name, info);
                    if (isStorage(e->kind)) {
                        const bool c = e->kind == ElementKind::C;
                        const QuantityUnit state { c ? info.displacement() : info.momentum(),
                            QLatin1String(c ? info.displacementUnit : info.momentumUnit) };
                        out.insert(e->name + QStringLiteral(".state"), state);
                        out.insert(e->name + (c ? QStringLiteral(".q") : QStringLiteral(".p")), state);
                    }
                }
            }
            for (const auto& [id, element] : m_graph.elements) {
                if (element.kind != ElementKind::Sensor)
                    continue;
                const QString of = element.settings.value(QStringLiteral("of"));
                const QString quantity = element.settings.value(QStringLiteral("quantity"));
                std::optional<QuantityUnit> measured;
                if (quantity == QLatin1String("state"))
                    measured = out.value(of + QStringLiteral(".state"));
                else if (const auto found = out.constFind(of
                             + (quantity.startsWith(QLatin1String("effort")) ? QStringLiteral(".e")
                                                                             : QStringLiteral(".f")));
                         found != out.constEnd())
                    measured = *found;
                if (!measured
                    || (quantity == QLatin1String("state") && !out.contains(of + QStringLiteral(".state"))))
                    continue;
                if (quantity.endsWith(QLatin1String("_integral")))
                    measured = integral(*measured, quantity.startsWith(QLatin1String("effort")));
                out.insert(element.name, *measured);
            }
        }

        // The time integral of an effort or a flow, named the way the domain names it.
        QuantityUnit integral(const QuantityUnit& q, bool effort) const
        {
            for (const auto& info : domains::kAll)
                if ((effort ? info.effort : info.flow) == q.dimension)
                    return { q.dimension * dim::time,
                        QLatin1String(effort ? info.momentumUnit : info.displacementUnit) };
            return { q.dimension * dim::time, units::describe(q.dimension * dim::time) };
        }

        void checkOutputs(const QHash<QString, QuantityUnit>& quantities, Diagnostics& problems) const
        {
            for (const auto& output : m_flat.outputs) {
                if (output.unit.trimmed().isEmpty())
                    continue;
                const auto q = quantities.constFind(output.quantity);
                auto unit = units::parse(output.unit);
                if (q == quantities.constEnd() || !unit)
                    continue;
                if (unit->dimension != q->dimension)
                    problems.error(Subject::output(output.name),
                        QStringLiteral("unit '%1' does not fit quantity '%2', which is in %3")
                            .arg(output.unit, output.quantity, q->unit));
            }
        }

        const Project& m_flat;
        const Graph& m_graph;
        const params::ParameterTable& m_table;
        std::map<std::pair<ElementId, QString>, BondId> m_portBond;
        std::map<int, ElementParameter> m_elementParameter;
        std::vector<int> m_order;
        std::vector<char> m_constant; // per entry: its expression has no leaves but numbers
        std::vector<std::optional<units::Unit>> m_declared; // per entry: its unit, if given and valid
        std::vector<std::optional<Dimension>> m_dimensions;
        DomainAssignment m_domains;
    };

} // namespace

std::optional<QuantityUnit> ModelDimensions::quantity(const QString& name) const
{
    const auto found = quantities.constFind(name);
    return found == quantities.constEnd() ? std::nullopt : std::optional<QuantityUnit>(*found);
}

ModelDimensions checkDimensions(const Project& flat, const params::ParameterTable& table)
{
    return Checker(flat, table).run();
}

} // namespace paynter
