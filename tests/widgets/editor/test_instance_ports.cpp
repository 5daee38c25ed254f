// Submodel instances' ports on the canvas, with the mouse: a connected port sits on the side
// of the box that faces what it is connected to, and follows when that element is dragged
// round; a signal drawn from one of an instance's outputs reads that output (the reader's
// "inputK" setting, which the flattened model follows), one undo step each; a drag from the
// instance's outline when it has several outputs is refused with a message naming them.
#include "canvas_support.h"
#include "core/io/project_file.h"
#include "core/model/flatten.h"
#include "support/editor_support.h"

#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

Element element(std::uint32_t id, ElementKind kind, const QString& name, QPointF position)
{
    Element e;
    e.id = ElementId { id };
    e.kind = kind;
    e.name = name;
    e.position = position;
    return e;
}

// A sensor pack: a power port on a junction and two signal outputs, v and F.
Project sensorProject()
{
    SubmodelDefinition sensors;
    sensors.name = QStringLiteral("sensors");
    for (Element e : { element(1, ElementKind::OneJunction, QStringLiteral("w"), { 0, 0 }),
             element(2, ElementKind::Constant, QStringLiteral("speed"), { 60, -40 }),
             element(3, ElementKind::Constant, QStringLiteral("force"), { 60, 40 }) })
        sensors.graph.elements.emplace(e.id, e);
    sensors.ports = { { QStringLiteral("shaft"), PortKind::Power, {}, QStringLiteral("w"), {}, {} },
        { QStringLiteral("v"), PortKind::Output, {}, QStringLiteral("speed"), {}, {} },
        { QStringLiteral("F"), PortKind::Output, {}, QStringLiteral("force"), {}, {} } };
    Project p;
    p.submodels.push_back(sensors);
    Element m = element(1, ElementKind::Submodel, QStringLiteral("m"), { 0, 0 });
    m.settings.insert(QString(kDefinitionSetting), QStringLiteral("sensors"));
    for (Element e : { m, element(2, ElementKind::Sum, QStringLiteral("add"), { 220, 0 }),
             element(3, ElementKind::OneJunction, QStringLiteral("j"), { 0, 160 }) })
        p.graph.elements.emplace(e.id, e);
    return p;
}

} // namespace

class TestInstancePorts : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aConnectedPortFacesWhatItIsConnectedTo()
    {
        EditorWindow window;
        QVERIFY(window.newProject());
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId pzt = canvas.drop(QStringLiteral("library:pzt-actuator"), { 0, 0 });
        const ElementId node = canvas.drop(QStringLiteral("1"), { 0, -150 });
        const ElementId step = canvas.drop(QStringLiteral("step"), { 200, 0 });
        QVERIFY(pzt.valid() && node.valid() && step.valid());
        const QRectF box = canvas.item(pzt)->symbolSceneRect();
        // Unconnected, each port is where its kind goes: the input left, the power port below.
        QCOMPARE(canvas.item(pzt)->portAnchor(QStringLiteral("u_in"))->x(), box.left());
        QCOMPARE(canvas.item(pzt)->portAnchor(QStringLiteral("out"))->y(), box.bottom());

        // Bonded from its power port to the junction above: the port goes to the top edge.
        canvas.drag(*canvas.item(pzt)->portAnchor(QStringLiteral("out")), canvas.centre(node));
        const Graph& graph = window.document()->project().graph;
        QCOMPARE(graph.bonds.size(), std::size_t(1));
        QCOMPARE(graph.bonds.begin()->second.from.port, QStringLiteral("out"));
        QCOMPARE(canvas.item(pzt)->portAnchor(QStringLiteral("out"))->y(), box.top());
        // A signal from the step on the right to the input: the input goes to the right edge.
        canvas.drag(canvas.band(step), *canvas.item(pzt)->portAnchor(QStringLiteral("u_in")));
        QCOMPARE(graph.element(pzt)->inputs, std::vector<ElementId> { step });
        QCOMPARE(canvas.item(pzt)->portAnchor(QStringLiteral("u_in"))->x(), box.right());

        // The junction dragged round to the right of the instance: its port follows, and the
        // move is one undo step that takes the port back.
        const int steps = window.undoStack().count();
        canvas.drag(canvas.centre(node), { 220, 120 });
        QCOMPARE(window.undoStack().count(), steps + 1);
        const QPointF out = *canvas.item(pzt)->portAnchor(QStringLiteral("out"));
        const QPointF in = *canvas.item(pzt)->portAnchor(QStringLiteral("u_in"));
        QCOMPARE(out.x(), box.right());
        QCOMPARE(in.x(), box.right());
        // Two ports on one side, in the order of what they face: the step above the junction.
        QVERIFY2(
            in.y() < out.y(), qPrintable(QStringLiteral("u_in at %1, out at %2").arg(in.y()).arg(out.y())));
        window.undoStack().undo();
        QCOMPARE(canvas.item(pzt)->portAnchor(QStringLiteral("out"))->y(), box.top());
        test::screenshot(window, QStringLiteral("instance_ports"));
        QCOMPARE(canvas.offCanvas(), 0);
    }

    void aSignalFromAnInstanceReadsTheOutputItStartsAt()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sensors.bgproj"));
        QVERIFY(!io::saveProjectFile(sensorProject(), path).hasErrors());
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const Graph& graph = window.document()->project().graph;
        const ElementId m = test::named(*window.document(), QStringLiteral("m"));
        const ElementId add = test::named(*window.document(), QStringLiteral("add"));

        // From the outline (its top edge, away from the ports): which output? Refused, naming them.
        const QRectF outline = canvas.item(m)->symbolSceneRect();
        canvas.drag({ outline.center().x(), outline.top() - 3 }, canvas.centre(add));
        QVERIFY(graph.element(add)->inputs.empty());
        QVERIFY2(window.messages().contains(
                     QStringLiteral("element 'm': has the outputs v, F: start the signal at one of them")),
            qPrintable(window.messages()));
        // From F, then from v: two inputs, each naming the output it reads.
        canvas.drag(*canvas.item(m)->portAnchor(QStringLiteral("F")), canvas.centre(add));
        canvas.drag(*canvas.item(m)->portAnchor(QStringLiteral("v")), canvas.centre(add));
        const Element& sum = *graph.element(add);
        QCOMPARE(sum.inputs, (std::vector<ElementId> { m, m }));
        QCOMPARE(sum.settings.value(QStringLiteral("input1")), QStringLiteral("F"));
        QCOMPARE(sum.settings.value(QStringLiteral("input2")), QStringLiteral("v"));
        // Both outputs face the sum, on the right edge.
        const QRectF box = canvas.item(m)->symbolSceneRect();
        QCOMPARE(box, outline);
        QCOMPARE(canvas.item(m)->portAnchor(QStringLiteral("F"))->x(), box.right());
        QCOMPARE(canvas.item(m)->portAnchor(QStringLiteral("v"))->x(), box.right());

        // The flattened model reads the instance's force block first, its speed block second.
        auto flat = flatten(window.document()->project(), FlattenOptions {});
        QVERIFY2(flat.ok(), qPrintable(flat.errorText()));
        const Element* flatSum = flat->project.graph.elementByName(QStringLiteral("add"));
        QVERIFY(flatSum && flatSum->inputs.size() == 2);
        QCOMPARE(flat->project.graph.element(flatSum->inputs[0])->name, QStringLiteral("m.force"));
        QCOMPARE(flat->project.graph.element(flatSum->inputs[1])->name, QStringLiteral("m.speed"));

        test::screenshot(window, QStringLiteral("instance_outputs"));
        // One undo step each.
        window.undoStack().undo();
        QCOMPARE(sum.inputs, std::vector<ElementId> { m });
        QVERIFY(!sum.settings.contains(QStringLiteral("input2")));
        window.undoStack().undo();
        QVERIFY(sum.inputs.empty());
        QVERIFY(!sum.settings.contains(QStringLiteral("input1")));
        QCOMPARE(canvas.offCanvas(), 0);
    }
};

QTEST_MAIN(TestInstancePorts)
#include "test_instance_ports.moc"
