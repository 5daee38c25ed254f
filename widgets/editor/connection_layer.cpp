#include "widgets/editor/connection_layer.h"

#include "widgets/editor/element_item.h"

#include <QPainter>

#include <cmath>

namespace paynter::widgets {

namespace {

    constexpr double kHalfArrow = 9.0;
    constexpr double kStroke = 7.0;

    // Where the ray from the centre of `rect` (in scene coordinates) towards `target` leaves it.
    QPointF exitPoint(const QRectF& rect, QPointF target)
    {
        const QPointF c = rect.center();
        const QPointF d = target - c;
        const double sx = d.x() == 0 ? INFINITY : (rect.width() / 2) / std::abs(d.x());
        const double sy = d.y() == 0 ? INFINITY : (rect.height() / 2) / std::abs(d.y());
        const double s = std::min({ sx, sy, 1.0 });
        return c + d * s;
    }

    QPointF unit(const QLineF& line)
    {
        const double length = line.length();
        return length > 0 ? (line.p2() - line.p1()) / length : QPointF(1, 0);
    }

} // namespace

ConnectionLayer::ConnectionLayer(const Document& document, ItemLookup items, CausalityLookup causality)
    : m_document(document)
    , m_items(std::move(items))
    , m_causality(std::move(causality))
{
    setZValue(0);
    setAcceptedMouseButtons(Qt::NoButton);
    refresh();
}

void ConnectionLayer::refresh()
{
    prepareGeometryChange();
    QRectF bounds;
    for (const auto& [id, e] : m_document.project().graph.elements)
        if (const ElementItem* item = m_items(e.id))
            bounds = bounds.united(item->sceneBoundingRect());
    m_bounds = bounds.adjusted(-20, -20, 20, 20);
    update();
}

QRectF ConnectionLayer::boundingRect() const
{
    return m_bounds;
}

std::optional<QLineF> ConnectionLayer::between(ElementId from, ElementId to) const
{
    const ElementItem* a = m_items(from);
    const ElementItem* b = m_items(to);
    if (!a || !b)
        return std::nullopt;
    const QRectF ra = a->sceneBoundingRect(), rb = b->sceneBoundingRect();
    return QLineF(exitPoint(ra, rb.center()), exitPoint(rb, ra.center()));
}

void ConnectionLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const causality::Assignment* causal = m_causality();
    const auto& graph = m_document.project().graph;
    painter->setPen(QPen(Qt::black, 1.2));
    for (const auto& [bondId, bond] : graph.bonds) {
        const auto line = between(bond.from.element, bond.to.element);
        if (!line || line->length() < 1)
            continue;
        painter->drawLine(*line);
        // Half-arrow at the head, on the left of the direction of power.
        const QPointF u = unit(*line);
        const QPointF normal(-u.y(), u.x());
        painter->drawLine(line->p2(), line->p2() - u * kHalfArrow + normal * kHalfArrow * 0.6);
        if (causal && causal->effortSetter.contains(bond.id)) {
            const QPointF at = causal->strokeEnd(bond.id) == causality::End::Head ? line->p2() : line->p1();
            painter->drawLine(at - normal * kStroke, at + normal * kStroke);
        }
    }
    painter->setPen(QPen(QColor(60, 60, 160), 1.0, Qt::DashLine));
    painter->setBrush(QColor(60, 60, 160));
    for (const auto& [elementId, e] : graph.elements)
        for (ElementId input : e.inputs) {
            const auto line = between(input, e.id);
            if (!line || line->length() < 1)
                continue;
            painter->drawLine(*line);
            const QPointF u = unit(*line);
            const QPointF normal(-u.y(), u.x());
            const QPointF tip = line->p2();
            const QPointF head[3] = { tip, tip - u * 8 + normal * 3.5, tip - u * 8 - normal * 3.5 };
            painter->setPen(Qt::NoPen);
            painter->drawPolygon(head, 3);
            painter->setPen(QPen(QColor(60, 60, 160), 1.0, Qt::DashLine));
        }
}

} // namespace paynter::widgets
