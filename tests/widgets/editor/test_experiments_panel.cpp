// Experiments made in the window alone, offscreen, with real clicks and keys: from a
// project with no experiments, New makes a transient, the form sets its stop time, F5 runs
// it (the spring's displacement against the closed form), the list renames, duplicates,
// reorders and deletes, a parameter sweep made on it gets its settings typed as JSON
// (refused while the JSON does not read), every step undoes and redoes, and the file saved
// holds what the window shows.
#include "core/analysis/study_projects.h"
#include "core/io/project_file.h"
#include "support/editor_support.h"
#include "support/project_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/experiments_panel.h"

#include <QApplication>
#include <QComboBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <cmath>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ExperimentsPanel;

namespace {

// The spring of study_projects.h (F = 10 N, k = 100 N/m, b = 1 N*s/m) with no experiments.
QString blankSpring(const QTemporaryDir& dir)
{
    QJsonObject project = QJsonDocument::fromJson(test::springProjectJson()).object();
    project.insert(QStringLiteral("experiments"), QJsonArray {});
    const QString path = dir.filePath(QStringLiteral("spring.bgproj"));
    if (!test::writeFile(path, QJsonDocument(project).toJson()))
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

// Replaces a line edit's text by typing, then Return.
void typeInto(QLineEdit* field, const QString& text)
{
    field->setFocus();
    QTest::mouseDClick(field, Qt::LeftButton);
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
}

// Types `text` into the editor, Return for each line break.
void typeJson(QPlainTextEdit* editor, const QString& text)
{
    const QStringList lines = text.split(QLatin1Char('\n'));
    for (qsizetype i = 0; i < lines.size(); ++i) {
        if (i > 0)
            QTest::keyClick(editor, Qt::Key_Return);
        QTest::keyClicks(editor, lines[i]);
    }
}

QStringList names(const Document& document)
{
    QStringList list;
    for (const Experiment& e : document.project().experiments)
        list << e.name;
    return list;
}

} // namespace

class TestExperimentsPanel : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void anExperimentMadeInThePanelRunsAndIsSaved()
    {
        QTemporaryDir dir;
        const QString path = blankSpring(dir);
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(path));
        ExperimentsPanel* panel = window.experimentsPanel();
        QVERIFY(panel);
        QCOMPARE(panel->list()->count(), 0);
        const Document& document = *window.document();

        // New -> transient: "run", with the defaults (0 .. 1 s every 10 ms).
        test::chooseNewKind(panel, QStringLiteral("transient"));
        QCOMPARE(names(document), QStringList { QStringLiteral("run") });
        QCOMPARE(panel->list()->count(), 1);
        QVERIFY(panel->list()->item(0)->text().contains(QStringLiteral("(transient)")));
        QCOMPARE(panel->currentExperiment(), QStringLiteral("run"));
        QCOMPARE(
            panel->findChild<QLabel*>(QStringLiteral("experimentKind"))->text(), QStringLiteral("transient"));

        // The stop time from the form; a value that does not read is marked and not applied.
        auto* stop = panel->findChild<QLineEdit*>(QStringLiteral("experimentStop"));
        typeInto(stop, QStringLiteral("0.5x"));
        QVERIFY(stop->property("invalid").toBool());
        QCOMPARE(document.project().experiment(QStringLiteral("run"))->stop, 1.0);
        typeInto(stop, QStringLiteral("0.5"));
        QCOMPARE(document.project().experiment(QStringLiteral("run"))->stop, 0.5);
        QVERIFY(!stop->property("invalid").toBool());
        auto* relTol = panel->findChild<QLineEdit*>(QStringLiteral("experimentRelTol"));
        typeInto(relTol, QStringLiteral("1e-10"));
        auto* absTol = panel->findChild<QLineEdit*>(QStringLiteral("experimentAbsTol"));
        typeInto(absTol, QStringLiteral("1e-14"));
        QCOMPARE(document.project().experiment(QStringLiteral("run"))->solver.relTol, 1e-10);

        // Undo and redo the stop time (the Undo and Redo keys with the list focused, so no
        // line edit takes the keys for its own undo).
        const auto undo = [&] {
            panel->list()->setFocus();
            QTest::keySequence(panel->list(), QKeySequence(QKeySequence::Undo));
        };
        const auto redo = [&] {
            panel->list()->setFocus();
            QTest::keySequence(panel->list(), QKeySequence(QKeySequence::Redo));
        };
        undo(); // absTol
        undo(); // relTol
        undo(); // stop
        QCOMPARE(document.project().experiment(QStringLiteral("run"))->stop, 1.0);
        QCOMPARE(stop->text(), QStringLiteral("1"));
        redo();
        redo();
        redo();
        QCOMPARE(document.project().experiment(QStringLiteral("run"))->stop, 0.5);
        QCOMPARE(stop->text(), QStringLiteral("0.5"));

        // F5 runs it: x(t) = F/k (1 - exp(-k t / b)) in mm, F/k = 0.1 m, b/k = 10 ms.
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        const ExperimentResult& result = *window.lastResult();
        QCOMPARE(result.experiment, QStringLiteral("run"));
        QCOMPARE(result.independent.size(), std::size_t { 51 });
        const auto& x = test::column(result, QStringLiteral("displacement")).values;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double exact = 100.0 * (1.0 - std::exp(-100.0 * result.independent[i]));
            QVERIFY2(std::abs(x[i] - exact) <= 1e-6 * 100.0,
                qPrintable(QStringLiteral("t = %1: %2 mm, exact %3")
                               .arg(result.independent[i])
                               .arg(x[i])
                               .arg(exact)));
        }

        // Rename in place (F2), duplicate, move, delete.
        panel->list()->setFocus();
        panel->list()->setCurrentRow(0);
        QTest::keyClick(panel->list(), Qt::Key_F2);
        auto* editor = panel->list()->findChild<QLineEdit*>();
        QVERIFY(editor);
        QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(editor, QStringLiteral("push"));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(names(document), QStringList { QStringLiteral("push") });
        QCOMPARE(window.findChild<QComboBox*>(QStringLiteral("experimentChoice"))->currentText(),
            QStringLiteral("push"));
        QTest::mouseClick(
            panel->findChild<QToolButton*>(QStringLiteral("duplicateExperiment")), Qt::LeftButton);
        QCOMPARE(names(document), (QStringList { QStringLiteral("push"), QStringLiteral("push-copy") }));
        QCOMPARE(panel->currentExperiment(), QStringLiteral("push-copy"));
        QCOMPARE(document.project().experiment(QStringLiteral("push-copy"))->stop, 0.5);
        QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("experimentUp")), Qt::LeftButton);
        QCOMPARE(names(document), (QStringList { QStringLiteral("push-copy"), QStringLiteral("push") }));
        QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("deleteExperiment")), Qt::LeftButton);
        QCOMPARE(names(document), QStringList { QStringLiteral("push") });
        undo();
        QCOMPARE(names(document), (QStringList { QStringLiteral("push-copy"), QStringLiteral("push") }));
        undo();
        undo();
        QCOMPARE(names(document), QStringList { QStringLiteral("push") });
        panel->selectExperiment(QStringLiteral("push"));
        QCOMPARE(panel->currentExperiment(), QStringLiteral("push"));

        // A parameter sweep of k on it, its settings typed as JSON.
        test::chooseNewKind(panel, QStringLiteral("parameter_sweep"));
        QCOMPARE(panel->currentExperiment(), QStringLiteral("parameter_sweep"));
        const Experiment* sweep = document.project().experiment(QStringLiteral("parameter_sweep"));
        QVERIFY(sweep);
        QCOMPARE(sweep->analysis.value(QStringLiteral("experiment")).toString(), QStringLiteral("push"));
        QCOMPARE(panel->findChild<QComboBox*>(QStringLiteral("setting_experiment"))->currentText(),
            QStringLiteral("push"));
        auto* json = panel->findChild<QPlainTextEdit*>(QStringLiteral("experimentAnalysis"));
        auto* apply = panel->findChild<QPushButton*>(QStringLiteral("applyAnalysis"));
        auto* status = panel->findChild<QLabel*>(QStringLiteral("analysisStatus"));
        json->setFocus();
        QTest::keyClick(json, Qt::Key_A, Qt::ControlModifier);
        typeJson(json,
            QStringLiteral("{ \"experiment\": \"push\",\n \"parameters\": [ { \"name\": \"k\" \"values\": "
                           "[50, 100, 200] } ] }"));
        QVERIFY2(status->text().startsWith(QStringLiteral("line 2")), qPrintable(status->text()));
        QVERIFY(!apply->isEnabled());
        QTest::keyClick(json, Qt::Key_A, Qt::ControlModifier);
        typeJson(json,
            QStringLiteral("{ \"experiment\": \"push\",\n \"parameters\": [ { \"name\": \"k\", \"values\": "
                           "[50, 100, 200] } ] }"));
        QVERIFY(apply->isEnabled());
        QTest::mouseClick(apply, Qt::LeftButton);
        sweep = document.project().experiment(QStringLiteral("parameter_sweep"));
        QCOMPARE(sweep->analysis.value(QStringLiteral("parameters")).toArray().size(), 1);
        finished.clear();
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        QCOMPARE(window.lastResult()->experiment, QStringLiteral("parameter_sweep"));
        QCOMPARE(window.lastResult()->independent, (std::vector<double> { 50, 100, 200 }));

        // Saved: the file holds both experiments as the window shows them.
        QVERIFY(window.saveProject(path));
        auto saved = io::loadProjectFile(path);
        QVERIFY2(saved.ok(), qPrintable(saved.errorText()));
        QCOMPARE(saved->experiments, document.project().experiments);
        QCOMPARE(saved->experiment(QStringLiteral("push"))->stop, 0.5);
        QCOMPARE(
            saved->experiment(QStringLiteral("parameter_sweep"))->kind, QStringLiteral("parameter_sweep"));
    }
};

QTEST_MAIN(TestExperimentsPanel)
#include "test_experiments_panel.moc"
