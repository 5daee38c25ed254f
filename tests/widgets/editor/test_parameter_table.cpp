// The Parameters dock beyond add and remove, through its widgets: the filter field shows the
// rows whose name or description contains the text (any case), and Remove, Add, rename and
// Add slider act on the parameter clicked in the filtered rows; Export writes the table as
// CSV and Import merges a CSV file as one undo step, a file with an error changing nothing and
// saying its row and column; the buttons ask with a file dialog; a dimension error of the
// model marks the row of the parameter it names, as an evaluation error does.
#include "core/io/parameter_csv.h"
#include "support/editor_support.h"
#include "widgets/editor/slider_panel.h"

#include <QFileDialog>
#include <QFont>
#include <QMenu>
#include <QStatusBar>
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

QStringList shownNames(EditorWindow& window)
{
    QStringList names;
    const QAbstractItemModel* shown = test::parameterTable(window)->model();
    for (int row = 0; row < shown->rowCount(); ++row)
        names << shown->index(row, ParameterTableModel::Name).data().toString();
    return names;
}

QToolButton* button(EditorWindow& window, const QString& name)
{
    return window.findChild<QToolButton*>(name);
}

bool typeFilter(EditorWindow& window, const QString& text)
{
    QLineEdit* field = test::parameterFilterField(window);
    if (!field)
        return false;
    field->setFocus();
    field->selectAll();
    QTest::keyClick(field, Qt::Key_Backspace);
    QTest::keyClicks(field, text);
    return field->text() == text;
}

bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

QByteArray readFile(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

const params::Parameter* parameterNamed(const EditorWindow& window, const QString& name)
{
    for (const params::Parameter& p : window.document()->project().parameters)
        if (p.name == name)
            return &p;
    return nullptr;
}

} // namespace

class TestParameterTable : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void filterShowsNameOrDescriptionMatchesInAnyCase()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const auto& parameters = window.document()->project().parameters;
        QCOMPARE(shownNames(window).mid(0, static_cast<int>(parameters.size())), parameterNames(window));

        QVERIFY(typeFilter(window, QStringLiteral("k_")));
        QStringList expected; // of every row, the globals' and the instances'
        const ParameterTableModel& model = *window.parameterModel();
        for (int row = 0; row < model.rowCount(); ++row) {
            const QString name = model.index(row, ParameterTableModel::Name).data().toString();
            if (name.contains(QStringLiteral("k_"), Qt::CaseInsensitive)
                || model.index(row, ParameterTableModel::Description)
                       .data()
                       .toString()
                       .contains(QStringLiteral("k_"), Qt::CaseInsensitive))
                expected << name;
        }
        QCOMPARE(shownNames(window), expected);
        QVERIFY(expected.contains(QStringLiteral("pzt_I.k_amp")));
        QVERIFY(expected.contains(QStringLiteral("k_out")));
        QVERIFY(!expected.contains(QStringLiteral("m_w")));
        QVERIFY(expected.size() < model.rowCount());

        // Any case, and the description counts: "YOUNG" finds E by "Young's modulus", and the
        // bridges' own E.
        QVERIFY(typeFilter(window, QStringLiteral("YOUNG")));
        QCOMPARE(shownNames(window),
            (QStringList {
                QStringLiteral("E"), QStringLiteral("bridge_I.E"), QStringLiteral("bridge_II.E") }));
        QVERIFY(typeFilter(window, QString()));
        QCOMPARE(shownNames(window).size(), model.rowCount());
        QCOMPARE(window.undoStack().count(), 0); // filtering edits nothing
    }

    void theDescriptionStaysReadable()
    {
        // The flagship's long formulas (k_out) and instance names (bridge_II.c_guided_xy) are
        // elided, not given the width the description needs; their tool tips say them whole.
        QTemporaryDir dir;
        EditorWindow window;
        window.resize(1400, 900);
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        QTableView* table = test::parameterTable(window);
        const int description = table->columnWidth(ParameterTableModel::Description);
        QVERIFY2(description >= 80, qPrintable(QString::number(description)));
        QVERIFY(table->columnWidth(ParameterTableModel::Expression)
            < table->fontMetrics().horizontalAdvance(test::expressionOf(window, QStringLiteral("k_out"))));
        const QModelIndex name = test::shownParameterCell(
            window, QStringLiteral("bridge_II.c_guided_xy"), ParameterTableModel::Name);
        QVERIFY(table->columnWidth(ParameterTableModel::Name)
            < table->fontMetrics().horizontalAdvance(name.data().toString()));
        QVERIFY(name.data(Qt::ToolTipRole).toString().startsWith(QStringLiteral("bridge_II.c_guided_xy")));
        QCOMPARE(test::shownParameterCell(window, QStringLiteral("k_out"), ParameterTableModel::Expression)
                     .data(Qt::ToolTipRole)
                     .toString(),
            test::expressionOf(window, QStringLiteral("k_out")));
    }

    void removeRenameAndAddActOnTheFilteredRow()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const QStringList original = parameterNames(window);
        QVERIFY(typeFilter(window, QStringLiteral("stiffness")));
        QVERIFY(!shownNames(window).contains(QStringLiteral("m_w")));

        // Remove: the clicked row of the filtered view, not the row at that place in the table.
        const QString second = shownNames(window).at(1);
        QVERIFY(original.indexOf(second) != 1);
        QVERIFY(test::clickParameterCell(window, second));
        QTest::mouseClick(button(window, QStringLiteral("removeParameter")), Qt::LeftButton);
        QStringList without = original;
        without.removeAll(second);
        QCOMPARE(parameterNames(window), without);
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("remove parameter %1").arg(second));
        QTest::keyClick(test::parameterTable(window), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(parameterNames(window), original);

        // Rename through the filtered view: the typed name goes to that parameter.
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("k_loadz"), ParameterTableModel::Name, QStringLiteral("k_vertical")));
        QCOMPARE(parameterNames(window).at(original.indexOf(QStringLiteral("k_loadz"))),
            QStringLiteral("k_vertical"));
        QVERIFY(test::typeIntoParameterCell(window, QStringLiteral("k_vertical"),
            ParameterTableModel::Expression, QStringLiteral("2*k_out")));
        QCOMPARE(test::expressionOf(window, QStringLiteral("k_vertical")), QStringLiteral("2*k_out"));

        // Add: "p1" does not match the filter, so the filter makes way and p1's name is open.
        QTest::mouseClick(button(window, QStringLiteral("addParameter")), Qt::LeftButton);
        QCOMPARE(parameterNames(window).back(), QStringLiteral("p1"));
        QVERIFY(test::parameterFilterField(window)->text().isEmpty());
        auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("preload"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(parameterNames(window).back(), QStringLiteral("preload"));
        for (int i = 0; i < 4; ++i)
            test::press(window, QKeySequence::Undo);
        QCOMPARE(parameterNames(window), original);
        QVERIFY(!window.isModified());
    }

    void sliderOfAFilteredRowIsThatParameters()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        QVERIFY(typeFilter(window, QStringLiteral("overshoot")));
        QCOMPARE(shownNames(window), (QStringList { QStringLiteral("Mp"), QStringLiteral("xi") }));
        QVERIFY(test::clickParameterCell(window, QStringLiteral("Mp")));
        QTest::keyClick(test::parameterTable(window), Qt::Key_L, Qt::ControlModifier);
        QVERIFY(window.sliderPanel()->sliderFor(QStringLiteral("Mp")));
        QCOMPARE(window.sliderPanel()->sliderCount(), 1);
        // Its mark is on its row, seen through the filter.
        QVERIFY(!test::shownParameterCell(window, QStringLiteral("Mp"), ParameterTableModel::Name)
                     .data(Qt::DecorationRole)
                     .isNull());
    }

    void aMessageShowsAParameterTheFilterHides()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        QVERIFY(typeFilter(window, QStringLiteral("mass")));
        QVERIFY(!shownNames(window).contains(QStringLiteral("E")));
        QVERIFY(window.showParameter(QStringLiteral("E")));
        QVERIFY(test::parameterFilterField(window)->text().isEmpty());
        QCOMPARE(test::parameterTable(window)->currentIndex().data().toString(), QStringLiteral("E"));
    }

    void exportWritesTheTableAsCsv()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const QString path = dir.filePath(QStringLiteral("table.csv"));
        QString asked;
        window.setSaveFileChooser([&](const QString&, const QString& filter, const QString& start) {
            asked = filter + QLatin1Char('|') + start;
            return path;
        });
        QTest::mouseClick(button(window, QStringLiteral("exportParameters")), Qt::LeftButton);
        QVERIFY2(asked.contains(QStringLiteral("*.csv")), qPrintable(asked));
        QVERIFY2(asked.endsWith(QStringLiteral("piezo-platform-parameters.csv")), qPrintable(asked));
        const QByteArray written = readFile(path);
        QCOMPARE(written, io::parametersToCsv(window.document()->project().parameters));
        auto back = io::parametersFromCsv(written, path);
        QVERIFY2(back.ok(), qPrintable(back.errorText()));
        QCOMPARE(back.value(), window.document()->project().parameters);
        QCOMPARE(window.undoStack().count(), 0);

        // The path-taking variant, as the menu's dialog calls it; an unwritable place is said.
        QVERIFY(!window.exportParameters(dir.filePath(QStringLiteral("no/such/dir/table.csv"))));
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot write")), qPrintable(window.messages()));
    }

    void importMergesAsOneUndoStep()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const std::vector<params::Parameter> before = window.document()->project().parameters;
        const QString path = dir.filePath(QStringLiteral("bench.csv"));
        QVERIFY(writeFile(path,
            "name,expression,unit,description,tolerance\n"
            "R,2.2,kOhm,measured on the bench,5%\n"
            "L_wire,10,nH,wire inductance,\n"));
        window.setOpenFileChooser([&](const QString&, const QString&, const QString&) { return path; });
        QTest::mouseClick(button(window, QStringLiteral("importParameters")), Qt::LeftButton);

        // R replaced in place, L_wire appended, the rest untouched; one step.
        QCOMPARE(window.undoStack().count(), 1);
        QCOMPARE(window.undoStack().undoText(), QStringLiteral("import parameters from bench.csv"));
        const auto& after = window.document()->project().parameters;
        QCOMPARE(after.size(), before.size() + 1);
        QCOMPARE(parameterNames(window).indexOf(QStringLiteral("R")), 1);
        QCOMPARE(parameterNamed(window, QStringLiteral("R"))->expression, QStringLiteral("2.2"));
        QCOMPARE(parameterNamed(window, QStringLiteral("R"))->description,
            QStringLiteral("measured on the bench"));
        QVERIFY(qAbs(parameterNamed(window, QStringLiteral("R"))->tolerance - 0.05) < 1e-12);
        QCOMPARE(after.back().name, QStringLiteral("L_wire"));
        QCOMPARE(after.back().unit, QStringLiteral("nH"));
        QCOMPARE(parameterNamed(window, QStringLiteral("tau"))->expression, QStringLiteral("R*C"));
        QVERIFY2(window.messages().contains(
                     QStringLiteral("Imported 2 parameters from bench.csv (1 new, 1 replaced)")),
            qPrintable(window.messages()));
        // The table shows it: tau = R*C follows the new R.
        const int tau = test::parameterRow(*window.parameterModel(), QStringLiteral("tau"));
        QCOMPARE(window.parameterModel()->index(tau, ParameterTableModel::Value).data().toString(),
            QStringLiteral("2.2"));

        QTest::keyClick(test::parameterTable(window), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(window.document()->project().parameters, before);
        QVERIFY(!window.isModified());
    }

    void importWithAnErrorChangesNothingAndSaysWhere()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const std::vector<params::Parameter> before = window.document()->project().parameters;
        const QString path = dir.filePath(QStringLiteral("broken.csv"));
        QVERIFY(writeFile(path,
            "name,expression,unit\n"
            "R,2.2,kOhm\n"
            "C,3*(1,uF\n"
            "V0,5,furlongs\n"));
        window.setOpenFileChooser([&](const QString&, const QString&, const QString&) { return path; });
        QTest::mouseClick(button(window, QStringLiteral("importParameters")), Qt::LeftButton);
        QCOMPARE(window.document()->project().parameters, before); // not even the good row
        QCOMPARE(window.undoStack().count(), 0);
        const QString messages = window.messages();
        QVERIFY2(messages.contains(QStringLiteral("nothing was changed")), qPrintable(messages));
        QVERIFY2(messages.contains(QStringLiteral("broken.csv: row 3")), qPrintable(messages));
        QVERIFY2(messages.contains(QStringLiteral("expression '3*(1'")), qPrintable(messages));
        QVERIFY2(messages.contains(QStringLiteral("broken.csv: row 4")), qPrintable(messages));
        QVERIFY2(messages.contains(QStringLiteral("unit:")), qPrintable(messages));
        QVERIFY(!window.isModified());
        // A missing file too, in the path-taking variant.
        QVERIFY(!window.importParameters(dir.filePath(QStringLiteral("missing.csv"))));
        QVERIFY2(window.messages().contains(QStringLiteral("Cannot read")), qPrintable(window.messages()));
    }

    void theButtonsAskWithAFileDialog()
    {
        QTemporaryDir dir;
        EditorWindow window; // the window's own choosers: real file dialogs
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/examples/rc-circuit.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        for (const QString& name :
            { QStringLiteral("importParameters"), QStringLiteral("exportParameters") }) {
            QString seen;
            // The dialog runs its own loop; once it is up, note it and cancel it.
            QTimer poll;
            poll.setInterval(20);
            connect(&poll, &QTimer::timeout, &poll, [&] {
                if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                    seen = dialog->windowTitle() + QLatin1Char('|')
                        + dialog->nameFilters().join(QLatin1Char(';'));
                    dialog->reject();
                }
            });
            poll.start();
            QTest::mouseClick(button(window, name), Qt::LeftButton);
            poll.stop();
            QVERIFY2(seen.contains(QStringLiteral("parameters")), qPrintable(name + QLatin1Char(':') + seen));
            QVERIFY2(seen.contains(QStringLiteral("*.csv")), qPrintable(seen));
        }
        QCOMPARE(window.undoStack().count(), 0); // cancelled: nothing read, nothing written
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("rc-circuit-parameters.csv"))));
    }

    void aDimensionErrorMarksItsRow()
    {
        // The issue's case: Young's modulus typed in kg instead of GPa. The bridge stiffness
        // k_out = 6*E*I_h/... [N/m] then is not N/m, and its row says so.
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const auto value = [&] {
            return test::shownParameterCell(window, QStringLiteral("k_out"), ParameterTableModel::Value);
        };
        QVERIFY(value().isValid());
        QVERIFY(value().data(Qt::ToolTipRole).toString().isEmpty());
        QVERIFY(value().data(Qt::ForegroundRole).isNull());

        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("E"), ParameterTableModel::Unit, QStringLiteral("kg")));
        QTRY_VERIFY(!value().data(Qt::ToolTipRole).toString().isEmpty()); // after the next build
        const QString why = value().data(Qt::ToolTipRole).toString();
        QVERIFY2(why.contains(QStringLiteral("expected")), qPrintable(why));
        QVERIFY2(value().data().toString().contains(why), qPrintable(value().data().toString()));
        QCOMPARE(value().data(Qt::ForegroundRole).value<QBrush>().color(), QColor(Qt::red));
        // E itself is a number in kg, which is fine on its own.
        QVERIFY(test::shownParameterCell(window, QStringLiteral("E"), ParameterTableModel::Value)
                    .data(Qt::ToolTipRole)
                    .toString()
                    .isEmpty());
        test::screenshot(window, QStringLiteral("parameter-dimension-error"));

        QTest::keyClick(test::parameterTable(window), Qt::Key_Z, Qt::ControlModifier);
        QTRY_VERIFY(value().data(Qt::ToolTipRole).toString().isEmpty());
        QVERIFY(value().data(Qt::ForegroundRole).isNull());
    }

    void instancesParametersFollowTheGlobals()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const ParameterTableModel& model = *window.parameterModel();
        const QStringList names = shownNames(window);
        const int globals = static_cast<int>(window.document()->project().parameters.size());
        QCOMPARE(names.mid(0, globals), parameterNames(window));
        // One group per instance, by name: bridge_I, bridge_II, pzt_I, pzt_II.
        QVERIFY(names.indexOf(QStringLiteral("bridge_I.E")) >= globals);
        QVERIFY(
            names.indexOf(QStringLiteral("bridge_II.E")) > names.indexOf(QStringLiteral("bridge_I.k_out")));
        QVERIFY(names.indexOf(QStringLiteral("pzt_I.K_p")) > names.indexOf(QStringLiteral("bridge_II.E")));
        QVERIFY(names.indexOf(QStringLiteral("pzt_II.K_p")) > names.indexOf(QStringLiteral("pzt_I.R_slip")));

        // The definition's default, greyed, with its unit and the value of the build (SI).
        const auto cell = [&](const QString& name, ParameterTableModel::Column column) {
            return test::shownParameterCell(window, name, column);
        };
        QCOMPARE(cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Expression).data().toString(),
            QStringLiteral("60"));
        QCOMPARE(cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Unit).data().toString(),
            QStringLiteral("N/um"));
        QCOMPARE(cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Expression)
                     .data(Qt::ForegroundRole)
                     .value<QBrush>()
                     .color(),
            QColor(Qt::gray));
        QVERIFY(!cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Name)
                     .data(Qt::FontRole)
                     .value<QFont>()
                     .bold());
        QTRY_COMPARE(cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Value).data().toString(),
            QStringLiteral("60000000"));
        // The file's override of k_amp is marked, and says what it overrides.
        const QModelIndex kAmp = cell(QStringLiteral("pzt_I.k_amp"), ParameterTableModel::Name);
        QVERIFY(kAmp.data(Qt::FontRole).value<QFont>().bold());
        QVERIFY2(kAmp.data(Qt::ToolTipRole).toString().contains(QStringLiteral("overrides the default 15")),
            qPrintable(kAmp.data(Qt::ToolTipRole).toString()));
        QCOMPARE(cell(QStringLiteral("pzt_I.k_amp"), ParameterTableModel::Expression).data().toString(),
            QStringLiteral("k_amp"));
        // The name, unit and description are the definition's.
        QVERIFY(!(cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Name).flags() & Qt::ItemIsEditable));
        QVERIFY(
            cell(QStringLiteral("pzt_I.K_p"), ParameterTableModel::Expression).flags() & Qt::ItemIsEditable);
        QVERIFY(model.isInstanceRow(test::parameterRow(model, QStringLiteral("pzt_I.K_p"))));

        // Remove on an instance's row removes nothing and says why.
        QVERIFY(test::clickParameterCell(window, QStringLiteral("pzt_I.K_p")));
        QTest::mouseClick(button(window, QStringLiteral("removeParameter")), Qt::LeftButton);
        QCOMPARE(window.undoStack().count(), 0);
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("Remove override")),
            qPrintable(window.statusBar()->currentMessage()));
    }

    void editingAnInstanceRowOverridesAndTheMenuRemovesIt()
    {
        QTemporaryDir dir;
        EditorWindow window;
        QVERIFY(window.openProject(test::copyOf(QStringLiteral("projects/piezo-platform.bgproj"), dir)));
        QVERIFY(test::showAndActivate(window));
        const Element* pzt = window.document()->project().graph.elementByName(QStringLiteral("pzt_I"));
        QVERIFY(pzt);
        const ElementId id = pzt->id;
        const auto overrideOf = [&](const QString& parameter) {
            return window.document()->project().graph.element(id)->parameters.value(parameter);
        };
        const auto cell = [&](ParameterTableModel::Column column) {
            return test::shownParameterCell(window, QStringLiteral("pzt_I.K_p"), column);
        };
        QVERIFY(test::typeIntoParameterCell(
            window, QStringLiteral("pzt_I.K_p"), ParameterTableModel::Expression, QStringLiteral("45")));
        QCOMPARE(overrideOf(QStringLiteral("K_p")), QStringLiteral("45"));
        QVERIFY(window.document()
                    ->project()
                    .graph.elementByName(QStringLiteral("pzt_II"))
                    ->parameters.value(QStringLiteral("K_p"))
                    .isEmpty()); // that instance only
        QCOMPARE(window.undoStack().count(), 1);
        QVERIFY(cell(ParameterTableModel::Name).data(Qt::FontRole).value<QFont>().bold());
        QVERIFY2(cell(ParameterTableModel::Name)
                     .data(Qt::ToolTipRole)
                     .toString()
                     .contains(QStringLiteral("overrides the default 60 of pzt-actuator")),
            qPrintable(cell(ParameterTableModel::Name).data(Qt::ToolTipRole).toString()));
        QTRY_COMPARE(cell(ParameterTableModel::Value).data().toString(), QStringLiteral("45000000"));
        // The Element panel's edit and this one are the same override.
        QCOMPARE(test::expressionOf(window, QStringLiteral("K_p")), QString()); // no global K_p appeared

        // Right click > Remove override: back to the default, one step.
        QVERIFY(test::clickParameterCell(window, QStringLiteral("pzt_I.K_p")));
        QTableView* table = test::parameterTable(window);
        bool picked = false;
        QTimer::singleShot(50, [&] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu)
                return;
            for (QAction* action : menu->actions())
                if (action->text() == QLatin1String("Remove override")) {
                    QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(action).center());
                    picked = true;
                }
            if (!picked)
                menu->close();
        });
        const QPoint at = table->visualRect(table->currentIndex()).center();
        QContextMenuEvent event(QContextMenuEvent::Mouse, at, table->viewport()->mapToGlobal(at));
        QApplication::sendEvent(table->viewport(), &event); // the menu runs its own loop until the pick
        QTRY_VERIFY(picked);
        QTRY_VERIFY(overrideOf(QStringLiteral("K_p")).isEmpty());
        QCOMPARE(window.undoStack().count(), 2);
        QVERIFY(!cell(ParameterTableModel::Name).data(Qt::FontRole).value<QFont>().bold());
        QTRY_COMPARE(cell(ParameterTableModel::Value).data().toString(), QStringLiteral("60000000"));

        QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(overrideOf(QStringLiteral("K_p")), QStringLiteral("45"));
        QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(overrideOf(QStringLiteral("K_p")).isEmpty());
        QVERIFY(!window.isModified());
        // Clearing the cell removes an override too (the file's k_amp = k_amp).
        table->setFocus();
        table->setCurrentIndex(
            test::shownParameterCell(window, QStringLiteral("pzt_I.k_amp"), ParameterTableModel::Expression));
        QTest::keyClick(table, Qt::Key_F2);
        auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        QVERIFY(editor);
        QCOMPARE(editor->text(), QStringLiteral("k_amp"));
        editor->selectAll();
        QTest::keyClick(editor, Qt::Key_Backspace);
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        QVERIFY(overrideOf(QStringLiteral("k_amp")).isEmpty());
        QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(overrideOf(QStringLiteral("k_amp")), QStringLiteral("k_amp"));
    }
};

QTEST_MAIN(TestParameterTable)
#include "test_parameter_table.moc"
