#pragma once
// The Parameters dock's filter: the rows of the parameter table whose name or description
// contains the text typed above it, ignoring case ("k_" finds k_lb and "spring k_..."). The
// view shows this proxy; every action on a row maps it back to the table (mapToSource).
#include <QSortFilterProxyModel>

namespace paynter::widgets {

class ParameterFilterModel : public QSortFilterProxyModel {
    Q_OBJECT

public:
    explicit ParameterFilterModel(QObject* parent = nullptr);

    // Shows the rows that contain `text` ("" shows every row).
    void setFilterText(const QString& text);
    // The source row shown: the filter is cleared first when it hides that row (a parameter
    // just added, or one a message names), so that it can be shown. Invalid for a bad row.
    QModelIndex showSourceRow(int sourceRow, int column);

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

Q_SIGNALS:
    void filterCleared(); // by showSourceRow: the field above the table empties itself
};

} // namespace paynter::widgets
