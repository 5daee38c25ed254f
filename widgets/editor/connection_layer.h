#pragma once
// Draws every bond and signal connection of the scene from the element items' current
// places, so lines follow an element while it is dragged. Bonds: a line with the power's
// half-arrow at its `to` end and, when causality is known, the causal stroke at the end
// whose element receives the effort. Signals: dashed, with a full arrow head.
#include "core/causality/causality.h"
#include "core/model/document.h"

#include <QGraphicsItem>

#include <functional>

namespace paynter::widgets {

class ElementItem;

class ConnectionLayer : public QGraphicsItem {
public:
    using ItemLookup = std::function<ElementItem*(ElementId)>;
    using CausalityLookup = std::function<const causality::Assignment*()>;

    ConnectionLayer(const Document& document, ItemLookup items, CausalityLookup causality);

    void refresh(); // geometry or content changed

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    // The segment between two items, cut back to their outlines.
    std::optional<QLineF> between(ElementId from, ElementId to) const;

    const Document& m_document;
    ItemLookup m_items;
    CausalityLookup m_causality;
    QRectF m_bounds;
};

} // namespace paynter::widgets
