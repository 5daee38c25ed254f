#pragma once
// The parameters of one element (its kind's parameters: the expression the element gives
// or, greyed, the kind's default) as an editable table; 20-sim's element parameters. Edits
// become SetElementParameterCommands; clearing an expression returns to the default.
// A submodel instance lists every parameter of its definition: the definition's default
// greyed, an override of this instance in bold; clearing an override removes it.
#include "core/model/connection_plan.h"
#include "core/model/document.h"
#include "core/model/element_kind.h"

#include <QAbstractTableModel>
#include <QUndoStack>

namespace paynter::widgets {

class ElementParameterModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Parameter, Expression, Description, ColumnCount };

    ElementParameterModel(Document& document, QUndoStack& undoStack, QObject* parent = nullptr);

    void showElement(ElementId id); // an invalid id shows nothing
    // Where an instance's definition is found (the scene resolves library components).
    void setDefinitions(DefinitionLookup definitions) { m_definitions = std::move(definitions); }
    // Read-only: shown, not edited (an element of a library component's definition).
    void setReadOnly(bool readOnly) { m_readOnly = readOnly; }
    // Whether the row's expression is the element's own (an override, for an instance).
    bool isOwn(int row) const;
    ElementId element() const { return m_element; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

private:
    const Element* current() const;
    std::vector<ParameterSpec> rows() const; // the kind's parameters; a submodel's definition's

    Document& m_document;
    QUndoStack& m_undoStack;
    ElementId m_element;
    DefinitionLookup m_definitions;
    bool m_readOnly = false;
};

} // namespace paynter::widgets
