// The modified state has one source of truth, the undo stack's clean state, and the autosave
// side file exists only while the document differs from its file: edited and undone back to
// the saved state, the window is unmodified, the side file is gone, closing asks nothing and
// the next open offers no recovery. Driven with real key events, as a user would.
#include "core/io/autosave.h"
#include "support/editor_support.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/parameter_table_model.h"

#include <QApplication>
#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
using test::copyOf;
using test::expressionOf;
using test::press;
using test::showAndActivate;
using widgets::EditorWindow;
using widgets::ParameterTableModel;

namespace {

// Dates the file a minute back, so that any autosave is newer (file times may be coarse).
bool makeOlder(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadWrite)
        && file.setFileTime(QDateTime::currentDateTime().addSecs(-60), QFileDevice::FileModificationTime);
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool typeExpression(EditorWindow& window, const QString& parameter, const QString& text)
{
    return test::typeIntoParameterCell(window, parameter, ParameterTableModel::Expression, text);
}

} // namespace

class TestEditorModifiedState : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void undoBackToSavedRemovesTheAutosave()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        QVERIFY(makeOlder(path));
        const QByteArray original = readAll(path);
        const QString sideFile = dir.filePath(QStringLiteral(".mass-spring-damper.bgproj.autosave"));
        {
            EditorWindow window;
            QVERIFY(window.openProject(path));
            QVERIFY(showAndActivate(window));
            const QString before = expressionOf(window, QStringLiteral("k"));
            QVERIFY(typeExpression(window, QStringLiteral("k"), QStringLiteral("250")));
            QCOMPARE(expressionOf(window, QStringLiteral("k")), QStringLiteral("250"));
            QVERIFY(window.isModified());
            QVERIFY(window.isWindowModified());
            QVERIFY(window.autosaveNow());
            QVERIFY(QFileInfo::exists(sideFile));

            press(window, QKeySequence::Undo); // Ctrl+Z
            QCOMPARE(expressionOf(window, QStringLiteral("k")), before);
            QVERIFY(!window.isModified());
            QVERIFY(!window.document()->isModified());
            QVERIFY(!window.isWindowModified());
            QVERIFY(!QFileInfo::exists(sideFile)); // removed at once, not only on close
            QVERIFY(!window.autosaveNow()); // and nothing to autosave

            press(window, QKeySequence::Redo);
            QCOMPARE(expressionOf(window, QStringLiteral("k")), QStringLiteral("250"));
            QVERIFY(window.isWindowModified());
            QVERIFY(window.autosaveNow());
            press(window, QKeySequence::Undo);
            QVERIFY(!QFileInfo::exists(sideFile));
            QVERIFY(window.close()); // unmodified: closes without asking
        }
        QCOMPARE(readAll(path), original);
        QVERIFY(io::findRecoverable(dir.path()).empty());

        int asked = 0;
        EditorWindow next;
        next.setRecoveryPrompt([&](const io::RecoverableFile&) {
            ++asked;
            return true;
        });
        QVERIFY(next.openProject(path));
        QCOMPARE(asked, 0);
        QVERIFY(!next.isModified());
    }

    void savedStateIsTheCleanState()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        const QString sideFile = dir.filePath(QStringLiteral(".mass-spring-damper.bgproj.autosave"));
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(showAndActivate(window));
        QVERIFY(typeExpression(window, QStringLiteral("k"), QStringLiteral("300")));
        press(window, QKeySequence::Save); // Ctrl+S
        QVERIFY(!window.isModified());
        QVERIFY(readAll(path).contains("\"300\""));

        // Past the saved state, an undo is an unsaved edit; coming back to it is clean again.
        press(window, QKeySequence::Undo);
        QVERIFY(window.isModified());
        QVERIFY(window.autosaveNow());
        QVERIFY(QFileInfo::exists(sideFile));
        press(window, QKeySequence::Redo);
        QVERIFY(!window.isModified());
        QVERIFY(!QFileInfo::exists(sideFile));
    }

    void recoveredDocumentOpensModified()
    {
        QTemporaryDir dir;
        const QString path = copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        QVERIFY(makeOlder(path));
        const QString sideFile = dir.filePath(QStringLiteral(".mass-spring-damper.bgproj.autosave"));
        {
            EditorWindow crashed;
            QVERIFY(crashed.openProject(path));
            QVERIFY(showAndActivate(crashed));
            QVERIFY(typeExpression(crashed, QStringLiteral("k"), QStringLiteral("400")));
            QVERIFY(crashed.autosaveNow());
        } // gone without saving or closing, as in a crash: the side file stays
        QVERIFY(QFileInfo::exists(sideFile));

        EditorWindow window;
        window.setRecoveryPrompt([](const io::RecoverableFile&) { return true; });
        QVERIFY(window.openProject(path));
        QVERIFY(showAndActivate(window));
        QCOMPARE(expressionOf(window, QStringLiteral("k")), QStringLiteral("400"));
        QVERIFY(window.isModified());
        QVERIFY(window.isWindowModified());
        // An edit and its undo do not lead back to the file: still modified, autosave kept.
        QVERIFY(typeExpression(window, QStringLiteral("k"), QStringLiteral("500")));
        press(window, QKeySequence::Undo);
        QCOMPARE(expressionOf(window, QStringLiteral("k")), QStringLiteral("400"));
        QVERIFY(window.isModified());
        QVERIFY(QFileInfo::exists(sideFile));
        press(window, QKeySequence::Save);
        QVERIFY(!window.isModified());
        QVERIFY(!QFileInfo::exists(sideFile));
        QVERIFY(readAll(path).contains("\"400\""));
    }
};

QTEST_MAIN(TestEditorModifiedState)
#include "test_editor_modified_state.moc"
