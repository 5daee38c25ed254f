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
    rebuild();
    connect(&m_document, &Document::elementAdded, this, &GraphScene::rebuild);
    connect(&m_document, &Document::elementRemoved, this, &GraphScene::rebuild);
    connect(&m_document, &Document::bondAdded, this, &GraphScene::rebuild);
    connect(&m_document, &Document::bondRemoved, this, &GraphScene::rebuild);
    connect(&m_document, &Document::bondChanged, this, &GraphScene::rebuild);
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
    connect(&m_document, &Document::modelChanged, this, [this] {
        updateCausality();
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

void GraphScene::rebuild()
{
    const std::vector<ElementId> selected = m_selectionOrder;
    clear(); // deletes the items
    m_items.clear();
    m_selectionOrder.clear();
    Q_EMIT elementSelectionChanged();
    for (const auto& [id, element] : m_document.project().graph.elements) {
        auto* item = new ElementItem(element); // the scene owns it
        addItem(item);
        m_items.emplace(id, item);
    }
    updateCausality();
    m_connections = new ConnectionLayer(
        m_document, [this](ElementId id) { return itemFor(id); },
        [this]() { return m_causality ? &*m_causality : nullptr; }); // the scene owns it
    addItem(m_connections);
    for (ElementId id : selected)
        if (ElementItem* item = itemFor(id))
            item->setSelected(true);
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

void GraphScene::updateCausality()
{
    m_causality.reset();
    const Graph& graph = m_document.project().graph;
    // Causality needs the whole graph; a graph with submodels shows its bonds without strokes.
    if (!isFlat(graph) || validateStructure(graph).hasErrors())
        return;
    if (auto assignment = causality::assign(graph))
        m_causality = std::move(assignment.value());
}

} // namespace paynter::widgets
