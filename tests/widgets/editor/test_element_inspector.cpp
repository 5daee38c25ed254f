// The Element panel's inspector, with clicks and keys: a C's nonlinear law typed (one undo
// step, a law the equation builder refuses said under the field), a sensor's target and
// quantity chosen, a domain stated, notes typed and kept even when the project is saved with
// the cursor still in them; inside a local definition the law lands in the definition, and a
// library component's inside is shown read-only.
#include "canvas_support.h"
#include "core/experiment/compiled_model.h"
#include "support/editor_support.h"
#include "support/rc_instance_project.h"

#include <QAbstractItemView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;

namespace {

template <typename Field> Field* field(EditorWindow& window, const char* name)
{
    return window.findChild<Field*>(QLatin1String(name));
}

// Clicks the element on the canvas shown, then the inspector's field (its dock in front).
void selectOnCanvas(EditorWindow& window, test::Canvas& canvas, ElementId id)
{
    canvas.click(canvas.centre(id));
    QCOMPARE(window.shownScene()->selectedElements(), std::vector<ElementId> { id });
}

void typeIntoLine(QLineEdit* line, const QString& text)
{
    widgets::raiseDockOf(line);
    QTest::mouseClick(line, Qt::LeftButton);
    line->selectAll();
    QTest::keyClick(line, Qt::Key_Backspace);
    QTest::keyClicks(line, text);
    QTest::keyClick(line, Qt::Key_Return);
}

// Picks `data` in a combo box as a user does with the keyboard: F4 opens the list, the arrows
// go to the item, Enter takes it (one choice, whatever was passed on the way); into an editable
// one the text is typed.
bool pickWithKeys(QComboBox* box, const QString& data)
{
    widgets::raiseDockOf(box);
    const int target = box->findData(data);
    if (target < 0 || !box->isEnabled())
        return false;
    box->setFocus();
    if (box->isEditable()) {
        box->lineEdit()->selectAll();
        QTest::keyClicks(box->lineEdit(), data);
        QTest::keyClick(box->lineEdit(), Qt::Key_Return);
        return box->currentText() == data;
    }
    QTest::keyClick(box, Qt::Key_F4);
    QAbstractItemView* list = box->view();
    if (!QTest::qWaitFor([list] { return list->isVisible(); }))
        return false;
    QTest::keyClick(list, Qt::Key_Home);
    for (int i = 0; i < target; ++i)
        QTest::keyClick(list, Qt::Key_Down);
    QTest::keyClick(list, Qt::Key_Return);
    return box->currentIndex() == target;
}

const Element& element(const EditorWindow& window, const QString& name)
{
    return *window.document()->project().graph.elementByName(name);
}

} // namespace

class TestElementInspector : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void lawIsTypedCheckedAndUndone()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(
            test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        auto* law = field<QLineEdit>(window, "elementLaw");
        auto* problem = field<QLabel>(window, "elementLawProblem");
        QVERIFY(law && problem);

        // A sensor takes no law: the row is hidden.
        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("x")));
        QVERIFY(!law->isVisible());

        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("spring")));
        QVERIFY(law->isVisibleTo(&window));
        QCOMPARE(field<QLabel>(window, "elementKind")->text(), kindInfo(ElementKind::C).displayName);
        QCOMPARE(law->placeholderText(), QStringLiteral("linear: e = q/C"));
        // A hardening spring, k q for small q: in newtons throughout, so nothing to say.
        const QString hardening = QStringLiteral("e = F0*sinh(k*q/F0)");
        typeIntoLine(law, hardening);
        QCOMPARE(element(window, QStringLiteral("spring")).law, hardening);
        QVERIFY2(problem->text().isEmpty(), qPrintable(problem->text()));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("law of spring"));

        // A bare coefficient makes the cubic term m^3: the dimension check's warning, under the field.
        typeIntoLine(law, QStringLiteral("e = q/C + 1e9*q^3"));
        QVERIFY2(problem->text().contains(QStringLiteral("mixes N and m^3")), qPrintable(problem->text()));

        // A law whose left side is no output of a C is refused by the equation builder, and
        // the panel says so at once; the edit itself stays (undo takes it back).
        typeIntoLine(law, QStringLiteral("p = q"));
        QCOMPARE(element(window, QStringLiteral("spring")).law, QStringLiteral("p = q"));
        QVERIFY2(problem->text().contains(QStringLiteral("the left side must be one of")),
            qPrintable(problem->text()));
        QVERIFY(problem->isVisible());

        canvas.click(canvas.centre(test::named(*window.document(), QStringLiteral("spring"))));
        test::screenshot(window, QStringLiteral("element-inspector-law-problem"));
        test::press(window, QKeySequence::Undo);
        test::press(window, QKeySequence::Undo);
        QCOMPARE(element(window, QStringLiteral("spring")).law, hardening);
        QCOMPARE(law->text(), hardening);
        QVERIFY2(problem->text().isEmpty(), qPrintable(problem->text())); // the undone law's message goes
        test::press(window, QKeySequence::Undo);
        QCOMPARE(element(window, QStringLiteral("spring")).law, QString());
        QCOMPARE(law->text(), QString());
        QVERIFY(law->isVisible());
        QTRY_VERIFY(law->height() > 0); // shown again after the sensor hid it, laid out with height
        test::screenshot(window, QStringLiteral("element-inspector-law"));
    }

    void sensorAndDomainAreChosen()
    {
        QTemporaryDir dir;
        EditorWindow window;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        auto* of = field<QComboBox>(window, "sensorOf");
        auto* quantity = field<QComboBox>(window, "sensorQuantity");
        QVERIFY(of && quantity);

        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("x")));
        QCOMPARE(of->currentText(), QStringLiteral("mass"));
        QCOMPARE(quantity->currentData().toString(), QStringLiteral("flow_integral"));
        QVERIFY(of->findData(QStringLiteral("spring")) >= 0);
        QCOMPARE(of->findData(QStringLiteral("force")), -1); // a signal block has nothing to measure
        QVERIFY(pickWithKeys(of, QStringLiteral("spring")));
        QVERIFY(pickWithKeys(quantity, QStringLiteral("effort")));
        QCOMPARE(element(window, QStringLiteral("x")).settings.value(QStringLiteral("of")),
            QStringLiteral("spring"));
        QCOMPARE(element(window, QStringLiteral("x")).settings.value(QStringLiteral("quantity")),
            QStringLiteral("effort"));

        // A stated domain, and back to not stated (the setting leaves the file).
        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("mass")));
        auto* domain = field<QComboBox>(window, "elementDomain");
        QVERIFY(domain->isVisible());
        QVERIFY(!field<QComboBox>(window, "elementDomain1")->isVisible()); // two-ports only
        QCOMPARE(domain->currentData().toString(), QString());
        QVERIFY(pickWithKeys(domain, QStringLiteral("rotation")));
        QCOMPARE(element(window, QStringLiteral("mass")).settings.value(QStringLiteral("domain")),
            QStringLiteral("rotation"));
        QVERIFY(window.saveProject(path));
        QFile saved(path);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QVERIFY(saved.readAll().contains(R"("domain": "rotation")"));
        QVERIFY(pickWithKeys(domain, QString()));
        QVERIFY(!element(window, QStringLiteral("mass")).settings.contains(QStringLiteral("domain")));

        // Each choice was one step: undo walks them back in order.
        for (int i = 0; i < 2; ++i)
            test::press(window, QKeySequence::Undo); // the two domain choices
        QVERIFY(!element(window, QStringLiteral("mass")).settings.contains(QStringLiteral("domain")));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(element(window, QStringLiteral("x")).settings.value(QStringLiteral("quantity")),
            QStringLiteral("flow_integral"));
    }

    void notesAreKeptWhenSavedWhileTyping()
    {
        QTemporaryDir dir;
        EditorWindow window;
        const QString path = test::copyOf(QStringLiteral("projects/examples/mass-spring-damper.bgproj"), dir);
        QVERIFY(window.openProject(path));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        auto* notes = field<QPlainTextEdit>(window, "elementNotes");
        QVERIFY(notes);
        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("damper")));
        widgets::raiseDockOf(notes);
        QTest::mouseClick(notes->viewport(), Qt::LeftButton);
        QTest::keyClicks(notes->viewport(), QStringLiteral("b from the datasheet"));
        QVERIFY(notes->hasFocus());
        QCOMPARE(element(window, QStringLiteral("damper")).notes, QString()); // still being typed
        test::press(window, QKeySequence::Save); // the cursor still in the notes
        QCOMPARE(element(window, QStringLiteral("damper")).notes, QStringLiteral("b from the datasheet"));
        QVERIFY(!window.document()->isModified());
        QFile saved(path);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QVERIFY(saved.readAll().contains(R"("notes": "b from the datasheet")"));

        // Typing on, then choosing another element: the notes go with the one they were typed on.
        QTest::keyClicks(notes->viewport(), QStringLiteral(", 2024"));
        selectOnCanvas(window, canvas, test::named(*window.document(), QStringLiteral("spring")));
        QCOMPARE(
            element(window, QStringLiteral("damper")).notes, QStringLiteral("b from the datasheet, 2024"));
        QCOMPARE(element(window, QStringLiteral("spring")).notes, QString());
        QCOMPARE(notes->toPlainText(), QString());
        QVERIFY(window.document()->isModified());
        test::screenshot(window, QStringLiteral("element-inspector-notes"));
    }

    void insideALocalDefinitionTheLawLandsInTheDefinition()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::writeRcInstanceProject(dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId instance = test::named(*window.document(), QStringLiteral("Sub"));
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(instance)));
        QCOMPARE(window.definitionDepth(), 1);
        const ElementId c1 = test::named(*window.shownDocument(), QStringLiteral("C1"));
        selectOnCanvas(window, canvas, c1);
        auto* law = field<QLineEdit>(window, "elementLaw");
        QVERIFY(law->isEnabled());
        typeIntoLine(law, QStringLiteral("e = q/C + q^3"));
        const SubmodelDefinition* rc = window.document()->project().submodel(QStringLiteral("rc"));
        QCOMPARE(rc->graph.element(c1)->law, QStringLiteral("e = q/C + q^3"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("law of C1 in rc"));
        QVERIFY(window.document()->isModified());
    }

    void aPortOfALocalDefinitionIsRenamedWithItsBonds()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::writeRcInstanceProject(dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const ElementId instance = test::named(*window.document(), QStringLiteral("Sub"));
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(instance)));
        auto* port = field<QLineEdit>(window, "definitionPort");
        selectOnCanvas(window, canvas, test::named(*window.shownDocument(), QStringLiteral("C1")));
        QVERIFY(!port->isVisibleTo(&window)); // no port leads to C1
        selectOnCanvas(window, canvas, test::named(*window.shownDocument(), QStringLiteral("loop")));
        QVERIFY(port->isVisibleTo(&window));
        QCOMPARE(port->text(), QStringLiteral("p"));
        typeIntoLine(port, QStringLiteral("pin"));
        const Project& project = window.document()->project();
        QCOMPARE(project.submodel(QStringLiteral("rc"))->ports.front().name, QStringLiteral("pin"));
        QCOMPARE(project.graph.bonds.begin()->second.to.port, QStringLiteral("pin")); // the instance's bond
        QCOMPARE(port->text(), QStringLiteral("pin"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("rename port p of rc to pin"));
        QVERIFY(CompiledModel::build(project).ok());

        typeIntoLine(port, QStringLiteral("2x")); // not a name: refused, with the reason
        QCOMPARE(project.submodel(QStringLiteral("rc"))->ports.front().name, QStringLiteral("pin"));
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot rename the port 'pin' of rc to '2x'")),
            qPrintable(window.messages()));
        QCOMPARE(port->text(), QStringLiteral("pin"));

        canvas.click(canvas.centre(test::named(*window.shownDocument(), QStringLiteral("loop"))));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.document()->project().submodel(QStringLiteral("rc"))->ports.front().name,
            QStringLiteral("p"));
    }

    void aLibraryComponentIsShownReadOnly()
    {
        EditorWindow window;
        QVERIFY(window.openProject(test::sourcePath(QStringLiteral("projects/piezo-platform.bgproj"))));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const Element* library = nullptr;
        for (const auto& [id, e] : window.document()->project().graph.elements)
            if (e.settings.contains(kLibrarySetting))
                library = &e;
        QVERIFY(library);
        QTest::mouseDClick(canvas.viewport(), Qt::LeftButton, {}, canvas.toView(canvas.centre(library->id)));
        QCOMPARE(window.definitionDepth(), 1);
        const auto& inside = window.shownDocument()->project().graph.elements;
        QVERIFY(!inside.empty());
        selectOnCanvas(window, canvas, inside.begin()->first);
        QVERIFY(!field<QLineEdit>(window, "elementLaw")->isEnabled());
        QVERIFY(field<QPlainTextEdit>(window, "elementNotes")->isReadOnly());
    }
};

QTEST_MAIN(TestElementInspector)
#include "test_element_inspector.moc"
