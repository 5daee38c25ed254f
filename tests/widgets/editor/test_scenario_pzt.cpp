// The scenario of issue 12, as a new user would do it in the window alone: File > New, draw
// the paper's PZT actuator with its driver (Fig. 3: input step, amplifier gain k_amp, the
// driver source, R_e, C_p, transformer T, mass m_p, stiffness K_p, damper b_p) from palette
// drops and drag-bonds, set Table 2's values in the element panel, add an output, run, and
// compare with the library component resources/library/pzt-actuator.bgproj driven the same
// way (a second, independently built model of the same structure) and with the closed-form
// steady state; save, reopen, undo everything back to the blank project. Counts the user's
// actions (a drop, a drag, a click, one cell edit) and prints `actions: N`.
#include "canvas_support.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QAction>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>

#include <cstdio>

using namespace paynter;
using widgets::EditorWindow;

namespace {

// Table 2 of the paper (resources/library/pzt-actuator.bgproj has the same values).
constexpr double kAmp = 15, kRe = 280, kCp = 2.5e-6, kT = 19.167, kMass = 0.04, kKp = 60e6, kBp = 150,
                 kUin = 8;

bool runAndWait(EditorWindow& window, test::Canvas& canvas)
{
    QSignalSpy finished(&window, &EditorWindow::runFinished);
    auto* run = window.findChild<QAction*>(QStringLiteral("run"));
    QToolButton* button = nullptr;
    for (QToolBar* bar : window.findChildren<QToolBar*>())
        if (auto* b = qobject_cast<QToolButton*>(bar->widgetForAction(run)))
            button = b;
    if (!button)
        return false;
    canvas.countAction();
    QTest::mouseClick(button, Qt::LeftButton);
    return finished.wait(120000) && finished.first().first().toBool();
}

} // namespace

class TestScenarioPzt : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void drawsTheActuatorFromABlankProject()
    {
        QTemporaryDir dir;
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        test::Canvas canvas(window);
        canvas.countAction();
        window.findChild<QAction*>(QStringLiteral("new"))->trigger(); // File > New
        const Project blank = window.document()->project();
        canvas.countAction();
        QTest::keyClick(
            canvas.viewport(), Qt::Key_Minus, Qt::ControlModifier); // View > Zoom out: room for the drawing
        QVERIFY(blank.graph.elements.empty());

        auto* table = window.findChild<QTableView*>(QStringLiteral("elementParameters"));
        QVERIFY(table);
        // One cell edit: click the parameter's expression, F2, type, Enter (the delegate
        // commits once the editor has seen the key: a queued call).
        auto edit = [&](int row, const QString& text) {
            canvas.countAction();
            const QRect cell = table->visualRect(table->model()->index(row, 1));
            QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
            QTest::keyClick(table->viewport(), Qt::Key_F2);
            QLineEdit* editor = nullptr; // the open one (a closed editor is deleted later)
            for (auto* candidate : table->viewport()->findChildren<QLineEdit*>())
                if (candidate->isVisible())
                    editor = candidate;
            if (!editor) {
                qWarning("no cell editor opened on row %d", row);
                return false;
            }
            editor->selectAll();
            QTest::keyClicks(editor, text);
            QTest::keyClick(editor, Qt::Key_Return);
            QCoreApplication::processEvents();
            return true;
        };
        // Drop, then set the main parameter while the new element is selected.
        auto place = [&](const QString& kind, QPointF at, const QString& value = {}) {
            const ElementId id = canvas.drop(kind, at);
            if (id.valid() && !value.isEmpty() && !edit(0, value))
                return ElementId {};
            return id;
        };
        const double dx = 95; // the drawing fits the canvas at 80 %
        const ElementId input = place(QStringLiteral("step"), { -3 * dx, 0 }, QString::number(kUin));
        const ElementId amplifier = place(QStringLiteral("gain"), { -2 * dx, 0 }, QString::number(kAmp));
        const ElementId driver = place(QStringLiteral("MSe"), { -dx, 0 });
        const ElementId current = place(QStringLiteral("1"), { 0, 0 });
        const ElementId re = place(QStringLiteral("R"), { 0, -90 }, QString::number(kRe));
        const ElementId voltage = place(QStringLiteral("0"), { dx, 0 });
        const ElementId cp = place(QStringLiteral("C"), { dx, -90 }, QStringLiteral("2.5e-6"));
        const ElementId transducer = place(QStringLiteral("TF"), { 2 * dx, 0 }, QStringLiteral("1/19.167"));
        const ElementId velocity = place(QStringLiteral("1"), { 3 * dx, 0 });
        const ElementId mass = place(QStringLiteral("I"), { 3 * dx, -90 }, QString::number(kMass));
        const ElementId stiffness = place(QStringLiteral("C"), { 4 * dx, -90 }, QStringLiteral("1/60e6"));
        canvas.countAction();
        QTest::mouseClick(
            window.findChild<QPushButton*>(QStringLiteral("addOutput")), Qt::LeftButton); // x = C2.state
        const ElementId damper = place(QStringLiteral("R"), { 3 * dx, 90 }, QString::number(kBp));
        for (ElementId id : { input, amplifier, driver, current, re, voltage, cp, transducer, velocity, mass,
                 stiffness, damper })
            QVERIFY2(id.valid(), qPrintable(QString::number(id.value) + window.messages()));
        QCOMPARE(window.document()->project().graph.element(stiffness)->parameters.value(QStringLiteral("C")),
            QStringLiteral("1/60e6"));

        canvas.connect(input, amplifier); // signals
        canvas.connect(amplifier, driver);
        for (const auto& [from, to] :
            std::vector<std::pair<ElementId, ElementId>> { { driver, current }, { current, re },
                { current, voltage }, { voltage, cp }, { voltage, transducer }, { transducer, velocity },
                { velocity, mass }, { velocity, stiffness }, { velocity, damper } })
            canvas.connect(from, to);
        const Project& drawn = window.document()->project();
        QCOMPARE(drawn.graph.bonds.size(), std::size_t(9));
        QCOMPARE(drawn.graph.element(driver)->inputs, std::vector<ElementId> { amplifier });
        QCOMPARE(drawn.outputs.size(), std::size_t(1));
        const QString output = drawn.outputs.front().name;
        QCOMPARE(drawn.outputs.front().quantity, QStringLiteral("C2.state"));
        QVERIFY2(window.scene()->causality().has_value(),
            qPrintable(window.scene()->causalityProblems().toString()));
        QVERIFY(window.scene()->causality()->derivativeStorage.empty());

        QVERIFY2(runAndWait(window, canvas), qPrintable(window.messages()));
        const ExperimentResult mine = *window.lastResult();

        // The library component under the same input and experiment.
        Project reference;
        {
            Project& top = reference;
            top.name = QStringLiteral("reference");
            Element step;
            step.id = ElementId { 1 };
            step.kind = ElementKind::Step;
            step.name = QStringLiteral("u");
            step.parameters.insert(QStringLiteral("amplitude"), QString::number(kUin));
            Element pzt;
            pzt.id = ElementId { 2 };
            pzt.kind = ElementKind::Submodel;
            pzt.name = QStringLiteral("pzt");
            pzt.settings.insert(QStringLiteral("library"), QStringLiteral("pzt-actuator"));
            pzt.inputs = { step.id };
            top.graph.elements.emplace(step.id, step);
            top.graph.elements.emplace(pzt.id, pzt);
            top.outputs = { { QStringLiteral("x"), QStringLiteral("pzt.stiffness.state"), {} } };
            top.experiments = blank.experiments;
        }
        auto expected = runExperiment(reference, reference.experiments.front(), {}, nullptr,
            test::sourcePath(QStringLiteral("resources/library")));
        QVERIFY2(expected.ok(), qPrintable(expected.errorText()));
        const auto& x = test::column(mine, output).values;
        const auto& xRef = test::column(*expected, QStringLiteral("x")).values;
        QCOMPARE(x.size(), xRef.size());
        double worst = 0, peak = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            worst = std::max(worst, std::abs(x[i] - xRef[i]));
            peak = std::max(peak, std::abs(xRef[i]));
        }
        // Both solved to relTol 1e-6: agreement far inside 1e-4 of the stroke.
        QVERIFY2(worst < 1e-4 * peak, qPrintable(QStringLiteral("worst %1 of %2").arg(worst).arg(peak)));
        // Closed form at rest: the stack voltage k_amp*u_in, force T*V on the spring K_p.
        const double stroke = kT * kAmp * kUin / kKp;
        QVERIFY2(std::abs(x.back() - stroke) < 1e-4 * stroke,
            qPrintable(QStringLiteral("%1 vs %2").arg(x.back()).arg(stroke)));
        Q_UNUSED(kRe);
        Q_UNUSED(kCp);
        Q_UNUSED(kMass);
        Q_UNUSED(kBp);

        // Save (the Save As dialog's answer), reopen in a second window: the same model.
        const QString path = dir.filePath(QStringLiteral("pzt-drawn.bgproj"));
        canvas.countAction();
        QVERIFY(window.saveProject(path));
        EditorWindow reopened;
        canvas.countAction();
        QVERIFY(reopened.openProject(path));
        QCOMPARE(reopened.document()->project().graph, drawn.graph);
        QCOMPARE(reopened.document()->project().outputs, drawn.outputs);
        QCOMPARE(reopened.document()->project().experiments, drawn.experiments);

        // Undo everything: one click on the first row of the undo history.
        auto* history = window.findChild<QUndoView*>(QStringLiteral("history"));
        QVERIFY(history);
        canvas.countAction();
        QTest::mouseClick(history->viewport(), Qt::LeftButton, {},
            history->visualRect(history->model()->index(0, 0)).center());
        QCOMPARE(window.document()->project(), blank);

        QCOMPARE(canvas.offCanvas(), 0);
        std::printf("actions: %d\n", canvas.actions());
        QVERIFY2(canvas.actions() <= 40, qPrintable(QString::number(canvas.actions())));
    }
};

QTEST_MAIN(TestScenarioPzt)
#include "test_scenario_pzt.moc"
