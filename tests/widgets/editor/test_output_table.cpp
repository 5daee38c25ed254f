// The Outputs dock and the canvas's "Add output", with clicks and keys: an output added from
// an element's context menu appears in the table; its name is renamed there (one step,
// refused with the reason when taken), its display unit set (a text that is no unit is
// refused), and it is removed with Remove; undo restores each.
#include "canvas_support.h"
#include "support/editor_support.h"
#include "widgets/editor/output_table_model.h"

#include <QMenu>
#include <QTemporaryDir>

using namespace paynter;
using widgets::EditorWindow;
using widgets::OutputTableModel;

namespace {

QTableView* outputTable(EditorWindow& window)
{
    return window.findChild<QTableView*>(QStringLiteral("outputTable"));
}

// The Outputs tab brought to the front, the cell clicked, the text typed over it.
bool typeIntoOutputCell(EditorWindow& window, int row, OutputTableModel::Column column, const QString& text)
{
    QTableView* table = outputTable(window);
    widgets::raiseDockOf(table);
    QCoreApplication::processEvents();
    const QModelIndex cell = table->model()->index(row, column);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(cell).center());
    return test::typeIntoCell(*table, cell, text);
}

QStringList outputNames(const EditorWindow& window)
{
    QStringList names;
    for (const OutputSpec& o : window.document()->project().outputs)
        names << o.name;
    return names;
}

} // namespace

class TestOutputTable : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void addRenameShowInAUnitAndRemove()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        test::Canvas canvas(window);
        const QStringList original = outputNames(window);
        QCOMPARE(outputTable(window)->model()->rowCount(), static_cast<int>(original.size()));

        // The resistor's effort, from its context menu.
        const ElementId r1 = test::named(*window.document(), QStringLiteral("R1"));
        QTest::mouseClick(canvas.viewport(), Qt::RightButton, {}, canvas.toView(canvas.centre(r1)));
        auto* menu = window.findChild<QMenu*>(QStringLiteral("canvasMenu"));
        QVERIFY(menu);
        QTRY_VERIFY(menu->isVisible());
        auto* outputs = menu->findChild<QMenu*>(QStringLiteral("addOutputMenu"));
        QVERIFY(outputs);
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(outputs->menuAction()).center());
        QTRY_VERIFY(outputs->isVisible());
        QAction* effort = nullptr;
        for (QAction* a : outputs->actions())
            if (a->text() == QStringLiteral("effort"))
                effort = a;
        QVERIFY(effort);
        QTest::mouseClick(outputs, Qt::LeftButton, {}, outputs->actionGeometry(effort).center());
        QCOMPARE(outputNames(window), original + QStringList { QStringLiteral("R1_e") });
        QCOMPARE(window.document()->project().outputs.back().quantity, QStringLiteral("R1.e"));
        QCOMPARE(outputTable(window)->model()->rowCount(), static_cast<int>(original.size()) + 1);
        const int row = static_cast<int>(original.size());

        // Renamed in the table; a taken name is refused with the reason.
        QVERIFY(typeIntoOutputCell(window, row, OutputTableModel::Name, QStringLiteral("v_R")));
        QCOMPARE(outputNames(window).back(), QStringLiteral("v_R"));
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("rename output R1_e to v_R"));
        QVERIFY(typeIntoOutputCell(window, row, OutputTableModel::Name, original.front()));
        QCOMPARE(outputNames(window).back(), QStringLiteral("v_R"));
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot rename output 'v_R'")),
            qPrintable(window.messages()));

        // Shown in mV; "furlongs" is no unit.
        QVERIFY(typeIntoOutputCell(window, row, OutputTableModel::Unit, QStringLiteral("mV")));
        QCOMPARE(window.document()->project().outputs.back().unit, QStringLiteral("mV"));
        QVERIFY(typeIntoOutputCell(window, row, OutputTableModel::Unit, QStringLiteral("furlongs")));
        QCOMPARE(window.document()->project().outputs.back().unit, QStringLiteral("mV"));
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot show output 'v_R' in 'furlongs'")),
            qPrintable(window.messages()));
        test::screenshot(window, QStringLiteral("outputs-dock"));

        // Removed, then each step undone.
        QTableView* table = outputTable(window);
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
            table->visualRect(table->model()->index(row, OutputTableModel::Quantity)).center());
        QTest::mouseClick(window.findChild<QToolButton*>(QStringLiteral("removeOutput")), Qt::LeftButton);
        QCOMPARE(outputNames(window), original);
        QCOMPARE(table->model()->rowCount(), static_cast<int>(original.size()));
        test::press(window, QKeySequence::Undo);
        QCOMPARE(outputNames(window).back(), QStringLiteral("v_R"));
        for (int i = 0; i < 3; ++i)
            test::press(window, QKeySequence::Undo);
        QCOMPARE(outputNames(window), original);
        QVERIFY(!window.isModified());
    }
};

QTEST_MAIN(TestOutputTable)
#include "test_output_table.moc"
