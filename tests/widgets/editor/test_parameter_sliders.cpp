// Parameter sliders in the window, offscreen, with real clicks, drags and keys: "Add
// slider" from a parameter row's context menu (the RC circuit's C) or by Ctrl+L (the
// flagship's hinge thickness t_h) puts a slider of +-50 % into the Sliders dock; dragging
// its handle reruns the selected experiment and the plotted curve is, value for value,
// what runExperiment() gives with the parameter overridden to the slider's value; a fast
// drag cancels the stale runs and plots only the newest; releasing makes one undoable edit
// of the expression; Escape during a drag makes none and plots the document's value again;
// the range and log scale are edited in the dock, saved in the project's ui section and
// back on reopen, and a project with sliders saves byte for byte as opened. The time from
// a value change to the replot is logged.
// Set PAYNTER_SCREENSHOT_DIR=DIR to keep pictures of the window.
#include "canvas_support.h"
#include "core/io/project_file.h"
#include "core/kinds/run_experiment.h"
#include "slider_support.h"
#include "support/editor_support.h"
#include "support/project_support.h"
#include "support/slow_load_curve.h"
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

#include <QCheckBox>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QProgressBar>
#include <QSignalSpy>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>

#include <cmath>

using namespace paynter;
using namespace paynter::test;
using widgets::DragSlider;
using widgets::EditorWindow;
using widgets::ParameterSlider;

namespace {

// Clicks the parameter's row in the parameter table, as a user picks it.
void clickParameterRow(EditorWindow& window, const QString& parameter)
{
    QVERIFY(test::parameterTable(window));
    QVERIFY(test::clickParameterCell(window, parameter));
}

// Right-clicks the row and picks "Add slider" from the context menu with a click.
void addSliderFromContextMenu(EditorWindow& window, const QString& parameter)
{
    clickParameterRow(window, parameter);
    QTableView* table = test::parameterTable(window);
    const QModelIndex index = table->currentIndex();
    bool picked = false;
    QTimer::singleShot(50, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        for (QAction* action : menu->actions())
            if (action->text() == QLatin1String("Add slider")) {
                QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
                picked = true;
            }
        if (!picked)
            menu->close();
    });
    const QPoint at = table->visualRect(index).center();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, table->viewport()->mapToGlobal(at));
    QApplication::sendEvent(table->viewport(), &event); // the menu runs its own loop until the pick
    QTRY_VERIFY(picked);
}

QJsonArray savedSliders(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll())
        .object()
        .value(QStringLiteral("ui"))
        .toObject()
        .value(QStringLiteral("sliders"))
        .toArray();
}

} // namespace

class TestParameterSliders : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void rcCircuitCapacitanceFromTheContextMenu()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir);
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("charge"));
        QVERIFY(window.runExperiment());
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QVERIFY(finished.wait(60000));
        const auto nominal = plottedCurves(window.plot());

        // A formula gets no slider; a plain number does, +-50 % of it, in its unit.
        clickParameterRow(window, QStringLiteral("tau"));
        QTest::keyClick(test::parameterTable(window), Qt::Key_L, Qt::ControlModifier);
        QCOMPARE(window.sliderPanel()->sliderCount(), 0);
        const int beforeAdd = window.undoStack().count();
        addSliderFromContextMenu(window, QStringLiteral("C"));
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("C"));
        QVERIFY(slider);
        QCOMPARE(window.undoStack().count(), beforeAdd + 1);
        QCOMPARE(slider->setting().minimum, 500.0);
        QCOMPARE(slider->setting().maximum, 1500.0);
        QVERIFY(!slider->setting().logScale);
        QVERIFY2(slider->valueLabel()->text().contains(QStringLiteral("1000 uF")),
            qPrintable(slider->valueLabel()->text()));
        QTRY_VERIFY(slider->isVisible()); // the dock came to the front with it
        QCOMPARE(slider->slider()->value(), 500);

        // Drag: the plot follows with C overridden to the slider's value, the nominal run faint under it.
        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 4, 0));
        QVERIFY(track->value() > 500);
        const QString dragged = textAt(slider);
        QVERIFY2(slider->valueLabel()->text().contains(dragged + QStringLiteral(" uF")),
            qPrintable(slider->valueLabel()->text()));
        QVERIFY(replotted.wait(30000));
        qInfo("RC charge: value change to replot %.1f ms", replotted.last().first().toDouble());
        QVERIFY(replotted.last().first().toDouble() < 5000.0);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("charge"), { { QStringLiteral("C"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        QVERIFY(!sameCurves(plottedCurves(window.plot()), nominal, 1e-6)); // it did change
        QVERIFY(window.runPanel()->runsList()->count() >= 1); // the run before, faint
        QVERIFY(window.runPanel()
                    ->runsList()
                    ->item(window.runPanel()->runsList()->count() - 1)
                    ->text()
                    .contains(QStringLiteral("C = 1000 (now %1)").arg(dragged)));
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")),
            QStringLiteral("1000")); // no edit while dragging
        test::screenshot(window, QStringLiteral("rc-slider-dragged"));

        // Release: one undoable edit of the expression.
        const int beforeRelease = window.undoStack().count();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 4, 0));
        QCOMPARE(window.undoStack().count(), beforeRelease + 1);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), dragged);
        QVERIFY(window.isModified());
        test::press(window, QKeySequence::Undo);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), QStringLiteral("1000"));
        QCOMPARE(track->value(), 500); // the slider follows the document
        test::press(window, QKeySequence::Redo);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), dragged);
        test::press(window, QKeySequence::Undo);

        // Escape during a drag: the value goes back, no edit, the plot shows C = 1000 again.
        const int beforeEscape = window.undoStack().index();
        const QPoint again = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, again);
        QTest::mouseMove(track, again - QPoint(track->width() / 5, 0));
        QVERIFY(track->value() < 500);
        QVERIFY(replotted.wait(30000));
        QVERIFY(!sameCurves(plottedCurves(window.plot()), nominal, 1e-6));
        QTest::keyClick(track, Qt::Key_Escape);
        QCOMPARE(track->value(), 500);
        QVERIFY2(slider->valueLabel()->text().contains(QStringLiteral("1000 uF")),
            qPrintable(slider->valueLabel()->text()));
        QTest::mouseMove(track, again + QPoint(track->width() / 5, 0)); // ignored until the release
        QCOMPARE(track->value(), 500);
        QTest::mouseRelease(track, Qt::LeftButton, {}, again + QPoint(track->width() / 5, 0));
        QCOMPARE(window.undoStack().index(), beforeEscape);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), QStringLiteral("1000"));
        QTRY_VERIFY_WITH_TIMEOUT(sameCurves(plottedCurves(window.plot()),
                                     expectedCurves(window, QStringLiteral("charge"), {}), 1e-12),
            30000);

        // A key step (no drag to take back) is one edit, and reruns.
        const int beforeKey = window.undoStack().index();
        const int replotsBeforeKey = static_cast<int>(replotted.size());
        track->setFocus();
        QTest::keyClick(track, Qt::Key_Right);
        QCOMPARE(track->value(), 501);
        QTRY_COMPARE(window.undoStack().index(), beforeKey + 1);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), QStringLiteral("1001"));
        QTRY_VERIFY_WITH_TIMEOUT(replotted.size() > replotsBeforeKey, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(sameCurves(plottedCurves(window.plot()),
                                     expectedCurves(window, QStringLiteral("charge"), {}), 1e-12),
            30000);
        test::press(window, QKeySequence::Undo);
        QCOMPARE(test::expressionOf(window, QStringLiteral("C")), QStringLiteral("1000"));

        // Undo of the slider's addition removes it; redo brings it back.
        window.undoStack().undo();
        QCOMPARE(window.sliderPanel()->sliderCount(), 0);
        window.undoStack().redo();
        QVERIFY(window.sliderPanel()->sliderFor(QStringLiteral("C")));

        // Renaming the parameter takes its slider along, in the same undo step.
        const int beforeRename = window.undoStack().index();
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("C"), widgets::ParameterTableModel::Name, QStringLiteral("C_1")));
        QCOMPARE(window.undoStack().index(), beforeRename + 1);
        QVERIFY(!window.sliderPanel()->sliderFor(QStringLiteral("C")));
        ParameterSlider* renamed = window.sliderPanel()->sliderFor(QStringLiteral("C_1"));
        QVERIFY(renamed);
        QCOMPARE(renamed->setting().minimum, 500.0);
        QVERIFY(renamed->slider()->isEnabled());
        window.undoStack().undo();
        QVERIFY(window.sliderPanel()->sliderFor(QStringLiteral("C")));
        QVERIFY(!window.sliderPanel()->sliderFor(QStringLiteral("C_1")));
    }

    void elementParameterFromTheInspector()
    {
        // The mass-spring-damper's step force starts at "time": "0", an element's own number.
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("step"));
        const Element* force = window.document()->project().graph.elementByName(QStringLiteral("force"));
        QVERIFY(force);
        const ElementId id = force->id;
        test::Canvas canvas(window);
        canvas.click(canvas.centre(id));
        QCOMPARE(window.elementParameterModel()->element(), id);
        auto* inspector = window.findChild<QTableView*>(QStringLiteral("elementParameters"));
        QVERIFY(inspector);
        int row = -1;
        for (int r = 0; r < window.elementParameterModel()->rowCount(); ++r)
            if (window.elementParameterModel()
                    ->index(r, widgets::ElementParameterModel::Parameter)
                    .data()
                    .toString()
                == QLatin1String("time"))
                row = r;
        QVERIFY(row >= 0);
        const QModelIndex index
            = window.elementParameterModel()->index(row, widgets::ElementParameterModel::Parameter);
        QTest::mouseClick(inspector->viewport(), Qt::LeftButton, {}, inspector->visualRect(index).center());
        QTest::keyClick(inspector, Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("force.time"));
        QVERIFY(slider);
        QCOMPARE(slider->setting().minimum, 0.0); // a zero value: 0 .. 1
        QCOMPARE(slider->setting().maximum, 1.0);

        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 3, 0));
        const QString dragged = textAt(slider);
        QVERIFY(dragged.toDouble() > 0.1);
        QVERIFY(replotted.wait(30000));
        QTRY_VERIFY_WITH_TIMEOUT(!window.liveRerun()->isBusy(), 30000);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("step"), { { QStringLiteral("force.time"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        // Before the delayed step nothing moves.
        QCOMPARE(test::column(*window.lastResult(), QStringLiteral("displacement")).values[1], 0.0);

        const int before = window.undoStack().index();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 3, 0));
        QCOMPARE(window.undoStack().index(), before + 1);
        QCOMPARE(window.document()->project().graph.element(id)->parameters.value(QStringLiteral("time")),
            dragged);
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.document()->project().graph.element(id)->parameters.value(QStringLiteral("time")),
            QStringLiteral("0"));
        QCOMPARE(track->value(), 0);
    }

    void flagshipLoadCurveGrowsWhileItReruns()
    {
        // The load curve takes seconds: while it reruns for the slider's value its points
        // arrive in the plot one by one, with the progress, and the end is runExperiment's.
        QTemporaryDir dir;
        const QString path = test::slowLoadCurveFlagship(dir);
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("load-z"));
        clickParameterRow(window, QStringLiteral("t_h"));
        QTest::keyClick(test::parameterTable(window), Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("t_h"));
        QVERIFY(slider);
        std::vector<int> plotted; // after every live update
        connect(&window, &EditorWindow::livePlotUpdated, this,
            [&] { plotted.push_back(window.runPanel()->plottedPoints()); });
        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start + QPoint(track->width() / 6, 0));
        const QString dragged = textAt(slider);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.runPanel()->progressLabel()->text().contains(QStringLiteral("of 4 points")), 120000);
        QVERIFY(replotted.wait(120000));
        qInfo("load-z (4 points): value change to replot %.1f ms; plotted points while it ran: %s",
            replotted.last().first().toDouble(), qPrintable([&] {
                QStringList s;
                for (int n : plotted)
                    s << QString::number(n);
                return s.join(QLatin1Char(' '));
            }()));
        QVERIFY(std::count_if(plotted.begin(), plotted.end(), [](int n) { return n > 0 && n < 4; }) >= 1);
        QCOMPARE(window.runPanel()->plottedPoints(), 4);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("load-z"), { { QStringLiteral("t_h"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        test::screenshot(window, QStringLiteral("flagship-load-z-slider"));
        const int before = window.undoStack().index();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start + QPoint(track->width() / 6, 0));
        QCOMPARE(window.undoStack().index(), before + 1);
        QCOMPARE(test::expressionOf(window, QStringLiteral("t_h")), dragged);
    }

    void flagshipLoadCurveFollowsTheHingeLive()
    {
        // The whole load curve (7 masses) of the shipped flagship on the exact solver, rerun
        // for each value of the hinge thickness: Fig. 18 moving under the mouse.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("load-z"));
        clickParameterRow(window, QStringLiteral("t_h"));
        QTest::keyClick(test::parameterTable(window), Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("t_h"));
        QVERIFY(slider);
        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        QTest::mouseMove(track, start - QPoint(track->width() / 5, 0));
        QVERIFY(replotted.wait(60000)); // with the baseline, the first time
        const QString dragged = textAt(slider);
        QTest::mouseMove(track, start - QPoint(track->width() / 4, 0));
        QVERIFY(replotted.wait(60000));
        const QString second = textAt(slider);
        QVERIFY(second != dragged);
        qInfo(
            "load-z (7 points, exact): value change to replot %.1f ms", replotted.last().first().toDouble());
        QCOMPARE(window.runPanel()->plottedPoints(), 7);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("load-z"), { { QStringLiteral("t_h"), second } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        test::screenshot(window, QStringLiteral("flagship-load-z-exact-slider"));
        QTest::mouseRelease(track, Qt::LeftButton, {}, start - QPoint(track->width() / 4, 0));
        QCOMPARE(test::expressionOf(window, QStringLiteral("t_h")), second);
    }

    void flagshipHingeThicknessMovesTravelX()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir);
        EditorWindow window;
        QVERIFY(test::showAndActivate(window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("travel-x"));
        clickParameterRow(window, QStringLiteral("t_h"));
        QTest::keyClick(test::parameterTable(window), Qt::Key_L, Qt::ControlModifier);
        ParameterSlider* slider = window.sliderPanel()->sliderFor(QStringLiteral("t_h"));
        QVERIFY(slider);
        QCOMPARE(slider->setting().minimum, 0.4);
        QCOMPARE(slider->setting().maximum, 1.2); // not 1.2000000000000002, 1.5 * 0.8 in doubles
        QVERIFY2(slider->valueLabel()->text().contains(QStringLiteral("0.8 mm")),
            qPrintable(slider->valueLabel()->text()));

        // A fast drag: several values while runs go; the stale ones are cancelled, and the
        // plot ends with the newest value's curve.
        QSignalSpy replotted(&window, &EditorWindow::sliderReplotted);
        DragSlider* track = slider->slider();
        const QPoint start = handleCentre(track);
        QTest::mousePress(track, Qt::LeftButton, {}, start);
        for (int step = 1; step <= 6; ++step)
            QTest::mouseMove(track, start - QPoint(step * track->width() / 30, 0));
        const QString dragged = textAt(slider);
        QVERIFY(dragged.toDouble() < 0.8);
        QTRY_VERIFY_WITH_TIMEOUT(!replotted.isEmpty() && !window.liveRerun()->isBusy(), 60000);
        QTest::qWait(50); // nothing stale arrives after the newest
        QCOMPARE(window.liveRerun()->isBusy(), false);
        qInfo("travel-x: %lld replots for 6 values (%d runs cancelled, %d requests dropped); value change to "
              "replot %.1f ms",
            static_cast<long long>(replotted.size()), window.liveRerun()->cancelledRuns(),
            window.liveRerun()->droppedRequests(), replotted.last().first().toDouble());
        QVERIFY(replotted.last().first().toDouble() < 5000.0);
        QVERIFY(replotted.size() < 6);
        ExperimentResult expected;
        const auto curves = expectedCurves(
            window, QStringLiteral("travel-x"), { { QStringLiteral("t_h"), dragged } }, &expected);
        QVERIFY(sameCurves(plottedCurves(window.plot()), curves, 1e-12));
        QVERIFY(sameColumns(*window.lastResult(), expected, 1e-12));
        // Nothing had run before: the document's own run came first and is the faint one.
        QVERIFY(window.runPanel()->runsList()->count() >= 1);
        QVERIFY2(window.runPanel()->runsList()->item(0)->text().contains(
                     QStringLiteral("t_h = 0.8 (now %1)").arg(dragged)),
            qPrintable(window.runPanel()->runsList()->item(0)->text()));
        // The faint curves are in view, not cut at the frame of a panel fitted to the new one.
        int overlays = 0;
        for (int i = 0; i < window.plot()->plottableCount(); ++i) {
            auto* graph = qobject_cast<QCPGraph*>(window.plot()->plottable(i));
            if (!graph || !graph->property("overlay").toBool())
                continue;
            ++overlays;
            bool found = false;
            const QCPRange values = graph->getValueRange(found);
            QVERIFY(found);
            const QCPRange shown = graph->valueAxis()->range();
            QVERIFY2(values.lower >= shown.lower && values.upper <= shown.upper,
                qPrintable(QStringLiteral("%1 .. %2 outside %3 .. %4")
                               .arg(values.lower)
                               .arg(values.upper)
                               .arg(shown.lower)
                               .arg(shown.upper)));
        }
        QVERIFY(overlays >= 2); // x and V_pzt_x of the run before
        // The hinge thickness moves the travel.
        ExperimentResult nominal;
        expectedCurves(window, QStringLiteral("travel-x"), {}, &nominal);
        const double stroke = test::metricValue(*window.lastResult(), QStringLiteral("stroke"));
        qInfo("travel-x stroke: %.6g m at t_h = 0.8 mm, %.6g m at t_h = %s mm",
            test::metricValue(nominal, QStringLiteral("stroke")), stroke, qPrintable(dragged));
        QVERIFY(!test::closeRelative(stroke, test::metricValue(nominal, QStringLiteral("stroke")), 1e-3));
        // The metrics table follows the newest run.
        const QString strokeShown = window.runPanel()->metricsTable()->item(0, 1)->toolTip();
        QVERIFY2(strokeShown.startsWith(
                     QString::number(test::metricValue(expected, QStringLiteral("stroke")), 'g', 12)),
            qPrintable(strokeShown));
        test::screenshot(window, QStringLiteral("flagship-t_h-dragged"));

        // One more value after the last replot: its latency alone.
        QTest::mouseMove(track, start - QPoint(7 * track->width() / 30, 0));
        const QString last = textAt(slider);
        QVERIFY(replotted.wait(30000));
        qInfo("travel-x: one value change to replot %.1f ms", replotted.last().first().toDouble());
        const int beforeRelease = window.undoStack().count();
        QTest::mouseRelease(track, Qt::LeftButton, {}, start - QPoint(7 * track->width() / 30, 0));
        QCOMPARE(window.undoStack().count(), beforeRelease + 1);
        QCOMPARE(test::expressionOf(window, QStringLiteral("t_h")), last);
        test::press(window, QKeySequence::Undo);
        QCOMPARE(test::expressionOf(window, QStringLiteral("t_h")), QStringLiteral("0.8"));

        // The range and the log scale, edited in the dock: undoable edits of the ui section.
        const int beforeRange = window.undoStack().index();
        QLineEdit* minimum = slider->minimumField();
        minimum->setFocus();
        QTest::keyClick(minimum, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(minimum, QStringLiteral("0.2"));
        QTest::keyClick(minimum, Qt::Key_Return);
        QCOMPARE(slider->setting().minimum, 0.2);
        QCOMPARE(window.undoStack().index(), beforeRange + 1);
        QTest::mouseClick(slider->logBox(), Qt::LeftButton);
        QVERIFY(slider->setting().logScale);
        QCOMPARE(window.undoStack().index(), beforeRange + 2);
        QCOMPARE(track->value(), slider->setting().positionOf(0.8));
        // A range that is not one is refused and the field shows the range again.
        QLineEdit* maximum = slider->maximumField();
        maximum->setFocus();
        QTest::keyClick(maximum, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(maximum, QStringLiteral("0.1"));
        QTest::keyClick(maximum, Qt::Key_Return);
        QCOMPARE(window.undoStack().index(), beforeRange + 2);
        QCOMPARE(maximum->text(), QStringLiteral("1.2"));

        // Saved in the ui section, back on reopen; a project with sliders saves as opened.
        QVERIFY(window.saveProject(path));
        const QJsonArray saved = savedSliders(path);
        QCOMPARE(saved.size(), 1);
        QCOMPARE(saved[0].toObject().value(QStringLiteral("parameter")).toString(), QStringLiteral("t_h"));
        QCOMPARE(saved[0].toObject().value(QStringLiteral("min")).toDouble(), 0.2);
        QCOMPARE(saved[0].toObject().value(QStringLiteral("log")).toBool(), true);
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        file.close();

        EditorWindow reopened;
        QVERIFY(test::showAndActivate(reopened));
        QVERIFY(reopened.openProject(path));
        ParameterSlider* back = reopened.sliderPanel()->sliderFor(QStringLiteral("t_h"));
        QVERIFY(back);
        QCOMPARE(back->setting(), slider->setting());
        QTRY_VERIFY(back->isVisible()); // the dock shows itself for a project with sliders
        QVERIFY(!reopened.isModified());
        const QString copy = dir.filePath(QStringLiteral("again.bgproj"));
        QVERIFY(reopened.saveProject(copy));
        QFile again(copy);
        QVERIFY(again.open(QIODevice::ReadOnly));
        QCOMPARE(again.readAll(), bytes);

        // Removing the slider is an edit too, and the saved file then has no sliders.
        QTest::mouseClick(back->removeButton(), Qt::LeftButton);
        QTRY_COMPARE(reopened.sliderPanel()->sliderCount(), 0);
        QVERIFY(reopened.isModified());
        QVERIFY(reopened.saveProject(copy));
        QCOMPARE(savedSliders(copy).size(), 0);
    }
};

QTEST_MAIN(TestParameterSliders)
#include "test_parameter_sliders.moc"
