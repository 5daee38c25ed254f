// Signal connections on their own, with the mouse and keys: a click on a signal's line
// selects it (drawn blue, tool tip names its ends), Delete removes that input alone, one
// undo step that puts it back in its place; a click elsewhere deselects it.
#include "canvas_support.h"
#include "support/editor_support.h"

#include <QFile>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

// u feeds g and s; g feeds s as its second input.
QString writeSignalProject(const QTemporaryDir& dir)
{
    const QByteArray json = R"j({ "formatVersion": 1, "name": "signals",
  "elements": [
    { "id": 1, "type": "step", "name": "u", "position": [0, 0] },
    { "id": 2, "type": "gain", "name": "g", "position": [200, 0], "inputs": [1] },
    { "id": 3, "type": "sum", "name": "s", "position": [200, 160], "inputs": [1, 2] } ],
  "bonds": [] }
)j";
    const QString path = dir.filePath(QStringLiteral("signals.bgproj"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size())
        return {};
    return path;
}

std::vector<ElementId> inputsOf(const EditorWindow& window, const QString& name)
{
    const Element* e = window.document()->project().graph.elementByName(name);
    return e ? e->inputs : std::vector<ElementId> {};
}

} // namespace

class TestSignalSelection : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void aSignalIsSelectedAndDeletedAlone()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(writeSignalProject(dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const Document& document = *window.document();
        const ElementId u = test::named(document, QStringLiteral("u"));
        const ElementId g = test::named(document, QStringLiteral("g"));
        const ElementId s = test::named(document, QStringLiteral("s"));
        const std::vector<ElementId> both { u, g };
        QCOMPARE(inputsOf(window, QStringLiteral("s")), both);

        // The line from g down to s, halfway.
        const QPointF gToS = (canvas.centre(g) + canvas.centre(s)) / 2;
        canvas.click(gToS);
        const std::set<SignalRef> selected { SignalRef { s, 1 } };
        QCOMPARE(window.scene()->selectedSignals(), selected);
        QVERIFY(window.scene()->selectedElements().empty());
        test::screenshot(window, QStringLiteral("signal-selected"));

        test::press(window, QKeySequence::Delete);
        QCOMPARE(inputsOf(window, QStringLiteral("s")), std::vector<ElementId> { u });
        QCOMPARE(inputsOf(window, QStringLiteral("g")), std::vector<ElementId> { u }); // the others stay
        QCOMPARE(window.undoStack().count(), 1);
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("delete signal g -> s"));
        QVERIFY(window.scene()->selectedSignals().empty());
        test::press(window, QKeySequence::Undo);
        QCOMPARE(inputsOf(window, QStringLiteral("s")), both); // back as its second input

        // The first input of s (from u), then a click on empty canvas deselects it.
        canvas.click((canvas.centre(u) + canvas.centre(s)) / 2);
        QCOMPARE(window.scene()->selectedSignals(), (std::set<SignalRef> { SignalRef { s, 0 } }));
        canvas.click({ -150, 200 });
        QVERIFY(window.scene()->selectedSignals().empty());
        test::press(window, QKeySequence::Delete);
        QCOMPARE(inputsOf(window, QStringLiteral("s")), both);
        QCOMPARE(window.undoStack().count(), 1); // the undone step, redoable; nothing new

        // Deleting u's signal to g leaves g without an input and s's inputs untouched.
        canvas.click((canvas.centre(u) + canvas.centre(g)) / 2);
        QCOMPARE(window.scene()->selectedSignals(), (std::set<SignalRef> { SignalRef { g, 0 } }));
        test::press(window, QKeySequence::Delete);
        QVERIFY(inputsOf(window, QStringLiteral("g")).empty());
        QCOMPARE(inputsOf(window, QStringLiteral("s")), both);
        test::press(window, QKeySequence::Undo);
        QCOMPARE(inputsOf(window, QStringLiteral("g")), std::vector<ElementId> { u });
    }
};

QTEST_MAIN(TestSignalSelection)
#include "test_signal_selection.moc"
