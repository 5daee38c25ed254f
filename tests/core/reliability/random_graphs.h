#pragma once
// Random bond graphs for the property tests in this folder: "wild" ones drawn from every
// element kind with random connections, names, parameters, laws and settings (almost all
// invalid), and valid junction trees with two-ports, sources and signal blocks that a
// mutation then breaks in one of the ways people break models.
#include "core/model/element_kind.h"
#include "core/model/project.h"

#include <QStringList>

#include <random>

namespace paynter::test {

class GraphBuilder {
public:
    Project project;

    ElementId add(ElementKind kind, const QString& name, QMap<QString, QString> parameters = {},
        std::vector<ElementId> inputs = {}, QMap<QString, QString> settings = {})
    {
        Element e;
        e.id = ElementId { m_nextElement++ };
        e.kind = kind;
        e.name = name;
        e.parameters = std::move(parameters);
        e.inputs = std::move(inputs);
        e.settings = std::move(settings);
        project.graph.elements[e.id] = e;
        return e.id;
    }

    BondId bond(ElementId from, const QString& fromPort, ElementId to, const QString& toPort)
    {
        const BondId id { m_nextBond++ };
        project.graph.bonds[id] = Bond { id, QString(), PortRef { from, fromPort }, PortRef { to, toPort } };
        return id;
    }
    BondId bond(ElementId from, ElementId to)
    {
        return bond(from, QStringLiteral("p"), to, QStringLiteral("p"));
    }

    std::uint32_t nextElement() const { return m_nextElement; }

private:
    std::uint32_t m_nextElement = 1;
    std::uint32_t m_nextBond = 1;
};

inline std::vector<ElementKind> allKinds()
{
    std::vector<ElementKind> kinds;
    for (const QString& name : allTypeNames())
        kinds.push_back(*kindFromTypeName(name));
    return kinds;
}

// Expressions people (and corrupted files) write: fine numbers, zero and negative values,
// overflow, division by zero, NaN, unknown and self references, syntax errors.
inline const QStringList& expressionPool()
{
    static const QStringList pool = { QStringLiteral("1"), QStringLiteral("0.5"), QStringLiteral("2e-3"),
        QStringLiteral("0"), QStringLiteral("-1"), QStringLiteral("1e308*10"), QStringLiteral("1/0"),
        QStringLiteral("sqrt(-1)"), QStringLiteral("log(0)"), QStringLiteral("nan"), QStringLiteral("inf"),
        QStringLiteral("k"), QStringLiteral("k*2"), QStringLiteral("nobody"), QStringLiteral("E0.C"),
        QStringLiteral("((1"), QStringLiteral("1 +"), QStringLiteral("if(k > 1, 1, 2)"), QStringLiteral("t"),
        QStringLiteral("pi"), QStringLiteral("1e-300"), QStringLiteral("1e300"), QStringLiteral(""),
        QStringLiteral("a"), QStringLiteral("2^1000"), QStringLiteral("sin("), QStringLiteral("1,2") };
    return pool;
}

inline const QStringList& lawPool()
{
    static const QStringList pool = { QString(), QString(), QStringLiteral("e = q/C"),
        QStringLiteral("e = q/C + q^3"), QStringLiteral("f = e/R"), QStringLiteral("e = R*f*abs(f)"),
        QStringLiteral("f = p/I"), QStringLiteral("q = e"), QStringLiteral("garbage"), QStringLiteral("e ="),
        QStringLiteral("e = x"), QStringLiteral("f = sin(p)"), QStringLiteral("e = 1/0"),
        QStringLiteral("e = e"), QStringLiteral("f = exp(e)"), QStringLiteral("e = q/C; f = 1") };
    return pool;
}

class RandomGraphs {
public:
    explicit RandomGraphs(std::uint32_t seed)
        : m_rng(seed)
    {
    }

    int uniform(int low, int high) { return std::uniform_int_distribution<int>(low, high)(m_rng); }
    bool chance(double p) { return std::bernoulli_distribution(p)(m_rng); }
    template <typename List> const auto& pick(const List& list)
    {
        return list[uniform(0, static_cast<int>(list.size()) - 1)];
    }
    QString number()
    {
        return QString::number(std::uniform_real_distribution<double>(0.2, 5.0)(m_rng), 'g', 17);
    }

    // Any kinds, any connections: almost all invalid.
    Project wild()
    {
        GraphBuilder g;
        randomGlobals(g);
        static const std::vector<ElementKind> kinds = allKinds();
        const int count = uniform(0, 14);
        for (int i = 0; i < count; ++i) {
            const ElementKind kind = pick(kinds);
            QString name = QStringLiteral("E%1").arg(i);
            if (chance(0.05))
                name = pick(QStringList { QStringLiteral("E0"), QStringLiteral("1x"), QString(),
                    QStringLiteral("a b"), QStringLiteral("t"), QStringLiteral("k") });
            QMap<QString, QString> parameters;
            for (const auto& spec : kindInfo(kind).parameters)
                if (chance(0.7))
                    parameters.insert(spec.name, randomExpression());
            if (chance(0.05))
                parameters.insert(QStringLiteral("zz"), QStringLiteral("1"));
            std::vector<ElementId> inputs;
            const int inputCount = chance(0.5) ? uniform(0, 3) : std::max(0, kindInfo(kind).signalInputs);
            for (int k = 0; k < inputCount; ++k)
                inputs.push_back(ElementId { static_cast<std::uint32_t>(uniform(1, count + 2)) });
            const ElementId id = g.add(kind, name, parameters, inputs, randomSettings(kind, count));
            Element& e = g.project.graph.elements[id];
            if (isStorage(kind) || kind == ElementKind::R)
                e.law = pick(lawPool());
            if (kind == ElementKind::Table)
                e.table = randomTable();
        }
        const int bonds = uniform(0, 16);
        for (int b = 0; b < bonds; ++b) {
            const auto end = [&] {
                const std::uint32_t id
                    = chance(0.05) ? 999u : static_cast<std::uint32_t>(uniform(1, std::max(1, count)));
                const Element* e = g.project.graph.element(ElementId { id });
                QString port = QStringLiteral("p");
                if (e && chance(0.9)) {
                    const QStringList ports = portNames(e->kind);
                    port = ports.isEmpty() ? QStringLiteral("p") : pick(ports);
                } else if (chance(0.5)) {
                    port = pick(QStringList {
                        QStringLiteral("p1"), QStringLiteral("p2"), QStringLiteral("x"), QString() });
                }
                return PortRef { ElementId { id }, port };
            };
            const PortRef from = end(), to = end();
            g.bond(from.element, from.port, to.element, to.port);
        }
        randomOutputs(g);
        return std::move(g.project);
    }

    // A valid model: a tree of junctions, some links through TF or GY, one or two sources
    // (possibly modulated by a signal block), C, I and R leaves. It may still fail
    // causality (two sources can conflict), which is then a finding the caller expects.
    Project tree()
    {
        GraphBuilder g;
        g.project.parameters = { { QStringLiteral("k"), number(), QString(), QString() } };
        std::vector<ElementId> junctions;
        const int count = uniform(1, 6);
        for (int j = 0; j < count; ++j) {
            junctions.push_back(g.add(chance(0.5) ? ElementKind::ZeroJunction : ElementKind::OneJunction,
                QStringLiteral("J%1").arg(j)));
            if (j == 0)
                continue;
            const ElementId parent = junctions[uniform(0, j - 1)];
            if (chance(0.3)) {
                const bool gyrator = chance(0.5);
                const ElementId two
                    = g.add(gyrator ? ElementKind::GY : ElementKind::TF, QStringLiteral("T%1").arg(j),
                        { { gyrator ? QStringLiteral("r") : QStringLiteral("n"), number() } });
                g.bond(parent, QStringLiteral("p"), two, QStringLiteral("p1"));
                g.bond(two, QStringLiteral("p2"), junctions.back(), QStringLiteral("p"));
            } else {
                chance(0.5) ? g.bond(parent, junctions.back()) : g.bond(junctions.back(), parent);
            }
        }
        const int sources = chance(0.8) ? 1 : 2;
        for (int s = 0; s < sources; ++s) {
            const QString name = QStringLiteral("S%1").arg(s);
            ElementId source;
            if (chance(0.3)) {
                const ElementId signal = g.add(ElementKind::Sine, name + QStringLiteral("_u"),
                    { { QStringLiteral("amplitude"), number() },
                        { QStringLiteral("frequency"), QStringLiteral("2") } });
                source = g.add(chance(0.5) ? ElementKind::MSe : ElementKind::MSf, name, {}, { signal });
            } else {
                const bool effort = chance(0.5);
                source = g.add(effort ? ElementKind::Se : ElementKind::Sf, name,
                    { { effort ? QStringLiteral("effort") : QStringLiteral("flow"), number() } });
            }
            chance(0.7) ? g.bond(source, pick(junctions)) : g.bond(pick(junctions), source);
        }
        int leaves = 0;
        for (const ElementId j : junctions)
            for (int c = uniform(1, 3); c > 0; --c) {
                const QString name = QStringLiteral("E%1").arg(leaves++);
                const int kind = uniform(0, 2);
                const ElementId e = kind == 0
                    ? g.add(ElementKind::C, name, { { QStringLiteral("C"), number() } })
                    : kind == 1 ? g.add(ElementKind::I, name, { { QStringLiteral("I"), number() } })
                                : g.add(ElementKind::R, name,
                                    { { QStringLiteral("R"), QStringLiteral("k*") + number() } });
                chance(0.5) ? g.bond(j, e) : g.bond(e, j);
            }
        for (const auto& [id, e] : g.project.graph.elements)
            if (isStorage(e.kind))
                g.project.outputs.push_back({ e.name, e.name + QStringLiteral(".state"), QString() });
        return std::move(g.project);
    }

    // One of the ways people break a model, applied to a valid one. Returns its name.
    QString mutate(Project& p)
    {
        auto& elements = p.graph.elements;
        auto& bonds = p.graph.bonds;
        const auto anyElement = [&]() -> Element& {
            return std::next(elements.begin(), uniform(0, static_cast<int>(elements.size()) - 1))->second;
        };
        const auto anyBond = [&]() -> Bond& {
            return std::next(bonds.begin(), uniform(0, static_cast<int>(bonds.size()) - 1))->second;
        };
        const BondId newBond = p.graph.nextBondId();
        switch (uniform(0, 11)) {
        case 0:
            if (bonds.empty())
                break;
            anyBond().to.element = ElementId { 9999 };
            return QStringLiteral("dangling bond end");
        case 1: {
            Element& e = anyElement();
            const ElementId other = anyElement().id;
            bonds[newBond] = Bond { newBond, QString(), PortRef { e.id, QStringLiteral("p") },
                PortRef { other, QStringLiteral("p") } };
            return QStringLiteral("extra bond (wrong arity or self bond)");
        }
        case 2:
            if (bonds.empty())
                break;
            bonds.erase(anyBond().id);
            return QStringLiteral("missing bond (open port)");
        case 3: {
            // A second source on a junction that another source already drives.
            Element s;
            s.id = p.graph.nextElementId();
            s.kind = chance(0.5) ? ElementKind::Se : ElementKind::Sf;
            s.name = QStringLiteral("Sx");
            const ElementId target = bonds.empty() ? anyElement().id : anyBond().to.element;
            elements[s.id] = s;
            bonds[newBond] = Bond { newBond, QString(), PortRef { s.id, QStringLiteral("p") },
                PortRef { target, QStringLiteral("p") } };
            return QStringLiteral("conflicting source");
        }
        case 4: {
            Element& e = anyElement();
            const auto& specs = kindInfo(e.kind).parameters;
            e.parameters.insert(specs.empty() ? QStringLiteral("zz") : pick(specs).name, randomExpression());
            return QStringLiteral("garbage parameter");
        }
        case 5: {
            Element& e = anyElement();
            e.law = pick(lawPool());
            return QStringLiteral("random law");
        }
        case 6:
            if (bonds.empty())
                break;
            anyBond().from.port = pick(
                QStringList { QStringLiteral("p1"), QStringLiteral("p2"), QStringLiteral("x"), QString() });
            return QStringLiteral("wrong port");
        case 7: {
            static const std::vector<ElementKind> kinds = allKinds();
            anyElement().kind = pick(kinds);
            return QStringLiteral("changed kind");
        }
        case 8: {
            Element& e = anyElement();
            e.inputs.push_back(chance(0.5) ? e.id : ElementId { 9999 });
            return QStringLiteral("bad signal input");
        }
        case 9:
            if (bonds.empty())
                break;
            std::swap(anyBond().from, anyBond().to);
            return QStringLiteral("swapped bond ends");
        case 10:
            p.parameters.push_back({ QStringLiteral("k"), QStringLiteral("k"), QString(), QString() });
            return QStringLiteral("duplicate, self-referencing parameter");
        case 11: {
            Element& e = anyElement();
            e.name = e.name == QStringLiteral("J0") ? QStringLiteral("E0") : QStringLiteral("J0");
            return QStringLiteral("duplicate name");
        }
        }
        anyElement().parameters.insert(QStringLiteral("zz"), QStringLiteral("1/0"));
        return QStringLiteral("unknown parameter");
    }

private:
    std::mt19937 m_rng;

    QString randomExpression() { return chance(0.5) ? number() : pick(expressionPool()); }

    void randomGlobals(GraphBuilder& g)
    {
        if (chance(0.7))
            g.project.parameters.push_back({ QStringLiteral("k"), randomExpression(),
                chance(0.2) ? QStringLiteral("N/m") : QString(), QString() });
        if (chance(0.2)) {
            g.project.parameters.push_back(
                { QStringLiteral("a"), QStringLiteral("b"), QString(), QString() });
            g.project.parameters.push_back({ QStringLiteral("b"),
                chance(0.5) ? QStringLiteral("a") : QStringLiteral("1"), QString(), QString() });
        }
        if (chance(0.1))
            g.project.parameters.push_back(
                { QStringLiteral("u"), QStringLiteral("1"), QStringLiteral("furlong"), QString() });
    }

    QMap<QString, QString> randomSettings(ElementKind kind, int count)
    {
        QMap<QString, QString> settings;
        if (kind == ElementKind::Sensor) {
            settings.insert(QStringLiteral("of"),
                chance(0.8) ? QStringLiteral("E%1").arg(uniform(0, std::max(0, count)))
                            : QStringLiteral("b1"));
            settings.insert(QStringLiteral("quantity"),
                pick(QStringList { QStringLiteral("effort"), QStringLiteral("flow"), QStringLiteral("state"),
                    QStringLiteral("flow_integral"), QStringLiteral("garbage"), QString() }));
        } else if (kind == ElementKind::Sum) {
            settings.insert(QStringLiteral("signs"),
                pick(QStringList {
                    QStringLiteral("+-"), QStringLiteral("++"), QStringLiteral("x"), QString() }));
        } else if (kind == ElementKind::Chirp) {
            settings.insert(QStringLiteral("mode"),
                pick(QStringList { QStringLiteral("linear"), QStringLiteral("log"), QStringLiteral("zzz") }));
        } else if (isSubmodelInstance(kind)) {
            settings.insert(
                QStringLiteral("definition"), pick(QStringList { QStringLiteral("nothing"), QString() }));
        }
        return settings;
    }

    std::vector<std::pair<double, double>> randomTable()
    {
        std::vector<std::pair<double, double>> table;
        double t = 0.0;
        for (int k = uniform(0, 4); k > 0; --k) {
            t += chance(0.8) ? 0.1 : -0.1; // sometimes decreasing: invalid
            table.emplace_back(t, std::uniform_real_distribution<double>(-1, 1)(m_rng));
        }
        return table;
    }

    void randomOutputs(GraphBuilder& g)
    {
        for (int k = uniform(0, 3); k > 0; --k)
            g.project.outputs.push_back({ QStringLiteral("o%1").arg(k),
                pick(QStringList { QStringLiteral("E0.e"), QStringLiteral("E1.state"), QStringLiteral("b1.f"),
                    QStringLiteral("E2"), QStringLiteral("t"), QStringLiteral("nothing.e") }),
                QString() });
    }
};

} // namespace paynter::test
