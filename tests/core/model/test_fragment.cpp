// Copy and paste of part of a graph (core/model/fragment): what is carried, how names and ids
// are made fresh, and what is mapped or dropped, on the mass-spring-damper example.
#include "support/project_support.h"

#include "core/io/project_format.h"
#include "core/model/fragment.h"
#include "core/model/submodel.h"

#include <QTest>

#include <set>

using namespace paynter;

namespace {

ElementId named(const Project& p, const char* name)
{
    const Element* e = p.graph.elementByName(QString::fromLatin1(name));
    return e ? e->id : ElementId {};
}

const Element* pastedNamed(const PastePlan& plan, const char* name)
{
    for (const Element& e : plan.elements)
        if (e.name == QLatin1String(name))
            return &e;
    return nullptr;
}

} // namespace

class TestFragment : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void carriesTheChosenElementsAndTheBondsBetweenThem()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const ElementId mass = named(p, "mass"), node = named(p, "v_mass"), spring = named(p, "spring");
        const Project fragment = fragmentOf(p, { mass, node, spring });
        QCOMPARE(fragment.graph.elements.size(), std::size_t(3));
        for (const auto& [id, bond] : fragment.graph.bonds) {
            QVERIFY(fragment.graph.element(bond.from.element));
            QVERIFY(fragment.graph.element(bond.to.element));
        }
        std::size_t inside = 0;
        for (const auto& [id, bond] : p.graph.bonds)
            inside += fragment.graph.element(bond.from.element) && fragment.graph.element(bond.to.element);
        QCOMPARE(fragment.graph.bonds.size(), inside);
        QVERIFY(inside >= 2);
        // It is a project: written and read back, it is the same graph.
        auto back = io::readProject(io::writeProject(fragment), QStringLiteral("clipboard"));
        QVERIFY2(back.ok(), qPrintable(back.errorText()));
        QCOMPARE(back->graph, fragment.graph);
    }

    void pastedCopiesGetFreshIdsNamesAndPositions()
    {
        const Project p = test::loadExample(QStringLiteral("projects/examples/mass-spring-damper.bgproj"));
        const ElementId mass = named(p, "mass"), node = named(p, "v_mass"), spring = named(p, "spring");
        const Project fragment = fragmentOf(p, { mass, node, spring });
        const ElementId first { p.graph.nextElementId().value + 5 }; // the document may have given out more
        const BondId firstBond { p.graph.nextBondId().value + 7 };
        const PastePlan plan = planPaste(p, fragment, QPointF(20, 40), first, firstBond);
        QCOMPARE(plan.elements.size(), std::size_t(3));
        QCOMPARE(plan.bonds.size(), fragment.graph.bonds.size());
        QVERIFY(plan.notes.isEmpty());
        std::set<ElementId> ids;
        for (const Element& e : plan.elements) {
            QVERIFY(e.id >= first);
            QVERIFY(!p.graph.elementByName(e.name)); // no name taken
            ids.insert(e.id);
        }
        QCOMPARE(ids.size(), std::size_t(3));
        // "mass" -> "mass_2" (no number to count on), numbered names count on.
        QVERIFY(pastedNamed(plan, "mass_2"));
        QCOMPARE(pastedNamed(plan, "mass_2")->position, p.graph.element(mass)->position + QPointF(20, 40));
        for (const Bond& b : plan.bonds) {
            QVERIFY(b.id >= firstBond);
            QVERIFY(ids.count(b.from.element) && ids.count(b.to.element));
        }
        // Pasting the pasted copy's names again counts on from there.
        Project withCopy = p;
        for (const Element& e : plan.elements)
            withCopy.graph.elements.emplace(e.id, e);
        const PastePlan again = planPaste(withCopy, fragment, QPointF(40, 80), ElementId { first.value + 3 },
            BondId { firstBond.value + 3 });
        QVERIFY(pastedNamed(again, "mass_3"));
    }

    void inputsAndSensorsFollowTheCopyOrAreDropped()
    {
        const QString json = QStringLiteral(R"({ "formatVersion": 1, "name": "signals",
  "elements": [ { "id": 1, "type": "step", "name": "u1", "position": [0, 0] },
    { "id": 2, "type": "gain", "name": "k1", "position": [50, 0], "inputs": [1] },
    { "id": 3, "type": "MSe", "name": "Vs", "position": [100, 0], "inputs": [2] },
    { "id": 4, "type": "C", "name": "C1", "position": [200, 0] },
    { "id": 5, "type": "sensor", "name": "s1", "position": [200, 50], "settings": { "of": "C1", "quantity": "e" } } ],
  "bonds": [ { "id": 1, "from": { "element": 3 }, "to": { "element": 4 } } ] })");
        auto loaded = io::readProject(json.toUtf8(), QStringLiteral("signals"));
        QVERIFY2(loaded.ok(), qPrintable(loaded.errorText()));
        const Project& p = loaded.value();
        // The gain without its step: its input is dropped. The sensor with its C: "of" follows.
        const PastePlan plan = planPaste(p,
            fragmentOf(p, { ElementId { 2 }, ElementId { 3 }, ElementId { 4 }, ElementId { 5 } }),
            QPointF(0, 100), ElementId { 10 }, BondId { 10 });
        const Element* gain = pastedNamed(plan, "k2");
        const Element* source = pastedNamed(plan, "Vs_2");
        const Element* sensor = pastedNamed(plan, "s2");
        QVERIFY(gain && source && sensor);
        QVERIFY(gain->inputs.empty());
        QCOMPARE(source->inputs, std::vector<ElementId> { gain->id });
        QCOMPARE(sensor->settings.value(QStringLiteral("of")), QStringLiteral("C2"));
        QCOMPARE(plan.bonds.size(), std::size_t(1));
    }

    void anInstanceOfAMissingDefinitionIsLeftOutWithANote()
    {
        Project source;
        SubmodelDefinition definition;
        definition.name = QStringLiteral("cell");
        source.submodels.push_back(definition);
        Element instance;
        instance.id = ElementId { 1 };
        instance.kind = ElementKind::Submodel;
        instance.name = QStringLiteral("cell1");
        instance.settings.insert(QString(kDefinitionSetting), QStringLiteral("cell"));
        source.graph.elements.emplace(instance.id, instance);
        const Project fragment = fragmentOf(source, { instance.id });
        QCOMPARE(fragment.submodels.size(), std::size_t(1)); // carried for a window that has none
        const PastePlan intoOther = planPaste(Project {}, fragment, {}, ElementId { 1 }, BondId { 1 });
        QVERIFY(intoOther.elements.empty());
        QCOMPARE(intoOther.notes.size(), 1);
        QVERIFY2(
            intoOther.notes.front().contains(QStringLiteral("cell")), qPrintable(intoOther.notes.front()));
        QCOMPARE(
            planPaste(source, fragment, {}, ElementId { 2 }, BondId { 1 }).elements.size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestFragment)
#include "test_fragment.moc"
