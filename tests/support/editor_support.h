#pragma once
// Helpers for tests that drive the editor window with real key events.
#include "support/testsupport.h"
#include "widgets/editor/editor_window.h"
#include "widgets/editor/element_parameter_model.h"
#include "widgets/editor/experiments_panel.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/parameter_table_model.h"

#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>

namespace paynter::test {

// Chooses an experiment in the tool bar's list, as a user picks it.
inline void selectExperiment(widgets::EditorWindow& window, const QString& experiment)
{
    auto* combo = window.findChild<QComboBox*>(QStringLiteral("experimentChoice"));
    QVERIFY(combo);
    const int index = combo->findText(experiment);
    QVERIFY(index >= 0);
    combo->setCurrentIndex(index);
}

// Opens the experiments panel's New menu with a click and picks `kind` with the keyboard,
// as a user does.
inline void chooseNewKind(widgets::ExperimentsPanel* panel, const QString& kind)
{
    auto* button = panel->findChild<QToolButton*>(QStringLiteral("newExperiment"));
    QVERIFY(button);
    const int steps = static_cast<int>(widgets::ExperimentsPanel::kinds().indexOf(kind));
    QVERIFY(steps >= 0);
    bool picked = false;
    QTimer::singleShot(50, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        for (int i = 0; i <= steps; ++i)
            QTest::keyClick(menu, Qt::Key_Down);
        QTest::keyClick(menu, Qt::Key_Return);
        picked = true;
    });
    QTest::mouseClick(button, Qt::LeftButton); // the menu runs its own loop until the pick
    QTRY_VERIFY(picked);
}

// The widget as a PNG in $PAYNTER_SCREENSHOT_DIR, when it is set (to look at a change).
inline void screenshot(QWidget& widget, const QString& name)
{
    const QString dir = qEnvironmentVariable("PAYNTER_SCREENSHOT_DIR");
    if (dir.isEmpty())
        return;
    QCoreApplication::processEvents(); // pending layouts first, as the screen would show them
    widget.grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

// A writable copy of a shipped project in `dir`.
inline QString copyOf(const QString& relative, const QTemporaryDir& dir)
{
    const QString target = dir.filePath(QFileInfo(relative).fileName());
    QFile::copy(sourcePath(relative), target);
    QFile::setPermissions(target, QFile::ReadOwner | QFile::WriteOwner);
    return target;
}

// The Parameters dock's table; it shows the parameter model through the dock's filter.
inline QTableView* parameterTable(widgets::EditorWindow& window)
{
    return window.findChild<QTableView*>(QStringLiteral("parameterTable"));
}

// The Parameters dock's filter field.
inline QLineEdit* parameterFilterField(widgets::EditorWindow& window)
{
    return window.findChild<QLineEdit*>(QStringLiteral("parameterFilter"));
}

inline int parameterRow(const widgets::ParameterTableModel& model, const QString& name)
{
    for (int row = 0; row < model.rowCount(); ++row)
        if (model.index(row, widgets::ParameterTableModel::Name).data().toString() == name)
            return row;
    return -1;
}

inline QString expressionOf(const widgets::EditorWindow& window, const QString& name)
{
    for (const auto& p : window.document()->project().parameters)
        if (p.name == name)
            return p.expression;
    return {};
}

// Types `text` over a table's cell: F2 opens the editor, Enter commits.
inline bool typeIntoCell(QTableView& table, const QModelIndex& cell, const QString& text)
{
    table.setFocus();
    table.setCurrentIndex(cell);
    QTest::keyClick(&table, Qt::Key_F2);
    auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    if (!editor)
        return false;
    editor->selectAll();
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    QCoreApplication::processEvents(); // the delegate commits and closes the editor queued
    return true;
}

// A parameter's cell as the table shows it (an index of the view's model, the filter), or
// an invalid index when the row is not shown.
inline QModelIndex shownParameterCell(
    widgets::EditorWindow& window, const QString& parameter, widgets::ParameterTableModel::Column column)
{
    QTableView* table = parameterTable(window);
    QAbstractItemModel* shown = table ? table->model() : nullptr;
    for (int row = 0; shown && row < shown->rowCount(); ++row)
        if (shown->index(row, widgets::ParameterTableModel::Name).data().toString() == parameter)
            return shown->index(row, column);
    return {};
}

// Clicks a cell of the parameter's row, as a user picks it.
inline bool clickParameterCell(widgets::EditorWindow& window, const QString& parameter,
    widgets::ParameterTableModel::Column column = widgets::ParameterTableModel::Name)
{
    QTableView* table = parameterTable(window);
    const QModelIndex cell = shownParameterCell(window, parameter, column);
    if (!cell.isValid())
        return false;
    table->scrollTo(cell);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(cell).center());
    return table->currentIndex() == cell;
}

// Types `text` into a cell of a parameter's row.
inline bool typeIntoParameterCell(widgets::EditorWindow& window, const QString& parameter,
    widgets::ParameterTableModel::Column column, const QString& text)
{
    QTableView* table = parameterTable(window);
    const QModelIndex cell = shownParameterCell(window, parameter, column);
    return cell.isValid() && typeIntoCell(*table, cell, text);
}

// Clicks the expression cell of `row` of the Element panel's table, opens its editor (F2),
// replaces its text and presses Enter; the delegate commits after the editor has seen the
// key (a queued call).
inline bool typeIntoElementParameterCell(QTableView& table, int row, const QString& text)
{
    const QRect cell
        = table.visualRect(table.model()->index(row, widgets::ElementParameterModel::Expression));
    QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, cell.center());
    QTest::keyClick(table.viewport(), Qt::Key_F2);
    QLineEdit* editor = nullptr; // the open one (a closed editor is deleted later)
    for (auto* candidate : table.viewport()->findChildren<QLineEdit*>())
        if (candidate->isVisible())
            editor = candidate;
    if (!editor)
        return false;
    editor->selectAll();
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    QCoreApplication::processEvents();
    return true;
}

// What the window's menu shortcuts get: a key pressed in the window's focused widget.
inline void press(widgets::EditorWindow& window, QKeySequence::StandardKey key)
{
    const QKeyCombination combination = QKeySequence(key)[0];
    QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : &window;
    QTest::keyClick(target, combination.key(), combination.keyboardModifiers());
}

// The name of the one element selected on the canvas, or "N selected".
inline QString selectedElementName(widgets::EditorWindow& window)
{
    const auto& selected = window.scene()->selectedElements();
    if (selected.size() != 1)
        return QStringLiteral("%1 selected").arg(selected.size());
    return window.document()->project().graph.element(selected.front())->name;
}

inline bool showAndActivate(widgets::EditorWindow& window)
{
    window.show();
    window.activateWindow();
    return QTest::qWaitForWindowActive(&window);
}

} // namespace paynter::test
