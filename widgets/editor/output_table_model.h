#pragma once
// The project's outputs (what every run records: a name, the quantity it reads, the unit it is
// shown in) as an editable table. A new name is a rename with every reference to it
// (experiments' outputs, metrics; core/model/rename.h), refused with the reason; a unit must
// read as one ("um", "kN", "" = SI). Each edit is one step of the undo stack.
#include "core/model/document.h"

#include <QAbstractTableModel>
#include <QUndoStack>

namespace paynter::widgets {

class OutputTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Name, Quantity, Unit, ColumnCount };

    OutputTableModel(Document& document, QUndoStack& undoStack, QObject* parent = nullptr);

    // Removes the output of `row`, one undo step; false when there is none.
    bool removeOutput(int row);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

Q_SIGNALS:
    // An edit the core refused (a taken or invalid name, a text that is not a unit): the reason.
    void editRefused(const QString& reason);

private:
    Document& m_document;
    QUndoStack& m_undoStack;
    int m_rowsShown = 0; // the rows the views know of
};

} // namespace paynter::widgets
