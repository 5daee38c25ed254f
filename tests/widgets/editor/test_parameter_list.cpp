// Adding and removing global parameters in the Parameters dock, with clicks and keys: Add
// appends "p1" = 0 with its name open for typing (a new name is a rename, a second step),
// Remove takes the clicked row; each is one undo step, and undo puts the table back. Removing
// a parameter the model still needs says at once what needs it; undo restores it.
#include "support/editor_support.h"

#include <QTemporaryDir>
#include <QTest>

using namespace paynter;
using widgets::EditorWindow;
using widgets::ParameterTableModel;

namespace {

QStringList parameterNames(const EditorWindow& window)
{
    QStringList names;
    for (const params::Parameter& p : window.document()->project().parameters)
        names << p.name;
    return names;
}

QToolButton* button(EditorWindow& window, const QString& name)
{
    return window.findChild<QToolButton*>(name);
}

} // namespace

class TestParameterList : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void addNameAndRemoveAParameter()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const QStringList original = parameterNames(window);
        QVERIFY(!original.isEmpty());

        QTest::mouseClick(button(window, QStringLiteral("addParameter")), Qt::LeftButton);
        QCOMPARE(parameterNames(window), original + QStringList { QStringLiteral("p1") });
        QCOMPARE(window.document()->project().parameters.back().expression, QStringLiteral("0"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("add parameter p1"));
        // Its name is open for typing: the new name replaces it.
        auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("gain"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(parameterNames(window).back(), QStringLiteral("gain"));
        QCOMPARE(window.undoStack().count(), 2);
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("gain"), ParameterTableModel::Expression, QStringLiteral("2.5")));
        QCOMPARE(window.document()->project().parameters.back().expression, QStringLiteral("2.5"));

        // Remove: the clicked row.
        QVERIFY(test::clickParameterCell(window, QStringLiteral("gain")));
        QTest::mouseClick(button(window, QStringLiteral("removeParameter")), Qt::LeftButton);
        QCOMPARE(parameterNames(window), original);
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("remove parameter gain"));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(parameterNames(window).back(), QStringLiteral("gain"));
        for (int i = 0; i < 3; ++i)
            test::press(window, QKeySequence::Undo);
        QCOMPARE(parameterNames(window), original);
        QVERIFY(!window.isModified());
    }

    void removingAParameterInUseIsReportedAndUndone()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const std::vector<params::Parameter> before = window.document()->project().parameters;
        const QString removed = before.front().name;
        QVERIFY(test::clickParameterCell(window, removed));
        QTest::mouseClick(button(window, QStringLiteral("removeParameter")), Qt::LeftButton);
        QVERIFY(!parameterNames(window).contains(removed));
        // The message names what is left without it, at once.
        QVERIFY2(window.messages().contains(QStringLiteral("Removed parameter %1").arg(removed)),
            qPrintable(window.messages()));
        QVERIFY2(window.messages().contains(QStringLiteral("Vs.effort")), qPrintable(window.messages()));
        test::screenshot(window, QStringLiteral("parameter-removed-in-use"));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(window.document()->project().parameters, before);
    }
};

QTEST_MAIN(TestParameterList)
#include "test_parameter_list.moc"
