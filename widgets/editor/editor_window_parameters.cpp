// The Parameters dock (built once by the constructor): the project's global parameters with a
// filter field above them, Add, Remove, and CSV import and export. The view shows the table
// through ParameterFilterModel, so every action maps the clicked row back to the table.
#include "widgets/editor/editor_window.h"

#include "core/experiment/compiled_model.h"
#include "core/io/parameter_csv.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/messages_pane.h"
#include "widgets/editor/parameter_filter_model.h"
#include "widgets/editor/parameter_table_model.h"

#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QSaveFile>
#include <QStatusBar>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace paynter::widgets {

namespace {

    // Long names ("bridge_II.c_guided_xy"), formulas and values must not push the description
    // out of sight when the columns are sized to their contents: such a cell is elided, and
    // its tool tip and editor show it whole.
    class CappedWidthDelegate : public QStyledItemDelegate {
    public:
        CappedWidthDelegate(int widest, QObject* parent)
            : QStyledItemDelegate(parent)
            , m_widest(widest)
        {
        }
        QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
        {
            QSize size = QStyledItemDelegate::sizeHint(option, index);
            size.setWidth(std::min(size.width(), m_widest));
            return size;
        }

    private:
        int m_widest;
    };

    // The table's row of a global ("k_out") or an instance's parameter ("pzt_I.K_p"); -1 if none.
    int rowNamed(const ParameterTableModel& model, const QString& name)
    {
        for (int row = 0; row < model.rowCount(); ++row)
            if (model.index(row, ParameterTableModel::Name).data().toString() == name)
                return row;
        return -1;
    }

} // namespace

QDockWidget* EditorWindow::buildParametersDock()
{
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    const auto button = [panel, buttons](const QString& text, const QString& name, const QString& tip) {
        auto* b = new QToolButton(panel);
        b->setText(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        buttons->addWidget(b);
        return b;
    };
    connect(button(tr("Add"), QStringLiteral("addParameter"), tr("A new parameter at the end of the table")),
        &QToolButton::clicked, this, &EditorWindow::addParameter);
    connect(button(tr("Remove"), QStringLiteral("removeParameter"), tr("Remove the selected parameter")),
        &QToolButton::clicked, this, &EditorWindow::removeSelectedParameter);
    buttons->addStretch(1);
    connect(button(tr("Import..."), QStringLiteral("importParameters"),
                tr("Read parameters from a CSV file: a name already in the table is replaced, new "
                   "names are added")),
        &QToolButton::clicked, this, &EditorWindow::chooseParameterImport);
    connect(button(tr("Export..."), QStringLiteral("exportParameters"),
                tr("Write the parameter table to a CSV file")),
        &QToolButton::clicked, this, &EditorWindow::chooseParameterExport);
    layout->addLayout(buttons);
    m_parameterFilterField = new QLineEdit(panel);
    m_parameterFilterField->setObjectName(QStringLiteral("parameterFilter"));
    m_parameterFilterField->setPlaceholderText(tr("Filter by name or description"));
    m_parameterFilterField->setClearButtonEnabled(true);
    layout->addWidget(m_parameterFilterField);
    m_parameterFilter = new ParameterFilterModel(this);
    connect(m_parameterFilterField, &QLineEdit::textChanged, m_parameterFilter,
        &ParameterFilterModel::setFilterText);
    connect(
        m_parameterFilter, &ParameterFilterModel::filterCleared, m_parameterFilterField, &QLineEdit::clear);
    m_table = new QTableView(panel);
    m_table->setObjectName(QStringLiteral("parameterTable"));
    m_table->setModel(m_parameterFilter);
    // The description stays readable: the last column takes the width the others leave.
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setWordWrap(false);
    for (const auto& [column, widest] :
        { std::pair { ParameterTableModel::Name, 120 }, std::pair { ParameterTableModel::Expression, 110 },
            std::pair { ParameterTableModel::Value, 90 } })
        m_table->setItemDelegateForColumn(column, new CappedWidthDelegate(widest, m_table));
    m_table->verticalHeader()->hide();
    layout->addWidget(m_table, 1);
    // A right click on an instance's overridden parameter offers the default back (the
    // sliders add their own entry to the same menu).
    auto* removeOverride = new QAction(tr("Remove override"), m_table);
    removeOverride->setObjectName(QStringLiteral("removeOverride"));
    m_table->addAction(removeOverride);
    m_table->setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(removeOverride, &QAction::triggered, this, &EditorWindow::removeOverrideOfCurrentRow);
    auto* dock = addDock(tr("Parameters"), QStringLiteral("parameters"), panel, Qt::RightDockWidgetArea);
    return dock;
}

void EditorWindow::showParameterModel()
{
    m_parameters->setDefinitions(m_scene->definitions()); // the instances' rows
    m_parameterFilter->setSourceModel(shownParameters()); // the columns are sized by showDocument
}

EditorWindow::DefinitionLevel* EditorWindow::editedLevel() const
{
    return !m_levels.empty() && !m_levels.back()->definition.isEmpty() ? m_levels.back().get() : nullptr;
}

ParameterTableModel* EditorWindow::shownParameters() const
{
    const DefinitionLevel* level = editedLevel();
    return level ? level->parameters.get() : m_parameters.get();
}

void EditorWindow::followLevelInParameters()
{
    // An open local definition shows its own parameters (the defaults of every instance), edited
    // on its canvas's stack like its graph; the project's table otherwise.
    if (!m_parameterFilter)
        return;
    DefinitionLevel* level = editedLevel();
    if (level && !level->parameters) {
        level->parameters = std::make_unique<ParameterTableModel>(*level->document, *level->gestures);
        level->parameters->setDefinitions(level->scene->definitions());
        level->parameters->setNamesFixed(true);
    }
    m_parameterFilter->setSourceModel(shownParameters());
    for (QWidget* w = m_table; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            dock->setWindowTitle(level
                    ? tr("Parameters of %1 (defaults of every instance)").arg(level->definition)
                    : tr("Parameters"));
            break;
        }
    m_table->resizeColumnsToContents();
}

Document* EditorWindow::parameterDocument() const
{
    const DefinitionLevel* level = editedLevel();
    return level ? level->document.get() : m_document.get();
}

QUndoStack& EditorWindow::parameterStack()
{
    DefinitionLevel* level = editedLevel();
    return level ? *level->gestures : m_undoStack;
}

void EditorWindow::showBuildInParameters(const CompiledModel* model)
{
    if (!m_parameters)
        return;
    if (!model) {
        m_parameters->setModelProblems({});
        return;
    }
    std::map<QString, double> values; // of the flattened table, where the instances' rows find theirs
    const params::ParameterTable& table = model->system.parameters;
    for (int i = 0; i < table.size(); ++i)
        values.emplace(table.parameter(i).name, table.value(i));
    m_parameters->setModelProblems(model->dimensions.problems, std::move(values));
}

void EditorWindow::removeOverrideOfCurrentRow()
{
    ParameterTableModel* shown = shownParameters();
    const int row = shown ? currentParameterRow() : -1;
    if (!shown || !shown->removeOverride(row))
        statusBar()->showMessage(
            tr("Right-click an instance's overridden parameter (in bold) to remove its override"), 4000);
}

int EditorWindow::currentParameterRow() const
{
    const QModelIndex shown = m_table->currentIndex();
    return shown.isValid() ? m_parameterFilter->mapToSource(shown).row() : -1;
}

bool EditorWindow::showParameter(const QString& name)
{
    const int source = shownParameters() ? rowNamed(*shownParameters(), name) : -1;
    if (source < 0)
        return false;
    const QModelIndex row = m_parameterFilter->showSourceRow(source, ParameterTableModel::Name);
    raiseDockOf(m_table);
    m_table->setCurrentIndex(row);
    m_table->scrollTo(row);
    return row.isValid();
}

void EditorWindow::addParameter()
{
    Document* document = parameterDocument();
    if (!document)
        return;
    std::vector<params::Parameter> parameters = document->project().parameters;
    QString name;
    for (int n = 1; name.isEmpty(); ++n) // "p1", "p2", ...: the first name nothing has
        if (const QString candidate = QStringLiteral("p%1").arg(n);
            std::none_of(parameters.begin(), parameters.end(),
                [&](const params::Parameter& p) { return p.name == candidate; })
            && !document->project().graph.elementByName(candidate))
            name = candidate;
    params::Parameter added;
    added.name = name;
    added.expression = QStringLiteral("0");
    parameters.push_back(std::move(added));
    parameterStack().push(new SetParameterListCommand(
        *document, std::move(parameters), tr("add parameter %1").arg(name))); // the stack owns it
    // Its name ready to be typed over (shown even if the filter would hide "p1"); the last
    // global, above the instances' rows.
    const QModelIndex row
        = m_parameterFilter->showSourceRow(shownParameters()->globalCount() - 1, ParameterTableModel::Name);
    raiseDockOf(m_table);
    m_table->setFocus();
    m_table->setCurrentIndex(row);
    m_table->edit(row);
}

void EditorWindow::removeSelectedParameter()
{
    Document* document = parameterDocument();
    const int row = document ? currentParameterRow() : -1;
    std::vector<params::Parameter> parameters
        = document ? document->project().parameters : std::vector<params::Parameter> {};
    if (row >= static_cast<int>(parameters.size())) { // an instance's: its definition has it
        statusBar()->showMessage(
            tr("An instance's parameter belongs to its definition; right-click > Remove override "
               "gives it the default back"),
            6000);
        return;
    }
    if (row < 0) {
        statusBar()->showMessage(tr("Click the parameter to remove first"), 4000);
        return;
    }
    const QString name = parameters[static_cast<std::size_t>(row)].name;
    parameters.erase(parameters.begin() + row);
    parameterStack().push(new SetParameterListCommand(
        *document, std::move(parameters), tr("remove parameter %1").arg(name))); // the stack owns it
    // What still names it is said at once, with where (of the whole project: a definition's
    // parameter is named inside it); undo brings it back.
    const QString directory
        = m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    if (auto model = CompiledModel::build(m_document->project(), {}, {}, directory); !model)
        report(model.errors(),
            tr("Removed parameter %1, which the model still needs (Undo brings it back):").arg(name));
}

QString EditorWindow::parameterCsvStart() const
{
    // Next to the project, named after it: "piezo-platform-parameters.csv".
    if (!m_document || m_document->filePath().isEmpty())
        return {};
    const QFileInfo project(m_document->filePath());
    return project.absoluteDir().filePath(project.completeBaseName() + QStringLiteral("-parameters.csv"));
}

void EditorWindow::chooseParameterImport()
{
    if (!m_document)
        return;
    const QString path = m_chooseOpen(tr("Import parameters"), tr("CSV files (*.csv)"), parameterCsvStart());
    if (!path.isEmpty())
        importParameters(path);
}

void EditorWindow::chooseParameterExport()
{
    if (!m_document)
        return;
    const QString path = m_chooseSave(tr("Export parameters"), tr("CSV files (*.csv)"), parameterCsvStart());
    if (!path.isEmpty())
        exportParameters(path);
}

bool EditorWindow::exportParameters(const QString& path)
{
    if (!m_document)
        return false;
    QSaveFile file(path); // all or nothing: a failed write leaves the old file
    if (!file.open(QIODevice::WriteOnly)
        || file.write(io::parametersToCsv(m_document->project().parameters)) < 0 || !file.commit()) {
        m_messages->appendPlainText(tr("Cannot write %1: %2").arg(path, file.errorString()));
        return false;
    }
    statusBar()->showMessage(tr("%1 parameters written to %2")
                                 .arg(m_document->project().parameters.size())
                                 .arg(QFileInfo(path).fileName()),
        4000);
    return true;
}

bool EditorWindow::importParameters(const QString& path)
{
    if (!m_document)
        return false;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        m_messages->appendPlainText(tr("Cannot read %1: %2").arg(path, file.errorString()));
        return false;
    }
    const QString fileName = QFileInfo(path).fileName();
    // Every error, each with its row and column; nothing changes unless the whole file reads.
    auto imported = io::parametersFromCsv(file.readAll(), fileName);
    if (!imported) {
        report(imported.errors(), tr("Cannot import parameters from %1; nothing was changed:").arg(path));
        raiseDockOf(m_messages);
        return false;
    }
    const auto& before = m_document->project().parameters;
    const auto added = std::count_if(imported->begin(), imported->end(), [&](const params::Parameter& p) {
        return std::none_of(
            before.begin(), before.end(), [&](const params::Parameter& old) { return old.name == p.name; });
    });
    std::vector<params::Parameter> merged = io::mergeParameters(before, imported.value());
    if (merged == before) {
        statusBar()->showMessage(tr("%1 holds the table as it is; nothing to change").arg(fileName), 4000);
        return true;
    }
    m_undoStack.push(new SetParameterListCommand(
        *m_document, std::move(merged), tr("import parameters from %1").arg(fileName))); // the stack owns it
    m_messages->appendPlainText(
        tr("Imported %1 parameters from %2 (%3 new, %4 replaced); Undo takes them back")
            .arg(imported->size())
            .arg(fileName)
            .arg(added)
            .arg(static_cast<long>(imported->size()) - added));
    return true;
}

} // namespace paynter::widgets
