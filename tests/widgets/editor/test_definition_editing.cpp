// Editing a local submodel definition in place, with the mouse and keys: a double-click on an
// instance opens its definition; there a drag moves an element, a palette kind clicked onto
// the canvas adds one, a drag from its band bonds it and the Element panel changes a
// parameter of what is selected there, each one step of the window's undo
// stack that changes the project's definition (and so every instance: the flattened model
// has the new element); undo and redo take the shown definition back and forth, the file
// saved holds the edits, and a definition whose instance an undo removes closes. A library
// component's definition stays read-only (test_submodel_editing).
// Set PAYNTER_SCREENSHOT_DIR=DIR to keep pictures of the window.
#include "canvas_support.h"
#include "core/io/project_file.h"
#include "core/model/flatten.h"
#include "support/editor_support.h"
#include "support/project_support.h"
#include "support/rc_instance_project.h"

#include <QLineEdit>
#include <QMenu>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ParameterTableModel;

namespace {

const SubmodelDefinition& rcDefinition(const EditorWindow& window)
{
    const SubmodelDefinition* definition = window.document()->project().submodel(QStringLiteral("rc"));
    if (!definition)
        qFatal("the project lost its definition rc");
    return *definition;
}

ElementId inDefinition(const EditorWindow& window, const QString& name)
{
    const Element* e = rcDefinition(window).graph.elementByName(name);
    return e ? e->id : ElementId {};
}

// Double-clicks the instance `name` of the project's graph.
void openInstance(EditorWindow& window, test::Canvas& canvas, const QString& name)
{
    const ElementId instance = test::named(*window.document(), name);
    QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(instance)));
}

QStringList flattenedNames(const Project& project)
{
    auto flat = flatten(project, {});
    QStringList names;
    if (flat)
        for (const auto& [id, e] : flat.value().project.graph.elements)
            names << e.name;
    names.sort();
    return names;
}

} // namespace

class TestDefinitionEditing : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void gesturesInALocalDefinitionEditTheProjectOneStepEach()
    {
        QTemporaryDir dir;
        const QString path = test::writeRcInstanceProject(dir);
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const SubmodelDefinition original = rcDefinition(window);
        openInstance(window, canvas, QStringLiteral("Sub"));
        QCOMPARE(window.definitionDepth(), 1);
        QVERIFY(!window.shownScene()->isReadOnly());
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("every instance of rc")),
            qPrintable(window.statusBar()->currentMessage()));

        // A drag of C1: one step, the project's definition has it where it was dropped.
        const ElementId c1 = inDefinition(window, QStringLiteral("C1"));
        const QPointF from = canvas.item(c1)->pos();
        canvas.drag(canvas.centre(c1), canvas.centre(c1) + QPointF(60, 40));
        QCOMPARE(window.undoStack().count(), 1);
        const QPointF moved = rcDefinition(window).graph.element(c1)->position;
        QCOMPARE(moved, from + QPointF(60, 40));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("move C1 in rc"));
        QVERIFY(window.isModified());

        // An inductor from the palette, clicked onto the canvas, then bonded to the loop.
        QTreeWidgetItem* entry = window.palette()->entry(QStringLiteral("I"));
        QVERIFY(entry);
        QTest::mouseClick(window.palette()->viewport(), Qt::LeftButton, {},
            window.palette()->visualItemRect(entry).center());
        QCOMPARE(window.shownScene()->placing(), QStringLiteral("I"));
        canvas.click({ -120, 0 });
        const ElementId i1 = inDefinition(window, QStringLiteral("I1"));
        QVERIFY(i1.valid());
        QCOMPARE(window.undoStack().count(), 2);
        QVERIFY(canvas.item(i1));
        canvas.connect(inDefinition(window, QStringLiteral("loop")), i1);
        QCOMPARE(window.undoStack().count(), 3);
        QCOMPARE(rcDefinition(window).graph.bonds.size(), std::size_t { 3 });
        // Every instance has it: the project's flattened model has the inductor in Sub.
        QVERIFY2(flattenedNames(window.document()->project()).contains(QStringLiteral("Sub.I1")),
            qPrintable(flattenedNames(window.document()->project()).join(QLatin1Char(' '))));
        // C1's capacitance from the Element panel, which shows what is selected in the definition.
        canvas.click(canvas.centre(c1));
        auto* inspector = window.findChild<QTableView*>(QStringLiteral("elementParameters"));
        QVERIFY(inspector);
        QCOMPARE(window.findChild<QLineEdit*>(QStringLiteral("elementName"))->text(), QStringLiteral("C1"));
        int row = -1;
        for (int r = 0; r < inspector->model()->rowCount(); ++r)
            if (inspector->model()->index(r, widgets::ElementParameterModel::Parameter).data()
                == QStringLiteral("C"))
                row = r;
        QVERIFY(row >= 0);
        QVERIFY(test::typeIntoElementParameterCell(*inspector, row, QStringLiteral("2*Cap")));
        QCOMPARE(rcDefinition(window).graph.element(c1)->parameters.value(QStringLiteral("C")),
            QStringLiteral("2*Cap"));
        QCOMPARE(window.undoStack().count(), 4);
        QVERIFY2(window.undoStack().undoText().endsWith(QStringLiteral(" in rc")),
            qPrintable(window.undoStack().undoText()));
        test::screenshot(window, QStringLiteral("definition-edited"));

        // Undo takes the shown definition back, step by step; redo forward again.
        test::press(window, QKeySequence::Undo);
        QCOMPARE(rcDefinition(window).graph.element(c1)->parameters.value(QStringLiteral("C")),
            QStringLiteral("Cap"));
        QCOMPARE(inspector->model()->index(row, widgets::ElementParameterModel::Expression).data(),
            QStringLiteral("Cap"));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(rcDefinition(window).graph.bonds.size(), std::size_t { 2 });
        test::press(window, QKeySequence::Undo);
        QVERIFY(!inDefinition(window, QStringLiteral("I1")).valid());
        QVERIFY(!canvas.item(i1));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(rcDefinition(window), original);
        QCOMPARE(canvas.item(c1)->pos(), from);
        QVERIFY(!window.isModified());
        test::press(window, QKeySequence::Redo);
        QCOMPARE(canvas.item(c1)->pos(), moved);
        QCOMPARE(rcDefinition(window).graph.element(c1)->position, moved);

        // Saved: the file holds the definition as edited.
        QVERIFY(window.saveProject(path));
        auto saved = io::loadProjectFile(path);
        QVERIFY2(saved, qPrintable(saved.errors().toString()));
        QCOMPARE(saved.value().submodel(QStringLiteral("rc"))->graph.element(c1)->position, moved);
        QVERIFY(!window.isModified());

        // Back up: the project's graph, its instance unchanged.
        auto* back = window.findChild<QToolButton*>(QStringLiteral("crumb0"));
        QVERIFY(back);
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(window.definitionDepth(), 0);
        QCOMPARE(window.view()->scene(), window.scene());
    }

    void anUndoThatRemovesTheDefinitionClosesIt()
    {
        // A submodel made from the selection, opened, edited; undoing back past its making
        // leaves no definition to show, so the canvas goes back to the project's graph.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::writeRcInstanceProject(dir)));
        QVERIFY(test::showAndActivate(window));
        window.setSubmodelNamePrompt([](const QString&) { return QStringLiteral("source"); });
        test::Canvas canvas(window);
        const ElementId vs = test::named(*window.document(), QStringLiteral("Vs"));
        canvas.click(canvas.centre(vs));
        QVERIFY(window.makeSubmodelFromSelection());
        QCOMPARE(window.undoStack().count(), 1);
        QVERIFY(window.document()->project().submodel(QStringLiteral("source")));
        openInstance(window, canvas, QStringLiteral("source"));
        QCOMPARE(window.definitionDepth(), 1);
        QVERIFY(!window.shownScene()->isReadOnly());
        QTest::mouseMove(canvas.viewport(), QPoint(40, 40)); // a free spot of the canvas
        canvas.type(QStringLiteral("R"));
        QTRY_COMPARE_WITH_TIMEOUT(window.undoStack().count(), 2, 3000); // after the typed-kind pause
        QVERIFY(window.document()
                    ->project()
                    .submodel(QStringLiteral("source"))
                    ->graph.elementByName(QStringLiteral("R1")));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.definitionDepth(), 1);
        test::press(window, QKeySequence::Undo);
        QVERIFY(!window.document()->project().submodel(QStringLiteral("source")));
        QCOMPARE(window.definitionDepth(), 0);
        QCOMPARE(window.view()->scene(), window.scene());
        test::press(window, QKeySequence::Redo); // the instance is back, on the project's graph
        QVERIFY(window.document()->project().submodel(QStringLiteral("source")));
        QCOMPARE(window.definitionDepth(), 0);
    }

    void theParametersDockShowsTheOpenDefinitionsOwn()
    {
        // Inside rc the Parameters dock is rc's table: its default Cap edited there is one step of
        // the project (every instance takes it); its names stay, as the overrides name them.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::writeRcInstanceProject(dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        QVERIFY(test::shownParameterCell(window, QStringLiteral("V0"), ParameterTableModel::Name).isValid());
        openInstance(window, canvas, QStringLiteral("Sub"));
        QCOMPARE(window.definitionDepth(), 1);
        QVERIFY(!test::shownParameterCell(window, QStringLiteral("V0"), ParameterTableModel::Name).isValid());
        const QModelIndex name
            = test::shownParameterCell(window, QStringLiteral("Cap"), ParameterTableModel::Name);
        QVERIFY(name.isValid());
        QVERIFY(!(name.flags() & Qt::ItemIsEditable));
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("Cap"), ParameterTableModel::Expression, QStringLiteral("2000")));
        QCOMPARE(rcDefinition(window).parameters.front().expression, QStringLiteral("2000"));
        QVERIFY2(window.undoStack().undoText().endsWith(QStringLiteral(" in rc")),
            qPrintable(window.undoStack().undoText()));
        test::screenshot(window, QStringLiteral("definition-parameters"));

        QTest::mouseClick(window.findChild<QToolButton*>(QStringLiteral("crumb0")), Qt::LeftButton);
        QVERIFY(test::shownParameterCell(window, QStringLiteral("V0"), ParameterTableModel::Name).isValid());
        test::press(window, QKeySequence::Undo);
        QCOMPARE(rcDefinition(window).parameters.front().expression, QStringLiteral("1000"));
    }

    void anEmbeddedLibraryComponentIsEditedInPlace()
    {
        // The flagship's PZT drive refers to the library; its context menu embeds a copy, which
        // opens editable; undo gives the library reference back.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId pzt = test::named(*window.document(), QStringLiteral("pzt_I"));
        QCOMPARE(window.document()->project().graph.element(pzt)->settings.value(kLibrarySetting),
            QStringLiteral("pzt-actuator"));
        QTest::mouseClick(canvas.viewport(), Qt::RightButton, {}, canvas.toView(canvas.centre(pzt)));
        auto* menu = window.findChild<QMenu*>(QStringLiteral("canvasMenu"));
        QVERIFY(menu);
        QTRY_VERIFY(menu->isVisible());
        QAction* embed = menu->findChild<QAction*>(QStringLiteral("embedComponent"));
        QVERIFY(embed);
        QCOMPARE(embed->text(), QStringLiteral("&Embed pzt-actuator in the project"));
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(embed).center());
        const Element& instance = *window.document()->project().graph.element(pzt);
        QCOMPARE(instance.settings.value(kDefinitionSetting), QStringLiteral("pzt_actuator"));
        QVERIFY(window.document()->project().submodel(QStringLiteral("pzt_actuator")));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("embed pzt_actuator of pzt_I"));

        openInstance(window, canvas, QStringLiteral("pzt_I"));
        QCOMPARE(window.definitionDepth(), 1);
        QVERIFY(!window.shownScene()->isReadOnly());
        test::screenshot(window, QStringLiteral("embedded-component"));
        QTest::mouseClick(window.findChild<QToolButton*>(QStringLiteral("crumb0")), Qt::LeftButton);
        QCOMPARE(window.definitionDepth(), 0);
        window.activateWindow(); // the context menu had the keyboard
        QVERIFY(QTest::qWaitForWindowActive(&window));
        canvas.click(canvas.centre(pzt)); // the canvas has the keys, not a field of a dock
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.document()->project().graph.element(pzt)->settings.value(kLibrarySetting),
            QStringLiteral("pzt-actuator"));
        QVERIFY(!window.document()->project().submodel(QStringLiteral("pzt_actuator")));
    }
};

QTEST_MAIN(TestDefinitionEditing)
#include "test_definition_editing.moc"
