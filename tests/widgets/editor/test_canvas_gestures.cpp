// The canvas used with the mouse and keys, offscreen: a rubber-band selection dragged moves
// every element in the document in one undo step (two drags, two steps); palette drops,
// click-to-place and typed kinds place elements where asked but never on another one; a drag
// from an element's band draws a bond (power in the direction of the drag) or a signal; bonds
// are selected, reversed, named and deleted on their own; the flagship, with submodel
// instances, shows a causal stroke on every bond.
#include "canvas_support.h"
#include "core/model/flatten.h"
#include "support/project_support.h"

#include <QLineEdit>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

QString copyOf(const QString& relative, const QTemporaryDir& dir)
{
    const QString target = dir.filePath(QFileInfo(relative).fileName());
    QFile::copy(test::sourcePath(relative), target);
    QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner);
    return target;
}

QPointF position(const EditorWindow& window, ElementId id)
{
    return window.document()->project().graph.element(id)->position;
}

bool overlapsAnother(const EditorWindow& window, ElementId id)
{
    const QRectF mine = window.scene()->itemFor(id)->symbolSceneRect();
    for (const auto& [other, e] : window.document()->project().graph.elements)
        if (other != id && window.scene()->itemFor(other)->symbolSceneRect().intersects(mine))
            return true;
    return false;
}

} // namespace

class TestCanvasGestures : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void init() { m_dir = std::make_unique<QTemporaryDir>(); }

    void rubberBandDragMovesEverySelectedElementInOneStep()
    {
        EditorWindow window;
        QVERIFY(window.openProject(
            copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), *m_dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        const ElementId mass = test::named(document, QStringLiteral("mass")),
                        spring = test::named(document, QStringLiteral("spring")),
                        node = test::named(document, QStringLiteral("v_mass"));
        // A rubber band around the mass, the junction and the spring only.
        QRectF band = canvas.item(mass)
                          ->symbolSceneRect()
                          .united(canvas.item(spring)->symbolSceneRect())
                          .united(canvas.item(node)->symbolSceneRect());
        band.adjust(-12, -12, 12, 12);
        canvas.drag(band.topLeft(), band.bottomRight());
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(3));
        std::map<ElementId, QPointF> before;
        for (const auto& [id, e] : document.project().graph.elements)
            before[id] = e.position;

        // Drag the junction by (40, 20) scene units: all three move in the document.
        const QPointF grab = canvas.centre(node);
        canvas.drag(grab, grab + QPointF(40, 20));
        QCOMPARE(window.undoStack().count(), 1);
        for (ElementId id : { mass, spring, node })
            QCOMPARE(position(window, id), before[id] + QPointF(40, 20));
        QCOMPARE(position(window, test::named(document, QStringLiteral("F"))),
            before[test::named(document, QStringLiteral("F"))]);
        // A second drag is a second step; undo takes back one drag at a time.
        canvas.drag(canvas.centre(node), canvas.centre(node) + QPointF(-20, 0));
        QCOMPARE(window.undoStack().count(), 2);
        QCOMPARE(position(window, mass), before[mass] + QPointF(20, 20));
        window.undoStack().undo();
        for (ElementId id : { mass, spring, node })
            QCOMPARE(position(window, id), before[id] + QPointF(40, 20));
        window.undoStack().undo();
        for (const auto& [id, p] : before) {
            QCOMPARE(position(window, id), p);
            QCOMPARE(canvas.item(id)->pos(), p);
        }
        QVERIFY(!document.isModified());
        QCOMPARE(canvas.offCanvas(), 0);
    }

    void placesFromThePaletteTheKeyboardAndClicksNeverOnAnother()
    {
        EditorWindow window;
        QVERIFY(window.newProject());
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId c = canvas.drop(QStringLiteral("C"), { 40, 30 });
        QVERIFY(c.valid());
        QCOMPARE(position(window, c), QPointF(40, 30));
        QCOMPARE(window.document()->project().graph.element(c)->kind, ElementKind::C);
        // The same spot again: the nearest free one instead.
        const ElementId again = canvas.drop(QStringLiteral("C"), { 40, 30 });
        QVERIFY(again.valid());
        QVERIFY(position(window, again) != QPointF(40, 30));
        QVERIFY(!overlapsAnother(window, again));
        QVERIFY(QLineF(position(window, again), QPointF(40, 30)).length() < 60);
        // A library component, with its ports drawn.
        const ElementId pzt = canvas.drop(QStringLiteral("library:pzt-actuator"), { 300, 0 });
        QVERIFY(pzt.valid());
        QCOMPARE(window.document()->project().graph.element(pzt)->settings.value(QStringLiteral("library")),
            QStringLiteral("pzt-actuator"));
        QVERIFY(canvas.item(pzt)->portAnchor(QStringLiteral("out")).has_value());
        QVERIFY(canvas.item(pzt)->portAnchor(QStringLiteral("u_in")).has_value());

        // Click a kind in the palette, then the canvas.
        QTreeWidgetItem* entry = window.palette()->entry(QStringLiteral("R"));
        QTest::mouseClick(window.palette()->viewport(), Qt::LeftButton, {},
            window.palette()->visualItemRect(entry).center());
        QCOMPARE(window.scene()->placing(), QStringLiteral("R"));
        canvas.click({ -100, 100 });
        const Element* r = window.document()->project().graph.elementByName(QStringLiteral("R1"));
        QVERIFY(r);
        QCOMPARE(r->position, QPointF(-100, 100));
        QVERIFY(window.scene()->placing().isEmpty());

        // Typed kinds at the cursor: "1", then "TF" (T alone could become more).
        QTest::mouseMove(canvas.viewport(), canvas.toView({ -100, -100 }));
        canvas.type(QStringLiteral("1"));
        const Element* one = window.document()->project().graph.elementByName(QStringLiteral("one1"));
        QVERIFY(one);
        QVERIFY(QLineF(one->position, QPointF(-100, -100)).length() <= 10);
        canvas.type(QStringLiteral("TF"));
        const Element* tf = window.document()->project().graph.elementByName(QStringLiteral("TF1"));
        QVERIFY2(tf, qPrintable(window.messages()));
        QVERIFY(!overlapsAnother(window, tf->id));
        QCOMPARE(window.undoStack().count(), 6);
        QCOMPARE(canvas.offCanvas(), 0);
    }

    void dragsBondsAndSignalsAndEditsBondsOnTheirOwn()
    {
        EditorWindow window;
        QVERIFY(window.newProject());
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId step = canvas.drop(QStringLiteral("step"), { -200, 0 });
        const ElementId source = canvas.drop(QStringLiteral("MSe"), { -100, 0 });
        const ElementId node = canvas.drop(QStringLiteral("1"), { 0, 0 });
        const ElementId mass = canvas.drop(QStringLiteral("I"), { 0, -80 });
        const ElementId tf = canvas.drop(QStringLiteral("TF"), { 100, 0 });
        const Graph& graph = window.document()->project().graph;

        // Mid-drag the target is highlighted; the bond follows the drag's direction.
        const QPoint a = canvas.toView(canvas.band(source)), b = canvas.toView(canvas.centre(node));
        QTest::mousePress(canvas.viewport(), Qt::LeftButton, {}, a);
        QTest::mouseMove(canvas.viewport(), (a + b) / 2);
        QTest::mouseMove(canvas.viewport(), b);
        QCOMPARE(graph.bonds.size(), std::size_t(0));
        QTest::mouseRelease(canvas.viewport(), Qt::LeftButton, {}, b);
        QCOMPARE(graph.bonds.size(), std::size_t(1));
        const Bond first = graph.bonds.begin()->second;
        QCOMPARE(first.from.element, source);
        QCOMPARE(first.to.element, node);
        QCOMPARE(position(window, source), QPointF(-100, 0)); // drawing a bond moves nothing

        canvas.connect(node, mass);
        canvas.connect(node, tf);
        QCOMPARE(graph.bonds.size(), std::size_t(3));
        QCOMPARE(graph.bonds.rbegin()->second.to.port, QStringLiteral("p1"));
        // A taken one-port is refused with a message naming it.
        canvas.connect(tf, source);
        QCOMPARE(graph.bonds.size(), std::size_t(3));
        QVERIFY2(window.messages().contains(QStringLiteral("element 'MSe1': is bonded already")),
            qPrintable(window.messages()));
        // A signal from the step to the modulated source.
        canvas.connect(step, source);
        QCOMPARE(graph.element(source)->inputs, std::vector<ElementId> { step });

        // Click the bond from the source, reverse it (Ctrl+R), name it, delete it.
        const auto line = QLineF(canvas.centre(source), canvas.centre(node));
        canvas.click(line.center());
        QCOMPARE(window.scene()->selectedBonds().size(), std::size_t(1));
        QVERIFY(window.scene()->selectedElements().empty());
        QTest::keyClick(canvas.viewport(), Qt::Key_R, Qt::ControlModifier);
        QCOMPARE(graph.bond(first.id)->from.element, node);
        QCOMPARE(graph.bond(first.id)->to.element, source);
        auto* name = window.findChild<QLineEdit*>(QStringLiteral("elementName"));
        QVERIFY(name && name->isEnabled());
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("drive"));
        QTest::keyClick(name, Qt::Key_Return);
        QCOMPARE(graph.bond(first.id)->name, QStringLiteral("drive"));
        canvas.click(line.center());
        QTest::keyClick(canvas.viewport(), Qt::Key_Delete);
        QVERIFY(!graph.bond(first.id));
        QCOMPARE(graph.elements.size(), std::size_t(5)); // only the bond went
        const int steps = window.undoStack().count();
        window.undoStack().undo();
        QCOMPARE(graph.bond(first.id)->name, QStringLiteral("drive"));
        QCOMPARE(steps, 5 + 3 + 1 + 3);
        QCOMPARE(canvas.offCanvas(), 0);
    }

    void theFlagshipShowsCausalStrokesOnEveryBond()
    {
        EditorWindow window;
        QVERIFY(window.openProject(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"))));
        const Graph& graph = window.document()->project().graph;
        QVERIFY(!isFlat(graph));
        const auto& assignment = window.scene()->causality();
        QVERIFY2(assignment.has_value(), qPrintable(window.scene()->causalityProblems().toString()));
        for (const auto& [id, bond] : graph.bonds)
            QVERIFY2(assignment->effortSetter.contains(id), qPrintable(QString::number(id.value)));
    }

    void aConflictIsColouredAndExplained()
    {
        // Two effort sources on one 0-junction: both impose its effort.
        EditorWindow window;
        QVERIFY(window.newProject());
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId e1 = canvas.drop(QStringLiteral("Se"), { -100, 0 });
        const ElementId node = canvas.drop(QStringLiteral("0"), { 0, 0 });
        const ElementId e2 = canvas.drop(QStringLiteral("Se"), { 100, 0 });
        canvas.connect(e1, node);
        canvas.connect(e2, node);
        QVERIFY(!window.scene()->causality().has_value()); // as the next paint asks
        QVERIFY(
            window.scene()->causalityProblems().toString().contains(QStringLiteral("causality conflict")));
        QVERIFY2(canvas.item(node)->toolTip().contains(QStringLiteral("causality conflict"))
                || canvas.item(e1)->toolTip().contains(QStringLiteral("causality conflict")),
            qPrintable(canvas.item(node)->toolTip()));
        // Undo the second bond: assignable again, and the colour goes.
        window.undoStack().undo();
        window.scene()->causality(); // as the next paint asks
        QVERIFY(!canvas.item(node)->toolTip().contains(QStringLiteral("conflict")));
        QCOMPARE(canvas.offCanvas(), 0);
    }

private:
    std::unique_ptr<QTemporaryDir> m_dir;
};

QTEST_MAIN(TestCanvasGestures)
#include "test_canvas_gestures.moc"
