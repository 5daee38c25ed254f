#pragma once
// The editor's edits of a Document, one QUndoCommand each, so that every change made in the
// window can be undone and redone. A command whose first redo() the document refuses (an
// unchanged value, an invalid name) marks itself obsolete and leaves the stack untouched.
#include "core/model/connection_plan.h"
#include "core/model/document.h"
#include "core/model/extract_submodel.h"
#include "core/model/fragment.h"

#include <QPointF>
#include <QUndoCommand>

namespace paynter::widgets {

// Moving elements: one drag of one or many elements is one step (two drags are two).
struct ElementMove {
    ElementId element;
    QPointF from, to;
};

class MoveElementsCommand : public QUndoCommand {
public:
    MoveElementsCommand(Document& document, std::vector<ElementMove> moves);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<ElementMove> m_moves;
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

// Replacing the global parameter table (a parameter added or removed).
class SetParameterListCommand : public QUndoCommand {
public:
    SetParameterListCommand(Document& document, std::vector<params::Parameter> after, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<params::Parameter> m_before, m_after;
};

// Setting one parameter expression of an element ("" = back to the kind's default).
class SetElementParameterCommand : public QUndoCommand {
public:
    SetElementParameterCommand(Document& document, ElementId element, QString parameter, QString expression);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    ElementId m_element;
    QString m_parameter, m_before, m_after;
};

// Renaming an element with every reference to it (Document::renameElement) and the sliders
// of its parameters, one step; undo renames back, which restores every reference. Refused
// renames make it obsolete.
class RenameElementCommand : public QUndoCommand {
public:
    RenameElementCommand(Document& document, ElementId element, QString name);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    ElementId m_element;
    QString m_before, m_after;
    QJsonObject m_uiBefore;
};

// Renaming a global parameter with every reference to it and its slider, one step.
class RenameParameterCommand : public QUndoCommand {
public:
    RenameParameterCommand(Document& document, QString from, QString to);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    QString m_from, m_to;
    QJsonObject m_uiBefore;
};

// Adding an element; the document assigns its id on the first redo and keeps it after.
class AddElementCommand : public QUndoCommand {
public:
    AddElementCommand(Document& document, Element element);
    void redo() override;
    void undo() override;
    ElementId elementId() const { return m_element.id; }

private:
    Document& m_document;
    Element m_element;
};

// Removing elements and bonds. Undo puts back the elements with their ids, every bond that
// went with them, and the signal inputs that referred to them.
class RemoveCommand : public QUndoCommand {
public:
    // `signalConnections`: inputs dropped from elements that stay.
    RemoveCommand(Document& document, std::vector<ElementId> elements, std::vector<BondId> bonds,
        const std::vector<SignalRef>& signalConnections = {});
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<Element> m_elements;
    std::vector<Bond> m_bonds;
    struct Inputs {
        ElementId element;
        std::vector<ElementId> sources;
        std::vector<QString> sourcePorts;
    };
    std::vector<Inputs> m_inputsBefore; // of elements that stay
    std::vector<Inputs> m_inputsAfter; // of elements that stay and lose a selected signal input
};

// Pasting a fragment (core/model/fragment.h): its elements, then its signal inputs and
// bonds, as one step. Elements are added without inputs first, so that inputs may refer to
// elements pasted after them (a feedback loop of blocks).
class PasteCommand : public QUndoCommand {
public:
    PasteCommand(Document& document, PastePlan plan);
    void redo() override;
    void undo() override;
    std::vector<ElementId> elements() const;

private:
    Document& m_document;
    PastePlan m_plan;
};

// Making a submodel from a selection (core/model/extract_submodel.h): the document's
// project before and after, swapped whole, since the edit touches the graph, the
// definitions, the outputs and the expressions at once.
class MakeSubmodelCommand : public QUndoCommand {
public:
    MakeSubmodelCommand(Document& document, SubmodelExtraction extraction);
    void redo() override;
    void undo() override;
    ElementId instance() const { return m_instance; }

private:
    Document& m_document;
    Project m_before;
    Project m_after;
    ElementId m_instance;
};

// Adding a bond (power from `from` to `to`).
class AddBondCommand : public QUndoCommand {
public:
    AddBondCommand(Document& document, Bond bond);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    Bond m_bond;
};

// Setting the signal inputs of an element (a drawn signal connection, or one removed).
class SetInputsCommand : public QUndoCommand {
public:
    SetInputsCommand(Document& document, ElementId element, std::vector<ElementId> inputs,
        std::vector<QString> sourcePorts);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    ElementId m_element;
    std::vector<ElementId> m_before, m_after;
    std::vector<QString> m_portsBefore, m_portsAfter;
};

// Reversing bonds: the assumed power direction (the half-arrow) goes to the other end.
class ReverseBondsCommand : public QUndoCommand {
public:
    ReverseBondsCommand(Document& document, std::vector<BondId> bonds);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<BondId> m_bonds;
};

// Naming a bond ("" clears the name; the document refuses invalid and duplicate names).
class RenameBondCommand : public QUndoCommand {
public:
    RenameBondCommand(Document& document, BondId bond, QString name);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    BondId m_bond;
    QString m_before, m_after;
};

// Renaming an output with every reference to it (Document::renameOutput).
class RenameOutputCommand : public QUndoCommand {
public:
    RenameOutputCommand(Document& document, QString from, QString to);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    QString m_from, m_to;
};

// Replacing the output list (an output added, renamed or removed).
class SetOutputsCommand : public QUndoCommand {
public:
    // `text` "" names the edit by what it does ("add output x", "edit outputs").
    SetOutputsCommand(Document& document, std::vector<OutputSpec> outputs, const QString& text = {});
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    std::vector<OutputSpec> m_before, m_after;
};

// Replacing the editor state kept with the project (its ui section: the parameter sliders).
class SetUiCommand : public QUndoCommand {
public:
    SetUiCommand(Document& document, QJsonObject ui, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    QJsonObject m_before, m_after;
};

// An edit made inside a local submodel definition opened from an instance: the definition
// before and after, swapped whole into the project (every instance of it changes), since the
// canvas of the definition edits a document of its own (EditorWindow::DefinitionLevel).
class EditDefinitionCommand : public QUndoCommand {
public:
    EditDefinitionCommand(
        Document& document, SubmodelDefinition before, SubmodelDefinition after, const QString& text);
    void redo() override;
    void undo() override;

private:
    void apply(const SubmodelDefinition& definition);

    Document& m_document;
    SubmodelDefinition m_before, m_after;
};

} // namespace paynter::widgets
