#pragma once
// The editor's edits of a Document, one QUndoCommand each, so that every change made in the
// window can be undone and redone. A command whose first redo() the document refuses (an
// unchanged value, an invalid name) marks itself obsolete and leaves the stack untouched.
#include "core/model/document.h"

#include <QPointF>
#include <QUndoCommand>

namespace paynter::widgets {

// Moving an element; consecutive moves of the same element merge into one step.
class MoveElementCommand : public QUndoCommand {
public:
    MoveElementCommand(Document& document, ElementId element, QPointF from, QPointF to);
    void redo() override;
    void undo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document& m_document;
    ElementId m_element;
    QPointF m_from, m_to;
};

// Replacing a global parameter (its expression, unit or description).
class SetParameterCommand : public QUndoCommand {
public:
    SetParameterCommand(Document& document, int index, params::Parameter after);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    int m_index;
    params::Parameter m_before, m_after;
};

} // namespace paynter::widgets
