#include "widgets/editor/element_parameter_model.h"

#include "core/model/element_kind.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/slider_mark.h"

#include <QBrush>
#include <QFont>

namespace paynter::widgets {

ElementParameterModel::ElementParameterModel(Document& document, QUndoStack& undoStack, QObject* parent)
    : QAbstractTableModel(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    connect(&m_document, &Document::elementChanged, this, [this](ElementId id, ElementChange change) {
        if (id == m_element && change == ElementChange::Parameters)
            Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    });
    connect(&m_document, &Document::uiChanged, this, [this] { // a slider added or removed
        if (rowCount() > 0)
            Q_EMIT dataChanged(index(0, Parameter), index(rowCount() - 1, Parameter),
                { Qt::DecorationRole, Qt::ToolTipRole });
    });
    connect(&m_document, &Document::elementRemoved, this, [this](ElementId id) {
        if (id == m_element)
            showElement({});
    });
}

void ElementParameterModel::showElement(ElementId id)
{
    beginResetModel();
    m_element = id;
    endResetModel();
}

const Element* ElementParameterModel::current() const
{
    return m_element.valid() ? m_document.project().graph.element(m_element) : nullptr;
}

std::vector<ParameterSpec> ElementParameterModel::rows() const
{
    const Element* e = current();
    if (!e)
        return {};
    if (!isSubmodelInstance(e->kind))
        return kindInfo(e->kind).parameters;
    // A submodel instance: every parameter of its definition, then overrides of names the
    // definition does not have (a definition that changed, or is not found), so none is hidden.
    std::vector<ParameterSpec> result;
    QStringList listed;
    if (const auto definition = m_definitions ? m_definitions(*e) : nullptr)
        for (const params::Parameter& p : definition->parameters) {
            const QString unit = p.unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(p.unit);
            result.push_back({ p.name, p.expression + unit, p.description });
            listed << p.name;
        }
    for (auto it = e->parameters.begin(); it != e->parameters.end(); ++it)
        if (!listed.contains(it.key()))
            result.push_back(
                { it.key(), QString(), tr("override of a parameter the definition does not have") });
    return result;
}

bool ElementParameterModel::isOwn(int row) const
{
    const Element* e = current();
    const auto all = rows();
    return e && row >= 0 && row < static_cast<int>(all.size())
        && e->parameters.contains(all[static_cast<std::size_t>(row)].name);
}

int ElementParameterModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(rows().size());
}

int ElementParameterModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant ElementParameterModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Parameter:
        return tr("Parameter");
    case Expression:
        return tr("Expression");
    case Description:
        return tr("Description");
    default:
        return {};
    }
}

QVariant ElementParameterModel::data(const QModelIndex& index, int role) const
{
    const Element* e = current();
    if (!e || !index.isValid() || index.row() >= rowCount())
        return {};
    const ParameterSpec spec = rows()[static_cast<std::size_t>(index.row())];
    const bool own = e->parameters.contains(spec.name);
    // The slider's name is the one overrides use: "C1.C", "pzt_I.K_p".
    const bool slider = index.column() == Parameter
        && hasSliderFor(m_document.project(), e->name + QLatin1Char('.') + spec.name);
    if (role == Qt::DecorationRole && slider)
        return sliderMarkIcon();
    if (role == Qt::ToolTipRole && slider)
        return sliderMarkToolTip();
    if (role == Qt::ForegroundRole && index.column() == Expression && !own)
        return QBrush(Qt::gray);
    if (role == Qt::FontRole && own && isSubmodelInstance(e->kind)) { // an override stands out
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::ToolTipRole && isSubmodelInstance(e->kind))
        return own ? tr("overridden for '%1' (the definition says %2); clear the cell to remove the override")
                         .arg(e->name, spec.defaultExpression)
                   : tr("the definition's value; type an expression to override it for '%1'").arg(e->name);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
    case Parameter:
        return spec.name;
    case Expression:
        return own ? e->parameters.value(spec.name)
                   : (role == Qt::EditRole ? QString() : spec.defaultExpression);
    case Description:
        return spec.description;
    default:
        return {};
    }
}

Qt::ItemFlags ElementParameterModel::flags(const QModelIndex& index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Expression && !m_readOnly)
        f |= Qt::ItemIsEditable;
    return f;
}

bool ElementParameterModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const Element* e = current();
    if (!e || role != Qt::EditRole || index.column() != Expression || index.row() >= rowCount())
        return false;
    const QString name = rows()[static_cast<std::size_t>(index.row())].name;
    const QString expression = value.toString().trimmed();
    if (e->parameters.value(name) == expression)
        return false;
    const int before = m_undoStack.count();
    m_undoStack.push(
        new SetElementParameterCommand(m_document, m_element, name, expression)); // the stack owns it
    return m_undoStack.count() != before;
}

} // namespace paynter::widgets
