#pragma once
// The bond graph of a Document as a QGraphicsScene, and the canvas's tools. One item per
// element, one layer drawing bonds (half-arrow, causal stroke) and signal arrows. The items
// only mirror the document; every gesture becomes one QUndoCommand:
// - a drag of one or many selected elements: one MoveElementsCommand for all that moved;
// - a drag from an element's band or port (or with the right button, or in connect mode)
//   to another element: a bond or signal connection (ports chosen by core/model/connection_plan);
// - a click with a kind chosen (placing), a drop of a palette entry, or a kind typed on the
//   canvas ("C", "1", "TF"): a new element at the nearest free spot;
// - a click on a bond selects it (delete, reverse, name), one on a signal connection too (delete).
// Causality is that of the flattened model, so graphs with submodel instances show strokes
// too; conflicts and derivative causality are coloured with the reason as tool tip.
#include "core/causality/causality.h"
#include "core/model/connection_plan.h"
#include "core/model/document.h"
#include "widgets/editor/alignment.h"
#include "widgets/editor/element_item.h"

#include <QGraphicsScene>
#include <QTimer>
#include <QUndoStack>

#include <map>
#include <optional>
#include <set>

class QGraphicsLineItem;

namespace paynter::widgets {

class ConnectionLayer;

// The palette's drag data: a type name ("C", "TF", "step") or "library:NAME".
inline constexpr char kElementMimeType[] = "application/x-paynter-element";

class GraphScene : public QGraphicsScene {
    Q_OBJECT

public:
    GraphScene(Document& document, QUndoStack& undoStack, QObject* parent = nullptr);

    ElementItem* itemFor(ElementId id) const; // nullptr if there is none
    void refreshConnections(); // an item moved or a connection changed
    void selectionOf(ElementId id, bool selected); // an item was (de)selected
    // The selected elements in the order they were selected.
    const std::vector<ElementId>& selectedElements() const { return m_selectionOrder; }
    const std::set<BondId>& selectedBonds() const { return m_selectedBonds; }
    const std::set<SignalRef>& selectedSignals() const { return m_selectedSignals; }
    void selectBond(BondId id); // and nothing else
    void selectSignal(SignalRef signalConnection); // and nothing else

    // Editing, each one undoable step; refusals are reported by message(). Deleting takes the
    // selected elements, bonds and signal connections.
    // `kind` is a type name or "library:NAME"; the element lands at the free spot nearest `at`.
    ElementId addElement(const QString& kind, QPointF at);
    bool connectElements(ElementId from, const QString& fromPort, ElementId to, const QString& toPort);
    bool deleteSelection();
    bool reverseSelectedBonds();
    // The selected elements and the bonds between them as project JSON (core/model/
    // fragment.h); empty when nothing is selected.
    QByteArray copySelection() const;
    // Pastes a fragment (project JSON, from this window or another) as one step, moved from
    // where it was copied until none of it lands on an element; the pasted elements end up
    // selected. False, with a message, when the text is not a project or adds nothing.
    bool paste(const QByteArray& fragmentJson);
    // Lines the selected symbols up with the first one selected, as one step
    // (widgets/editor/alignment.h). False, with a message, for fewer than two.
    bool alignSelection(Alignment how);
    // Whether a drag ends on the grid (on by default).
    void setSnapToGrid(bool on) { m_snapToGrid = on; }
    bool snapsToGrid() const { return m_snapToGrid; }

    // The kind the next click places ("" = none); typed kinds and drops need none.
    void setPlacing(const QString& kind);
    const QString& placing() const { return m_placing; }
    // In connect mode every drag from an element draws a connection.
    void setConnectMode(bool on) { m_connectMode = on; }
    // A read-only scene (a submodel's definition shown from an instance) selects, shows tool
    // tips and opens instances, but places, moves and connects nothing.
    void setReadOnly(bool readOnly);
    bool isReadOnly() const { return m_readOnly; }

    // Causality of the graph (flattened when it has instances), assigned again after the
    // model changed, when first asked for. Empty when the graph cannot be assigned (the
    // problem says why).
    const std::optional<causality::Assignment>& causality() const;
    const Diagnostics& causalityProblems() const;
    DefinitionLookup definitions() const;

Q_SIGNALS:
    void elementSelectionChanged(); // elements or bonds
    void message(const QString& text);
    void placingChanged(const QString& kind);
    void instanceOpened(paynter::ElementId id); // a submodel instance was double-clicked
    // A double click on another element's label (or F2 on the one selected): edit that line
    // of its label in place. Not on a read-only canvas.
    void labelEditRequested(paynter::ElementId id, paynter::widgets::ElementItem::LabelLine line);
    // A right click on an element, pressed and released in place (a right drag draws a
    // connection instead): the editor shows its context menu there.
    void contextMenuRequested(paynter::ElementId id, QPoint screenPosition);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void dragEnterEvent(QGraphicsSceneDragDropEvent* event) override;
    void dragMoveEvent(QGraphicsSceneDragDropEvent* event) override;
    void dropEvent(QGraphicsSceneDragDropEvent* event) override;
    void helpEvent(QGraphicsSceneHelpEvent* event) override;

private:
    QRectF footprintOf(const Element& element) const; // the symbol's rect at its position
    std::vector<QRectF> occupiedRects() const;
    void addElementItem(ElementId id);
    // Each instance port goes on the side of its item that faces what it is connected to.
    void placeInstancePorts();
    ElementItem* elementAt(QPointF scenePosition, ElementId except = {}) const;
    bool pressTool(QGraphicsSceneMouseEvent* event); // placing, connecting, bond selection; false = none
    void rememberDragStart();
    void finishMove();
    void finishConnection(std::optional<QPointF> at); // nullopt: give the drag up
    void placeTyped();
    void clearConnectionSelection(); // bonds and signals; the layer stops showing them selected
    QString signalText(SignalRef signalConnection) const; // its tool tip: from what, to what
    const causality::Assignment* causalityOrNull() const;
    QString uniqueName(const QString& base) const;

    Document& m_document;
    QUndoStack& m_undoStack;
    std::map<ElementId, ElementItem*> m_items; // owned by the scene
    ConnectionLayer* m_connections = nullptr; // owned by the scene
    mutable std::optional<causality::Assignment> m_causality; // a cache of causality()
    mutable Diagnostics m_causalityProblems;
    mutable bool m_causalityStale = true;
    mutable std::map<QString, std::optional<SubmodelDefinition>> m_libraryCache;
    std::vector<ElementId> m_selectionOrder;
    std::set<BondId> m_selectedBonds;
    std::set<SignalRef> m_selectedSignals; // cleared whenever any element's inputs change
    std::map<ElementId, QPointF> m_dragStart; // the selection's places when the button went down
    // A connection being dragged.
    ElementId m_connectFrom;
    QString m_connectPort;
    std::optional<QPointF> m_rightPress; // where a right-button connection drag began
    QGraphicsLineItem* m_rubberLine = nullptr; // owned by the scene while it exists
    ElementItem* m_target = nullptr;
    QString m_placing;
    bool m_connectMode = false;
    bool m_readOnly = false;
    bool m_snapToGrid = true;
    QPointF m_cursor;
    QString m_typed;
    QTimer m_typedTimer;
    QTimer m_causalityTimer; // colours follow an edit within a frame, painted or not
};

} // namespace paynter::widgets
