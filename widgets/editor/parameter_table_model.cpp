#include "widgets/editor/parameter_table_model.h"

#include "core/model/rename.h"
#include "core/parameters/parameter_table.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/slider_mark.h"

#include <QBrush>
#include <QFont>

#include <algorithm>

namespace paynter::widgets {

ParameterTableModel::ParameterTableModel(Document& document, QUndoStack& undoStack, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    reevaluate();
    m_rowsShown = rowCount();
    connect(&m_document, &Document::parametersChanged, this, &ParameterTableModel::refresh);
    // Instances added, removed or renamed, and overrides set: the instance rows.
    connect(&m_document, &Document::modelChanged, this, &ParameterTableModel::refresh);
    // A slider added or removed marks or unmarks its row.
    connect(&m_document, &Document::uiChanged, this, [this] {
        if (m_rowsShown > 0)
            Q_EMIT dataChanged(
                index(0, Name), index(m_rowsShown - 1, Name), { Qt::DecorationRole, Qt::ToolTipRole });
    });
}

void ParameterTableModel::setDefinitions(DefinitionLookup definitions)
{
    beginResetModel();
    m_definitions = std::move(definitions);
    m_instanceRows = instanceRows();
    m_rowsShown = rowCount();
    endResetModel();
}

void ParameterTableModel::refresh()
{
    std::vector<InstanceRow> rows = instanceRows();
    const auto sameRows = [&] {
        if (rows.size() != m_instanceRows.size())
            return false;
        for (std::size_t i = 0; i < rows.size(); ++i)
            if (rows[i].name != m_instanceRows[i].name)
                return false;
        return true;
    };
    // A reset while the view commits an edit would destroy the open editor under it, so an
    // edit that keeps the rows only refreshes their data.
    if (globalCount() + static_cast<int>(rows.size()) == m_rowsShown && sameRows()) {
        m_instanceRows = std::move(rows);
        reevaluate();
        if (m_rowsShown > 0)
            Q_EMIT dataChanged(index(0, 0), index(m_rowsShown - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_instanceRows = std::move(rows);
    reevaluate();
    m_rowsShown = rowCount();
    endResetModel();
}

std::vector<ParameterTableModel::InstanceRow> ParameterTableModel::instanceRows() const
{
    std::vector<InstanceRow> rows;
    if (!m_definitions)
        return rows;
    std::vector<const Element*> instances;
    for (const auto& [id, element] : m_document.project().graph.elements)
        if (isSubmodelInstance(element.kind))
            instances.push_back(&element);
    std::sort(instances.begin(), instances.end(),
        [](const Element* a, const Element* b) { return a->name < b->name; });
    for (const Element* instance : instances)
        if (const SubmodelDefinition* definition = m_definitions(*instance))
            for (const params::Parameter& p : definition->parameters)
                rows.push_back({ instance->id, instance->name + QLatin1Char('.') + p.name, p.name,
                    definition->name, p });
    return rows;
}

int ParameterTableModel::globalCount() const
{
    return static_cast<int>(m_document.project().parameters.size());
}

bool ParameterTableModel::isInstanceRow(int row) const
{
    return row >= globalCount() && row < rowCount();
}

QString ParameterTableModel::overrideOf(const InstanceRow& row) const
{
    const Element* instance = m_document.project().graph.element(row.instance);
    return instance ? instance->parameters.value(row.parameter) : QString();
}

bool ParameterTableModel::isOverride(int row) const
{
    return isInstanceRow(row)
        && !overrideOf(m_instanceRows[static_cast<std::size_t>(row - globalCount())]).isEmpty();
}

bool ParameterTableModel::removeOverride(int row)
{
    if (!isOverride(row))
        return false;
    const InstanceRow& r = m_instanceRows[static_cast<std::size_t>(row - globalCount())];
    m_undoStack.push(
        new SetElementParameterCommand(m_document, r.instance, r.parameter, QString())); // the stack owns it
    return true;
}

QString ParameterTableModel::rowName(int row) const
{
    if (row < 0 || row >= rowCount())
        return {};
    return row < globalCount() ? m_document.project().parameters[static_cast<std::size_t>(row)].name
                               : m_instanceRows[static_cast<std::size_t>(row - globalCount())].name;
}

int ParameterTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : globalCount() + static_cast<int>(m_instanceRows.size());
}

int ParameterTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ParameterTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Name:
        return tr("Name");
    case Expression:
        return tr("Expression");
    case Unit:
        return tr("Unit");
    case Value:
        return tr("Value (SI)");
    case Description:
        return tr("Description");
    default:
        return {};
    }
}

QVariant ParameterTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    if (isInstanceRow(index.row()))
        return instanceData(
            m_instanceRows[static_cast<std::size_t>(index.row() - globalCount())], index.column(), role);
    const params::Parameter& p = m_document.project().parameters[static_cast<std::size_t>(index.row())];
    const QString problem = problemOf(index.row());
    const bool slider = index.column() == Name && hasSliderFor(m_document.project(), p.name);
    if (role == Qt::DecorationRole && slider)
        return sliderMarkIcon();
    if (role == Qt::ToolTipRole && !problem.isEmpty())
        return slider ? problem + QLatin1Char('\n') + sliderMarkToolTip() : problem;
    if (role == Qt::ToolTipRole && slider)
        return sliderMarkToolTip();
    if (role == Qt::ToolTipRole && (index.column() == Name || index.column() == Expression))
        return index.column() == Name ? p.name : p.expression; // whole, where the column is narrow
    if (role == Qt::ForegroundRole && index.column() == Value && !problem.isEmpty())
        return QBrush(Qt::red);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
    case Name:
        return p.name;
    case Expression:
        return p.expression;
    case Unit:
        return p.unit;
    case Description:
        return p.description;
    case Value: {
        if (role == Qt::EditRole)
            return {};
        const auto value = m_values.find(p.name);
        if (value == m_values.end()) // not evaluated: the reason instead
            return problem.isEmpty() ? QVariant() : QVariant(problem);
        const QString number = QString::number(value->second, 'g', 10);
        return problem.isEmpty() ? number : number + QStringLiteral(" \u2014 ") + problem;
    }
    default:
        return {};
    }
}

QVariant ParameterTableModel::instanceData(const InstanceRow& row, int column, int role) const
{
    const QString own = overrideOf(row);
    const bool slider = column == Name && hasSliderFor(m_document.project(), row.name);
    const QString problem = m_modelProblems.contains(row.name) ? m_modelProblems.at(row.name) : QString();
    const QString instance = row.name.section(QLatin1Char('.'), 0, 0);
    switch (role) {
    case Qt::DecorationRole:
        return slider ? QVariant(sliderMarkIcon()) : QVariant();
    case Qt::FontRole: {
        if (own.isEmpty())
            return {};
        QFont bold; // an override stands out
        bold.setBold(true);
        return bold;
    }
    case Qt::ForegroundRole:
        if (column == Value && !problem.isEmpty())
            return QBrush(Qt::red);
        return column == Expression && own.isEmpty() ? QVariant(QBrush(Qt::gray)) : QVariant();
    case Qt::ToolTipRole: {
        QStringList tip;
        if (column == Name || column == Expression) // whole, where the column is narrow
            tip << (column == Name ? row.name : (own.isEmpty() ? row.defaults.expression : own));
        if (!problem.isEmpty())
            tip << problem;
        tip << (own.isEmpty() ? tr("the default of %1; type an expression to override it for '%2'")
                                    .arg(row.definition, instance)
                              : tr("overrides the default %1 of %2 for '%3'; clear the cell or right-click > "
                                   "Remove override to go back to it")
                                    .arg(row.defaults.expression, row.definition, instance));
        if (slider)
            tip << sliderMarkToolTip();
        return tip.join(QLatin1Char('\n'));
    }
    case Qt::DisplayRole:
    case Qt::EditRole:
        break;
    default:
        return {};
    }
    switch (column) {
    case Name:
        return row.name;
    case Expression:
        return own.isEmpty() ? (role == Qt::EditRole ? QString() : row.defaults.expression) : own;
    case Unit:
        return row.defaults.unit;
    case Description:
        return row.defaults.description;
    case Value: {
        const auto value = m_modelValues.find(row.name);
        if (role == Qt::EditRole || value == m_modelValues.end())
            return {};
        const QString number = QString::number(value->second, 'g', 10);
        return problem.isEmpty() ? number : number + QStringLiteral(" \u2014 ") + problem;
    }
    default:
        return {};
    }
}

Qt::ItemFlags ParameterTableModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (isInstanceRow(index.row())) // only the override: the rest is the definition's
        return index.column() == Expression ? f | Qt::ItemIsEditable : f;
    if ((index.column() == Name && !m_namesFixed) || index.column() == Expression || index.column() == Unit
        || index.column() == Description)
        f |= Qt::ItemIsEditable;
    return f;
}

bool ParameterTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || !(flags(index) & Qt::ItemIsEditable))
        return false;
    if (isInstanceRow(index.row())) { // the instance's override; "" goes back to the default
        const InstanceRow& row = m_instanceRows[static_cast<std::size_t>(index.row() - globalCount())];
        const QString expression = value.toString().trimmed();
        if (overrideOf(row) == expression)
            return false;
        const int before = m_undoStack.count();
        m_undoStack.push(new SetElementParameterCommand(
            m_document, row.instance, row.parameter, expression)); // the stack owns it
        return m_undoStack.count() != before;
    }
    params::Parameter edited = m_document.project().parameters[static_cast<std::size_t>(index.row())];
    const QString text = value.toString();
    if (index.column() == Name) { // a rename, with every reference to the parameter
        if (text.trimmed() == edited.name)
            return false;
        if (const auto refused = paynter::renameParameter(m_document.project(), edited.name, text.trimmed());
            !refused) {
            Q_EMIT renameRefused(edited.name, text.trimmed(), refused.errors());
            return false;
        }
        m_undoStack.push(
            new RenameParameterCommand(m_document, edited.name, text.trimmed())); // the stack owns it
        return true;
    }
    switch (index.column()) {
    case Expression:
        edited.expression = text.trimmed();
        break;
    case Unit:
        edited.unit = text.trimmed();
        break;
    case Description:
        edited.description = text;
        break;
    default:
        return false;
    }
    if (edited == m_document.project().parameters[static_cast<std::size_t>(index.row())])
        return false;
    const int before = m_undoStack.count();
    m_undoStack.push(
        new SetParameterCommand(m_document, index.row(), std::move(edited))); // the stack owns it
    return m_undoStack.count() != before;
}

QString ParameterTableModel::problemOf(int row) const
{
    const QString name = rowName(row);
    if (name.isEmpty())
        return {};
    if (const auto evaluation = m_problems.find(name); evaluation != m_problems.end())
        return evaluation->second;
    const auto model = m_modelProblems.find(name);
    return model == m_modelProblems.end() ? QString() : model->second;
}

void ParameterTableModel::setModelProblems(const Diagnostics& problems, std::map<QString, double> values)
{
    for (auto it = values.begin(); it != values.end();) // only what the rows show is kept
        it = std::any_of(m_instanceRows.begin(), m_instanceRows.end(),
                 [&](const InstanceRow& row) { return row.name == it->first; })
            ? std::next(it)
            : values.erase(it);
    std::map<QString, QString> byParameter;
    for (const Diagnostic& d : problems)
        if (d.subject.kind == Subject::Kind::Parameter) {
            QString& message = byParameter[d.subject.name];
            message += (message.isEmpty() ? QString() : QStringLiteral("\n")) + d.message;
        }
    if (byParameter == m_modelProblems && values == m_modelValues)
        return;
    m_modelProblems = std::move(byParameter);
    m_modelValues = std::move(values);
    if (m_rowsShown > 0)
        Q_EMIT dataChanged(index(0, 0), index(m_rowsShown - 1, ColumnCount - 1));
}

void ParameterTableModel::reevaluate()
{
    m_values.clear();
    m_problems.clear();
    m_problem.clear();
    auto table = params::ParameterTable::build(m_document.project().parameters);
    if (!table) {
        m_problem = table.errorText();
        for (const Diagnostic& d : table.errors())
            if (d.subject.kind == Subject::Kind::Parameter)
                m_problems.emplace(d.subject.name, d.message);
        return;
    }
    for (int i = 0; i < table->size(); ++i)
        m_values.emplace(table->parameter(i).name, table->value(i));
}

} // namespace paynter::widgets
