// Sliders on submodel instances, offscreen, with real clicks, drags and keys: "Add slider"
// (Ctrl+L) on an instance's row in the Element panel (a local definition's "Cap", the
// flagship's PZT "K_p") makes a slider named as the run's overrides name it ("Sub.Cap"),
// starting from the definition's default in its unit; dragging reruns with that override,
// value for value runExperiment()'s; releasing is one undoable edit of the instance's
// override; Escape makes none. A slider on an element moved into the instance ("Sub.R1.R")
// sets the instance's "R1.R" override. Rows with a slider carry a mark and a tooltip in the
// parameter table and in the Element panel, gone with the slider.
// Set PAYNTER_SCREENSHOT_DIR=DIR to keep pictures of the window.
#include "canvas_support.h"
#include "core/kinds/run_experiment.h"
#include "slider_support.h"
#include "support/editor_support.h"
#include "support/project_support.h"
#include "support/rc_instance_project.h"
#include "widgets/editor/drag_slider.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/live_rerun.h"
#include "widgets/editor/parameter_slider.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/run_panel.h"
#include "widgets/editor/slider_panel.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QStatusBar>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QToolButton>

using namespace paynter;
using namespace paynter::test;
using widgets::DragSlider;
using widgets::EditorWindow;
using widgets::ParameterSlider;

namespace {

// Clicks the element on the canvas and then its parameter's row in the Element panel.
QModelIndex clickElementRow(EditorWindow& window, const QString& element, const QString& parameter)
{
    const Element* e = window.document()->project().graph.elementByName(element);
    if (!e)
        return {};
    test::Canvas canvas(window);
    canvas.click(canvas.centre(e->id));
    if (window.elementParameterModel()->element() != e->id)
        return {};
    auto* inspector = window.findChild<QTableView*>(QStringLiteral("elementParameters"));
    for (int r = 0; inspector && r < window.elementParameterModel()->rowCount(); ++r) {
        const QModelIndex index
            = window.elementParameterModel()->index(r, widgets::ElementParameterModel::Parameter);
        if (index.data().toString() != parameter)
            continue;
        inspector->scrollTo(index);
        QTest::mouseClick(inspector->viewport(), Qt::LeftButton, {}, inspector->visualRect(index).center());
        return inspector->currentIndex().row() == r ? index : QModelIndex();
    }
    return {};
}

QTableView* elementTable(EditorWindow& window)
{
    return window.findChild<QTableView*>(QStringLiteral("elementParameters"));
}

QString overrideOf(EditorWindow& window, const QString& instance, const QString& key)
{
    const Element* e = window.document()->project().graph.elementByName(instance);
    return e ? e->parameters.value(key) : QStringLiteral("(no element)");
}

bool hasOverride(EditorWindow& window, const QString& instance, const QString& key)
{
    const Element* e = window.document()->project().graph.elementByName(instance);
    return e && e->parameters.contains(key);
}

bool marked(const QModelIndex& index)
{
    return !index.data(Qt::DecorationRole).isNull()
        && index.data(Qt::ToolTipRole).toString() == QLatin1String("has a slider in the Sliders dock");
}

} // namespace

class TestInstanceSliders : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void instanceParameterFromTheElementPanel()
    {
        QTemporaryDir dir;
        const QString path = writeRcInstanceProject(dir);
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("charge"));
        const auto nominal = expectedCurves(window, QStringLiteral("charge"), {});
        QVERIFY(!nominal.empty());

        // Ctrl+L on the instance's "Cap" row: a slider for the override, around the definition's 1000 uF.
        const QModelIndex capRow = clickElementRow(window, QStringLiteral("Sub"), QStringLiteral("Cap"));
        QVERIFY(capRow.isValid());
        QVERIFY(!marked(capRow));
        const int beforeAdd = window.undoStack().count();
        QTest::keyClick(elementTable(window), Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("Sub.Cap"));
        QVERIFY(slider);
        QCOMPARE(window.undoStack().count(), beforeAdd + 1);
        QCOMPARE(slider->setting().minimum, 500.0);
        QCOMPARE(slider->setting().maximum, 1500.0);
        QVERIFY2(slider->valueLabel()->text().contains(QStringLiteral("1000 uF")),
            qPrintable(slider->valueLabel()->text()));
        QVERIFY(slider->slider()->isEnabled());
        QVERIFY(marked(capRow)); // the Element panel's row shows it has a slider
        test::screenshot(*elementTable(window), QStringLiteral("element-panel-slider-mark"));
        QTRY_VERIFY(slider->isVisible());

        // Drag: the rerun overrides Sub.Cap, as runExperiment with that override gives.
        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 4, 0));
        QVERIFY(track->value() > 500);
        const QString dragged = textAt(slider);
        QVERIFY(replotted.wait(30000));
        QTRY_VERIFY_WITH_TIMEOUT(!window.liveRerun()->isBusy(), 30000);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("charge"), { { QStringLiteral("Sub.Cap"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        QVERIFY(!sameCurves(curves, nominal, 1e-6)); // the override does reach the model
        QVERIFY(!hasOverride(window, QStringLiteral("Sub"), QStringLiteral("Cap"))); // no edit while dragging
        test::screenshot(window, QStringLiteral("instance-slider-dragged"));

        // Release: one undoable edit, the instance's override.
        const int beforeRelease = window.undoStack().index();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 4, 0));
        QCOMPARE(window.undoStack().index(), beforeRelease + 1);
        QCOMPARE(overrideOf(window, QStringLiteral("Sub"), QStringLiteral("Cap")), dragged);
        QCOMPARE(capRow.data(Qt::DisplayRole).toString(), QStringLiteral("Cap"));
        QCOMPARE(window.elementParameterModel()
                     ->index(capRow.row(), widgets::ElementParameterModel::Expression)
                     .data()
                     .toString(),
            dragged);
        test::press(window, QKeySequence::Undo);
        QVERIFY(!hasOverride(window, QStringLiteral("Sub"), QStringLiteral("Cap")));
        QCOMPARE(track->value(), 500); // back at the definition's value
        test::press(window, QKeySequence::Redo);
        QCOMPARE(overrideOf(window, QStringLiteral("Sub"), QStringLiteral("Cap")), dragged);
        QCOMPARE(track->value(),
            slider->setting().positionOf(dragged.toDouble())); // the override is where it starts now
        test::press(window, QKeySequence::Undo);

        // Escape during a drag: no edit, and the plot is the document's again.
        const int beforeEscape = window.undoStack().index();
        const QPoint again = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, again);
        QTest::mouseMove(track, again - QPoint(track->width() / 5, 0));
        QVERIFY(track->value() < 500);
        QVERIFY(replotted.wait(30000));
        QTest::keyClick(track, Qt::Key_Escape);
        QCOMPARE(track->value(), 500);
        QTest::mouseRelease(track, Qt::LeftButton, {}, again - QPoint(track->width() / 5, 0));
        QCOMPARE(window.undoStack().index(), beforeEscape);
        QVERIFY(!hasOverride(window, QStringLiteral("Sub"), QStringLiteral("Cap")));
        QTRY_VERIFY_WITH_TIMEOUT(sameCurves(plottedCurves(window.plot()), nominal, 1e-12), 30000);

        // Removing the slider in the dock takes the mark away.
        auto* remove = slider->findChild<QToolButton*>(QStringLiteral("removeSlider"));
        QVERIFY(remove);
        QTest::mouseClick(remove, Qt::LeftButton);
        QTRY_COMPARE(window.sliderPanel()->sliderCount(), 0);
        QVERIFY(!marked(
            window.elementParameterModel()->index(capRow.row(), widgets::ElementParameterModel::Parameter)));
    }

    void elementMovedIntoTheInstanceSetsItsOverride()
    {
        // A slider kept from before R1 went into the submodel: "Sub.R1.R" (the flattener
        // takes the instance's override "R1.R" for it).
        QTemporaryDir dir;
        const QString path = writeRcInstanceProject(dir,
            R"j({ "sliders": [ { "parameter": "Sub.R1.R", "min": 500, "max": 1500, "log": false } ] })j");
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("charge"));
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("Sub.R1.R"));
        QVERIFY(slider);
        QTRY_VERIFY(slider->isVisible());
        QVERIFY(slider->slider()->isEnabled()); // its value is the definition's R1.R, 1000
        QCOMPARE(slider->slider()->value(), 500);

        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 3, 0));
        const QString dragged = textAt(slider);
        QVERIFY(replotted.wait(30000));
        QTRY_VERIFY_WITH_TIMEOUT(!window.liveRerun()->isBusy(), 30000);
        const auto curves
            = expectedCurves(window, QStringLiteral("charge"), { { QStringLiteral("Sub.R1.R"), dragged } });
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(!sameCurves(curves, expectedCurves(window, QStringLiteral("charge"), {}), 1e-6));

        const int before = window.undoStack().index();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 3, 0));
        QCOMPARE(window.undoStack().index(), before + 1);
        QCOMPARE(overrideOf(window, QStringLiteral("Sub"), QStringLiteral("R1.R")), dragged);
        // The document's run with the edit is the curve the drag showed.
        QVERIFY(sameCurves(expectedCurves(window, QStringLiteral("charge"), {}), curves, 1e-12));
        test::press(window, QKeySequence::Undo);
        QVERIFY(!hasOverride(window, QStringLiteral("Sub"), QStringLiteral("R1.R")));
        QCOMPARE(track->value(), 500);
    }

    void sliderOnAnUnknownInnerParameterIsRefused()
    {
        // A slider whose instance has no such inner parameter cannot be dragged into a silent no-op.
        QTemporaryDir dir;
        const QString path = writeRcInstanceProject(
            dir, R"j({ "sliders": [ { "parameter": "Sub.R9.R", "min": 0, "max": 1, "log": false } ] })j");
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("Sub.R9.R"));
        QVERIFY(slider);
        QVERIFY(!slider->slider()->isEnabled()); // no value to start from
        QVERIFY(slider->valueLabel()->text().contains(QStringLiteral("no such parameter")));
        QVERIFY2(slider->toolTip().contains(QStringLiteral(
                     "submodel 'Sub' (rc) has no parameter and no inner element's parameter 'R9.R'")),
            qPrintable(slider->toolTip()));
    }

    void formulaOverrideGetsNoSlider()
    {
        // An override that is a formula is no number to slide: Ctrl+L says so and adds nothing.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(writeRcInstanceProject(dir, "{}", R"j({ "Cap": "V0*200" })j")));
        QVERIFY(clickElementRow(window, QStringLiteral("Sub"), QStringLiteral("Cap")).isValid());
        const int before = window.undoStack().count();
        QTest::keyClick(elementTable(window), Qt::Key_L, Qt::ControlModifier);
        QCOMPARE(window.sliderPanel()->sliderCount(), 0);
        QCOMPARE(window.undoStack().count(), before);
        QVERIFY2(window.statusBar()->currentMessage().contains(
                     QStringLiteral("Sub.Cap is not a plain number (V0*200)")),
            qPrintable(window.statusBar()->currentMessage()));
    }

    void parameterTableMarksItsSliders()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(writeRcInstanceProject(dir)));
        QTableView* table = test::parameterTable(window);
        const QModelIndex name
            = test::shownParameterCell(window, QStringLiteral("V0"), widgets::ParameterTableModel::Name);
        QVERIFY(test::clickParameterCell(window, QStringLiteral("V0")));
        QVERIFY(!marked(name));
        QTest::keyClick(table, Qt::Key_L, Qt::ControlModifier);
        QVERIFY(window.sliderPanel()->sliderFor(QStringLiteral("V0")));
        QVERIFY(marked(name));
        QCOMPARE(name.data().toString(), QStringLiteral("V0")); // the name itself stays as typed
        QVERIFY(table->columnWidth(widgets::ParameterTableModel::Name)
            > 16 + table->fontMetrics().horizontalAdvance(QStringLiteral("V0"))); // mark and name, not elided
        QTRY_VERIFY(window.sliderPanel()->sliderFor(QStringLiteral("V0"))->isVisible());
        test::screenshot(window, QStringLiteral("parameter-table-slider-mark"));
        test::press(window, QKeySequence::Undo); // the slider goes, and its mark
        QCOMPARE(window.sliderPanel()->sliderCount(), 0);
        QVERIFY(!marked(name));
    }

    void flagshipPztStiffnessFromTheElementPanel()
    {
        // The flagship's PZT is a library instance: its K_p slider starts at the
        // definition's 60 N/um, and releasing overrides it on that instance only.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("travel-x"));
        const QModelIndex row = clickElementRow(window, QStringLiteral("pzt_I"), QStringLiteral("K_p"));
        QVERIFY(row.isValid());
        QTest::keyClick(elementTable(window), Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("pzt_I.K_p"));
        QVERIFY(slider);
        QCOMPARE(slider->setting().minimum, 30.0);
        QCOMPARE(slider->setting().maximum, 90.0);
        QVERIFY2(slider->valueLabel()->text().contains(QStringLiteral("60 N/um")),
            qPrintable(slider->valueLabel()->text()));
        QVERIFY(marked(row));
        QTRY_VERIFY(slider->isVisible());

        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 4, 0));
        const QString dragged = textAt(slider);
        QVERIFY(replotted.wait(60000));
        QTRY_VERIFY_WITH_TIMEOUT(!window.liveRerun()->isBusy(), 60000);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("travel-x"), { { QStringLiteral("pzt_I.K_p"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        // The run before is listed with the definition's value it had.
        QListWidget* runs = window.runPanel()->runsList();
        QVERIFY(runs->count() >= 1);
        QVERIFY2(runs->item(runs->count() - 1)
                     ->text()
                     .contains(QStringLiteral("pzt_I.K_p = 60 (now %1)").arg(dragged)),
            qPrintable(runs->item(runs->count() - 1)->text()));
        test::screenshot(window, QStringLiteral("flagship-pzt-slider"));

        const int before = window.undoStack().index();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 4, 0));
        QCOMPARE(window.undoStack().index(), before + 1);
        QCOMPARE(overrideOf(window, QStringLiteral("pzt_I"), QStringLiteral("K_p")), dragged);
        QVERIFY(!hasOverride(window, QStringLiteral("pzt_II"), QStringLiteral("K_p")));
        test::press(window, QKeySequence::Undo);
        QVERIFY(!hasOverride(window, QStringLiteral("pzt_I"), QStringLiteral("K_p")));
    }
};

QTEST_MAIN(TestInstanceSliders)
#include "test_instance_sliders.moc"
