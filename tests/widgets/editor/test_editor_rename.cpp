// Renaming a parameter in the editor's table, with real key events: every reference follows
// in one undo step (Ctrl+Z brings all of them back), the model still runs, and a taken name
// is refused with the reason in the messages and nothing changed.
#include "core/experiment/transient.h"
#include "core/kinds/run_experiment.h"
#include "support/editor_support.h"

#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ParameterTableModel;

namespace {

const Element& elementNamed(const EditorWindow& window, const QString& name)
{
    return *window.document()->project().graph.elementByName(name);
}

} // namespace

class TestEditorRename : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void parameterRenameIsOneUndoableEdit()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        const Project before = window.document()->project();
        const int steps = window.undoStack().count();

        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("k"), ParameterTableModel::Name, QStringLiteral("stiffness")));
        QCOMPARE(window.undoStack().count(), steps + 1);
        QCOMPARE(test::expressionOf(window, QStringLiteral("stiffness")), QStringLiteral("100"));
        QCOMPARE(elementNamed(window, QStringLiteral("spring")).parameters.value(QStringLiteral("C")),
            QStringLiteral("1/stiffness"));
        QVERIFY(window.isModified());
        // The renamed model runs and gives the same numbers.
        const Experiment& step = window.document()->project().experiments.front();
        auto renamed = runExperiment(window.document()->project(), step);
        auto original = runExperiment(before, before.experiments.front());
        QVERIFY2(renamed, qPrintable(renamed.errorText()));
        QCOMPARE(renamed->columns.front().values, original->columns.front().values);

        test::press(window, QKeySequence::Undo); // Ctrl+Z: every reference back at once
        QCOMPARE(window.document()->project(), before);
        QVERIFY(!window.isModified());
        test::press(window, QKeySequence::Redo);
        QCOMPARE(elementNamed(window, QStringLiteral("spring")).parameters.value(QStringLiteral("C")),
            QStringLiteral("1/stiffness"));
    }

    void takenNameIsRefusedWithTheReason()
    {
        QTemporaryDir dir;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        const Project before = window.document()->project();
        const int steps = window.undoStack().count();
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("k"), ParameterTableModel::Name, QStringLiteral("b")));
        QCOMPARE(window.undoStack().count(), steps);
        QCOMPARE(window.document()->project(), before);
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot rename parameter 'k' to 'b'")),
            qPrintable(window.messages()));
        QVERIFY2(window.messages().contains(QStringLiteral("another parameter is called 'b'")),
            qPrintable(window.messages()));
        QVERIFY(!window.isModified());
    }
};

QTEST_MAIN(TestEditorRename)
#include "test_editor_rename.moc"
