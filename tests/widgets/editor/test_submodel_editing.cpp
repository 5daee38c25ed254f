// Submodels and equations in the window, with the mouse and keys: a double-click on an
// instance of the flagship opens its library definition (read-only, with causal strokes on
// every bond) under a breadcrumb whose first crumb goes back; an instance's parameter is
// overridden in the element panel (greyed default, bold override, cleared to remove it), one
// undo step each; the equations dock lists the drawn model's equations in the user's names
// and follows an edit.
#include "canvas_support.h"
#include "support/editor_support.h"
#include "support/project_support.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/equation_view.h"

#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTableView>
#include <QToolButton>

using namespace paynter;
using widgets::EditorWindow;

namespace {

int rowNamed(const QAbstractItemModel& model, const QString& name)
{
    for (int row = 0; row < model.rowCount(); ++row)
        if (model.index(row, widgets::ElementParameterModel::Parameter).data().toString() == name)
            return row;
    return -1;
}

} // namespace

class TestSubmodelEditing : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void doubleClickOpensTheDefinitionAndTheBreadcrumbLeadsBack()
    {
        EditorWindow window;
        QVERIFY(window.openProject(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"))));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId pzt = test::named(*window.document(), QStringLiteral("pzt_I"));
        QVERIFY(pzt.valid());
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(pzt)));
        QCOMPARE(window.definitionDepth(), 1);
        widgets::GraphScene* definition = window.shownScene();
        QVERIFY(definition != window.scene());
        QCOMPARE(window.view()->scene(), definition);
        QVERIFY(definition->isReadOnly());
        // Every element and bond of the library component's file, every bond with its stroke.
        const Project component = test::loadExample(QStringLiteral("resources/library/pzt-actuator.bgproj"));
        int drawn = 0;
        for (QGraphicsItem* item : definition->items())
            drawn += qgraphicsitem_cast<widgets::ElementItem*>(item) ? 1 : 0;
        QCOMPARE(drawn, static_cast<int>(component.graph.elements.size()));
        const auto& assignment = definition->causality();
        QVERIFY2(assignment.has_value(), qPrintable(definition->causalityProblems().toString()));
        QCOMPARE(assignment->effortSetter.size(), component.graph.bonds.size());
        auto* back = window.findChild<QToolButton*>(QStringLiteral("crumb0"));
        QVERIFY(back && back->isVisible());
        QCOMPARE(back->text(), QStringLiteral("piezo-platform"));
        QCOMPARE(window.findChild<QToolButton*>(QStringLiteral("crumb1"))->text(),
            QStringLiteral("pzt_I : pzt-actuator"));
        // Read-only: a typed kind places nothing, a drag moves nothing.
        QTest::keyClicks(canvas.viewport(), QStringLiteral("C"));
        QTest::qWait(900); // past the typed-kind pause
        QCOMPARE(window.undoStack().count(), 0);
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(window.definitionDepth(), 0);
        QCOMPARE(window.view()->scene(), window.scene());
        QVERIFY(!window.findChild<QWidget*>(QStringLiteral("breadcrumb"))->isVisible());
        QCOMPARE(window.undoStack().count(), 0);
        QVERIFY(!window.document()->isModified());
    }

    void anInstanceParameterIsOverriddenAndTheOverrideRemoved()
    {
        EditorWindow window;
        QVERIFY(window.openProject(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"))));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId pzt = test::named(*window.document(), QStringLiteral("pzt_I"));
        canvas.click(canvas.centre(pzt));
        QCOMPARE(window.scene()->selectedElements(), std::vector<ElementId> { pzt });
        auto* table = window.findChild<QTableView*>(QStringLiteral("elementParameters"));
        QVERIFY(table);
        // Every parameter of the definition is listed, the definition's value greyed.
        const int row = rowNamed(*table->model(), QStringLiteral("K_p"));
        QVERIFY(row >= 0);
        QVERIFY(rowNamed(*table->model(), QStringLiteral("R_e")) >= 0);
        QVERIFY(!window.elementParameterModel()->isOwn(row));
        const QString before
            = window.document()->project().graph.element(pzt)->parameters.value(QStringLiteral("K_p"));
        QVERIFY(before.isEmpty());

        QVERIFY(test::typeIntoElementParameterCell(*table, row, QStringLiteral("70e6")));
        QCOMPARE(window.document()->project().graph.element(pzt)->parameters.value(QStringLiteral("K_p")),
            QStringLiteral("70e6"));
        QVERIFY(window.elementParameterModel()->isOwn(row));
        QVERIFY(table->model()
                    ->index(row, widgets::ElementParameterModel::Expression)
                    .data(Qt::FontRole)
                    .value<QFont>()
                    .bold());
        QCOMPARE(window.undoStack().count(), 1);
        // The other instance keeps the definition's value.
        QVERIFY(!window.document()
                     ->project()
                     .graph.elementByName(QStringLiteral("pzt_II"))
                     ->parameters.contains(QStringLiteral("K_p")));

        // Cleared: the override goes, the definition's value shows again.
        QVERIFY(test::typeIntoElementParameterCell(*table, row, QString()));
        QVERIFY(!window.document()->project().graph.element(pzt)->parameters.contains(QStringLiteral("K_p")));
        QVERIFY(!window.elementParameterModel()->isOwn(row));
        QCOMPARE(window.undoStack().count(), 2);
        window.undoStack().undo();
        window.undoStack().undo();
        QVERIFY(!window.document()->isModified());
    }

    void theEquationsDockFollowsTheDrawing()
    {
        EditorWindow window;
        QVERIFY(window.newProject());
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const ElementId source = canvas.drop(QStringLiteral("Se"), { -100, 0 });
        const ElementId node = canvas.drop(QStringLiteral("1"), { 0, 0 });
        const ElementId mass = canvas.drop(QStringLiteral("I"), { 0, -80 });
        canvas.connect(source, node);
        canvas.connect(node, mass);
        QCOMPARE(window.document()->project().graph.bonds.size(), std::size_t(2));
        QTRY_VERIFY2(window.equations()->text().contains(QStringLiteral("I1")),
            qPrintable(window.equations()->text()));
        QVERIFY(!window.equations()->text().contains(QStringLiteral("R1")));
        // A damper added: its equation appears after the edit.
        const ElementId damper = canvas.drop(QStringLiteral("R"), { 0, 80 });
        canvas.connect(node, damper);
        QTRY_VERIFY2(window.equations()->text().contains(QStringLiteral("R1")),
            qPrintable(window.equations()->text()));
        QCOMPARE(canvas.offCanvas(), 0);
    }
};

QTEST_MAIN(TestSubmodelEditing)
#include "test_submodel_editing.moc"
