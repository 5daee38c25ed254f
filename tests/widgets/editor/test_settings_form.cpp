// A kind's own settings edited in the form built from its description, with real clicks and
// keys: a parameter sweep made in the panel gets its swept parameter typed into the records
// table, a value that does not read turns red and is not applied, a parameter that does not
// exist is reported by the check under the form with its cell marked, the sweep runs (F5)
// to the same table as runExperiment, and Ctrl+Z takes the edits back one by one.
#include "core/analysis/study_projects.h"
#include "core/kinds/experiment_kinds.h"
#include "core/kinds/run_experiment.h"
#include "support/editor_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/experiments_panel.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ExperimentsPanel;

namespace {

// Scrolls the experiment form until `widget` shows, as a user scrolls to it.
void scrollTo(QWidget* widget)
{
    for (QWidget* w = widget; w; w = w->parentWidget())
        if (auto* scroll = qobject_cast<QScrollArea*>(w)) {
            scroll->ensureWidgetVisible(widget);
            break;
        }
    QCoreApplication::processEvents();
}

// Types into a cell of the table as a user does: double-click, select all, type, Return.
void typeIntoCell(QTableWidget* table, int row, int column, const QString& text)
{
    scrollTo(table);
    const QRect cell = table->visualRect(table->model()->index(row, column));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QWidget* editor = QApplication::focusWidget();
    QVERIFY(editor && editor != table);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    QTest::qWait(20); // the edit is applied once the cell's editor has closed
}

void typeInto(QLineEdit* field, const QString& text)
{
    scrollTo(field);
    field->setFocus();
    QTest::mouseClick(field, Qt::LeftButton);
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(field, Qt::Key_Backspace);
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
    QTest::qWait(20);
}

QJsonObject analysisOf(const Document& document, const QString& name)
{
    const Experiment* e = document.project().experiment(name);
    return e ? e->analysis : QJsonObject();
}

} // namespace

class TestSettingsForm : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aSweepIsSetUpInTheFormAndRuns()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("spring.bgproj"));
        QVERIFY(test::writeFile(path, test::springProjectJson()));
        EditorWindow window;
        window.resize(1500, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(path));
        window.findChild<QDockWidget*>(QStringLiteral("experiments"))->raise();
        ExperimentsPanel* panel = window.experimentsPanel();
        const Document& document = *window.document();

        test::chooseNewKind(panel, QStringLiteral("parameter_sweep"));
        QCOMPARE(panel->currentExperiment(), QStringLiteral("parameter_sweep"));
        QCOMPARE(analysisOf(document, QStringLiteral("parameter_sweep"))
                     .value(QStringLiteral("experiment"))
                     .toString(),
            QStringLiteral("static"));
        auto* child = panel->findChild<QComboBox*>(QStringLiteral("setting_experiment"));
        QVERIFY(child);
        QCOMPARE(child->currentText(), QStringLiteral("static"));
        // The required parameters are missing: the check says so under the form.
        auto* problems = panel->findChild<QLabel*>(QStringLiteral("experimentProblems"));
        QVERIFY2(problems->text().contains(QStringLiteral("analysis.parameters: missing")),
            qPrintable(problems->text()));

        // One record: k over three values, typed into the table.
        QWidget* records = panel->findChild<QWidget*>(QStringLiteral("setting_parameters"));
        QVERIFY(records);
        auto* table = records->findChild<QTableWidget*>(QStringLiteral("records"));
        scrollTo(records);
        QTest::mouseClick(records->findChild<QToolButton*>(QStringLiteral("addRecord")), Qt::LeftButton);
        QCOMPARE(table->rowCount(), 1);
        typeIntoCell(table, 0, 0, QStringLiteral("kk"));
        QCOMPARE(analysisOf(document, QStringLiteral("parameter_sweep"))
                     .value(QStringLiteral("parameters"))
                     .toArray()
                     .size(),
            1);
        typeIntoCell(table, 0, 1, QStringLiteral("50, 100, 200"));
        // "kk" is no parameter: the check names it, and its cell is marked.
        QVERIFY2(
            problems->text().contains(QStringLiteral("parameters[0].name")), qPrintable(problems->text()));
        table = panel->findChild<QWidget*>(QStringLiteral("setting_parameters"))
                    ->findChild<QTableWidget*>(QStringLiteral("records"));
        QCOMPARE(table->item(0, 0)->background().color(), QColor(0xf8, 0xd0, 0xd0));
        typeIntoCell(table, 0, 0, QStringLiteral("k"));
        QVERIFY2(!problems->isVisible() || problems->text().isEmpty(), qPrintable(problems->text()));
        const QJsonObject swept = analysisOf(document, QStringLiteral("parameter_sweep"));
        QCOMPARE(swept.value(QStringLiteral("parameters")).toArray().first().toObject(),
            (QJsonObject { { QStringLiteral("name"), QStringLiteral("k") },
                { QStringLiteral("values"), QJsonArray { 50, 100, 200 } } }));

        // A value that does not read: red, not applied; a good one is; empty removes the key.
        auto* threads = panel->findChild<QLineEdit*>(QStringLiteral("setting_threads"));
        QVERIFY(threads);
        QVERIFY(threads->placeholderText().contains(QStringLiteral("all cores")));
        typeInto(threads, QStringLiteral("two"));
        QVERIFY(threads->property("invalid").toBool());
        QVERIFY(!analysisOf(document, QStringLiteral("parameter_sweep")).contains(QStringLiteral("threads")));
        typeInto(threads, QStringLiteral("2"));
        QCOMPARE(
            analysisOf(document, QStringLiteral("parameter_sweep")).value(QStringLiteral("threads")).toInt(),
            2);
        threads = panel->findChild<QLineEdit*>(QStringLiteral("setting_threads"));
        typeInto(threads, QString());
        QVERIFY(!analysisOf(document, QStringLiteral("parameter_sweep")).contains(QStringLiteral("threads")));
        test::screenshot(window, QStringLiteral("settings-form-sweep"));

        // F5 runs it: the table the window shows is runExperiment's, value for value.
        QSignalSpy finished(&window, &EditorWindow::runFinished);
        QTest::keyClick(&window, Qt::Key_F5);
        QVERIFY(finished.wait(60000));
        QVERIFY2(finished.first().first().toBool(), qPrintable(window.messages()));
        auto direct = runExperiment(
            document.project(), *document.project().experiment(QStringLiteral("parameter_sweep")));
        QVERIFY2(direct, qPrintable(direct.errorText()));
        QCOMPARE(window.lastResult()->independent, (std::vector<double> { 50, 100, 200 }));
        QCOMPARE(window.lastResult()->columns.size(), direct->columns.size());
        for (std::size_t c = 0; c < direct->columns.size(); ++c)
            QCOMPARE(window.lastResult()->columns[c].values, direct->columns[c].values);

        // Each committed field was one undo step: back to the sweep as created.
        for (int i = 0; i < 5; ++i)
            QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(
            !analysisOf(document, QStringLiteral("parameter_sweep")).contains(QStringLiteral("parameters")));
        QCOMPARE(analysisOf(document, QStringLiteral("parameter_sweep"))
                     .value(QStringLiteral("experiment"))
                     .toString(),
            QStringLiteral("static"));
    }

    // Every kind's form is built from its description: one editor per setting.
    void everyKindGetsAFieldPerSetting()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("spring.bgproj"));
        QVERIFY(test::writeFile(path, test::springProjectJson()));
        EditorWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(path));
        ExperimentsPanel* panel = window.experimentsPanel();
        for (const QString& kind : ExperimentsPanel::kinds()) {
            test::chooseNewKind(panel, kind);
            const kinds::ExperimentKind* described = kinds::findExperimentKind(kind);
            QVERIFY(described);
            for (const kinds::SettingField& field : described->settings)
                QVERIFY2(panel->findChild<QWidget*>(QStringLiteral("setting_") + field.key),
                    qPrintable(kind + QLatin1Char('.') + field.key));
        }
    }
};

QTEST_MAIN(TestSettingsForm)
#include "test_settings_form.moc"
