#include "widgets/editor/parameter_filter_model.h"

#include "widgets/editor/parameter_table_model.h"

namespace paynter::widgets {

ParameterFilterModel::ParameterFilterModel(QObject* parent)
    : QSortFilterProxyModel(parent)
{
    setFilterCaseSensitivity(Qt::CaseInsensitive);
}

void ParameterFilterModel::setFilterText(const QString& text)
{
    setFilterFixedString(text.trimmed());
}

QModelIndex ParameterFilterModel::showSourceRow(int sourceRow, int column)
{
    QAbstractItemModel* source = sourceModel();
    if (!source || sourceRow < 0 || sourceRow >= source->rowCount())
        return {};
    const QModelIndex wanted = source->index(sourceRow, column);
    if (!mapFromSource(wanted).isValid()) {
        setFilterText({});
        Q_EMIT filterCleared();
    }
    return mapFromSource(wanted);
}

bool ParameterFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const
{
    const QString text = filterRegularExpression().pattern();
    if (text.isEmpty())
        return true;
    const QAbstractItemModel* source = sourceModel();
    for (const int column : { ParameterTableModel::Name, ParameterTableModel::Description })
        if (source->index(sourceRow, column, sourceParent)
                .data()
                .toString()
                .contains(filterRegularExpression()))
            return true;
    return false;
}

} // namespace paynter::widgets
