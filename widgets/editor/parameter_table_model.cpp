#include "widgets/editor/parameter_table_model.h"

#include "core/model/rename.h"
#include "core/parameters/parameter_table.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/slider_mark.h"

#include <QBrush>

namespace paynter::widgets {

ParameterTableModel::ParameterTableModel(Document& document, QUndoStack& undoStack, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    reevaluate();
    connect(&m_document, &Document::parametersChanged, this, [this] {
        // A reset while the view commits an edit would destroy the open editor under it, so an
        // edit that keeps the rows only refreshes their data.
        if (static_cast<std::size_t>(m_rowsShown) == m_document.project().parameters.size()) {
            reevaluate();
            if (m_rowsShown > 0)
                Q_EMIT dataChanged(index(0, 0), index(m_rowsShown - 1, ColumnCount - 1));
            return;
        }
        beginResetModel();
        reevaluate();
        m_rowsShown = static_cast<int>(m_document.project().parameters.size());
        endResetModel();
    });
    m_rowsShown = static_cast<int>(m_document.project().parameters.size());
    // A slider added or removed marks or unmarks its row.
    connect(&m_document, &Document::uiChanged, this, [this] {
        if (m_rowsShown > 0)
            Q_EMIT dataChanged(
                index(0, Name), index(m_rowsShown - 1, Name), { Qt::DecorationRole, Qt::ToolTipRole });
    });
}

int ParameterTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document.project().parameters.size());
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
    const params::Parameter& p = m_document.project().parameters[static_cast<std::size_t>(index.row())];
    const QString problem = problemOf(index.row());
    const bool slider = index.column() == Name && hasSliderFor(m_document.project(), p.name);
    if (role == Qt::DecorationRole && slider)
        return sliderMarkIcon();
    if (role == Qt::ToolTipRole && !problem.isEmpty())
        return slider ? problem + QLatin1Char('\n') + sliderMarkToolTip() : problem;
    if (role == Qt::ToolTipRole && slider)
        return sliderMarkToolTip();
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

Qt::ItemFlags ParameterTableModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Name || index.column() == Expression || index.column() == Unit
        || index.column() == Description)
        f |= Qt::ItemIsEditable;
    return f;
}

bool ParameterTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || !(flags(index) & Qt::ItemIsEditable))
        return false;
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
    if (row < 0 || row >= rowCount())
        return {};
    const QString& name = m_document.project().parameters[static_cast<std::size_t>(row)].name;
    if (const auto evaluation = m_problems.find(name); evaluation != m_problems.end())
        return evaluation->second;
    const auto model = m_modelProblems.find(name);
    return model == m_modelProblems.end() ? QString() : model->second;
}

void ParameterTableModel::setModelProblems(const Diagnostics& problems)
{
    std::map<QString, QString> byParameter;
    for (const Diagnostic& d : problems)
        if (d.subject.kind == Subject::Kind::Parameter) {
            QString& message = byParameter[d.subject.name];
            message += (message.isEmpty() ? QString() : QStringLiteral("\n")) + d.message;
        }
    if (byParameter == m_modelProblems)
        return;
    m_modelProblems = std::move(byParameter);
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
