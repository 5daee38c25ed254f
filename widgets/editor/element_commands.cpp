#include "widgets/editor/element_commands.h"

namespace paynter::widgets {

SetElementTextCommand::SetElementTextCommand(
    Document& document, ElementId element, ElementText property, QString after, QString settingKey)
    : m_document(document)
    , m_element(element)
    , m_property(property)
    , m_settingKey(std::move(settingKey))
    , m_after(std::move(after))
{
    const Element* e = document.project().graph.element(element);
    m_before = e ? textOf(*e, property, m_settingKey) : QString();
    const QString name = e ? e->name : QString();
    switch (property) {
    case ElementText::Law:
        setText(m_after.isEmpty() ? QObject::tr("linear law of %1").arg(name)
                                  : QObject::tr("law of %1").arg(name));
        break;
    case ElementText::Setting:
        setText(QObject::tr("set %1 of %2").arg(m_settingKey, name));
        break;
    case ElementText::Notes:
        setText(QObject::tr("notes of %1").arg(name));
        break;
    }
}

QString SetElementTextCommand::textOf(const Element& element, ElementText property, const QString& settingKey)
{
    switch (property) {
    case ElementText::Law:
        return element.law;
    case ElementText::Setting:
        return element.settings.value(settingKey);
    case ElementText::Notes:
        return element.notes;
    }
    return {};
}

bool SetElementTextCommand::apply(const QString& text)
{
    switch (m_property) {
    case ElementText::Law:
        return m_document.setElementLaw(m_element, text);
    case ElementText::Setting:
        return m_document.setElementSetting(m_element, m_settingKey, text);
    case ElementText::Notes:
        return m_document.setElementNotes(m_element, text);
    }
    return false;
}

void SetElementTextCommand::redo()
{
    if (!apply(m_after))
        setObsolete(true);
}

void SetElementTextCommand::undo()
{
    apply(m_before);
}

RenamePortCommand::RenamePortCommand(Document& document, QString definition, QString from, QString to)
    : m_document(document)
    , m_definition(std::move(definition))
    , m_from(std::move(from))
    , m_to(std::move(to))
{
    setText(QObject::tr("rename port %1 of %2 to %3").arg(m_from, m_definition, m_to));
}

void RenamePortCommand::redo()
{
    if (m_document.renamePort(m_definition, m_from, m_to).hasErrors())
        setObsolete(true);
}

void RenamePortCommand::undo()
{
    m_document.renamePort(m_definition, m_to, m_from);
}

ReplaceProjectCommand::ReplaceProjectCommand(Document& document, Project after, const QString& text)
    : m_document(document)
    , m_before(document.project())
    , m_after(std::move(after))
{
    setText(text);
}

void ReplaceProjectCommand::redo()
{
    if (!m_document.replaceProject(m_after))
        setObsolete(true);
}

void ReplaceProjectCommand::undo()
{
    m_document.replaceProject(m_before);
}

} // namespace paynter::widgets
