#pragma once
// Edits of one element besides its parameters: its nonlinear law, one of its settings (sensor
// "of", sum "signs", a stated domain, ...) and its notes; a definition's port renamed; and
// edits that replace the project whole. One undo step each.
#include "core/model/document.h"

#include <QUndoCommand>

namespace paynter::widgets {

enum class ElementText { Law, Setting, Notes };

// Sets one text property of an element ("" clears it: a linear law, an unstated setting, no
// notes). `settingKey` names the setting for ElementText::Setting. A value the document
// refuses (unchanged, too long) makes the command obsolete on its first redo.
class SetElementTextCommand : public QUndoCommand {
public:
    SetElementTextCommand(
        Document& document, ElementId element, ElementText property, QString after, QString settingKey = {});
    void redo() override;
    void undo() override;

    // The property's current text on `element`.
    static QString textOf(const Element& element, ElementText property, const QString& settingKey);

private:
    bool apply(const QString& text);

    Document& m_document;
    ElementId m_element;
    ElementText m_property;
    QString m_settingKey;
    QString m_before, m_after;
};

// Renaming a port of a local definition with every reference to it (Document::renamePort:
// the instances' bonds and signal inputs); undo renames it back.
class RenamePortCommand : public QUndoCommand {
public:
    RenamePortCommand(Document& document, QString definition, QString from, QString to);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    QString m_definition, m_from, m_to;
};

// An edit that changes the graph, the definitions and the references to them together
// (embedding a library component, renaming an element inside a definition): the project
// before and after, swapped whole.
class ReplaceProjectCommand : public QUndoCommand {
public:
    ReplaceProjectCommand(Document& document, Project after, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    Project m_before;
    Project m_after;
};

} // namespace paynter::widgets
