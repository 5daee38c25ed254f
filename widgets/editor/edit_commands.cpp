#include "widgets/editor/edit_commands.h"

namespace paynter::widgets {

MoveElementCommand::MoveElementCommand(Document& document, ElementId element, QPointF from, QPointF to)
    : m_document(document)
    , m_element(element)
    , m_from(from)
    , m_to(to)
{
    const Element* e = document.project().graph.element(element);
    setText(QStringLiteral("move %1").arg(e ? e->name : QStringLiteral("element")));
}

void MoveElementCommand::redo()
{
    // The scene moved the item already; the document follows (and a no-op move is dropped).
    if (!m_document.setElementPosition(m_element, m_to) && m_from == m_to)
        setObsolete(true);
}

void MoveElementCommand::undo()
{
    m_document.setElementPosition(m_element, m_from);
}

bool MoveElementCommand::mergeWith(const QUndoCommand* other)
{
    const auto* move = static_cast<const MoveElementCommand*>(other);
    if (move->m_element != m_element)
        return false;
    m_to = move->m_to;
    setObsolete(m_from == m_to);
    return true;
}

SetParameterCommand::SetParameterCommand(Document& document, int index, params::Parameter after)
    : m_document(document)
    , m_index(index)
    , m_after(std::move(after))
{
    const auto& parameters = document.project().parameters;
    if (index >= 0 && index < static_cast<int>(parameters.size()))
        m_before = parameters[static_cast<std::size_t>(index)];
    setText(QStringLiteral("edit parameter %1").arg(m_after.name));
}

void SetParameterCommand::redo()
{
    if (!m_document.setParameter(m_index, m_after))
        setObsolete(true);
}

void SetParameterCommand::undo()
{
    m_document.setParameter(m_index, m_before);
}

} // namespace paynter::widgets
