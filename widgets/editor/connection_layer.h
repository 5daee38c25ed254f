#pragma once
// Draws every bond and signal connection of the scene from the element items' current
// places, so lines follow an element while it is dragged. Bonds: a line with the power's
// half-arrow at its `to` end and, when causality is known, the causal stroke at the end
// whose element receives the effort; a bond to an instance starts at the port's mark.
// Signals: dashed, with a full arrow head, from and to instances' signal ports. Selected bonds and signals
// are blue, bonds with a causality problem red (conflict) or orange (derivative causality).
#include "core/causality/causality.h"
#include "core/model/connection_plan.h"
#include "core/model/document.h"

#include <QGraphicsItem>

#include <functional>
#include <map>
#include <set>

namespace paynter::widgets {

class ElementItem;

class ConnectionLayer : public QGraphicsItem {
public:
    using ItemLookup = std::function<ElementItem*(ElementId)>;
    using CausalityLookup = std::function<const causality::Assignment*()>;

    ConnectionLayer(
        const Document& document, ItemLookup items, CausalityLookup causality, DefinitionLookup definitions);

    void refresh(); // geometry or content changed
    void setSelectedBonds(std::set<BondId> bonds);
    void setSelectedSignals(std::set<SignalRef> signalConnections);
    void setProblemBonds(std::map<BondId, bool> conflictOrDerivative); // true = conflict

    // The bond drawn within a few pixels of the point, if any.
    BondId bondAt(QPointF scenePosition) const;
    std::optional<QLineF> bondLine(BondId id) const;
    // The signal connection drawn within a few pixels of the point, if any (bonds first: a
    // caller asks bondAt before).
    std::optional<SignalRef> signalAt(QPointF scenePosition) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    // The segment between two ends, cut back to the items' outlines or from their port marks.
    std::optional<QLineF> between(const PortRef& from, const PortRef& to) const;
    std::optional<QLineF> signalLine(const Element& consumer, std::size_t k) const;

    const Document& m_document;
    ItemLookup m_items;
    CausalityLookup m_causality;
    DefinitionLookup m_definitions;
    QRectF m_bounds;
    std::set<BondId> m_selected;
    std::set<SignalRef> m_selectedSignals;
    std::map<BondId, bool> m_problems;
};

} // namespace paynter::widgets
