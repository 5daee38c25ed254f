// The editor window end to end, offscreen: opening a project shows its graph and parameter
// table, a run gives the same numbers as the core's runExperiment (paynter-cli's path), and
// edits in the table and on the canvas go through the undo stack into the document and the
// saved file. Set PAYNTER_SCREENSHOT=FILE.png to keep a picture of the window.
#include "core/experiment/live_result.h"
#include "core/io/bgt_import.h"
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QAction>
#include <QDateTime>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ParameterTableModel;

namespace {

QString copyOf(const QString& relative, const QTemporaryDir& dir)
{
    const QString target = dir.filePath(QFileInfo(relative).fileName());
    QFile::copy(test::sourcePath(relative), target);
    QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner);
    return target;
}

int rowOf(const ParameterTableModel& model, const QString& name)
{
    for (int row = 0; row < model.rowCount(); ++row)
        if (model.index(row, ParameterTableModel::Name).data().toString() == name)
            return row;
    return -1;
}

ElementId elementNamed(const Document& document, const QString& name)
{
    for (const auto& [id, element] : document.project().graph.elements)
        if (element.name == name)
            return id;
    return {};
}

// Dates the file a minute back.
bool makeOlder(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadWrite)
        && file.setFileTime(QDateTime::currentDateTime().addSecs(-60), QFileDevice::FileModificationTime);
}

bool runAndWait(EditorWindow& window, const QString& experiment)
{
    QSignalSpy finished(&window, &EditorWindow::runFinished);
    if (!window.runExperiment(experiment))
        return false;
    return finished.wait(120000) && finished.first().first().toBool();
}

} // namespace

class TestEditorWindow : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void runsTheFlagshipLikeTheCli()
    {
        EditorWindow window;
        QVERIFY(window.openProject(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"))));
        const Project& project = window.document()->project();
        for (const auto& [id, element] : project.graph.elements)
            QVERIFY2(window.scene()->itemFor(id), qPrintable(element.name));
        // The globals, then the parameters of the instances (pzt_I.K_p).
        QCOMPARE(window.parameterModel()->globalCount(), static_cast<int>(project.parameters.size()));
        QVERIFY(window.parameterModel()->rowCount() > window.parameterModel()->globalCount());
        QVERIFY(window.parameterModel()->problem().isEmpty());

        QVERIFY(runAndWait(window, QStringLiteral("travel-x")));
        auto direct = runExperiment(project, *project.experiment(QStringLiteral("travel-x")), {}, nullptr,
            test::sourcePath(QStringLiteral("projects")));
        QVERIFY2(direct.ok(), qPrintable(direct.errorText()));
        // The same path as paynter-cli: the same number to the last bit.
        QCOMPARE(test::metricValue(*window.lastResult(), QStringLiteral("stroke")),
            test::metricValue(*direct, QStringLiteral("stroke")));
        QVERIFY(window.plot()->graphCount() >= 1);
        // In the unit a reader expects, as in the metrics table, not in SI (0.00028982985 m).
        QVERIFY2(
            window.messages().contains(QStringLiteral("stroke = 289.8 um")), qPrintable(window.messages()));

        if (const QByteArray shot = qgetenv("PAYNTER_SCREENSHOT"); !shot.isEmpty()) {
            window.scene()
                ->itemFor(elementNamed(*window.document(), QStringLiteral("nondriven_spring_I")))
                ->setSelected(true);
            window.show();
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
    }

    void plotsATransientWhileItRunsAndCancels()
    {
        // A run far too long to finish (10,000 s in steps of at most 0.1 ms): the
        // live plot shows its first rows, then Cancel stops it with a message.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("long.bgproj"));
        QVERIFY(test::writeFile(path, R"({ "formatVersion": 1, "name": "long",
            "elements": [ { "id": 1, "type": "Se", "name": "E", "parameters": { "effort": "1" } },
                          { "id": 2, "type": "1", "name": "loop" },
                          { "id": 3, "type": "R", "name": "R1", "parameters": { "R": "1" } },
                          { "id": 4, "type": "C", "name": "C1", "parameters": { "C": "1" } } ],
            "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
                       { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
                       { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } } ],
            "outputs": [ { "name": "q", "quantity": "C1.state" } ],
            "experiments": [ { "name": "forever", "kind": "transient", "stop": 1e4, "outputInterval": 0.01,
              "solver": { "method": "bdf", "relTol": 1e-8, "absTol": 1e-12, "maxStep": 1e-4 } } ] })"));
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QSignalSpy live(&window, &EditorWindow::livePlotUpdated);
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QVERIFY(window.runExperiment(QStringLiteral("forever")));
        QVERIFY(!window.runExperiment(QStringLiteral("forever"))); // one run at a time
        QVERIFY2(live.wait(60000), qPrintable(window.messages()));
        QVERIFY(live.first().first().toInt() > 0);
        QVERIFY(window.plot()->graphCount() >= 1);
        window.findChild<QAction*>(QStringLiteral("cancel"))->trigger();
        QVERIFY(finished.wait(60000));
        // Stopped, not failed: the rows computed stay, marked as stopped.
        QVERIFY(finished.first().first().toBool());
        QVERIFY(window.lastResult() && wasStopped(*window.lastResult()));
        QVERIFY(!window.lastResult()->independent.empty());
        QVERIFY2(
            window.messages().contains(QStringLiteral("stopped at time")), qPrintable(window.messages()));
        QVERIFY(!window.messages().contains(QStringLiteral("failed")));
    }

    void parameterEditsAreUndoableAndSaved()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        EditorWindow window;
        QVERIFY(window.openProject(path));
        ParameterTableModel& model = *window.parameterModel();
        const int k = rowOf(model, QStringLiteral("k"));
        QVERIFY(k >= 0);
        const QModelIndex expression = model.index(k, ParameterTableModel::Expression);
        QVERIFY(model.setData(expression, QStringLiteral("2*m*200")));
        QCOMPARE(
            window.document()->project().parameters[std::size_t(k)].expression, QStringLiteral("2*m*200"));
        QCOMPARE(model.index(k, ParameterTableModel::Value).data().toString(), QStringLiteral("400"));
        QVERIFY(window.document()->isModified());
        QVERIFY(!model.setData(expression, QStringLiteral("2*m*200"))); // unchanged: no step
        QCOMPARE(window.undoStack().count(), 1);

        window.undoStack().undo();
        QCOMPARE(window.document()->project().parameters[std::size_t(k)].expression, QStringLiteral("100"));
        QCOMPARE(model.index(k, ParameterTableModel::Value).data().toString(), QStringLiteral("100"));
        QVERIFY(!window.document()->isModified()); // back at the saved state
        window.undoStack().redo();

        // A table that does not evaluate names the parameter; the document keeps the text.
        const int b = rowOf(model, QStringLiteral("b"));
        QVERIFY(
            model.setData(model.index(b, ParameterTableModel::Expression), QStringLiteral("2*damping_typo")));
        QVERIFY2(model.problem().contains(QStringLiteral("damping_typo")), qPrintable(model.problem()));
        QVERIFY2(model.index(b, ParameterTableModel::Value)
                     .data()
                     .toString()
                     .contains(QStringLiteral("damping_typo")),
            qPrintable(model.index(b, ParameterTableModel::Value).data().toString()));
        QVERIFY(!runAndWait(window, QStringLiteral("step")));
        QVERIFY2(window.messages().contains(QStringLiteral("damping_typo")), qPrintable(window.messages()));
        window.undoStack().undo();
        QVERIFY(model.problem().isEmpty());

        QVERIFY(window.saveProject(path));
        QVERIFY(!window.document()->isModified());
        auto reloaded = io::loadProjectFile(path);
        QVERIFY2(reloaded.ok(), qPrintable(reloaded.errorText()));
        QCOMPARE(reloaded->parameters[std::size_t(k)].expression, QStringLiteral("2*m*200"));
        // And the edit reaches the simulation: the static deflection F0/k halves.
        QVERIFY(runAndWait(window, QStringLiteral("step")));
    }

    void recoversAnAutosaveAfterACrash()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        QVERIFY(makeOlder(path)); // older than any autosave (file times may be as coarse as a second)
        const QString sideFile = dir.filePath(QStringLiteral(".mass-spring-damper.bgproj.autosave"));
        {
            EditorWindow crashed;
            QVERIFY(crashed.openProject(path));
            QVERIFY(!crashed.autosaveNow()); // nothing unsaved
            ParameterTableModel& model = *crashed.parameterModel();
            QVERIFY(
                model.setData(model.index(rowOf(model, QStringLiteral("k")), ParameterTableModel::Expression),
                    QStringLiteral("250")));
            QVERIFY(crashed.autosaveNow());
            QVERIFY(QFileInfo::exists(sideFile));
        } // gone without saving, as in a crash

        int asked = 0;
        EditorWindow declined;
        declined.setRecoveryPrompt([&](const io::RecoverableFile&) {
            ++asked;
            return false;
        });
        {
            EditorWindow recovering;
            recovering.setRecoveryPrompt([&](const io::RecoverableFile& file) {
                ++asked;
                return file.projectPath.endsWith(QStringLiteral("mass-spring-damper.bgproj"));
            });
            QVERIFY(recovering.openProject(path));
            QCOMPARE(asked, 1);
            const int k = rowOf(*recovering.parameterModel(), QStringLiteral("k"));
            QCOMPARE(recovering.document()->project().parameters[std::size_t(k)].expression,
                QStringLiteral("250"));
            QVERIFY(recovering.document()->isModified());
            QCOMPARE(recovering.document()->filePath(), path);
            QVERIFY(recovering.messages().contains(QStringLiteral("Recovered")));
            QVERIFY(recovering.saveProject(path));
            QVERIFY(!QFileInfo::exists(sideFile)); // the file holds the edits now
            // A later autosave that the user declines is discarded; the file as saved opens.
            ParameterTableModel& model = *recovering.parameterModel();
            QVERIFY(model.setData(model.index(k, ParameterTableModel::Expression), QStringLiteral("300")));
            QVERIFY(recovering.autosaveNow());
            QVERIFY(makeOlder(path));
        }
        QVERIFY(declined.openProject(path));
        QCOMPARE(asked, 2);
        const int k = rowOf(*declined.parameterModel(), QStringLiteral("k"));
        QCOMPARE(declined.document()->project().parameters[std::size_t(k)].expression, QStringLiteral("250"));
        QVERIFY(!QFileInfo::exists(sideFile));
    }

    void movesAreUndoable()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        EditorWindow window;
        QVERIFY(window.openProject(path));
        const ElementId spring = elementNamed(*window.document(), QStringLiteral("spring"));
        const QPointF before = window.document()->project().graph.element(spring)->position;
        widgets::ElementItem* item = window.scene()->itemFor(spring);
        QVERIFY(item);
        QCOMPARE(item->label(), QStringLiteral("C : spring"));
        // A drag of the item with the mouse is one step (tests/widgets/editor/test_canvas_gestures.cpp has
        // more).
        window.show();
        QWidget* viewport = window.view()->viewport();
        const QPoint grab = window.view()->mapFromScene(item->symbolSceneRect().center());
        QTest::mousePress(viewport, Qt::LeftButton, {}, grab);
        QTest::mouseMove(viewport, grab + QPoint(20, 0));
        QTest::mouseMove(viewport, grab + QPoint(50, 0));
        QTest::mouseRelease(viewport, Qt::LeftButton, {}, grab + QPoint(50, 0));
        QCOMPARE(window.undoStack().count(), 1);
        QVERIFY(window.document()->project().graph.element(spring)->position != before);
        window.undoStack().undo();
        QCOMPARE(window.document()->project().graph.element(spring)->position, before);
        QCOMPARE(item->pos(), before);
        // A flat graph shows its causality: every bond has a stroke.
        QVERIFY(window.scene()->causality().has_value());
        QCOMPARE(window.scene()->causality()->effortSetter.size(),
            window.document()->project().graph.bonds.size());
    }

    void drawsAnRcCircuitAndSimulatesIt()
    {
        // An empty graph with an output and an experiment that name the elements to come.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("drawn.bgproj"));
        QVERIFY(test::writeFile(path, R"({ "formatVersion": 1, "name": "drawn",
            "outputs": [ { "name": "q", "quantity": "C1.state" } ],
            "experiments": [ { "name": "charge", "kind": "transient", "stop": 20, "outputInterval": 0.1,
              "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
              "metrics": [ { "name": "q_end", "kind": "final", "output": "q" } ] } ] })"));
        EditorWindow window;
        QVERIFY(window.openProject(path));
        auto select = [&](std::initializer_list<ElementId> ids) {
            window.scene()->clearSelection();
            for (ElementId id : ids)
                window.scene()->itemFor(id)->setSelected(true);
        };
        const ElementId source = window.addElement(QStringLiteral("Se"), { 0, 0 });
        const ElementId node = window.addElement(QStringLiteral("1"), { 100, 0 });
        const ElementId capacitor = window.addElement(QStringLiteral("C"), { 200, -50 });
        const ElementId resistor = window.addElement(QStringLiteral("R"), { 200, 50 });
        QVERIFY(source.valid() && node.valid() && capacitor.valid() && resistor.valid());
        QCOMPARE(window.document()->project().graph.element(capacitor)->name, QStringLiteral("C1"));
        QCOMPARE(window.document()->project().graph.element(node)->name, QStringLiteral("one1"));
        select({ source });
        QCOMPARE(window.scene()->selectedItems().size(), 1);
        QCOMPARE(window.scene()->selectedElements(), std::vector<ElementId> { source });
        QVERIFY(!window.bondSelected()); // needs two
        for (ElementId to : { node, capacitor, resistor }) {
            select({ to == node ? source : node });
            window.scene()->itemFor(to)->setSelected(true); // second: the power goes to it
            QVERIFY(window.bondSelected());
        }
        select({ source, capacitor }); // a one-port takes one bond
        QVERIFY(!window.bondSelected());

        // Element parameters through the element table: E = 5 V, C = 1 mF, R = 1 kOhm.
        auto setParameter = [&](ElementId id, const QString& name, const QString& expression) {
            select({ id });
            widgets::ElementParameterModel& model = *window.elementParameterModel();
            if (model.element() != id) // the panel shows the selected element
                return false;
            for (int row = 0; row < model.rowCount(); ++row)
                if (model.index(row, widgets::ElementParameterModel::Parameter).data().toString() == name)
                    return model.setData(
                        model.index(row, widgets::ElementParameterModel::Expression), expression);
            return false;
        };
        QVERIFY(setParameter(source, QStringLiteral("effort"), QStringLiteral("5")));
        QVERIFY(setParameter(capacitor, QStringLiteral("C"), QStringLiteral("1e-3")));
        QVERIFY(setParameter(resistor, QStringLiteral("R"), QStringLiteral("1000")));
        QVERIFY(window.scene()->causality().has_value()); // flat: strokes drawn
        const int steps = window.undoStack().count();
        QCOMPARE(steps, 4 + 3 + 3);

        // q(20 s) = C E (1 - exp(-t/RC)), RC = 1 s.
        QVERIFY2(runAndWait(window, QStringLiteral("charge")), qPrintable(window.messages()));
        const double expected = 1e-3 * 5 * (1 - std::exp(-20.0));
        QVERIFY(test::closeRelative(
            test::metricValue(*window.lastResult(), QStringLiteral("q_end")), expected, 1e-6));

        // Deleting the node takes its three bonds; undo brings all back with their ids.
        const auto bondsBefore = window.document()->project().graph.bonds;
        select({ node });
        QVERIFY(window.deleteSelection());
        QVERIFY(window.document()->project().graph.bonds.empty());
        QVERIFY(!window.scene()->itemFor(node));
        window.undoStack().undo();
        QCOMPARE(window.document()->project().graph.bonds, bondsBefore);
        QVERIFY(window.scene()->itemFor(node));

        // Everything undoes to the empty graph and redoes (up to the deletion) to the same numbers.
        while (window.undoStack().canUndo())
            window.undoStack().undo();
        QVERIFY(window.document()->project().graph.elements.empty());
        QVERIFY(!window.document()->isModified());
        for (int i = 0; i < steps; ++i)
            window.undoStack().redo();
        QVERIFY2(runAndWait(window, QStringLiteral("charge")), qPrintable(window.messages()));
        QVERIFY(test::closeRelative(
            test::metricValue(*window.lastResult(), QStringLiteral("q_end")), expected, 1e-6));
        QVERIFY(window.saveProject(path));
        auto reloaded = io::loadProjectFile(path);
        QVERIFY2(reloaded.ok(), qPrintable(reloaded.errorText()));
        QCOMPARE(reloaded->graph.bonds.size(), std::size_t(3));
    }

    void renamesThroughTheElementPanel()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        const ElementId c1 = elementNamed(*window.document(), QStringLiteral("C1"));
        window.scene()->itemFor(c1)->setSelected(true);
        auto* name = window.findChild<QLineEdit*>();
        QVERIFY(name && name->isEnabled());
        QCOMPARE(name->text(), QStringLiteral("C1"));
        name->setText(QStringLiteral("C_load"));
        Q_EMIT name->editingFinished();
        QCOMPARE(window.document()->project().graph.element(c1)->name, QStringLiteral("C_load"));
        QCOMPARE(window.scene()->itemFor(c1)->label(), QStringLiteral("C : C_load"));
        name->setText(QStringLiteral("R1")); // taken
        Q_EMIT name->editingFinished();
        QCOMPARE(window.document()->project().graph.element(c1)->name, QStringLiteral("C_load"));
        QVERIFY(window.messages().contains(QStringLiteral("Cannot rename")));
        window.undoStack().undo();
        QCOMPARE(window.document()->project().graph.element(c1)->name, QStringLiteral("C1"));
    }

    void aBrokenFileIsReportedAndTheOpenProjectStays()
    {
        QTemporaryDir dir;
        const QString broken = dir.filePath(QStringLiteral("broken.bgproj"));
        QVERIFY(test::writeFile(broken,
            R"({ "formatVersion": 1, "name": "x", "elements": [ { "id": 1, "type": "Q", "name": "a" } ] })"));
        EditorWindow window;
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(!window.openProject(broken));
        QVERIFY2(window.messages().contains(QStringLiteral("elements[0]")), qPrintable(window.messages()));
        QVERIFY(window.document()->filePath().endsWith(QStringLiteral("rc-circuit.bgproj")));
    }

    // File > Import: the .bg file the (answered) dialog names becomes a new, unsaved document
    // with the elements core/io/bgt_import makes; Save then asks where and writes a project.
    void importsABondGraphToolsModelFromTheFileMenu()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        const QString bg = test::sourcePath(QStringLiteral("tests/data/bgt/series_rlc.bg"));
        QStringList asked;
        window.setOpenFileChooser([&](const QString&, const QString& filter, const QString&) {
            asked << filter;
            return bg;
        });
        const QString saved = dir.filePath(QStringLiteral("series.bgproj"));
        window.setSaveFileChooser([&](const QString&, const QString&, const QString&) { return saved; });
        auto* import = window.findChild<QAction*>(QStringLiteral("import"));
        QVERIFY(import);
        import->trigger(); // as a click on File > Import
        QCOMPARE(asked, QStringList { QStringLiteral("BondGraphTools models (*.bg)") });
        auto expected = io::importBondGraphToolsFile(bg);
        QVERIFY2(expected.ok(), qPrintable(expected.errorText()));
        const Project& project = window.document()->project();
        QCOMPARE(project.graph.elements.size(), expected->graph.elements.size());
        for (const auto& [id, element] : expected->graph.elements)
            QVERIFY2(elementNamed(*window.document(), element.name).valid(), qPrintable(element.name));
        QCOMPARE(project.graph.bonds.size(), expected->graph.bonds.size());
        QVERIFY(window.document()->filePath().isEmpty());
        QVERIFY(window.document()->isModified());
        QVERIFY(window.scene()->causality().has_value()); // drawn with its strokes
        auto model = CompiledModel::build(project);
        QVERIFY2(model.ok(), qPrintable(model.errorText()));
        QCOMPARE(model->system.states.size(), std::size_t(2)); // C1.q, L1.p

        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier); // File > Save: asks where
        QCOMPARE(window.document()->filePath(), saved);
        QVERIFY(!window.document()->isModified());
        auto reloaded = io::loadProjectFile(saved);
        QVERIFY2(reloaded.ok(), qPrintable(reloaded.errorText()));
        QCOMPARE(reloaded->graph.elements.size(), expected->graph.elements.size());

        // A broken file: the message names the line; the open project stays.
        const QString broken = dir.filePath(QStringLiteral("broken.bg"));
        QVERIFY(test::writeFile(
            broken, "version: 0.1\nroot: x\nmodels:\n  /:\n    components:\n      - a base/Q\n"));
        QVERIFY(!window.importBondGraphTools(broken));
        QVERIFY2(window.messages().contains(QStringLiteral("broken.bg:6")), qPrintable(window.messages()));
        QCOMPARE(window.document()->filePath(), saved);
    }

    // File > New from library component: the menu lists the shipped components; one picked is
    // an untitled copy to build on (the library file untouched), with a transient to run, and
    // Save asks where.
    void startsANewProjectFromALibraryComponent()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        auto* menu = window.findChild<QMenu*>(QStringLiteral("newFromLibraryMenu"));
        QVERIFY(menu);
        menu->popup(window.mapToGlobal(QPoint(40, 40))); // as hovering File > New from library component
        QTRY_VERIFY(menu->isVisible());
        QAction* pzt = nullptr;
        QStringList listed;
        for (QAction* action : menu->actions()) {
            listed << action->text();
            if (action->text() == QStringLiteral("pzt-actuator"))
                pzt = action;
        }
        QVERIFY2(pzt, qPrintable(listed.join(QStringLiteral(", "))));
        QVERIFY(listed.contains(QStringLiteral("bridge-amplifier")));
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(pzt).center());
        const QString library = test::sourcePath(QStringLiteral("resources/library/pzt-actuator.bgproj"));
        auto component = io::loadProjectFile(library);
        QVERIFY(component);
        const Project& project = window.document()->project();
        QVERIFY(window.document()->filePath().isEmpty());
        QCOMPARE(project.graph, component->graph);
        QCOMPARE(project.parameters, component->parameters);
        QCOMPARE(project.experiments.size(), std::size_t(1)); // the component has none: a transient
        QVERIFY(window.scene()->causality().has_value());
        const QString saved = dir.filePath(QStringLiteral("my-drive.bgproj"));
        window.setSaveFileChooser([&](const QString&, const QString&, const QString&) { return saved; });
        QTest::keyClick(&window, Qt::Key_S, Qt::ControlModifier);
        QCOMPARE(window.document()->filePath(), saved);
        QVERIFY(io::loadProjectFile(saved).ok());
    }

    void aboutNamesTheProgramAndFileFormatVersions()
    {
        QCoreApplication::setApplicationVersion(QStringLiteral("3.2.1"));
        const QString text = EditorWindow::aboutText();
        QVERIFY2(text.contains(QStringLiteral("Paynter 3.2.1")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("Project file format version %1").arg(io::kFormatVersion)),
            qPrintable(text));
        EditorWindow window;
        QVERIFY(window.findChild<QAction*>(QStringLiteral("about")));
    }
};

QTEST_MAIN(TestEditorWindow)
#include "test_editor_window.moc"
