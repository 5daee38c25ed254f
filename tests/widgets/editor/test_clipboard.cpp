// Cut, copy, paste and duplicate on the canvas, with the keys a user presses: a rubber-band
// selection copied (Ctrl+C) lands on the clipboard as project JSON; Ctrl+V pastes it as one
// undo step, on no element already drawn, selected; Ctrl+D duplicates; Ctrl+X cuts; another
// window pastes it, and a save keeps it.
#include "canvas_support.h"
#include "support/editor_support.h"
#include "support/project_support.h"

#include "core/io/project_file.h"
#include "core/io/project_format.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QMimeData>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

bool overlapsAnother(const EditorWindow& window, ElementId id)
{
    const QRectF mine = window.scene()->itemFor(id)->symbolSceneRect();
    for (const auto& [other, e] : window.document()->project().graph.elements)
        if (other != id && window.scene()->itemFor(other)->symbolSceneRect().intersects(mine))
            return true;
    return false;
}

// Rubber band around the mass, its junction and the spring.
void selectMassJunctionSpring(EditorWindow& window, test::Canvas& canvas)
{
    const Document& document = *window.document();
    QRectF band = canvas.item(test::named(document, QStringLiteral("mass")))->symbolSceneRect();
    for (const char* name : { "v_mass", "spring" })
        band = band.united(canvas.item(test::named(document, QString::fromLatin1(name)))->symbolSceneRect());
    band.adjust(-12, -12, 12, 12);
    canvas.drag(band.topLeft(), band.bottomRight());
}

} // namespace

class TestClipboard : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void copyPasteDuplicateCutAndPasteIntoAnotherWindow()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        const std::size_t elements = document.project().graph.elements.size();
        const std::size_t bonds = document.project().graph.bonds.size();
        selectMassJunctionSpring(window, canvas);
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(3));

        // Copy: project JSON on the clipboard, readable as text too.
        QTest::keyClick(canvas.viewport(), Qt::Key_C, Qt::ControlModifier);
        const QMimeData* mime = QGuiApplication::clipboard()->mimeData();
        QVERIFY(mime && mime->hasFormat(QStringLiteral("application/x-paynter-project")));
        auto copied = io::readProject(mime->text().toUtf8(), QStringLiteral("clipboard"));
        QVERIFY2(copied.ok(), qPrintable(copied.errorText()));
        QCOMPARE(copied->graph.elements.size(), std::size_t(3));
        const std::size_t innerBonds = copied->graph.bonds.size();
        QVERIFY(innerBonds >= 2);
        QCOMPARE(window.undoStack().count(), 0); // copying edits nothing

        // Paste: one step, three new elements with fresh names, none on another, selected.
        QTest::keyClick(canvas.viewport(), Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(window.undoStack().count(), 1);
        QCOMPARE(document.project().graph.elements.size(), elements + 3);
        QCOMPARE(document.project().graph.bonds.size(), bonds + innerBonds);
        QVERIFY(test::named(document, QStringLiteral("mass_2")).valid());
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(3));
        for (ElementId id : window.scene()->selectedElements())
            QVERIFY2(!overlapsAnother(window, id), qPrintable(document.project().graph.element(id)->name));
        // Duplicate the pasted copy: a third set, again one step.
        QTest::keyClick(canvas.viewport(), Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(window.undoStack().count(), 2);
        QCOMPARE(document.project().graph.elements.size(), elements + 6);
        QVERIFY(test::named(document, QStringLiteral("mass_3")).valid());
        for (ElementId id : window.scene()->selectedElements())
            QVERIFY(!overlapsAnother(window, id));
        test::screenshot(window, QStringLiteral("clipboard-duplicated"));
        // Undo takes back one paste at a time.
        window.undoStack().undo();
        QCOMPARE(document.project().graph.elements.size(), elements + 3);
        window.undoStack().undo();
        QCOMPARE(document.project().graph.elements.size(), elements);
        QCOMPARE(document.project().graph.bonds.size(), bonds);
        QVERIFY(!document.isModified());

        // Cut: the selection goes, the clipboard has it.
        selectMassJunctionSpring(window, canvas);
        QTest::keyClick(canvas.viewport(), Qt::Key_X, Qt::ControlModifier);
        QCOMPARE(document.project().graph.elements.size(), elements - 3);
        QVERIFY(!test::named(document, QStringLiteral("mass")).valid());
        window.undoStack().undo();
        QCOMPARE(document.project().graph.elements.size(), elements);

        // Another window pastes it, and its save keeps it.
        EditorWindow other;
        const QString otherPath = test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir);
        QVERIFY(other.openProject(otherPath));
        other.show();
        QVERIFY(QTest::qWaitForWindowActive(&other));
        const std::size_t otherElements = other.document()->project().graph.elements.size();
        test::Canvas otherCanvas(other);
        QTest::keyClick(otherCanvas.viewport(), Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(other.document()->project().graph.elements.size(), otherElements + 3);
        QVERIFY(test::named(*other.document(), QStringLiteral("mass")).valid()); // free there: kept
        QTest::keyClick(&other, Qt::Key_S, Qt::ControlModifier);
        auto saved = io::loadProjectFile(otherPath);
        QVERIFY2(saved.ok(), qPrintable(saved.errorText()));
        QCOMPARE(saved->graph.elements.size(), otherElements + 3);
        QVERIFY(saved->graph.elementByName(QStringLiteral("spring")));
    }

    void pastingTextThatIsNoProjectSaysSo()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QGuiApplication::clipboard()->setText(QStringLiteral("just some words"));
        test::Canvas canvas(window);
        const std::size_t elements = window.document()->project().graph.elements.size();
        QTest::keyClick(canvas.viewport(), Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(window.document()->project().graph.elements.size(), elements);
        QCOMPARE(window.undoStack().count(), 0);
        QVERIFY2(window.messages().contains(QStringLiteral("no elements to paste")),
            qPrintable(window.messages()));
    }
};

QTEST_MAIN(TestClipboard)
#include "test_clipboard.moc"
