#pragma once
// Edits of one element besides its parameters: its nonlinear law, one of its settings (sensor
// "of", sum "signs", a stated domain, ...) and its notes; and embedding the library component
// an instance refers to. One undo step each.
#include "core/model/document.h"
#include "core/model/embed_component.h"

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

// An instance's library component copied into the project's definitions: the project before
// and after, swapped whole (the graph and the definitions change together).
class EmbedComponentCommand : public QUndoCommand {
public:
    EmbedComponentCommand(Document& document, EmbeddedComponent embedded, const QString& instanceName);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    Project m_before;
    Project m_after;
};

} // namespace paynter::widgets
