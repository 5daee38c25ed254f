// Edit > Make submodel from selection as a user uses it: a rubber band over the RLC loop,
// Ctrl+G, and the loop is one instance of a new definition, selected, drawn with its port
// and the source's bond on it; it runs to the same result; double-click shows the
// definition; Ctrl+Z gives back the project exactly. Nothing selected: the action is off;
// a refused selection says why in the Messages pane and changes nothing.
#include "canvas_support.h"
#include "support/editor_support.h"

#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "widgets/editor/slider_settings.h"

#include <QAction>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

// A rubber band from above left of the named elements to below right of them.
void bandAround(EditorWindow& window, test::Canvas& canvas, const QStringList& names)
{
    QRectF band;
    for (const QString& name : names)
        band = band.united(canvas.item(test::named(*window.document(), name))->symbolSceneRect());
    band.adjust(-12, -12, 12, 12);
    canvas.drag(band.topLeft(), band.bottomRight());
}

ExperimentResult runShown(EditorWindow& window)
{
    QSignalSpy finished(&window, &EditorWindow::runFinished);
    if (!window.runExperiment(QStringLiteral("step")) || !finished.wait(60000)
        || !finished.first().first().toBool() || !window.lastResult())
        qFatal("the run failed: %s", qPrintable(window.messages()));
    return *window.lastResult();
}

} // namespace

class TestMakeSubmodel : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void rubberBandThenCtrlGMakesOneInstanceAndUndoRestores()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.setSubmodelNamePrompt([](const QString& suggested) { return suggested; });
        // The example with a slider on the resistor's own parameter, which has to follow it.
        const QString path = test::copyOf(QStringLiteral("projects/examples/series-rlc.bgproj"), dir);
        auto withSlider = io::loadProjectFile(path);
        QVERIFY(withSlider);
        withSlider->ui = widgets::withSliders(withSlider->ui, { { QStringLiteral("R1.R"), 5, 20, false } });
        QVERIFY(test::writeFile(path, io::writeProject(withSlider.value())));
        QVERIFY(window.openProject(path));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        const Project original = document.project();
        const ExperimentResult before = runShown(window);

        auto* action = window.findChild<QAction*>(QStringLiteral("makeSubmodel"));
        QVERIFY(action);
        QVERIFY(!action->isEnabled()); // nothing selected yet
        bandAround(window, canvas, { "loop", "R1", "L1", "C1" });
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(4));
        QVERIFY(action->isEnabled());

        QTest::keyClick(canvas.viewport(), Qt::Key_G, Qt::ControlModifier);
        QCOMPARE(window.undoStack().count(), 1);
        const Project& made = document.project();
        QCOMPARE(made.submodels.size(), std::size_t(1));
        QCOMPARE(made.submodels.front().name, QStringLiteral("Submodel1"));
        QCOMPARE(made.submodels.front().graph.elements.size(), std::size_t(4));
        QCOMPARE(made.graph.elements.size(), std::size_t(3));
        const ElementId instance = test::named(document, QStringLiteral("Submodel1"));
        QVERIFY(instance.valid());
        QCOMPARE(made.graph.element(instance)->kind, ElementKind::Submodel);
        QCOMPARE(window.scene()->selectedElements(), std::vector<ElementId> { instance });
        QVERIFY(window.scene()->itemFor(instance));
        const ElementId loop = original.graph.elementByName(QStringLiteral("loop"))->id;
        QVERIFY(!test::named(document, QStringLiteral("loop")).valid());
        QVERIFY(!window.scene()->itemFor(loop)); // its symbol went with it
        // The source's bond now ends at the instance's port, and the canvas assigns causality.
        QCOMPARE(made.graph.bonds.at(BondId { 1 }).to, (PortRef { instance, QStringLiteral("loop") }));
        QCOMPARE(widgets::slidersOf(made.ui).front().parameter, QStringLiteral("Submodel1.R1.R"));
        const auto& causality = window.scene()->causality();
        QVERIFY2(causality.has_value(), qPrintable(window.scene()->causalityProblems().toString()));
        test::screenshot(window, QStringLiteral("make-submodel"));

        const ExperimentResult after = runShown(window);
        QCOMPARE(after.columns.size(), before.columns.size());
        for (std::size_t c = 0; c < before.columns.size(); ++c) {
            QCOMPARE(after.columns[c].name, before.columns[c].name);
            QCOMPARE(after.columns[c].values.size(), before.columns[c].values.size());
            for (std::size_t i = 0; i < before.columns[c].values.size(); ++i)
                QVERIFY(test::closeRelative(
                    after.columns[c].values[i], before.columns[c].values[i], 1e-9, 1e-15));
        }

        // Double-click: the definition, with the four elements moved into it.
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(instance)));
        QCOMPARE(window.definitionDepth(), 1);
        int drawn = 0;
        for (QGraphicsItem* item : window.shownScene()->items())
            drawn += qgraphicsitem_cast<widgets::ElementItem*>(item) ? 1 : 0;
        QCOMPARE(drawn, 4);
        test::screenshot(window, QStringLiteral("make-submodel-definition"));
        window.showLevel(0);

        QTest::keyClick(canvas.viewport(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(document.project() == original);
        QVERIFY(window.scene()->itemFor(test::named(document, QStringLiteral("loop"))));
        QVERIFY(!window.scene()->itemFor(instance));
        QVERIFY(!document.isModified());
        QTest::keySequence(canvas.viewport(), QKeySequence(QKeySequence::Redo)); // the platform's redo keys
        QCOMPARE(document.project().submodels.size(), std::size_t(1));
        QVERIFY(window.scene()->itemFor(instance));
        // Saved as an edit of the file's text, it reads back as it is.
        QVERIFY2(window.saveProject(path), qPrintable(window.messages()));
        auto saved = io::loadProjectFile(path);
        QVERIFY2(saved, qPrintable(saved.errorText()));
        QVERIFY(saved.value() == document.project());
    }

    // The motor's electrical side: the supply's bond and the shaft's each end at a port of
    // their own, and the canvas assigns causality through the instance.
    void twoBondsAcrossTheBorderTwoPorts()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.setSubmodelNamePrompt([](const QString& suggested) { return suggested; });
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/dc-motor.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        bandAround(window, canvas, { "armature", "Ra", "La", "motor" });
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(4));
        QTest::keyClick(canvas.viewport(), Qt::Key_G, Qt::ControlModifier);
        const ElementId instance = test::named(document, QStringLiteral("Submodel1"));
        QVERIFY2(instance.valid(), qPrintable(window.messages()));
        const Graph& graph = document.project().graph;
        QCOMPARE(
            graph.bonds.size(), std::size_t(4)); // supply's, the shaft's and the two of the shaft junction
        QCOMPARE(graph.bonds.at(BondId { 1 }).to, (PortRef { instance, QStringLiteral("armature") }));
        QCOMPARE(graph.bonds.at(BondId { 5 }).from, (PortRef { instance, QStringLiteral("motor_p2") }));
        const auto& causality = window.scene()->causality();
        QVERIFY2(causality.has_value(), qPrintable(window.scene()->causalityProblems().toString()));
        test::screenshot(window, QStringLiteral("make-submodel-two-ports"));
    }

    // Right click on one of the selected elements: the canvas's menu, with the action.
    void fromTheCanvasContextMenu()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.setSubmodelNamePrompt([](const QString& suggested) { return suggested; });
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/series-rlc.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        bandAround(window, canvas, { "R1", "L1" });
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(2));
        QTest::mouseClick(canvas.viewport(), Qt::RightButton, {},
            canvas.toView(canvas.centre(test::named(document, QStringLiteral("L1")))));
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(2)); // the selection stays
        QVERIFY(!window.messages().contains(QStringLiteral("Drop the bond"))); // a click is no connection
        auto* menu = window.findChild<QMenu*>(QStringLiteral("canvasMenu"));
        QVERIFY(menu);
        QTRY_VERIFY(menu->isVisible());
        auto* action = window.findChild<QAction*>(QStringLiteral("makeSubmodel"));
        QVERIFY(menu->actions().contains(action));
        test::screenshot(window, QStringLiteral("make-submodel-context-menu"));
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
        QCOMPARE(document.project().submodels.size(), std::size_t(1));
        QCOMPARE(document.project().submodels.front().ports.size(), std::size_t(2));
        QCOMPARE(window.scene()->selectedElements(),
            std::vector<ElementId> { test::named(document, QStringLiteral("Submodel1")) });
        QTRY_VERIFY(!window.findChild<QMenu*>(QStringLiteral("canvasMenu")));
        // A right drag is still a connection being drawn, not a menu: dropped on nothing, it says so.
        const QPointF c1 = canvas.centre(test::named(document, QStringLiteral("C1")));
        canvas.drag(c1, c1 + QPointF(0, 90), {}, Qt::RightButton);
        QVERIFY2(window.messages().contains(QStringLiteral("Drop the bond on the element it goes to")),
            qPrintable(window.messages()));
        QVERIFY(!window.findChild<QMenu*>(QStringLiteral("canvasMenu")));
    }

    // The user names the definition: the prompt suggests the first free "Submodel<n>"; a
    // cancel does nothing; a name that is not an identifier, or taken, is refused with why.
    void theUserNamesTheDefinition()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QStringList suggested;
        QString answer;
        window.setSubmodelNamePrompt([&](const QString& s) {
            suggested << s;
            return answer;
        });
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/series-rlc.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        bandAround(window, canvas, { "R1", "L1" });
        const auto makeIt = [&](const QString& name) {
            answer = name;
            QTest::keyClick(canvas.viewport(), Qt::Key_G, Qt::ControlModifier);
        };
        makeIt(QString()); // cancelled
        QCOMPARE(suggested, QStringList { "Submodel1" });
        QCOMPARE(window.undoStack().count(), 0);
        makeIt(QStringLiteral("2x"));
        QVERIFY2(window.messages().contains(QStringLiteral("submodel '2x': invalid name")),
            qPrintable(window.messages()));
        QCOMPARE(window.undoStack().count(), 0);
        makeIt(QStringLiteral("Losses"));
        QCOMPARE(window.undoStack().count(), 1);
        QCOMPARE(document.project().submodels.front().name, QStringLiteral("Losses"));
        const ElementId losses = test::named(document, QStringLiteral("Losses"));
        QVERIFY(losses.valid());
        // The next one: the name just used is taken (the suggestion is still the first free one).
        bandAround(window, canvas, { "C1" });
        makeIt(QStringLiteral("Losses"));
        QCOMPARE(suggested.last(), QStringLiteral("Submodel1"));
        QVERIFY2(window.messages().contains(QStringLiteral(
                     "submodel 'Losses': the project has a submodel definition of that name already")),
            qPrintable(window.messages()));
        QCOMPARE(window.undoStack().count(), 1);
    }

    void aRefusedSelectionSaysWhyAndChangesNothing()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.setSubmodelNamePrompt([](const QString& suggested) { return suggested; });
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        const Project original = window.document()->project();
        // The displacement sensor alone: what it measures would stay outside.
        QTest::mouseClick(canvas.viewport(), Qt::LeftButton, {},
            canvas.toView(canvas.centre(test::named(*window.document(), QStringLiteral("x")))));
        QCOMPARE(window.scene()->selectedElements().size(), std::size_t(1));
        window.findChild<QAction*>(QStringLiteral("makeSubmodel"))->trigger();
        QCOMPARE(window.undoStack().count(), 0);
        QVERIFY(window.document()->project() == original);
        QVERIFY2(window.messages().contains(QStringLiteral(
                     "element 'x': the sensor measures 'mass', which stays outside the selection")),
            qPrintable(window.messages()));
    }
};

QTEST_MAIN(TestMakeSubmodel)
#include "test_make_submodel.moc"
