// Labels edited in place on the canvas, with clicks and keys: a double click on an element's
// name opens a line edit over it (Enter renames with every reference, one undo step), on its
// main parameter ("C = 1/k") edits that expression; F2 opens the name of the selected element;
// Escape leaves the label as it was; a taken name is refused with the reason; inside a local
// definition a rename reaches the project's references through the instance.
#include "canvas_support.h"
#include "support/editor_support.h"
#include "support/rc_instance_project.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/label_editor.h"

#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ElementItem;
using Line = widgets::ElementItem::LabelLine;

namespace {

widgets::LabelEditor* openEditor(EditorWindow& window)
{
    for (auto* editor : window.findChildren<widgets::LabelEditor*>())
        if (editor->isVisible())
            return editor;
    return nullptr;
}

// Double-clicks the line of the element's label, as a user does.
widgets::LabelEditor* doubleClickLabel(EditorWindow& window, test::Canvas& canvas, ElementId id, Line line)
{
    const QPointF at = canvas.item(id)->labelLineSceneRect(line).center();
    QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(at));
    return openEditor(window);
}

void type(widgets::LabelEditor* editor, const QString& text, Qt::Key end = Qt::Key_Return)
{
    editor->selectAll();
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, end);
    QCoreApplication::processEvents(); // the editor deletes itself later
}

const Element* named(const EditorWindow& window, const QString& name)
{
    return window.document()->project().graph.elementByName(name);
}

} // namespace

class TestLabelEditing : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void nameAndParameterAreEditedOnTheCanvas()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId spring = test::named(*window.document(), QStringLiteral("spring"));

        widgets::LabelEditor* editor = doubleClickLabel(window, canvas, spring, Line::Name);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("spring"));
        QVERIFY(editor->hasFocus());
        test::screenshot(window, QStringLiteral("label-editing"));
        type(editor, QStringLiteral("k_spring"));
        QVERIFY(!openEditor(window));
        QVERIFY(named(window, QStringLiteral("k_spring")));
        QCOMPARE(canvas.item(spring)->label(), QStringLiteral("C : k_spring"));
        // The sensor of its neighbour still measures what it did; outputs naming it follow.
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("rename spring to k_spring"));

        editor = doubleClickLabel(window, canvas, spring, Line::Parameter);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("1/k"));
        type(editor, QStringLiteral("2/k"));
        QCOMPARE(named(window, QStringLiteral("k_spring"))->parameters.value(QStringLiteral("C")),
            QStringLiteral("2/k"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("set k_spring.C"));

        test::press(window, QKeySequence::Undo);
        QCOMPARE(named(window, QStringLiteral("k_spring"))->parameters.value(QStringLiteral("C")),
            QStringLiteral("1/k"));
        test::press(window, QKeySequence::Undo);
        QVERIFY(named(window, QStringLiteral("spring")));
    }

    void f2OpensTheNameAndEscapeLeavesIt()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId damper = test::named(*window.document(), QStringLiteral("damper"));
        canvas.click(canvas.centre(damper));
        QTest::keyClick(canvas.viewport(), Qt::Key_F2);
        widgets::LabelEditor* editor = openEditor(window);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("damper"));
        type(editor, QStringLiteral("b_damper"), Qt::Key_Escape);
        QVERIFY(!openEditor(window));
        QVERIFY(named(window, QStringLiteral("damper")));
        QCOMPARE(window.undoStack().count(), 0);

        // A taken name: refused, the reason in the Messages dock, nothing changed.
        canvas.click(canvas.centre(damper));
        QTest::keyClick(canvas.viewport(), Qt::Key_F2);
        type(openEditor(window), QStringLiteral("mass"));
        QVERIFY(named(window, QStringLiteral("damper")));
        QCOMPARE(window.undoStack().count(), 0);
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot rename 'damper' to 'mass'")),
            qPrintable(window.messages()));
    }

    void anElementOfALocalDefinitionIsRenamedEverywhere()
    {
        // Inside the definition rc of instance Sub: C1 renamed on its label; the project's
        // output Sub.C1.e follows, one undo step of the project.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::writeRcInstanceProject(dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId instance = test::named(*window.document(), QStringLiteral("Sub"));
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(instance)));
        QCOMPARE(window.definitionDepth(), 1);
        const ElementId c1 = test::named(*window.shownDocument(), QStringLiteral("C1"));
        widgets::LabelEditor* editor = doubleClickLabel(window, canvas, c1, Line::Name);
        QVERIFY(editor);
        type(editor, QStringLiteral("cap"));
        const Project& project = window.document()->project();
        QCOMPARE(project.submodel(QStringLiteral("rc"))->graph.element(c1)->name, QStringLiteral("cap"));
        QCOMPARE(project.outputs.front().quantity, QStringLiteral("Sub.cap.e"));
        QCOMPARE(window.shownDocument()->project().graph.element(c1)->name, QStringLiteral("cap"));
        QCOMPARE(canvas.item(c1)->label(), QStringLiteral("C : cap"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("rename C1 to cap in rc"));
        QCOMPARE(window.findChild<QLineEdit*>(QStringLiteral("elementName"))->text(), QStringLiteral("cap"));
        canvas.click(canvas.centre(c1));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.document()->project().outputs.front().quantity, QStringLiteral("Sub.C1.e"));
        QCOMPARE(canvas.item(c1)->label(), QStringLiteral("C : C1"));
    }

    void clickingElsewhereCommits()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId mass = test::named(*window.document(), QStringLiteral("mass"));
        widgets::LabelEditor* editor = doubleClickLabel(window, canvas, mass, Line::Parameter);
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("m"));
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("2*m"));
        // A click on empty canvas takes the focus away: the edit is kept, as in a table cell.
        QTest::mouseClick(canvas.viewport(), Qt::LeftButton, {}, QPoint(4, 4)); // a corner: no element there
        QTRY_VERIFY(!openEditor(window));
        QCOMPARE(named(window, QStringLiteral("mass"))->parameters.value(QStringLiteral("I")),
            QStringLiteral("2*m"));
    }
};

QTEST_MAIN(TestLabelEditing)
#include "test_label_editing.moc"
