#pragma once
// The document's global parameters as an editable table (name, expression, unit, value in
// SI, description), 20-sim's parameter table. Edits become SetParameterCommands on the undo
// stack; the value column is recomputed from the whole table after every change, and a
// table that does not evaluate (an unknown name, a cycle, a division by zero) shows the
// message on the parameter it names. The model's own checks (the dimension check of a build,
// core/model/domain_check.h) mark their parameters' rows the same way (setModelProblems).
#include "core/model/document.h"

#include <QAbstractTableModel>
#include <QUndoStack>

#include <map>

namespace paynter::widgets {

class ParameterTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Name, Expression, Unit, Value, Description, ColumnCount };

    ParameterTableModel(Document& document, QUndoStack& undoStack, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    // What evaluating the table reported ("" when every value is known).
    const QString& problem() const { return m_problem; }
    // What a build of the model found in the table beyond evaluation (a formula whose
    // dimension is not its unit's): the problems naming a parameter mark its row, red value
    // and tool tip, until the next call.
    void setModelProblems(const Diagnostics& problems);
    // The row's problem, evaluation or model ("" for none).
    QString problemOf(int row) const;

Q_SIGNALS:
    // An edit of a name that the core refused (taken, invalid, already referred to): the reason.
    void renameRefused(const QString& from, const QString& to, const paynter::Diagnostics& reason);

private:
    void reevaluate();

    Document& m_document;
    QUndoStack& m_undoStack;
    std::map<QString, double> m_values; // SI, by name
    int m_rowsShown = 0; // the rows the views know of, to tell a refresh from a reset
    std::map<QString, QString> m_problems; // message, by the parameter it names
    std::map<QString, QString> m_modelProblems; // the build's (dimensions), by parameter
    QString m_problem;
};

} // namespace paynter::widgets
