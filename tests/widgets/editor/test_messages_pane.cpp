// The Messages dock as a way to the problem: a message about an element, a parameter or an
// experiment carries that subject (core/util/subject.h), and double-clicking its line shows
// it: the element selected on the canvas, the parameter's row current in the table, the
// experiment chosen in its panel. A double-click below the last line shows nothing.
#include "support/editor_support.h"

#include "widgets/editor/graph_scene.h"
#include "widgets/editor/messages_pane.h"

#include <QScrollBar>
#include <QSignalSpy>
#include <QTextBlock>

using namespace paynter;
using widgets::EditorWindow;
using widgets::MessagesPane;

namespace {

// The RC example with one line of its text replaced, written to `dir`.
QString brokenRc(const QTemporaryDir& dir, const QString& line, const QString& replacement)
{
    const QString path = test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QString text = QString::fromUtf8(file.readAll());
    file.close();
    if (!text.contains(line))
        return {};
    text.replace(line, replacement);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return {};
    file.write(text.toUtf8());
    return path;
}

MessagesPane* messages(EditorWindow& window)
{
    auto* pane = window.findChild<MessagesPane*>(QStringLiteral("messagesPane"));
    if (pane) {
        pane->parentWidget()->show();
        pane->parentWidget()->raise();
    }
    return pane;
}

// F5 in the window, as a user starts the selected experiment; true when it has finished.
bool runWithF5(EditorWindow& window)
{
    QSignalSpy finished(&window, &EditorWindow::runFinished);
    QTest::keyClick(&window, Qt::Key_F5);
    return finished.wait(20000) || !finished.isEmpty();
}

// Double-clicks the first line of the pane that contains `text`; false when there is none.
bool doubleClickLine(MessagesPane* pane, const QString& text)
{
    for (QTextBlock block = pane->document()->firstBlock(); block.isValid(); block = block.next())
        if (block.text().contains(text)) {
            pane->verticalScrollBar()->setValue(block.blockNumber());
            const QPoint at = pane->cursorRect(QTextCursor(block)).center() + QPoint(12, 0);
            QTest::mouseDClick(pane->viewport(), Qt::LeftButton, {}, at);
            return true;
        }
    return false;
}

} // namespace

class TestMessagesPane : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void anElementsMessageSelectsIt()
    {
        QTemporaryDir dir;
        const QString path = brokenRc(dir, QStringLiteral(R"("expression": "1000", "unit": "uF")"),
            QStringLiteral(R"("expression": "0", "unit": "uF")"));
        QVERIFY(!path.isEmpty());
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        MessagesPane* pane = messages(window);
        QVERIFY(pane);
        QVERIFY(runWithF5(window));
        QVERIFY2(
            pane->toPlainText().contains(QStringLiteral("element 'C1'")), qPrintable(pane->toPlainText()));
        QVERIFY(window.scene()->selectedElements().empty());
        QVERIFY(doubleClickLine(pane, QStringLiteral("element 'C1'")));
        QCOMPARE(test::selectedElementName(window), QStringLiteral("C1"));
        test::screenshot(window, QStringLiteral("messages-element"));

        // Below the last line there is no message: nothing changes.
        window.scene()->clearSelection();
        const QPoint below(20, pane->viewport()->height() - 4);
        QVERIFY(!pane->subjectAt(below));
        QTest::mouseDClick(pane->viewport(), Qt::LeftButton, {}, below);
        QVERIFY(window.scene()->selectedElements().empty());
        QCOMPARE(window.undoStack().count(), 0); // showing edits nothing
    }

    void aParametersMessageMakesItsRowCurrent()
    {
        QTemporaryDir dir;
        const QString path = brokenRc(
            dir, QStringLiteral(R"("expression": "R*C")"), QStringLiteral(R"("expression": "R*C_x")"));
        QVERIFY(!path.isEmpty());
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        MessagesPane* pane = messages(window);
        QVERIFY(runWithF5(window));
        QVERIFY2(
            pane->toPlainText().contains(QStringLiteral("parameter 'tau'")), qPrintable(pane->toPlainText()));
        QTableView* table = test::parameterTable(window);
        QVERIFY(table);
        const int row = test::parameterRow(*window.parameterModel(), QStringLiteral("tau"));
        QVERIFY(row > 0);
        QVERIFY(table->currentIndex().row() != row);
        QVERIFY(doubleClickLine(pane, QStringLiteral("parameter 'tau'")));
        QCOMPARE(table->currentIndex().row(), row);
        QVERIFY(table->isVisible());
    }

    void anExperimentsMessageChoosesIt()
    {
        QTemporaryDir dir;
        // A metric of a kind that does not exist: the run refuses it at the experiment's metric.
        const QString path = brokenRc(dir, QStringLiteral(R"("outputInterval": 0.01,)"),
            QStringLiteral(
                R"("outputInterval": 0.01, "metrics": [ { "name": "s", "kind": "strok", "output": "v_C" } ],)"));
        QVERIFY(!path.isEmpty());
        EditorWindow window;
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        MessagesPane* pane = messages(window);
        QVERIFY(runWithF5(window));
        QVERIFY2(pane->toPlainText().contains(QStringLiteral("experiment 'charge': metric 's'")),
            qPrintable(pane->toPlainText()));
        const auto subject = [&] {
            for (QTextBlock b = pane->document()->firstBlock(); b.isValid(); b = b.next())
                if (b.text().contains(QStringLiteral("metric 's'")))
                    return pane->subjectAt(pane->cursorRect(QTextCursor(b)).center() + QPoint(12, 0));
            return std::optional<Subject>();
        }();
        QVERIFY(subject);
        QCOMPARE(subject->kind, Subject::Kind::Experiment);
        QCOMPARE(subject->name, QStringLiteral("charge"));
        QCOMPARE(subject->part, QStringLiteral("metric 's'"));
        QVERIFY(doubleClickLine(pane, QStringLiteral("metric 's'")));
        auto* panel = window.findChild<widgets::ExperimentsPanel*>();
        QVERIFY(panel && panel->isVisible());
    }
};

QTEST_MAIN(TestMessagesPane)
#include "test_messages_pane.moc"
