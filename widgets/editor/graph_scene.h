#pragma once
// The bond graph of a Document as a QGraphicsScene: one item per element (its type and
// name, movable), one line per bond with its half-arrow at the power's `to` end and, where
// the graph is flat enough to assign causality, the causal stroke; signal connections are
// dashed arrows. The items only mirror the document: dragging an element pushes a
// MoveElementCommand, and the scene follows the document's signals (undo included).
#include "core/causality/causality.h"
#include "core/model/document.h"

#include <QGraphicsScene>
#include <QUndoStack>

#include <map>
#include <optional>

namespace paynter::widgets {

class ConnectionLayer;
class ElementItem;

class GraphScene : public QGraphicsScene {
    Q_OBJECT

public:
    GraphScene(Document& document, QUndoStack& undoStack, QObject* parent = nullptr);

    // The item showing an element (nullptr if there is none).
    ElementItem* itemFor(ElementId id) const;
    // Called by an item when the user dropped it at a new place.
    void elementDragged(ElementId id, QPointF from, QPointF to);
    // Called by an item while it moves, so that its bonds follow.
    void refreshConnections();
    // Called by an item when it is selected or deselected.
    void selectionOf(ElementId id, bool selected);
    // The selected elements in the order they were selected (a bond goes from the first to
    // the second).
    const std::vector<ElementId>& selectedElements() const { return m_selectionOrder; }
    // Causality of the main graph, when it is flat and assignable; assigned again after
    // the model changed, when first asked for.
    const std::optional<causality::Assignment>& causality() const;

Q_SIGNALS:
    // The selected elements changed (as soon as an item is selected or deselected).
    void elementSelectionChanged();

private:
    void addElementItem(ElementId id);
    const causality::Assignment* causalityOrNull() const;

    Document& m_document;
    QUndoStack& m_undoStack;
    std::map<ElementId, ElementItem*> m_items;          // owned by the scene
    ConnectionLayer* m_connections = nullptr;           // owned by the scene
    mutable std::optional<causality::Assignment> m_causality; // a cache of causality()
    mutable bool m_causalityStale = true;
    std::vector<ElementId> m_selectionOrder;
};

} // namespace paynter::widgets
