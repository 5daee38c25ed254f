// Runs in the window as a user makes them, offscreen: F5 runs the selected experiment and
// the flagship's load curve (load-z, trimmed to four light points) grows point by point in
// the plot while the event loop stays responsive; its result equals `paynter-cli run`'s
// byte for byte; Esc stops it and the finished points stay, marked as stopped. The plot
// zooms, pans, rescales, toggles curves from the legend, reads two cursors, changes a
// display unit, exports and copies; metrics are shown in display units; earlier runs stay
// as faint overlays with what differs, can be pinned and cleared.
// Set PAYNTER_SCREENSHOT_DIR=DIR to keep pictures of the window.
#include "core/io/project_file.h"
#include "core/io/result_files.h"
#include "support/editor_support.h"
#include "support/plot_studies.h"
#include "support/project_support.h"
#include "support/sanitizer_slowdown.h"
#include "support/slow_load_curve.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/parameter_table_model.h"
#include "widgets/editor/power_flow_layer.h"
#include "widgets/editor/power_flow_panel.h"
#include "widgets/editor/run_panel.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/qcustomplot_include.h"

#include "widgets/editor/element_item.h"
#include "widgets/editor/graph_scene.h"
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QProcess>
#include <QProgressBar>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSlider>
#include <QSplitter>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

using namespace paynter;
using widgets::EditorWindow;
using widgets::RunPanel;

namespace {

QString copyOf(const QString& relative, const QTemporaryDir& dir)
{
    const QString target = dir.filePath(QFileInfo(relative).fileName());
    QFile::copy(test::sourcePath(relative), target);
    QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner);
    return target;
}

// Measures the longest time the event loop went without running a 5 ms timer.
class GapMeter {
public:
    GapMeter()
    {
        m_clock.start();
        m_timer.setInterval(5);
        QObject::connect(
            &m_timer, &QTimer::timeout, [this] { m_worst = std::max(m_worst, m_clock.restart()); });
        m_timer.start();
    }
    qint64 worstMs() const { return m_worst; }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_worst = 0;
};

QPoint centreOf(QCustomPlot* plot, int panel)
{
    return plot->axisRects().at(panel)->rect().center();
}

// Data points drawn in panel `panel` of the plot (overlays left out); -1 without that panel.
int panelPoints(QCustomPlot* plot, int panel)
{
    if (panel >= plot->axisRectCount())
        return -1;
    const QCPAxisRect* rect = plot->axisRect(panel);
    int points = 0;
    for (int i = 0; i < plot->plottableCount(); ++i) {
        QCPAbstractPlottable* p = plot->plottable(i);
        if (p->property("overlay").toBool() || p->keyAxis()->axisRect() != rect)
            continue;
        if (auto* graph = qobject_cast<QCPGraph*>(p))
            points = std::max(points, graph->dataCount());
        else if (auto* curve = qobject_cast<QCPCurve*>(p))
            points = std::max(points, curve->dataCount());
    }
    return points;
}

// The mass-spring-damper example with its measured step in `dir`, the transient
// `experiment` limited to steps of `maxStep` seconds: the fit (`identify`, of the child
// `step`) or the sine sweep (`sweep`) then takes a few seconds, long enough to watch it grow.
QString slowMassSpringDamper(const QTemporaryDir& dir, const QString& experiment, double maxStep)
{
    QFile in(test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper.bgproj")));
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read the example");
    QJsonObject project = QJsonDocument::fromJson(in.readAll()).object();
    QJsonArray experiments = project.value(QStringLiteral("experiments")).toArray();
    for (qsizetype i = 0; i < experiments.size(); ++i) {
        QJsonObject e = experiments[i].toObject();
        if (e.value(QStringLiteral("name")).toString() == experiment) {
            QJsonObject solver = e.value(QStringLiteral("solver")).toObject();
            solver.insert(QStringLiteral("maxStep"), maxStep * test::kSanitizerSlowdown); // as long to watch
            e.insert(QStringLiteral("solver"), solver);
        }
        experiments[i] = e;
    }
    project.insert(QStringLiteral("experiments"), experiments);
    const QString path = dir.filePath(QStringLiteral("mass-spring-damper.bgproj"));
    if (!test::writeFile(path, QJsonDocument(project).toJson()))
        qFatal("cannot write %s", qPrintable(path));
    QFile::copy(test::sourcePath(QStringLiteral("projects/examples/mass-spring-damper-step.csv")),
        dir.filePath(QStringLiteral("mass-spring-damper-step.csv")));
    return path;
}

// Runs `experiment` of `path` with F5 and records panelPoints(panel) after every live
// update; once two updates drew in that panel, a screenshot `name` is taken and the
// progress text kept in `progress`.
std::vector<int> watchPanel(EditorWindow& window, const QString& path, const QString& experiment, int panel,
    const QString& name, QString& progress)
{
    std::vector<int> seen;
    if (!window.openProject(path))
        return seen;
    test::selectExperiment(window, experiment);
    RunPanel* runs = window.runPanel();
    QMetaObject::Connection watching = QObject::connect(&window, &EditorWindow::livePlotUpdated, &window,
        [&] { seen.push_back(panelPoints(runs->plot(), panel)); });
    QSignalSpy finished(&window, &EditorWindow::runFinished);
    QTest::keyClick(&window, Qt::Key_F5);
    bool shot = false;
    QElapsedTimer clock;
    clock.start();
    while (finished.isEmpty() && clock.elapsed() < 120000) {
        QTest::qWait(20);
        if (!shot && std::count_if(seen.begin(), seen.end(), [](int n) { return n > 0; }) >= 2) {
            test::screenshot(window, name);
            test::screenshot(*runs->plot(), name + QStringLiteral("-plot")); // every panel, unscrolled
            progress = runs->progressLabel()->text();
            shot = true;
        }
    }
    QObject::disconnect(watching);
    if (finished.isEmpty() || !finished.first().first().toBool())
        qWarning("%s did not finish: %s", qPrintable(experiment), qPrintable(window.messages()));
    return seen;
}

QString listed(const std::vector<int>& values)
{
    QStringList s;
    for (int n : values)
        s << QString::number(n);
    return s.join(QLatin1Char(' '));
}

} // namespace

class TestRunPanel : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { qunsetenv("PAYNTER_THREADS"); }

    void loadCurveGrowsPointByPointAndEqualsTheCli()
    {
        QTemporaryDir dir;
        const QString path = test::slowLoadCurveFlagship(dir);
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("load-z"));
        RunPanel* panel = window.runPanel();
        std::vector<int> plotted; // after every live update
        connect(&window, &EditorWindow::livePlotUpdated, this,
            [&] { plotted.push_back(panel->plottedPoints()); });
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        GapMeter gaps;
        QTest::keyClick(&window, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(panel->progressBar()->value() > 0, 60000);
        QVERIFY(panel->progressLabel()->text().contains(QStringLiteral("of 4 points")));
        QVERIFY(panel->progressLabel()->text().contains(QStringLiteral("left")));
        test::screenshot(window, QStringLiteral("load-z-running"));
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        qInfo("load-z: plotted points after each live update: %s; worst event-loop gap %lld ms",
            qPrintable([&] {
                QStringList s;
                for (int n : plotted)
                    s << QString::number(n);
                return s.join(QLatin1Char(' '));
            }()),
            gaps.worstMs());
        QVERIFY(gaps.worstMs() < 1000);
        // The curve grew: at least two partial curves before the whole one, each longer.
        QVERIFY(plotted.size() >= 3);
        QVERIFY(std::is_sorted(plotted.begin(), plotted.end()));
        QVERIFY(plotted.front() < 4);
        QCOMPARE(
            std::count_if(plotted.begin(), plotted.end(), [](int n) { return n > 0 && n < 4; }) >= 2, true);
        QCOMPARE(panel->plottedPoints(), 4);
        test::screenshot(window, QStringLiteral("load-z-done"));

        // The window's result is paynter-cli's, byte for byte.
        QVERIFY(window.lastResult().has_value());
        QProcess cli;
        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("run"), path, QStringLiteral("--experiment"), QStringLiteral("load-z"),
                QStringLiteral("--out"), dir.filePath(QStringLiteral("cli")) });
        QVERIFY(cli.waitForFinished(120000));
        QCOMPARE(cli.exitCode(), 0);
        QFile csv(dir.filePath(QStringLiteral("cli/load-z.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(io::resultCsv(*window.lastResult()), csv.readAll());
        // Metrics in display units: the strokes are micrometres, not 0.000... m.
        QTableWidget* metrics = panel->metricsTable();
        QVERIFY(metrics->rowCount() > 0);
        for (int row = 0; row < metrics->rowCount(); ++row)
            if (metrics->item(row, 0)->text().startsWith(QStringLiteral("stroke_up")))
                QVERIFY2(metrics->item(row, 1)->text().endsWith(QStringLiteral(" um")),
                    qPrintable(metrics->item(row, 1)->text()));
        // The plot's value axis is in micrometres too.
        QCOMPARE(panel->plotView()->axisUnit({ 0, true }), QStringLiteral("um"));
    }

    void everyKindEqualsTheCli()
    {
        // One small study of each kind on the spring, run from the window (F5) and by
        // `paynter-cli run --all`: the same CSV and JSON, byte for byte.
        QTemporaryDir dir;
        const QString variants = QStringLiteral(R"(,
    { "name": "compare", "kind": "variants",
      "analysis": { "experiment": "static", "output": "displacement", "variants": [
        { "name": "nominal" }, { "name": "soft", "parameters": { "k": "50" } } ] } })");
        const QString path = dir.filePath(QStringLiteral("studies.bgproj"));
        QVERIFY(test::writeFile(path, test::springProjectJson(test::plotStudiesJson() + variants)));
        auto project = io::loadProjectFile(path);
        QVERIFY2(project.ok(), qPrintable(project.errorText()));
        test::writeMeasuredData(project.value(), dir.path());
        QProcess cli;
        cli.start(QStringLiteral(PAYNTER_CLI_PATH),
            { QStringLiteral("run"), path, QStringLiteral("--all"), QStringLiteral("--out"),
                dir.filePath(QStringLiteral("cli")) });
        QVERIFY(cli.waitForFinished(120000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());

        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(path));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QStringList kinds;
        for (const Experiment& e : project->experiments) {
            test::selectExperiment(window, e.name);
            finished.clear();
            QTest::keyClick(&window, Qt::Key_F5);
            QVERIFY(finished.wait(60000));
            QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
            QFile csv(dir.filePath(QStringLiteral("cli/%1.csv").arg(e.name)));
            QFile json(dir.filePath(QStringLiteral("cli/%1.json").arg(e.name)));
            QVERIFY(csv.open(QIODevice::ReadOnly) && json.open(QIODevice::ReadOnly));
            QCOMPARE(io::resultCsv(*window.lastResult()), csv.readAll());
            QCOMPARE(io::resultJson(*window.lastResult()), json.readAll());
            QVERIFY(window.runPanel()->plottedPoints() > 0);
            if (!kinds.contains(e.kind))
                kinds << e.kind;
            test::screenshot(window, QStringLiteral("kind-") + e.name);
        }
        kinds.sort();
        QCOMPARE(kinds.join(QLatin1Char(' ')),
            QStringLiteral("fit monte_carlo parameter_sweep sensitivity transient variants workspace"));
        // Run all: every experiment once, one after the other, the last one shown.
        finished.clear();
        window.findChild<QAction*>(QStringLiteral("runAll"))->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), static_cast<int>(project->experiments.size()), 120000);
        for (const auto& call : finished)
            QVERIFY(call.first().toBool());
        QCOMPARE(window.lastResult()->experiment, project->experiments.back().name);
    }

    void aFitShowsItsResidualFallingWhileItRuns()
    {
        // While the fit iterates, a third panel plots the residual RMS of every iteration so
        // far: it gains a point per iteration; the progress counts iterations. The result
        // (its standard plot: data and fit, residuals) replaces it at the end.
        QTemporaryDir dir;
        const QString path = slowMassSpringDamper(dir, QStringLiteral("step"), 0.00015); // about 4 s
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QString progress;
        const std::vector<int> iterations = watchPanel(
            window, path, QStringLiteral("identify"), 2, QStringLiteral("fit-running"), progress);
        qInfo("identify: residual RMS points after each live update: %s; mid-run: %s",
            qPrintable(listed(iterations)), qPrintable(progress));
        QVERIFY2(progress.contains(QStringLiteral(" of at most 100 iterations")), qPrintable(progress));
        QVERIFY2(
            !progress.contains(QStringLiteral("left")), qPrintable(progress)); // no estimate from a limit
        std::vector<int> drawn;
        std::copy_if(
            iterations.begin(), iterations.end(), std::back_inserter(drawn), [](int n) { return n > 0; });
        QVERIFY2(drawn.size() >= 2, qPrintable(listed(iterations)));
        QVERIFY(std::is_sorted(drawn.begin(), drawn.end()));
        QVERIFY2(drawn.front() < drawn.back(), qPrintable(listed(iterations)));
        QVERIFY(window.lastResult().has_value());
        QVERIFY(!wasStopped(*window.lastResult()));
        QCOMPARE(window.runPanel()->plot()->axisRectCount(), 2);
        QVERIFY(window.runPanel()->progressLabel()->text().contains(QStringLiteral("done")));
        test::screenshot(window, QStringLiteral("fit-done"));
    }

    void escapeStopsAFitAtItsEstimateSoFar()
    {
        QTemporaryDir dir;
        const QString path = slowMassSpringDamper(dir, QStringLiteral("step"), 0.00015);
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("identify"));
        RunPanel* panel = window.runPanel();
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(panelPoints(panel->plot(), 2) >= 2, 60000);
        QTest::keyClick(&window, Qt::Key_Escape);
        QVERIFY(finished.wait(60000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        const ExperimentResult& kept = *window.lastResult();
        QVERIFY(wasStopped(kept));
        const int iterations = kept.details.value(QStringLiteral("finished")).toInt();
        QVERIFY(iterations >= 1);
        // The estimate of the last iteration shown, with its history: the residual panel stays.
        QCOMPARE(panelPoints(panel->plot(), 2), iterations + 1);
        QVERIFY2(panel->progressLabel()->text().contains(
                     QStringLiteral("stopped after %1 of at most 100 iterations").arg(iterations)),
            qPrintable(panel->progressLabel()->text()));
        QVERIFY2(window.messages().contains(QStringLiteral("of at most 100 iterations")),
            qPrintable(window.messages()));
        test::screenshot(window, QStringLiteral("fit-stopped"));
    }

    void aSineSweepsFrfBuildsUpWhileItRuns()
    {
        // The Bode magnitude panel holds the frequencies the chirp has passed: more with every
        // live update, all 200 at the end.
        QTemporaryDir dir;
        const QString path = slowMassSpringDamper(dir, QStringLiteral("sweep"), 0.00001); // about 4 s
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QString progress;
        const std::vector<int> frequencies
            = watchPanel(window, path, QStringLiteral("sweep"), 0, QStringLiteral("sweep-running"), progress);
        qInfo("sweep: frequencies drawn after each live update: %s; mid-run: %s",
            qPrintable(listed(frequencies)), qPrintable(progress));
        QVERIFY2(progress.contains(QStringLiteral(" of 40 s")), qPrintable(progress));
        std::vector<int> drawn;
        std::copy_if(
            frequencies.begin(), frequencies.end(), std::back_inserter(drawn), [](int n) { return n > 0; });
        QVERIFY2(drawn.size() >= 3, qPrintable(listed(frequencies)));
        QVERIFY(std::is_sorted(drawn.begin(), drawn.end()));
        QVERIFY2(std::count_if(drawn.begin(), drawn.end(), [](int n) { return n < 200; }) >= 2,
            qPrintable(listed(frequencies)));
        QVERIFY(window.lastResult().has_value());
        QCOMPARE(panelPoints(window.runPanel()->plot(), 0), 200);
        test::screenshot(window, QStringLiteral("sweep-done"));
    }

    void escapeStopsAndKeepsTheFinishedPoints()
    {
        QTemporaryDir dir;
        const QString path = test::slowLoadCurveFlagship(dir);
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(path));
        test::selectExperiment(window, QStringLiteral("load-z"));
        RunPanel* panel = window.runPanel();
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(panel->plottedPoints() >= 2, 120000);
        QTest::keyClick(&window, Qt::Key_Escape);
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        QVERIFY(window.lastResult().has_value());
        const ExperimentResult& kept = *window.lastResult();
        QVERIFY(wasStopped(kept));
        QVERIFY(kept.independent.size() >= 2 && kept.independent.size() < 4);
        QCOMPARE(panel->plottedPoints(), static_cast<int>(kept.independent.size()));
        QVERIFY2(window.messages().contains(QStringLiteral("stopped after")), qPrintable(window.messages()));
        QVERIFY(!window.messages().contains(QStringLiteral("failed")));
        QVERIFY(panel->progressLabel()->text().contains(QStringLiteral("stopped")));
        // The points kept are the sweep's first ones, as a whole run computes them.
        const std::vector<double> loads { 0.0, 0.1, 0.2, 0.3 };
        QCOMPARE(kept.independent,
            std::vector<double>(
                loads.begin(), loads.begin() + static_cast<std::ptrdiff_t>(kept.independent.size())));
        test::screenshot(window, QStringLiteral("load-z-stopped"));
    }

    void thePlotIsInteractive()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.resize(1400, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(
            window.openProject(copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("step"));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QVERIFY(finished.first().first().toBool());
        widgets::InteractivePlot* view = window.runPanel()->plotView();
        QCustomPlot* plot = view->plot();
        QVERIFY(plot->axisRects().size() >= 2); // displacement [mm] and velocity [m/s] panels
        QCPAxis* x = plot->axisRects().at(0)->axis(QCPAxis::atBottom);
        const QCPRange fitted = x->range();

        // Wheel zooms the panel under the mouse.
        const QPoint centre = centreOf(plot, 0);
        QWheelEvent wheel(centre, plot->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
            Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot, &wheel);
        QVERIFY(x->range().size() < 0.95 * fitted.size());
        // Drag pans it.
        const QCPRange zoomed = x->range();
        QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, centre);
        QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(80, 0)),
            plot->mapToGlobal(QPointF(centre + QPoint(80, 0))), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(plot, &move);
        QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, centre + QPoint(80, 0));
        QVERIFY(x->range().lower < zoomed.lower);
        // Double-click fits again.
        QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, centre);
        QTRY_VERIFY(
            std::abs(plot->axisRects().at(0)->axis(QCPAxis::atBottom)->range().lower - fitted.lower) < 1e-9
            && std::abs(plot->axisRects().at(0)->axis(QCPAxis::atBottom)->range().upper - fitted.upper)
                < 1e-9);

        // Cursors: A by a click, B by Shift+click; values and differences.
        window.findChild<QToolButton*>(QStringLiteral("cursors"))->click();
        QCPAxisRect* rect = plot->axisRects().at(0);
        const int y0 = rect->rect().center().y();
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier,
            QPoint(static_cast<int>(rect->axis(QCPAxis::atBottom)->coordToPixel(0.5)), y0));
        QTest::mouseClick(plot, Qt::LeftButton, Qt::ShiftModifier,
            QPoint(static_cast<int>(rect->axis(QCPAxis::atBottom)->coordToPixel(1.5)), y0));
        const QString readout = view->readout();
        QVERIFY2(readout.contains(QStringLiteral("B-A  dtime = ")), qPrintable(readout));
        QVERIFY(window.findChild<QLabel*>(QStringLiteral("cursorReadout"))->isVisible());
        test::screenshot(window, QStringLiteral("cursors"));
        // A sits where the click was (within a pixel of t = 0.5 s) and reads the result
        // there, interpolated between the rows recorded every 10 ms.
        const QRegularExpression a(
            QStringLiteral("A  time = ([0-9.e+-]+) s   displacement = ([0-9.e+-]+) mm"));
        const auto match = a.match(readout);
        QVERIFY2(match.hasMatch(), qPrintable(readout));
        const double tA = match.captured(1).toDouble();
        const double pixel = fitted.size() / rect->width();
        QVERIFY(std::abs(tA - 0.5) <= 1.5 * pixel);
        const auto& t = window.lastResult()->independent;
        const auto& xs = test::column(*window.lastResult(), QStringLiteral("displacement")).values;
        const auto i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tA) - t.begin());
        const double expected = xs[i - 1] + (tA - t[i - 1]) / (t[i] - t[i - 1]) * (xs[i] - xs[i - 1]);
        QVERIFY2(std::abs(match.captured(2).toDouble() - expected) <= 1e-4 * std::abs(expected) + 1e-9,
            qPrintable(readout));
        window.findChild<QToolButton*>(QStringLiteral("cursors"))->click();

        // A display unit per axis: displacement in um.
        QCOMPARE(view->axisUnit({ 0, true }), QStringLiteral("mm"));
        QVERIFY(view->setAxisUnit({ 0, true }, QStringLiteral("um")));
        QVERIFY(plot->axisRects().at(0)->axis(QCPAxis::atLeft)->label().endsWith(QStringLiteral("[um]")));
        QVERIFY(!view->setAxisUnit({ 0, true }, QStringLiteral("s"))); // not a length

        // Export and copy.
        for (const char* suffix : { "png", "svg", "pdf", "csv" }) {
            const QString file = dir.filePath(QStringLiteral("plot.") + QLatin1String(suffix));
            const Diagnostics problems = view->exportTo(file);
            QVERIFY2(!problems.hasErrors(), qPrintable(problems.toString()));
            QVERIFY(QFileInfo(file).size() > 100);
        }
        QFile csv(dir.filePath(QStringLiteral("plot.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll(), io::resultCsv(*window.lastResult()));
        QVERIFY(view->exportTo(dir.filePath(QStringLiteral("plot.bmp"))).hasErrors());
        window.findChild<QToolButton*>(QStringLiteral("copy"))->click();
        const QMimeData* copied = QApplication::clipboard()->mimeData();
        QVERIFY(copied && copied->hasImage());
        QCOMPARE(copied->text().toUtf8(), io::resultCsv(*window.lastResult()));

        // Metrics in display units.
        QTableWidget* metrics = window.runPanel()->metricsTable();
        bool sawTime = false;
        for (int row = 0; row < metrics->rowCount(); ++row)
            if (metrics->item(row, 0)->text() == QLatin1String("peak_time")) {
                sawTime = true;
                QVERIFY2(metrics->item(row, 1)->text().endsWith(QStringLiteral(" ms"))
                        || metrics->item(row, 1)->text().endsWith(QStringLiteral(" s")),
                    qPrintable(metrics->item(row, 1)->text()));
            }
        QVERIFY(sawTime);
    }

    void aMetricsValueIsNeverCutByItsName()
    {
        // The flagship's readings of X: four variants with long names ("compliance-matrix.stroke")
        // beside a narrow table. Every value and unit shows whole; the names give way, each
        // with its whole name as tool tip, and show whole again when the table widens.
        QTemporaryDir dir;
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("readings-x"));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(120000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        QTableWidget* metrics = window.runPanel()->metricsTable();
        const auto valuesShowWhole = [&] {
            QCoreApplication::processEvents();
            const QFontMetrics font(metrics->font());
            if (metrics->rowCount() < 2
                || metrics->columnWidth(0) + metrics->columnWidth(1) > metrics->viewport()->width())
                return false;
            for (int row = 0; row < metrics->rowCount(); ++row) {
                const QTableWidgetItem* value = metrics->item(row, 1);
                const QTableWidgetItem* name = metrics->item(row, 0);
                if (font.horizontalAdvance(value->text()) > metrics->columnWidth(1)
                    || name->toolTip() != name->text())
                    return false;
            }
            return true;
        };
        QVERIFY(valuesShowWhole());
        test::screenshot(window, QStringLiteral("metrics-long-names"));
        // The splitter beside the plot moved to give the table 120 pixels more: now the
        // names show whole too (the panel cannot get narrower than its buttons).
        const QFontMetrics font(metrics->font());
        QVERIFY(font.horizontalAdvance(QStringLiteral("compliance-matrix.stroke")) > metrics->columnWidth(0));
        auto* split = qobject_cast<QSplitter*>(metrics->parentWidget()->parentWidget());
        QVERIFY(split);
        const int before = metrics->viewport()->width();
        QList<int> sizes = split->sizes();
        sizes[0] -= 120;
        sizes[1] += 120;
        split->setSizes(sizes);
        QTRY_VERIFY(metrics->viewport()->width() > before + 100);
        QVERIFY(valuesShowWhole());
        QVERIFY(font.horizontalAdvance(QStringLiteral("compliance-matrix.stroke")) < metrics->columnWidth(0));
    }

    void metricsReadInTheirOutputsDisplayUnits()
    {
        // The flagship's X stroke reads in the output's um, and its FRF peak in um/V rather
        // than as 2.9e-06 s^3*A/(kg*m); the tooltip and the result file keep SI, in m/V.
        QTemporaryDir dir;
        EditorWindow window;
        window.resize(1400, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(window.openProject(copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        const auto runAndFind = [&](const QString& experiment, const QString& metric) -> QTableWidgetItem* {
            test::selectExperiment(window, experiment);
            QSignalSpy finished(&window, &EditorWindow::runFinished);
            QTest::keyClick(&window, Qt::Key_F5);
            if (!finished.wait(120000) || !finished.first().first().toBool())
                return nullptr;
            QTableWidget* metrics = window.runPanel()->metricsTable();
            for (int row = 0; row < metrics->rowCount(); ++row)
                if (metrics->item(row, 0)->text() == metric)
                    return metrics->item(row, 1);
            return nullptr;
        };

        const QTableWidgetItem* stroke = runAndFind(QStringLiteral("travel-x"), QStringLiteral("stroke"));
        QVERIFY2(stroke, qPrintable(window.messages()));
        const Metric* strokeSi = window.lastResult()->metrics.find(QStringLiteral("stroke"));
        QCOMPARE(strokeSi->unit, QStringLiteral("m"));
        QCOMPARE(stroke->text(), QString::number(strokeSi->value * 1e6, 'g', 4) + QStringLiteral(" um"));
        QVERIFY2(stroke->text().startsWith(QStringLiteral("289.8 ")), qPrintable(stroke->text()));

        const QTableWidgetItem* peak
            = runAndFind(QStringLiteral("frequency-x"), QStringLiteral("frf_peak_magnitude"));
        QVERIFY2(peak, qPrintable(window.messages()));
        test::screenshot(window, QStringLiteral("metrics-in-display-units"));
        const Metric* peakSi = window.lastResult()->metrics.find(QStringLiteral("frf_peak_magnitude"));
        QCOMPARE(peakSi->unit, QStringLiteral("m/V"));
        QCOMPARE(peak->text(), QString::number(peakSi->value * 1e6, 'g', 4) + QStringLiteral(" um/V"));
        QCOMPARE(peak->toolTip(), QString::number(peakSi->value, 'g', 12) + QStringLiteral(" m/V"));
        const QJsonObject written = QJsonDocument::fromJson(io::resultJson(*window.lastResult()))
                                        .object()
                                        .value(QStringLiteral("metrics"))
                                        .toObject()
                                        .value(QStringLiteral("frf_peak_magnitude"))
                                        .toObject();
        QCOMPARE(written.value(QStringLiteral("unit")).toString(), QStringLiteral("m/V"));
        QCOMPARE(written.value(QStringLiteral("value")).toDouble(), peakSi->value);
    }

    void theLegendTogglesCurves()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.resize(1400, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(
            window.openProject(copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        test::selectExperiment(window, QStringLiteral("step"));
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QCustomPlot* plot = window.plot();
        // The panel with two curves (displacement and x_sensor, both mm) has a legend.
        QCPLegend* legend = nullptr;
        for (QCPAxisRect* rect : plot->axisRects())
            for (int i = 0; i < rect->insetLayout()->elementCount(); ++i)
                if (auto* l = qobject_cast<QCPLegend*>(rect->insetLayout()->elementAt(i)))
                    legend = l;
        QVERIFY(legend && legend->itemCount() >= 2);
        QCPAbstractLegendItem* item = legend->item(0);
        QCPAbstractPlottable* curve = qobject_cast<QCPPlottableLegendItem*>(item)->plottable();
        QVERIFY(curve->visible());
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, item->rect().center());
        QVERIFY(!curve->visible());
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, item->rect().center());
        QVERIFY(curve->visible());
    }

    void powerFlowReplaysOnTheDiagram()
    {
        // The mass-spring-damper's force source delivers F0 v: the bond out of it carries
        // that power, drawn towards the mass while v > 0 and back while the mass returns.
        QTemporaryDir dir;
        EditorWindow window;
        window.resize(1400, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(
            window.openProject(copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("step"));
        widgets::PowerFlowPanel* panel = window.powerFlowPanel();
        QSignalSpy computed(panel, &widgets::PowerFlowPanel::computed);
        window.findChild<QAction*>(QStringLiteral("powerFlow"))->trigger();
        QVERIFY(computed.wait(60000));
        QVERIFY2(computed.first().first().toBool(), qPrintable(computed.first().at(1).toString()));
        QVERIFY(panel->table()->rowCount() >= 5);
        QVERIFY2(panel->summary()->text().contains(QStringLiteral("residual")),
            qPrintable(panel->summary()->text()));
        QVERIFY(panel->balance()->relativeResidual < 1e-5);

        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        const ExperimentResult& run = *window.lastResult();
        const auto& v = test::column(run, QStringLiteral("velocity")).values;
        // The first time the mass moves back.
        std::size_t back = 0;
        while (back < v.size() && !(v[back] < -1e-3))
            ++back;
        QVERIFY(back < v.size());
        QSlider* slider = panel->slider();
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_Home);
        QCOMPARE(slider->value(), 0);
        for (std::size_t i = 0; i < back; ++i)
            QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(panel->layer()->row(), back);
        QCOMPARE(panel->balance()->times[back], run.independent[back]);
        // The bond from the source: its power is F0 v (F0 = 10 N), drawn away from the mass.
        const QString source = QStringLiteral("F");
        const auto& bonds = panel->balance()->bonds;
        const auto it = std::find_if(
            bonds.begin(), bonds.end(), [&](const analysis::BondPower& b) { return b.from == source; });
        QVERIFY(it != bonds.end());
        QVERIFY(test::closeRelative(it->power[back], 10.0 * v[back], 1e-6, 1e-12));
        const QRectF sourceRect = window.scene()
                                      ->itemFor(window.document()->project().graph.elementByName(source)->id)
                                      ->sceneBoundingRect();
        bool drawnBack = false;
        for (const auto& drawn : panel->layer()->drawnBonds())
            if (std::abs(drawn.power - it->power[back]) < 1e-15
                && sourceRect.adjusted(-2, -2, 2, 2).contains(drawn.line.p2()))
                drawnBack = true;
        QVERIFY(drawnBack); // the half-arrow points at the source: it takes power back
        test::screenshot(window, QStringLiteral("power-flow"));
    }

    void earlierRunsStayAsOverlays()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QVERIFY(
            window.openProject(copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        test::selectExperiment(window, QStringLiteral("step"));
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        auto run = [&] {
            finished.clear();
            QTest::keyClick(&window, Qt::Key_F5);
            return finished.wait(60000) && finished.first().first().toBool();
        };
        auto overlays = [&] {
            int n = 0;
            for (int i = 0; i < window.plot()->plottableCount(); ++i)
                n += window.plot()->plottable(i)->property("overlay").toBool();
            return n;
        };
        QVERIFY(run());
        QListWidget* runs = window.runPanel()->runsList();
        QCOMPARE(runs->count(), 0);
        QCOMPARE(overlays(), 0);
        // Stiffer spring: the first run becomes an overlay, listed with the value it had.
        auto* model = window.parameterModel();
        int k = -1;
        for (int row = 0; row < model->rowCount(); ++row)
            if (model->index(row, widgets::ParameterTableModel::Name).data().toString() == QLatin1String("k"))
                k = row;
        QVERIFY(k >= 0);
        const QString before = model->index(k, widgets::ParameterTableModel::Expression).data().toString();
        QVERIFY(
            model->setData(model->index(k, widgets::ParameterTableModel::Expression), QStringLiteral("400")));
        QVERIFY(run());
        QCOMPARE(runs->count(), 1);
        QVERIFY2(runs->item(0)->text().contains(QStringLiteral("k = %1 (now 400)").arg(before)),
            qPrintable(runs->item(0)->text()));
        QVERIFY(overlays() > 0);
        test::screenshot(window, QStringLiteral("compare"));
        // Pin the first run; four more runs push the other unpinned ones out, not it.
        runs->item(0)->setCheckState(Qt::Checked);
        for (int i = 0; i < 4; ++i)
            QVERIFY(run());
        QCOMPARE(runs->count(), 4); // the pinned one and the three latest earlier runs
        QVERIFY(runs->item(0)->text().startsWith(QStringLiteral("run 1")));
        QCOMPARE(runs->item(0)->checkState(), Qt::Checked);
        window.findChild<QToolButton*>(QStringLiteral("clearRuns"))->click();
        QCOMPARE(runs->count(), 1); // only the pinned run stays
        QVERIFY(runs->item(0)->text().startsWith(QStringLiteral("run 1")));
    }
};

QTEST_MAIN(TestRunPanel)
#include "test_run_panel.moc"
