// Document: guarded setters (no-op -> false and silence), typed signals in a defined order,
// referential cleanup on removal, refusal of edits that would make the project unloadable,
// and the modified flag across save and open.
#include "core/io/project_format.h"
#include "core/model/document.h"
#include "support/testsupport.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;

namespace {

QString changeName(ElementChange change)
{
    switch (change) {
    case ElementChange::Name:
        return QStringLiteral("Name");
    case ElementChange::Position:
        return QStringLiteral("Position");
    case ElementChange::Parameters:
        return QStringLiteral("Parameters");
    case ElementChange::Law:
        return QStringLiteral("Law");
    case ElementChange::Inputs:
        return QStringLiteral("Inputs");
    case ElementChange::Settings:
        return QStringLiteral("Settings");
    case ElementChange::Notes:
        return QStringLiteral("Notes");
    }
    return {};
}

// Every signal of a Document, with its arguments, in emission order.
class SignalLog {
public:
    explicit SignalLog(Document& d)
    {
        const auto id = [this](const char* name) {
            return [this, name](
                       auto id) { add(QStringLiteral("%1(%2)").arg(QLatin1String(name)).arg(id.value)); };
        };
        const auto plain = [this](const char* name) { return [this, name]() { add(QLatin1String(name)); }; };
        QObject::connect(&d, &Document::elementAdded, id("elementAdded"));
        QObject::connect(&d, &Document::elementRemoved, id("elementRemoved"));
        QObject::connect(&d, &Document::elementChanged, [this](ElementId e, ElementChange change) {
            add(QStringLiteral("elementChanged(%1,%2)").arg(e.value).arg(changeName(change)));
        });
        QObject::connect(&d, &Document::bondAdded, id("bondAdded"));
        QObject::connect(&d, &Document::bondRemoved, id("bondRemoved"));
        QObject::connect(&d, &Document::bondChanged, id("bondChanged"));
        QObject::connect(&d, &Document::parametersChanged, plain("parametersChanged"));
        QObject::connect(&d, &Document::outputsChanged, plain("outputsChanged"));
        QObject::connect(&d, &Document::experimentsChanged, plain("experimentsChanged"));
        QObject::connect(&d, &Document::uiChanged, plain("uiChanged"));
        QObject::connect(&d, &Document::modelChanged, plain("modelChanged"));
        QObject::connect(&d, &Document::modifiedChanged, [this](bool modified) {
            add(modified ? QStringLiteral("modified") : QStringLiteral("unmodified"));
        });
    }

    // The entries since the last take().
    QStringList take() { return std::exchange(m_entries, {}); }

private:
    void add(const QString& entry) { m_entries << entry; }
    QStringList m_entries;
};

Element makeElement(std::uint32_t id, ElementKind kind, const char* name, std::vector<ElementId> inputs = {})
{
    Element e;
    e.id = ElementId { id };
    e.kind = kind;
    e.name = QString::fromLatin1(name);
    e.inputs = std::move(inputs);
    return e;
}

Bond makeBond(
    std::uint32_t id, std::uint32_t from, const char* fromPort, std::uint32_t to, const char* toPort)
{
    return Bond { BondId { id }, QString(), PortRef { ElementId { from }, QString::fromLatin1(fromPort) },
        PortRef { ElementId { to }, QString::fromLatin1(toPort) } };
}

// Se1 -> J1 -> C1, MSe1 -> J1, with the signal chain K -> G -> MSe1 and a TF.
Project circuit()
{
    Project p;
    for (Element e : { makeElement(1, ElementKind::Se, "Se1"), makeElement(2, ElementKind::OneJunction, "J1"),
             makeElement(3, ElementKind::C, "C1"), makeElement(4, ElementKind::Constant, "K"),
             makeElement(5, ElementKind::Gain, "G", { ElementId { 4 } }),
             makeElement(6, ElementKind::MSe, "MSe1", { ElementId { 5 } }),
             makeElement(7, ElementKind::TF, "TF1") })
        p.graph.elements.emplace(e.id, e);
    for (Bond b : { makeBond(1, 1, "p", 2, "p"), makeBond(2, 2, "p", 3, "p"), makeBond(3, 6, "p", 2, "p") })
        p.graph.bonds.emplace(b.id, b);
    p.parameters = { { QStringLiteral("a"), QStringLiteral("1"), QString(), QString() } };
    p.outputs = { { QStringLiteral("v"), QStringLiteral("C1.e"), QString() } };
    Experiment run;
    run.name = QStringLiteral("run");
    p.experiments = { run };
    return p;
}

const ElementId kSe { 1 }, kJunction { 2 }, kC { 3 }, kConstant { 4 }, kGain { 5 }, kTf { 7 };

} // namespace

class TestDocument : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void noOpSettersReturnFalseAndEmitNothing()
    {
        Document doc(circuit());
        SignalLog log(doc);
        const Project before = doc.project();
        QVERIFY(!doc.setElementName(kC, QStringLiteral("C1")));
        QVERIFY(!doc.setElementPosition(kC, QPointF(0, 0)));
        QVERIFY(!doc.setElementParameter(kC, QStringLiteral("C"), QString())); // not set: removing is a no-op
        QVERIFY(!doc.setElementLaw(kC, QString()));
        QVERIFY(!doc.setElementInputs(kGain, { kConstant }));
        QVERIFY(!doc.setElementSetting(kC, QStringLiteral("of"), QString()));
        QVERIFY(!doc.setBondName(BondId { 1 }, QString()));
        QVERIFY(!doc.setParameters(before.parameters));
        QVERIFY(!doc.setParameter(0, before.parameters.front()));
        QVERIFY(!doc.setOutputs(before.outputs));
        QVERIFY(!doc.setExperiments(before.experiments));
        QVERIFY(!doc.setUi(QJsonObject()));
        // Unknown ids and indices are refusals, not changes.
        QVERIFY(!doc.removeElement(ElementId { 99 }));
        QVERIFY(!doc.removeBond(BondId { 99 }));
        QVERIFY(!doc.reverseBond(BondId { 99 }));
        QVERIFY(!doc.setElementName(ElementId { 99 }, QStringLiteral("X")));
        QVERIFY(!doc.setParameter(5, {}));
        QVERIFY(!doc.removeParameter(-1));
        doc.setModified(false);
        QCOMPARE(log.take(), QStringList());
        QVERIFY(!doc.isModified());
        QVERIFY(doc.project() == before);
    }

    void elementChangesEmitTypedSignals()
    {
        Document doc(circuit());
        SignalLog log(doc);
        QVERIFY(doc.setElementName(kC, QStringLiteral("C2")));
        QCOMPARE(log.take(), (QStringList { "elementChanged(3,Name)", "modified", "modelChanged" }));
        QCOMPARE(doc.project().graph.element(kC)->name, QStringLiteral("C2"));

        // A position cannot affect the equations.
        QVERIFY(doc.setElementPosition(kC, QPointF(1.5, -2)));
        QCOMPARE(log.take(), QStringList { "elementChanged(3,Position)" });
        QVERIFY(!doc.setElementPosition(kC, QPointF(1.5, -2)));

        QVERIFY(doc.setElementParameter(kC, QStringLiteral("C"), QStringLiteral("2*a")));
        QCOMPARE(log.take(), (QStringList { "elementChanged(3,Parameters)", "modelChanged" }));
        QVERIFY(!doc.setElementParameter(kC, QStringLiteral("C"), QStringLiteral("2*a")));
        QVERIFY(doc.setElementParameter(kC, QStringLiteral("C"), QString())); // back to the default
        QVERIFY(!doc.project().graph.element(kC)->parameters.contains(QStringLiteral("C")));
        log.take();

        QVERIFY(doc.setElementLaw(kC, QStringLiteral("e = q/C")));
        QCOMPARE(log.take(), (QStringList { "elementChanged(3,Law)", "modelChanged" }));
        QVERIFY(doc.setElementInputs(kGain, {}));
        QCOMPARE(log.take(), (QStringList { "elementChanged(5,Inputs)", "modelChanged" }));
        QVERIFY(doc.setElementSetting(kGain, QStringLiteral("x"), QStringLiteral("y")));
        QCOMPARE(log.take(), (QStringList { "elementChanged(5,Settings)", "modelChanged" }));
        QVERIFY(!doc.setElementSetting(kGain, QStringLiteral("x"), QStringLiteral("y")));
        // Notes, like a position, leave the equations alone.
        QVERIFY(doc.setElementNotes(kC, QStringLiteral("from the datasheet")));
        QCOMPARE(log.take(), QStringList { "elementChanged(3,Notes)" });
        QVERIFY(!doc.setElementNotes(kC, QStringLiteral("from the datasheet")));
        QVERIFY(doc.isModified());
    }

    void bondAndTableChangesEmitTypedSignals()
    {
        Document doc(circuit());
        doc.setModified(true);
        SignalLog log(doc);
        QVERIFY(doc.setBondName(BondId { 2 }, QStringLiteral("B2")));
        QCOMPARE(log.take(), (QStringList { "bondChanged(2)", "modelChanged" }));
        QVERIFY(doc.reverseBond(BondId { 2 }));
        QCOMPARE(log.take(), (QStringList { "bondChanged(2)", "modelChanged" }));
        QCOMPARE(doc.project().graph.bond(BondId { 2 })->from.element, kC);
        QCOMPARE(doc.project().graph.bond(BondId { 2 })->to.element, kJunction);

        std::vector<params::Parameter> parameters = doc.project().parameters;
        parameters.front().expression = QStringLiteral("2");
        QVERIFY(doc.setParameters(parameters));
        QCOMPARE(log.take(), (QStringList { "parametersChanged", "modelChanged" }));
        std::vector<OutputSpec> outputs { { QStringLiteral("q"), QStringLiteral("C1.state"), QString() } };
        QVERIFY(doc.setOutputs(outputs));
        QCOMPARE(log.take(), (QStringList { "outputsChanged", "modelChanged" }));
        std::vector<Experiment> experiments = doc.project().experiments;
        experiments.front().stop = 3;
        QVERIFY(doc.setExperiments(experiments));
        QCOMPARE(log.take(), (QStringList { "experimentsChanged", "modelChanged" }));
        QVERIFY(doc.setUi(QJsonObject { { QStringLiteral("zoom"), 2 } }));
        QCOMPARE(log.take(), QStringList { "uiChanged" });
    }

    // A whole new project (making a submodel, and its undo): removals first, then additions,
    // then changes and the tables, so a view never draws a bond to a missing element.
    void replaceProjectSignalsWhatChanged()
    {
        Document doc(circuit());
        SignalLog log(doc);
        Project next = circuit();
        next.graph.elements.erase(kC);
        next.graph.bonds.erase(BondId { 2 });
        next.graph.elements.emplace(ElementId { 8 }, makeElement(8, ElementKind::R, "R1"));
        next.graph.bonds.emplace(BondId { 4 }, makeBond(4, 2, "p", 8, "p"));
        next.graph.elements.at(kGain).name = QStringLiteral("G2");
        next.outputs.front().quantity = QStringLiteral("R1.e");
        QVERIFY(doc.replaceProject(next));
        QCOMPARE(log.take(),
            (QStringList { "bondRemoved(2)", "elementRemoved(3)", "elementAdded(8)", "bondAdded(4)",
                "elementChanged(5,Name)", "outputsChanged", "modified", "modelChanged" }));
        QVERIFY(doc.project() == next);
        QVERIFY(!doc.replaceProject(next)); // the same project: nothing to do, nothing emitted
        QVERIFY(log.take().isEmpty());
        QCOMPARE(doc.nextElementId(), ElementId { 9 });
        QVERIFY(doc.replaceProject(circuit())); // and back
        QVERIFY(doc.project() == circuit());
        QCOMPARE(doc.nextElementId(), ElementId { 9 }); // ids are still never reused
    }

    void removeElementRemovesItsBondsAndInputReferences()
    {
        Document doc(circuit());
        SignalLog log(doc);
        QVERIFY(doc.removeElement(kJunction));
        QCOMPARE(log.take(),
            (QStringList { "bondRemoved(1)", "bondRemoved(2)", "bondRemoved(3)", "elementRemoved(2)",
                "modified", "modelChanged" }));
        QVERIFY(doc.project().graph.bonds.empty());
        QVERIFY(!doc.project().graph.element(kJunction));

        QVERIFY(doc.removeElement(kConstant));
        QCOMPARE(
            log.take(), (QStringList { "elementChanged(5,Inputs)", "elementRemoved(4)", "modelChanged" }));
        QVERIFY(doc.project().graph.element(kGain)->inputs.empty());
        // What remains can be saved and opened again.
        QVERIFY(io::readProject(io::writeProject(doc.project()), QStringLiteral("memory")).ok());
    }

    void duplicateAndInvalidNamesAreRefused()
    {
        Document doc(circuit());
        SignalLog log(doc);
        QVERIFY(!doc.addElement(makeElement(0, ElementKind::R, "C1")).valid());
        QVERIFY(!doc.addElement(makeElement(0, ElementKind::R, "")).valid());
        QVERIFY(!doc.addElement(makeElement(0, ElementKind::R, "R 1")).valid());
        QVERIFY(!doc.addElement(makeElement(3, ElementKind::R, "R1")).valid()); // id taken
        QVERIFY(!doc.addElement(makeElement(0, ElementKind::Gain, "G2", { ElementId { 42 } })).valid());
        QVERIFY(!doc.setElementName(kC, QStringLiteral("Se1")));
        QVERIFY(!doc.setElementName(kC, QString()));
        QVERIFY(!doc.setElementName(kC, QStringLiteral("1C")));
        QVERIFY(!doc.setElementInputs(kGain, { ElementId { 42 } }));
        QVERIFY(doc.setBondName(BondId { 1 }, QStringLiteral("B")));
        log.take();
        QVERIFY(!doc.setBondName(BondId { 2 }, QStringLiteral("B")));
        QVERIFY(!doc.setBondName(BondId { 2 }, QStringLiteral("B.e")));
        QVERIFY(doc.addParameter({ QStringLiteral("a"), QStringLiteral("2"), QString(), QString() }) < 0);
        QVERIFY(doc.addParameter({ QString(), QStringLiteral("2"), QString(), QString() }) < 0);
        std::vector<OutputSpec> twice(
            2, OutputSpec { QStringLiteral("v"), QStringLiteral("C1.e"), QString() });
        QVERIFY(!doc.setOutputs(twice));
        std::vector<Experiment> unnamed(1);
        QVERIFY(!doc.setExperiments(unnamed));
        QCOMPARE(log.take(), QStringList());
    }

    void addElementAssignsIdsThatAreNeverReused()
    {
        Document doc(circuit());
        SignalLog log(doc);
        const ElementId r = doc.addElement(makeElement(0, ElementKind::R, "R1"));
        QCOMPARE(r, ElementId { 8 });
        QCOMPARE(log.take(), (QStringList { "elementAdded(8)", "modified", "modelChanged" }));
        QVERIFY(doc.removeElement(r));
        const ElementId next = doc.addElement(makeElement(0, ElementKind::R, "R2"));
        QCOMPARE(next, ElementId { 9 });
        // Undo of a removal may restore the original id.
        QVERIFY(doc.removeElement(kC));
        QCOMPARE(doc.addElement(makeElement(3, ElementKind::C, "C1")), kC);
    }

    void addBondChecksItsEnds()
    {
        Document doc(circuit());
        SignalLog log(doc);
        QVERIFY(!doc.addBond(makeBond(0, 2, "p", 7, "")).valid()); // a TF port must be named
        QVERIFY(!doc.addBond(makeBond(0, 2, "p", 7, "p3")).valid());
        QVERIFY(!doc.addBond(makeBond(0, 2, "p", 4, "")).valid()); // signal block
        QVERIFY(!doc.addBond(makeBond(0, 2, "p", 42, "p")).valid());
        QVERIFY(!doc.addBond(makeBond(0, 2, "p", 2, "p")).valid());
        QVERIFY(!doc.addBond(makeBond(1, 2, "p", 7, "p1")).valid()); // id taken
        QCOMPARE(log.take(), QStringList());

        const BondId b = doc.addBond(makeBond(0, 2, "", 7, "p1"));
        QCOMPARE(b, BondId { 4 });
        QCOMPARE(doc.project().graph.bond(b)->from.port, QStringLiteral("p")); // the only port, filled in
        QCOMPARE(log.take(), (QStringList { "bondAdded(4)", "modified", "modelChanged" }));
        QVERIFY(doc.removeBond(b));
        QCOMPARE(log.take(), (QStringList { "bondRemoved(4)", "modelChanged" }));
        QCOMPARE(doc.addBond(makeBond(0, kSe.value, "p", kTf.value, "p1")), BondId { 5 });
    }

    void parameterListEditing()
    {
        Document doc(circuit());
        SignalLog log(doc);
        QCOMPARE(
            doc.addParameter({ QStringLiteral("b"), QStringLiteral("a+1"), QStringLiteral("m"), QString() }),
            1);
        QCOMPARE(log.take(), (QStringList { "parametersChanged", "modified", "modelChanged" }));
        QVERIFY(!doc.setParameter(
            1, { QStringLiteral("a"), QStringLiteral("3"), QString(), QString() })); // name taken
        QVERIFY(doc.setParameter(1, { QStringLiteral("b"), QStringLiteral("3"), QString(), QString() }));
        QCOMPARE(doc.project().parameters.at(1).expression, QStringLiteral("3"));
        QVERIFY(doc.removeParameter(0));
        QCOMPARE(doc.project().parameters.size(), std::size_t(1));
        QCOMPARE(doc.project().parameters.front().name, QStringLiteral("b"));
    }

    void modifiedFlagFollowsSaveAndOpen()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        Document doc(circuit());
        QVERIFY(!doc.isModified());
        QSignalSpy modified(&doc, &Document::modifiedChanged);
        QVERIFY(doc.setElementName(kC, QStringLiteral("C2")));
        QVERIFY(doc.setElementName(kC, QStringLiteral("C3")));
        QCOMPARE(modified.count(), 1); // only the first change flips the flag
        QVERIFY(doc.isModified());

        // A failed save leaves everything as it was.
        const Project before = doc.project();
        const QString impossible = dir.filePath(QStringLiteral("missing-folder/sub/p.bgproj"));
        QVERIFY(doc.save(impossible).hasErrors());
        QVERIFY(doc.isModified());
        QVERIFY(doc.filePath().isEmpty());
        QVERIFY(doc.project() == before);

        const QString path = dir.filePath(QStringLiteral("p.bgproj"));
        QVERIFY(!doc.save(path).hasErrors());
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.count(), 2);
        QCOMPARE(modified.at(1).at(0).toBool(), false);
        QCOMPARE(doc.filePath(), path);

        const auto opened = Document::open(path);
        QVERIFY2(opened.ok(), qPrintable(opened.errorText()));
        QVERIFY((*opened)->project() == doc.project());
        QVERIFY(!(*opened)->isModified());
        QCOMPARE((*opened)->filePath(), path);

        const auto missing = Document::open(dir.filePath(QStringLiteral("absent.bgproj")));
        QVERIFY(!missing.ok());
        QVERIFY(missing.errorText().contains(QStringLiteral("absent.bgproj")));
    }

    void signalsCarryTypedArguments()
    {
        Document doc(circuit());
        QSignalSpy changed(&doc, &Document::elementChanged);
        QVERIFY(doc.setElementLaw(kC, QStringLiteral("e = q/C")));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.at(0).at(0).value<ElementId>(), kC);
        QCOMPARE(changed.at(0).at(1).value<ElementChange>(), ElementChange::Law);
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
