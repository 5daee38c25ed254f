// The Equations dock as a way into the diagram: clicking an equation selects the element it
// belongs to (for the flagship's flattened names, the instance the canvas shows), and a
// refresh of the listing selects nothing by itself.
#include "support/editor_support.h"

#include "widgets/editor/graph_scene.h"

#include <QPlainTextEdit>
#include <QScrollBar>
#include <QTemporaryDir>
#include <QTextBlock>

using namespace paynter;
using widgets::EditorWindow;

namespace {

QPlainTextEdit* listing(EditorWindow& window)
{
    return window.findChild<QPlainTextEdit*>(QStringLiteral("equationsListing"));
}

// Clicks the first line that starts with `start` in the listing, as a user does.
bool clickLine(EditorWindow& window, const QString& start)
{
    QPlainTextEdit* text = listing(window);
    for (QTextBlock block = text->document()->firstBlock(); block.isValid(); block = block.next())
        if (block.text().startsWith(start)) {
            text->verticalScrollBar()->setValue(block.blockNumber()); // scrolled to, as with the wheel
            const QPoint at = text->cursorRect(QTextCursor(block)).center() + QPoint(8, 0);
            QTest::mouseClick(text->viewport(), Qt::LeftButton, {}, at);
            return true;
        }
    return false;
}

} // namespace

class TestEquationClick : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void clickingAnEquationSelectsItsElement()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QPlainTextEdit* text = listing(window);
        QVERIFY(text);
        text->parentWidget()->show();
        text->parentWidget()->raise();
        QTRY_VERIFY_WITH_TIMEOUT(text->toPlainText().contains(QStringLiteral("C1.e = ")), 5000);
        QVERIFY(window.scene()->selectedElements().empty()); // the listing's own refresh selects nothing
        QVERIFY(clickLine(window, QStringLiteral("C1.e = ")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("C1"));
        QVERIFY(clickLine(window, QStringLiteral("R1.")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("R1"));
        QCOMPARE(window.undoStack().count(), 0); // selecting edits nothing
    }

    void aFlattenedNameSelectsTheInstance()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QPlainTextEdit* text = listing(window);
        text->parentWidget()->show();
        text->parentWidget()->raise();
        QTRY_VERIFY_WITH_TIMEOUT(text->toPlainText().contains(QStringLiteral("pzt_I.")), 10000);
        QVERIFY(clickLine(window, QStringLiteral("pzt_I.")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("pzt_I"));
        test::screenshot(window, QStringLiteral("equation-click-flagship"));
    }
};

QTEST_MAIN(TestEquationClick)
#include "test_equation_click.moc"
