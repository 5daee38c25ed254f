// Which ports a drawn bond takes and which input a drawn signal feeds (core/model/connection_plan),
// without a window: defaults by power direction, ports asked for by name, taken ports refused
// with the element's name, submodel instances' ports from their definition.
#include "core/model/connection_plan.h"
#include "core/model/document.h"

#include <QTest>

using namespace paynter;

namespace {

Element make(std::uint32_t id, ElementKind kind, const QString& name)
{
    Element e;
    e.id = ElementId { id };
    e.kind = kind;
    e.name = name;
    return e;
}

void add(Graph& graph, Element e)
{
    graph.elements.emplace(e.id, std::move(e));
}

void addBond(Graph& graph, std::uint32_t id, PortRef from, PortRef to)
{
    Bond b;
    b.id = BondId { id };
    b.from = std::move(from);
    b.to = std::move(to);
    graph.bonds.emplace(b.id, b);
}

// A definition with a power port on a junction ("shaft"), one on a C ("wall") and an input.
SubmodelDefinition motorDefinition()
{
    SubmodelDefinition d;
    d.name = QStringLiteral("motor");
    add(d.graph, make(1, ElementKind::OneJunction, QStringLiteral("w")));
    add(d.graph, make(2, ElementKind::C, QStringLiteral("k")));
    add(d.graph, make(3, ElementKind::Constant, QStringLiteral("u")));
    d.ports = { { QStringLiteral("shaft"), PortKind::Power, {}, QStringLiteral("w"), {}, {} },
        { QStringLiteral("wall"), PortKind::Power, {}, QStringLiteral("k"), {}, {} },
        { QStringLiteral("u"), PortKind::Input, {}, QStringLiteral("u"), {}, {} } };
    return d;
}

} // namespace

class TestConnectionPlan : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void twoPortsTakePowerInAtP1AndOutAtP2()
    {
        Graph g;
        add(g, make(1, ElementKind::ZeroJunction, QStringLiteral("u")));
        add(g, make(2, ElementKind::TF, QStringLiteral("T")));
        add(g, make(3, ElementKind::OneJunction, QStringLiteral("x")));
        auto in = planBond(g, ElementId { 1 }, {}, ElementId { 2 }, {}, {});
        QVERIFY2(in.ok(), qPrintable(in.errorText()));
        QCOMPARE(in->from.port, QStringLiteral("p"));
        QCOMPARE(in->to.port, QStringLiteral("p1"));
        auto out = planBond(g, ElementId { 2 }, {}, ElementId { 3 }, {}, {});
        QVERIFY(out.ok());
        QCOMPARE(out->from.port, QStringLiteral("p2"));
        // p1 bonded: a second bond into T takes p2, the one left.
        addBond(g, 1, { ElementId { 1 }, QStringLiteral("p") }, { ElementId { 2 }, QStringLiteral("p1") });
        auto second = planBond(g, ElementId { 3 }, {}, ElementId { 2 }, {}, {});
        QVERIFY(second.ok());
        QCOMPARE(second->to.port, QStringLiteral("p2"));
        // A port asked for by name is not swapped: p1 is taken.
        auto asked = planBond(g, ElementId { 3 }, {}, ElementId { 2 }, QStringLiteral("p1"), {});
        QVERIFY(!asked.ok());
        QCOMPARE(asked.errorText(),
            QStringLiteral(
                "element 'T': port 'p1' is bonded already; a port takes one bond (a junction any number)"));
        addBond(g, 2, { ElementId { 2 }, QStringLiteral("p2") }, { ElementId { 3 }, QStringLiteral("p") });
        auto full = planBond(g, ElementId { 1 }, {}, ElementId { 2 }, {}, {});
        QCOMPARE(
            full.errorText(), QStringLiteral("element 'T': every power port (p1, p2) is bonded already"));
    }

    void oneTakesOneBondAJunctionMany()
    {
        Graph g;
        add(g, make(1, ElementKind::Se, QStringLiteral("E")));
        add(g, make(2, ElementKind::OneJunction, QStringLiteral("i")));
        add(g, make(3, ElementKind::C, QStringLiteral("C1")));
        add(g, make(4, ElementKind::Step, QStringLiteral("s")));
        addBond(g, 1, { ElementId { 1 }, QStringLiteral("p") }, { ElementId { 2 }, QStringLiteral("p") });
        QCOMPARE(planBond(g, ElementId { 1 }, {}, ElementId { 3 }, {}, {}).errorText(),
            QStringLiteral("element 'E': is bonded already: a one-port takes one bond"));
        QVERIFY(planBond(g, ElementId { 2 }, {}, ElementId { 3 }, {}, {}).ok());
        QCOMPARE(planBond(g, ElementId { 2 }, {}, ElementId { 2 }, {}, {}).errorText(),
            QStringLiteral("element 'i': cannot be bonded to itself"));
        QCOMPARE(planBond(g, ElementId { 4 }, {}, ElementId { 2 }, {}, {}).errorText(),
            QStringLiteral(
                "element 's': a signal block has no power port; draw a signal connection instead"));
        QVERIFY(isSignalConnection(*g.element(ElementId { 4 }), *g.element(ElementId { 2 })));
        QVERIFY(!isSignalConnection(*g.element(ElementId { 1 }), *g.element(ElementId { 2 })));
    }

    void instancesOfferTheirDefinitionsPorts()
    {
        Project p;
        p.submodels.push_back(motorDefinition());
        Element m = make(1, ElementKind::Submodel, QStringLiteral("m"));
        m.settings.insert(QString(kDefinitionSetting), QStringLiteral("motor"));
        add(p.graph, m);
        add(p.graph, make(2, ElementKind::OneJunction, QStringLiteral("a")));
        add(p.graph, make(3, ElementKind::OneJunction, QStringLiteral("b")));
        add(p.graph, make(4, ElementKind::Step, QStringLiteral("s")));
        const DefinitionLookup lookup = [&](const Element& e) { return localDefinition(p, e); };
        QCOMPARE(powerPorts(*p.graph.element(ElementId { 1 }), lookup),
            (QStringList { QStringLiteral("shaft"), QStringLiteral("wall") }));
        auto first = planBond(p.graph, ElementId { 1 }, {}, ElementId { 2 }, {}, lookup);
        QVERIFY(first.ok());
        QCOMPARE(first->from.port, QStringLiteral("shaft"));
        // The Document takes an instance's port by name.
        Document document(p);
        QVERIFY(document.addBond(*first).valid());
        // "shaft" leads to a junction inside: it takes a second bond; "wall" (a C) only one.
        auto again = planBond(
            document.project().graph, ElementId { 1 }, QStringLiteral("shaft"), ElementId { 3 }, {}, lookup);
        QVERIFY2(again.ok(), qPrintable(again.errorText()));
        auto wall = planBond(
            document.project().graph, ElementId { 3 }, {}, ElementId { 1 }, QStringLiteral("wall"), lookup);
        QVERIFY(wall.ok());
        QVERIFY(document.addBond(*wall).valid());
        QVERIFY(!planBond(
            document.project().graph, ElementId { 2 }, {}, ElementId { 1 }, QStringLiteral("wall"), lookup)
                     .ok());
        QCOMPARE(planBond(document.project().graph, ElementId { 2 }, {}, ElementId { 1 },
                     QStringLiteral("nope"), lookup)
                     .errorText(),
            QStringLiteral("element 'm': has no power port 'nope' (ports: shaft, wall)"));
        // Its input port takes a signal.
        auto signal = planSignal(document.project().graph, ElementId { 4 }, ElementId { 1 }, lookup);
        QVERIFY(signal.ok());
        QCOMPARE(*signal, std::vector<ElementId> { ElementId { 4 } });
        // Without its definition an instance has no ports, and says so.
        QVERIFY(!planBond(p.graph, ElementId { 1 }, {}, ElementId { 2 }, {}, {}).ok());
    }

    void signalsFeedFreeInputs()
    {
        Graph g;
        add(g, make(1, ElementKind::Step, QStringLiteral("s")));
        add(g, make(2, ElementKind::MSe, QStringLiteral("drive")));
        add(g, make(3, ElementKind::Sine, QStringLiteral("w")));
        add(g, make(4, ElementKind::Sum, QStringLiteral("add")));
        add(g, make(5, ElementKind::C, QStringLiteral("C1")));
        auto feed = planSignal(g, ElementId { 1 }, ElementId { 2 }, {});
        QVERIFY(feed.ok());
        g.elements[ElementId { 2 }].inputs = *feed;
        QCOMPARE(planSignal(g, ElementId { 3 }, ElementId { 2 }, {}).errorText(),
            QStringLiteral(
                "element 'drive': every signal input is connected already (1 of 1); delete one first"));
        QCOMPARE(planSignal(g, ElementId { 1 }, ElementId { 2 }, {}).errorText(),
            QStringLiteral("element 'drive': reads 's' already"));
        QCOMPARE(planSignal(g, ElementId { 1 }, ElementId { 5 }, {}).errorText(),
            QStringLiteral("element 'C1': a Capacitance takes no signal input"));
        QCOMPARE(planSignal(g, ElementId { 5 }, ElementId { 4 }, {}).errorText(),
            QStringLiteral("element 'C1': a Capacitance gives no signal"));
        // A sum takes any number.
        g.elements[ElementId { 4 }].inputs = { ElementId { 1 } };
        auto more = planSignal(g, ElementId { 3 }, ElementId { 4 }, {});
        QVERIFY(more.ok());
        QCOMPARE(more->size(), std::size_t(2));
    }
};

QTEST_GUILESS_MAIN(TestConnectionPlan)
#include "test_connection_plan.moc"
