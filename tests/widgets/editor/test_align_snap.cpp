// Edit > Align and View > Snap to grid on the canvas: elements picked with the mouse (the
// first click is the anchor) line up with the first one's edge or centre in one undo step;
// with snapping off a drag ends where the mouse let go, with it on on the grid; the choice
// is kept for the next window.
#include "canvas_support.h"
#include "support/editor_support.h"

#include <QAction>
#include <QSettings>
#include <QTemporaryDir>

#include <cmath>

using namespace paynter;
using widgets::EditorWindow;

namespace {

ElementId named(const Document& document, const char* name)
{
    const Element* e = document.project().graph.elementByName(QString::fromLatin1(name));
    return e ? e->id : ElementId {};
}

QAction* action(EditorWindow& window, const char* name)
{
    return window.findChild<QAction*>(QString::fromLatin1(name));
}

bool onGrid(QPointF p)
{
    return std::fmod(p.x(), 10.0) == 0.0 && std::fmod(p.y(), 10.0) == 0.0;
}

} // namespace

class TestAlignSnap : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase()
    {
        // The snapping choice goes to this test's own settings, not the user's.
        QCoreApplication::setOrganizationName(QStringLiteral("PaynterTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_align_snap"));
        QSettings().clear();
    }

    void alignsWithTheFirstSelected()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        const ElementId mass = named(document, "mass"), spring = named(document, "spring"),
                        damper = named(document, "damper");
        // Click the spring, then Ctrl+click the mass and the damper: the spring is the anchor.
        canvas.click(canvas.centre(spring));
        canvas.click(canvas.centre(mass), Qt::ControlModifier);
        canvas.click(canvas.centre(damper), Qt::ControlModifier);
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(3));
        QCOMPARE(window.scene()->selectedElements().front(), spring);
        const QRectF anchor = canvas.item(spring)->symbolSceneRect();

        action(window, "alignLeft")->trigger();
        QCOMPARE(window.undoStack().count(), 1);
        for (ElementId id : { mass, damper })
            QCOMPARE(canvas.item(id)->symbolSceneRect().left(), anchor.left());
        QCOMPARE(canvas.item(spring)->symbolSceneRect(), anchor); // the anchor stays
        action(window, "alignMiddle")->trigger();
        QCOMPARE(window.undoStack().count(), 2);
        for (ElementId id : { mass, damper })
            QCOMPARE(canvas.item(id)->symbolSceneRect().center().y(), anchor.center().y());
        test::screenshot(window, QStringLiteral("aligned"));
        // Already in line: nothing to do, no step.
        action(window, "alignMiddle")->trigger();
        QCOMPARE(window.undoStack().count(), 2);
        // Undo takes back one alignment at a time, in the document too.
        window.undoStack().undo();
        for (ElementId id : { mass, damper })
            QCOMPARE(canvas.item(id)->symbolSceneRect().left(), anchor.left());
        window.undoStack().undo();
        QVERIFY(!document.isModified());

        // One element only: a message, no step.
        canvas.click(canvas.centre(mass));
        action(window, "alignTop")->trigger();
        QCOMPARE(window.undoStack().index(), 0);
        QCOMPARE(window.undoStack().count(), 2); // the two undone alignments, still there to redo
        QVERIFY2(
            window.messages().contains(QStringLiteral("select two or more")), qPrintable(window.messages()));
    }

    void snapToGridIsAChoiceKeptForTheNextWindow()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        {
            EditorWindow window;
            QVERIFY(window.openProject(path));
            window.show();
            QVERIFY(QTest::qWaitForWindowActive(&window));
            test::Canvas canvas(window);
            const ElementId mass = named(*window.document(), "mass");
            QVERIFY(action(window, "snapToGrid")->isChecked()); // on by default
            const QPointF grab = canvas.centre(mass);
            canvas.drag(grab, grab + QPointF(33, 17));
            QVERIFY(onGrid(window.document()->project().graph.element(mass)->position));
            action(window, "snapToGrid")->trigger(); // off
            const QPointF before = window.document()->project().graph.element(mass)->position;
            canvas.drag(canvas.centre(mass), canvas.centre(mass) + QPointF(33, 17));
            const QPointF after = window.document()->project().graph.element(mass)->position;
            QVERIFY2(!onGrid(after), qPrintable(QStringLiteral("%1, %2").arg(after.x()).arg(after.y())));
            QVERIFY(std::abs((after - before).x() - 33) <= 1.5 && std::abs((after - before).y() - 17) <= 1.5);
        }
        EditorWindow next;
        QVERIFY(next.openProject(path));
        QVERIFY(!action(next, "snapToGrid")->isChecked());
        QVERIFY(!next.scene()->snapsToGrid());
    }
};

QTEST_MAIN(TestAlignSnap)
#include "test_align_snap.moc"
