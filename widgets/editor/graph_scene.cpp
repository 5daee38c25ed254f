#include "widgets/editor/graph_scene.h"

#include "core/model/flatten.h"
#include "core/model/validation.h"
#include "widgets/editor/connection_layer.h"
#include "widgets/editor/edit_commands.h"
#include "widgets/editor/element_item.h"

#include <algorithm>

namespace paynter::widgets {

GraphScene::GraphScene(Document& document, QUndoStack& undoStack, QObject* parent)
    : QGraphicsScene(parent)
    , m_document(document)
    , m_undoStack(undoStack)
{
    for (const auto& [id, element] : m_document.project().graph.elements)
        addElementItem(id);
    m_connections = new ConnectionLayer(
        m_document, [this](ElementId id) { return itemFor(id); }, [this]() { return causalityOrNull(); }); // the scene owns it
    addItem(m_connections);

    // One item per element, added and removed one at a time (an undo of a large deletion
    // re-adds many); bonds are drawn by the connection layer and need no items.
    connect(&m_document, &Document::elementAdded, this, [this](ElementId id) {
        addElementItem(id);
        m_connections->refresh();
    });
    connect(&m_document, &Document::elementRemoved, this, [this](ElementId id) {
        const auto it = m_items.find(id);
        if (it == m_items.end())
            return;
        std::unique_ptr<ElementItem> item(it->second); // taken back from the scene
        m_items.erase(it);
        removeItem(item.get());
        if (std::erase(m_selectionOrder, id) > 0)
            Q_EMIT elementSelectionChanged();
        m_connections->refresh();
    });
    connect(&m_document, &Document::elementChanged, this, [this](ElementId id, ElementChange change) {
        ElementItem* item = itemFor(id);
        const Element* element = m_document.project().graph.element(id);
        if (!item || !element)
            return;
        if (change == ElementChange::Position)
            item->setPos(element->position);
        else
            item->show(*element);
        m_connections->refresh();
    });
    // Causality is assigned again when it is next needed (the next paint), so a burst of
    // changes (an undo that puts back many bonds) costs one assignment.
    connect(&m_document, &Document::modelChanged, this, [this] {
        m_causalityStale = true;
        m_connections->refresh();
    });
}

ElementItem* GraphScene::itemFor(ElementId id) const
{
    const auto it = m_items.find(id);
    return it == m_items.end() ? nullptr : it->second;
}

void GraphScene::elementDragged(ElementId id, QPointF from, QPointF to)
{
    m_undoStack.push(new MoveElementCommand(m_document, id, from, to)); // the stack owns it
}

void GraphScene::refreshConnections()
{
    if (m_connections)
        m_connections->refresh();
}

void GraphScene::selectionOf(ElementId id, bool selected)
{
    std::erase(m_selectionOrder, id);
    if (selected)
        m_selectionOrder.push_back(id);
    Q_EMIT elementSelectionChanged();
}

void GraphScene::addElementItem(ElementId id)
{
    const Element* element = m_document.project().graph.element(id);
    if (!element || m_items.contains(id))
        return;
    auto* item = new ElementItem(*element); // the scene owns it
    addItem(item);
    m_items.emplace(id, item);
}

const std::optional<causality::Assignment>& GraphScene::causality() const
{
    if (m_causalityStale) {
        m_causalityStale = false;
        m_causality.reset();
        const Graph& graph = m_document.project().graph;
        // Causality needs the whole graph; a graph with submodels shows its bonds without strokes.
        if (isFlat(graph) && !validateStructure(graph).hasErrors())
            if (auto assignment = causality::assign(graph))
                m_causality = std::move(assignment.value());
    }
    return m_causality;
}

const causality::Assignment* GraphScene::causalityOrNull() const
{
    const auto& assignment = causality();
    return assignment ? &*assignment : nullptr;
}

} // namespace paynter::widgets
