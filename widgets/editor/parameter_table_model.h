#pragma once
// The document's global parameters as an editable table (name, expression, unit, value in
// SI, description), 20-sim's parameter table. Edits become SetParameterCommands on the undo
// stack; the value column is recomputed from the whole table after every change, and a
// table that does not evaluate (an unknown name, a cycle, a division by zero) shows the
// message on the parameter it names. The model's own checks (the dimension check of a build,
// core/model/domain_check.h) mark their parameters' rows the same way (setModelProblems).
//
// Below the globals, one group of rows per submodel instance of the project's graph
// ("pzt_I.K_p"): every parameter of its definition, the definition's default greyed, the
// instance's override in bold with a tool tip naming the default. Editing such a row's
// expression sets the override (SetElementParameterCommand, as the Element panel does);
// clearing it, or removeOverride(), goes back to the default.
#include "core/model/connection_plan.h"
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

    // Where an instance's definition is found (the scene resolves library components).
    void setDefinitions(DefinitionLookup definitions);
    // A local definition's table: its names are fixed here, since the instances' overrides in the
    // project name them.
    void setNamesFixed(bool fixed) { m_namesFixed = fixed; }
    int globalCount() const; // the rows of the global parameters come first
    bool isInstanceRow(int row) const;
    bool isOverride(int row) const; // an instance row whose instance sets its own expression
    bool removeOverride(int row); // one undo step; false if the row is no override

    // What evaluating the table reported ("" when every value is known).
    const QString& problem() const { return m_problem; }
    // What a build of the model found in the table beyond evaluation (a formula whose
    // dimension is not its unit's): the problems naming a parameter mark its row, red value
    // and tool tip, until the next call. `values` (SI, by flattened name) gives the instance
    // rows their values; empty when the model does not build.
    void setModelProblems(const Diagnostics& problems, std::map<QString, double> values = {});
    // The row's problem, evaluation or model ("" for none).
    QString problemOf(int row) const;

Q_SIGNALS:
    // An edit of a name that the core refused (taken, invalid, already referred to): the reason.
    void renameRefused(const QString& from, const QString& to, const paynter::Diagnostics& reason);

private:
    // One parameter of one instance's definition.
    struct InstanceRow {
        ElementId instance;
        QString name; // "pzt_I.K_p", as sliders and the flattened model name it
        QString parameter; // "K_p"
        QString definition; // "pzt-actuator"
        params::Parameter defaults; // the definition's entry
    };
    void refresh(); // after an edit: the data of the rows, or a reset when their number changed
    void reevaluate();
    std::vector<InstanceRow> instanceRows() const;
    QString rowName(int row) const;
    QString overrideOf(const InstanceRow& row) const; // "" = the default
    QVariant instanceData(const InstanceRow& row, int column, int role) const;

    Document& m_document;
    QUndoStack& m_undoStack;
    std::map<QString, double> m_values; // SI, by name
    int m_rowsShown = 0; // the rows the views know of, to tell a refresh from a reset
    std::map<QString, QString> m_problems; // message, by the parameter it names
    std::map<QString, QString> m_modelProblems; // the build's (dimensions), by parameter
    std::map<QString, double> m_modelValues; // the build's, by flattened name
    DefinitionLookup m_definitions;
    std::vector<InstanceRow> m_instanceRows; // as shown
    QString m_problem;
    bool m_namesFixed = false;
};

} // namespace paynter::widgets
