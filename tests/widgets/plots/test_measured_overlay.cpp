// Measured data over a transient, as a user compares a run with the bench: after F5 on the
// spring (x = F/k (1 - exp(-t k/b)), in mm), Measured > Add measured data... draws the CSV's
// points as markers in the displacement panel, converted from the file's unit (um) to the
// panel's; a file that does not read is reported with its line; Remove takes them away, and
// they stay over the next run until then.
#include "core/analysis/study_projects.h"
#include "support/editor_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/run_panel.h"
#include "widgets/plots/interactive_plot.h"
#include "widgets/plots/qcustomplot_include.h"

#include <QApplication>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <cmath>

using namespace paynter;

namespace {

// Opens the Measured menu with a click and picks the entry `row` with the keyboard.
void chooseMeasured(widgets::InteractivePlot* plot, int row)
{
    auto* button = plot->findChild<QToolButton*>(QStringLiteral("measured"));
    QVERIFY(button);
    bool picked = false;
    QTimer::singleShot(50, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        for (int i = 0; i <= row; ++i)
            QTest::keyClick(menu, Qt::Key_Down);
        QTest::keyClick(menu, Qt::Key_Return);
        picked = true;
    });
    QTest::mouseClick(button, Qt::LeftButton);
    QTRY_VERIFY(picked);
}

std::vector<QCPGraph*> measuredGraphs(QCustomPlot* plot)
{
    std::vector<QCPGraph*> graphs;
    for (int i = 0; i < plot->graphCount(); ++i)
        if (plot->graph(i)->property("measured").toBool())
            graphs.push_back(plot->graph(i));
    return graphs;
}

} // namespace

class TestMeasuredOverlay : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void measuredPointsOverARun()
    {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("spring.bgproj"));
        QVERIFY(test::writeFile(project, test::springProjectJson()));
        // The closed form, in um, at 25 times (a bench would be noisier).
        QString csv = QStringLiteral("time [s],x [um]\n");
        std::vector<double> times, microns;
        for (int i = 0; i <= 24; ++i) {
            const double t = 0.002 * i;
            times.push_back(t);
            microns.push_back(1e6 * 0.1 * (1.0 - std::exp(-t * 100.0)));
            csv += QStringLiteral("%1,%2\n").arg(t, 0, 'g', 17).arg(microns.back(), 0, 'g', 17);
        }
        const QString data = dir.filePath(QStringLiteral("bench.csv"));
        QVERIFY(test::writeFile(data, csv.toUtf8()));
        const QString broken = dir.filePath(QStringLiteral("broken.csv"));
        QVERIFY(test::writeFile(broken, "time,x\n0,1\n0.1,abc\n"));

        widgets::EditorWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(project));
        QSignalSpy finished(&window, &widgets::EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        widgets::InteractivePlot* plot = window.findChild<widgets::RunPanel*>()->plotView();
        QString answer;
        plot->setMeasuredPrompt([&answer] { return answer; });

        answer = broken;
        chooseMeasured(plot, 0);
        QVERIFY2(window.messages().contains(QStringLiteral("broken.csv:3")), qPrintable(window.messages()));
        QVERIFY(measuredGraphs(plot->plot()).empty());

        answer = data;
        chooseMeasured(plot, 0);
        auto graphs = measuredGraphs(plot->plot());
        QCOMPARE(graphs.size(), std::size_t(1));
        // Shown in the panel's unit: the displacement output is in mm.
        QCOMPARE(plot->shownSpec().panels.front().y.unit, QStringLiteral("mm"));
        const auto* points = graphs.front()->data().data();
        QCOMPARE(points->size(), static_cast<int>(times.size()));
        int i = 0;
        for (auto it = points->constBegin(); it != points->constEnd(); ++it, ++i) {
            QCOMPARE(it->key, times[static_cast<std::size_t>(i)]);
            QVERIFY(std::abs(it->value - microns[static_cast<std::size_t>(i)] / 1000.0) <= 1e-12);
        }
        test::screenshot(window, QStringLiteral("measured-overlay"));

        // Kept over the next run; removed on request.
        finished.clear();
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QCOMPARE(measuredGraphs(plot->plot()).size(), std::size_t(1));
        chooseMeasured(plot, 1);
        QVERIFY(measuredGraphs(plot->plot()).empty());
    }
};

QTEST_MAIN(TestMeasuredOverlay)
#include "test_measured_overlay.moc"
