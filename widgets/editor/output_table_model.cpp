#include "widgets/editor/output_table_model.h"

#include "core/model/rename.h"
#include "core/units/unit.h"
#include "widgets/editor/edit_commands.h"

namespace paynter::widgets {

OutputTableModel::OutputTableModel(Document& document, QUndoStack& undoStack, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    // A reset while a view commits an edit would destroy its editor: an edit that keeps the
    // rows only refreshes them.
    connect(&m_document, &Document::outputsChanged, this, [this] {
        const int rows = rowCount();
        if (rows == m_rowsShown) {
            if (rows > 0)
                Q_EMIT dataChanged(index(0, 0), index(rows - 1, ColumnCount - 1));
            return;
        }
        beginResetModel();
        m_rowsShown = rows;
        endResetModel();
    });
    m_rowsShown = rowCount();
}

int OutputTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_document.project().outputs.size());
}

int OutputTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant OutputTableModel::data(const QModelIndex& index, int role) const
{
    const auto& outputs = m_document.project().outputs;
    if (!index.isValid() || index.row() >= static_cast<int>(outputs.size()))
        return {};
    const OutputSpec& output = outputs[static_cast<std::size_t>(index.row())];
    if (role == Qt::ToolTipRole && index.column() == Unit)
        return tr("The unit it is shown and plotted in; empty = SI");
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (static_cast<Column>(index.column())) {
    case Name:
        return output.name;
    case Quantity:
        return output.quantity;
    case Unit:
        return output.unit;
    case ColumnCount:
        break;
    }
    return {};
}

QVariant OutputTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (static_cast<Column>(section)) {
    case Name:
        return tr("Name");
    case Quantity:
        return tr("Quantity");
    case Unit:
        return tr("Unit");
    case ColumnCount:
        break;
    }
    return {};
}

Qt::ItemFlags OutputTableModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Name || index.column() == Unit)
        f |= Qt::ItemIsEditable;
    return f;
}

bool OutputTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const auto& outputs = m_document.project().outputs;
    if (role != Qt::EditRole || !index.isValid() || index.row() >= static_cast<int>(outputs.size()))
        return false;
    const OutputSpec& output = outputs[static_cast<std::size_t>(index.row())];
    const QString text = value.toString().trimmed();
    if (index.column() == Name) {
        if (text == output.name)
            return false;
        if (auto renamed = renameOutput(m_document.project(), output.name, text); !renamed) {
            Q_EMIT editRefused(
                tr("Cannot rename output '%1' to '%2': %3").arg(output.name, text, renamed.errorText()));
            return false;
        }
        m_undoStack.push(new RenameOutputCommand(m_document, output.name, text)); // the stack owns it
        return true;
    }
    if (index.column() != Unit || text == output.unit)
        return false;
    if (auto unit = units::parse(text); !text.isEmpty() && !unit) {
        Q_EMIT editRefused(
            tr("Cannot show output '%1' in '%2': %3").arg(output.name, text, unit.errorText()));
        return false;
    }
    std::vector<OutputSpec> changed = outputs;
    changed[static_cast<std::size_t>(index.row())].unit = text;
    m_undoStack.push(new SetOutputsCommand(m_document, std::move(changed),
        tr("show output %1 in %2").arg(output.name, text.isEmpty() ? tr("SI") : text))); // the stack owns it
    return true;
}

bool OutputTableModel::removeOutput(int row)
{
    std::vector<OutputSpec> outputs = m_document.project().outputs;
    if (row < 0 || row >= static_cast<int>(outputs.size()))
        return false;
    const QString name = outputs[static_cast<std::size_t>(row)].name;
    outputs.erase(outputs.begin() + row);
    m_undoStack.push(new SetOutputsCommand(
        m_document, std::move(outputs), tr("remove output %1").arg(name))); // the stack owns it
    return true;
}

} // namespace paynter::widgets
