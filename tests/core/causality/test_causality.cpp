// SCAP on small graphs whose causality is known by hand, and conflicts with messages.
#include "core/causality/causality.h"
#include "core/model/validation.h"
#include "support/project_support.h"

#include <QTest>

using namespace paynter;

namespace {

Element makeElement(std::uint32_t id, ElementKind kind, const QString& name)
{
    Element e;
    e.id = ElementId { id };
    e.kind = kind;
    e.name = name;
    return e;
}

void addBond(Graph& g, std::uint32_t id, std::uint32_t from, std::uint32_t to,
    const QString& fromPort = QStringLiteral("p"), const QString& toPort = QStringLiteral("p"))
{
    g.bonds[BondId { id }] = Bond { BondId { id }, QString(), PortRef { ElementId { from }, fromPort },
        PortRef { ElementId { to }, toPort } };
}

void add(Graph& g, Element e)
{
    g.elements[e.id] = std::move(e);
}

} // namespace

class TestCausality : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rcCircuitIsIntegral()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/rc-circuit.bgproj"));
        auto a = causality::assign(p.graph);
        QVERIFY2(a.ok(), qPrintable(a.errorText()));
        QCOMPARE(a->integralStorage.size(), std::size_t(1));
        QVERIFY(a->derivativeStorage.empty());
        // The source sets the effort of its bond; the capacitor sets the effort of its own.
        QVERIFY(a->setsEffort(BondId { 1 }, causality::End::Tail));
        QVERIFY(a->setsEffort(BondId { 3 }, causality::End::Head));
        // Source and capacitor both set an effort on the 1-junction, so the resistor must set its flow.
        QVERIFY(a->setsEffort(BondId { 2 }, causality::End::Tail));
        QCOMPARE(a->strokeEnd(BondId { 1 }), causality::End::Head);
    }

    void coupledMassesGiveOneDerivative()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/coupled-masses.bgproj"));
        auto a = causality::assign(p.graph);
        QVERIFY2(a.ok(), qPrintable(a.errorText()));
        QCOMPARE(a->integralStorage.size(), std::size_t(1));
        QCOMPARE(a->derivativeStorage.size(), std::size_t(1));
    }

    void dcMotorPropagatesThroughGyrator()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/dc-motor.bgproj"));
        auto a = causality::assign(p.graph);
        QVERIFY2(a.ok(), qPrintable(a.errorText()));
        QCOMPARE(a->integralStorage.size(), std::size_t(2));
        QVERIFY(a->derivativeStorage.empty());
        // Gyrator: either both ports set effort or neither.
        QCOMPARE(a->setsEffort(BondId { 4 }, causality::End::Head),
            a->setsEffort(BondId { 5 }, causality::End::Tail));
    }

    void twoEffortSourcesOnZeroJunctionConflict()
    {
        Graph g;
        add(g, makeElement(1, ElementKind::Se, QStringLiteral("Va")));
        add(g, makeElement(2, ElementKind::Se, QStringLiteral("Vb")));
        add(g, makeElement(3, ElementKind::ZeroJunction, QStringLiteral("node")));
        add(g, makeElement(4, ElementKind::R, QStringLiteral("R1")));
        addBond(g, 1, 1, 3);
        addBond(g, 2, 2, 3);
        addBond(g, 3, 3, 4);
        QVERIFY(!validateStructure(g).hasErrors());
        auto a = causality::assign(g);
        QVERIFY(!a.ok());
        const QString text = a.errorText();
        QVERIFY2(text.contains(QStringLiteral("element 'node'")), qPrintable(text));
        QVERIFY2(
            text.contains(QStringLiteral("'Va'")) && text.contains(QStringLiteral("'Vb'")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("causality conflict")), qPrintable(text));
    }

    void twoFlowSourcesOnOneJunctionConflict()
    {
        Graph g;
        add(g, makeElement(1, ElementKind::Sf, QStringLiteral("Ia")));
        add(g, makeElement(2, ElementKind::Sf, QStringLiteral("Ib")));
        add(g, makeElement(3, ElementKind::OneJunction, QStringLiteral("series")));
        add(g, makeElement(4, ElementKind::C, QStringLiteral("C1")));
        addBond(g, 1, 1, 3);
        addBond(g, 2, 2, 3);
        addBond(g, 3, 3, 4);
        auto a = causality::assign(g);
        QVERIFY(!a.ok());
        const QString text = a.errorText();
        QVERIFY2(text.contains(QStringLiteral("element 'series'")) && text.contains(QStringLiteral("'Ia'"))
                && text.contains(QStringLiteral("'Ib'")),
            qPrintable(text));
    }

    void transformerChainKeepsIntegralCausality()
    {
        // Se -> 1 -> TF -> 1 -> I, C: the TF passes the causality through.
        Graph g;
        add(g, makeElement(1, ElementKind::Se, QStringLiteral("S")));
        add(g, makeElement(2, ElementKind::OneJunction, QStringLiteral("j1")));
        add(g, makeElement(3, ElementKind::TF, QStringLiteral("lever")));
        add(g, makeElement(4, ElementKind::OneJunction, QStringLiteral("j2")));
        add(g, makeElement(5, ElementKind::I, QStringLiteral("m")));
        add(g, makeElement(6, ElementKind::C, QStringLiteral("k")));
        addBond(g, 1, 1, 2);
        addBond(g, 2, 2, 3, QStringLiteral("p"), QStringLiteral("p1"));
        addBond(g, 3, 3, 4, QStringLiteral("p2"), QStringLiteral("p"));
        addBond(g, 4, 4, 5);
        addBond(g, 5, 4, 6);
        auto a = causality::assign(g);
        QVERIFY2(a.ok(), qPrintable(a.errorText()));
        QCOMPARE(a->integralStorage.size(), std::size_t(2));
    }

    void unconnectedPortIsReported()
    {
        Graph g;
        add(g, makeElement(1, ElementKind::Se, QStringLiteral("S")));
        add(g, makeElement(2, ElementKind::TF, QStringLiteral("T")));
        addBond(g, 1, 1, 2, QStringLiteral("p"), QStringLiteral("p1"));
        const auto d = validateStructure(g);
        QVERIFY(d.hasErrors());
        QVERIFY2(d.toString().contains(QStringLiteral("element 'T': port p2 is not connected")),
            qPrintable(d.toString()));
    }
};

QTEST_GUILESS_MAIN(TestCausality)
#include "test_causality.moc"
