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

// A sensor pack: a power port on a junction, two signal outputs and two inputs.
SubmodelDefinition sensorDefinition()
{
    SubmodelDefinition d;
    d.name = QStringLiteral("sensors");
    add(d.graph, make(1, ElementKind::OneJunction, QStringLiteral("w")));
    add(d.graph, make(2, ElementKind::Gain, QStringLiteral("speed")));
    add(d.graph, make(3, ElementKind::Gain, QStringLiteral("force")));
    add(d.graph, make(4, ElementKind::Constant, QStringLiteral("a")));
    add(d.graph, make(5, ElementKind::Constant, QStringLiteral("b")));
    d.ports = { { QStringLiteral("shaft"), PortKind::Power, {}, QStringLiteral("w"), {}, {} },
        { QStringLiteral("v"), PortKind::Output, {}, QStringLiteral("speed"), {}, {} },
        { QStringLiteral("F"), PortKind::Output, {}, QStringLiteral("force"), {}, {} },
        { QStringLiteral("a"), PortKind::Input, {}, QStringLiteral("a"), {}, {} },
        { QStringLiteral("b"), PortKind::Input, {}, QStringLiteral("b"), {}, {} } };
    return d;
}

// A project holding the local definition and one instance "m" (id 1) of it.
Project withInstanceOf(SubmodelDefinition definition)
{
    Project p;
    Element m = make(1, ElementKind::Submodel, QStringLiteral("m"));
    m.settings.insert(QString(kDefinitionSetting), definition.name);
    p.submodels.push_back(std::move(definition));
    add(p.graph, m);
    return p;
}

// The project's local definitions; `p` must outlive the lookup.
DefinitionLookup localLookup(const Project& p)
{
    return [&p](const Element& e) { return localDefinition(p, e); };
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
        QVERIFY(isSignalConnection(*g.element(ElementId { 4 }), {}, *g.element(ElementId { 2 }), {}, {}));
        QVERIFY(!isSignalConnection(*g.element(ElementId { 1 }), {}, *g.element(ElementId { 2 }), {}, {}));
    }

    void instancesOfferTheirDefinitionsPorts()
    {
        Project p = withInstanceOf(motorDefinition());
        add(p.graph, make(2, ElementKind::OneJunction, QStringLiteral("a")));
        add(p.graph, make(3, ElementKind::OneJunction, QStringLiteral("b")));
        add(p.graph, make(4, ElementKind::Step, QStringLiteral("s")));
        const DefinitionLookup lookup = localLookup(p);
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
        auto signal = planSignal(document.project().graph, ElementId { 4 }, {}, ElementId { 1 }, {}, lookup);
        QVERIFY(signal.ok());
        QCOMPARE(signal->inputs, std::vector<ElementId> { ElementId { 4 } });
        QCOMPARE(signal->sourcePorts, std::vector<QString> { QString() });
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
        auto feed = planSignal(g, ElementId { 1 }, {}, ElementId { 2 }, {}, {});
        QVERIFY(feed.ok());
        g.elements[ElementId { 2 }].inputs = feed->inputs;
        QCOMPARE(planSignal(g, ElementId { 3 }, {}, ElementId { 2 }, {}, {}).errorText(),
            QStringLiteral(
                "element 'drive': every signal input is connected already (1 of 1); delete one first"));
        QCOMPARE(planSignal(g, ElementId { 1 }, {}, ElementId { 2 }, {}, {}).errorText(),
            QStringLiteral("element 'drive': reads 's' already"));
        QCOMPARE(planSignal(g, ElementId { 1 }, {}, ElementId { 5 }, {}, {}).errorText(),
            QStringLiteral("element 'C1': a Capacitance takes no signal input"));
        QCOMPARE(planSignal(g, ElementId { 5 }, {}, ElementId { 4 }, {}, {}).errorText(),
            QStringLiteral("element 'C1': a Capacitance gives no signal"));
        // A sum takes any number.
        g.elements[ElementId { 4 }].inputs = { ElementId { 1 } };
        auto more = planSignal(g, ElementId { 3 }, {}, ElementId { 4 }, {}, {});
        QVERIFY(more.ok());
        QCOMPARE(more->inputs.size(), std::size_t(2));
    }

    // A signal out of an instance reads the output port the drag starts at; the reader keeps it
    // in its "inputK" setting, and the setting follows its input when an earlier one goes.
    void signalsFromAnInstanceNameTheOutputTheyRead()
    {
        Project p = withInstanceOf(sensorDefinition());
        add(p.graph, make(2, ElementKind::Sum, QStringLiteral("add")));
        add(p.graph, make(3, ElementKind::MSe, QStringLiteral("drive")));
        add(p.graph, make(4, ElementKind::Step, QStringLiteral("s")));
        const DefinitionLookup lookup = localLookup(p);
        const Element& instance = *p.graph.element(ElementId { 1 });
        const Element& drive = *p.graph.element(ElementId { 3 });
        // From an output port: a signal; from the outline of an instance with a power port: a bond.
        QVERIFY(isSignalConnection(instance, QStringLiteral("F"), drive, {}, lookup));
        QVERIFY(!isSignalConnection(instance, {}, drive, {}, lookup));
        QVERIFY(!isSignalConnection(instance, QStringLiteral("shaft"), drive, {}, lookup));
        QCOMPARE(planSignal(p.graph, ElementId { 1 }, {}, ElementId { 2 }, {}, lookup).errorText(),
            QStringLiteral("element 'm': has the outputs v, F: start the signal at one of them"));
        QCOMPARE(planSignal(p.graph, ElementId { 1 }, QStringLiteral("x"), ElementId { 2 }, {}, lookup)
                     .errorText(),
            QStringLiteral("element 'm': has no output 'x' (outputs: v, F)"));

        Document document(p);
        const Graph& graph = document.project().graph;
        for (const auto& [source, port] : { std::pair { 4u, QString() },
                 std::pair { 1u, QStringLiteral("F") }, std::pair { 1u, QStringLiteral("v") } }) {
            auto plan = planSignal(graph, ElementId { source }, port, ElementId { 2 }, {}, lookup);
            QVERIFY2(plan.ok(), qPrintable(plan.errorText()));
            QVERIFY(document.setElementInputs(ElementId { 2 }, plan->inputs, plan->sourcePorts));
        }
        QCOMPARE(
            planSignal(graph, ElementId { 1 }, QStringLiteral("F"), ElementId { 2 }, {}, lookup).errorText(),
            QStringLiteral("element 'add': reads 'm.F' already"));
        const Element& sum = *graph.element(ElementId { 2 });
        QCOMPARE(sum.settings.value(QStringLiteral("input2")), QStringLiteral("F"));
        QCOMPARE(sum.settings.value(QStringLiteral("input3")), QStringLiteral("v"));
        QCOMPARE(signalEnds(graph, sum, 1, lookup).sourcePort, QStringLiteral("F"));
        QCOMPARE(signalEnds(graph, sum, 0, lookup).sourcePort, QString());
        // The step goes: the instance's inputs move up, and the outputs they read with them.
        QVERIFY(document.removeElement(ElementId { 4 }));
        QCOMPARE(sum.inputs, (std::vector<ElementId> { ElementId { 1 }, ElementId { 1 } }));
        QCOMPARE(sum.settings.value(QStringLiteral("input1")), QStringLiteral("F"));
        QCOMPARE(sum.settings.value(QStringLiteral("input2")), QStringLiteral("v"));
        QVERIFY(!sum.settings.contains(QStringLiteral("input3")));
    }

    // An instance's inputs are read in the order of its ports, so a drag to one of them must
    // feed the next free one; the drawn line ends at that port.
    void anInstancesInputsAreFedInOrder()
    {
        Project p = withInstanceOf(sensorDefinition());
        add(p.graph, make(2, ElementKind::Step, QStringLiteral("s")));
        const DefinitionLookup lookup = localLookup(p);
        QVERIFY(isSignalConnection(*p.graph.element(ElementId { 2 }), {}, *p.graph.element(ElementId { 1 }),
            QStringLiteral("b"), lookup));
        QCOMPARE(planSignal(p.graph, ElementId { 2 }, {}, ElementId { 1 }, QStringLiteral("b"), lookup)
                     .errorText(),
            QStringLiteral("element 'm': input 'b' is not next; its inputs are connected in order, and the "
                           "next is 'a'"));
        auto plan = planSignal(p.graph, ElementId { 2 }, {}, ElementId { 1 }, QStringLiteral("a"), lookup);
        QVERIFY2(plan.ok(), qPrintable(plan.errorText()));
        p.graph.elements[ElementId { 1 }].setInputs(plan->inputs, plan->sourcePorts);
        const Element& instance = *p.graph.element(ElementId { 1 });
        QCOMPARE(signalEnds(p.graph, instance, 0, lookup).inputPort, QStringLiteral("a"));
        QCOMPARE(planSignal(p.graph, ElementId { 2 }, {}, ElementId { 1 }, QStringLiteral("a"), lookup)
                     .errorText(),
            QStringLiteral("element 'm': reads 's' already"));
    }
};

QTEST_GUILESS_MAIN(TestConnectionPlan)
#include "test_connection_plan.moc"
