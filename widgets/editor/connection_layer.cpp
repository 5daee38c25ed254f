#include "widgets/editor/connection_layer.h"

#include "widgets/editor/element_item.h"

#include <QPainter>

#include <algorithm>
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

    double distanceToSegment(QPointF p, const QLineF& line)
    {
        const QPointF d = line.p2() - line.p1();
        const double t
            = std::clamp(QPointF::dotProduct(p - line.p1(), d) / QPointF::dotProduct(d, d), 0.0, 1.0);
        return QLineF(p, line.p1() + d * t).length();
    }

    constexpr double kPickDistance = 5.0; // how near a click must be to a line to pick it

} // namespace

ConnectionLayer::ConnectionLayer(
    const Document& document, ItemLookup items, CausalityLookup causality, DefinitionLookup definitions)
    : m_document(document)
    , m_items(std::move(items))
    , m_causality(std::move(causality))
    , m_definitions(std::move(definitions))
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

void ConnectionLayer::setSelectedBonds(std::set<BondId> bonds)
{
    if (bonds != m_selected) {
        m_selected = std::move(bonds);
        update();
    }
}

void ConnectionLayer::setSelectedSignals(std::set<SignalRef> signalConnections)
{
    if (signalConnections != m_selectedSignals) {
        m_selectedSignals = std::move(signalConnections);
        update();
    }
}

void ConnectionLayer::setProblemBonds(std::map<BondId, bool> problems)
{
    if (problems != m_problems) {
        m_problems = std::move(problems);
        update();
    }
}

std::optional<QLineF> ConnectionLayer::between(const PortRef& from, const PortRef& to) const
{
    const ElementItem* a = m_items(from.element);
    const ElementItem* b = m_items(to.element);
    if (!a || !b)
        return std::nullopt;
    const QRectF ra = a->symbolSceneRect(), rb = b->symbolSceneRect();
    const auto pa = a->portAnchor(from.port);
    const auto pb = b->portAnchor(to.port);
    const QPointF aimA = pa ? *pa : ra.center();
    const QPointF aimB = pb ? *pb : rb.center();
    return QLineF(pa ? *pa : exitPoint(ra, aimB), pb ? *pb : exitPoint(rb, aimA));
}

std::optional<QLineF> ConnectionLayer::bondLine(BondId id) const
{
    const Bond* bond = m_document.project().graph.bond(id);
    return bond ? between(bond->from, bond->to) : std::nullopt;
}

std::optional<QLineF> ConnectionLayer::signalLine(const Element& consumer, std::size_t k) const
{
    const SignalEnds ends = signalEnds(m_document.project().graph, consumer, k, m_definitions);
    return between({ consumer.inputs[k], ends.sourcePort }, { consumer.id, ends.inputPort });
}

std::optional<SignalRef> ConnectionLayer::signalAt(QPointF p) const
{
    std::optional<SignalRef> best;
    double bestDistance = kPickDistance;
    for (const auto& [id, e] : m_document.project().graph.elements)
        for (std::size_t k = 0; k < e.inputs.size(); ++k) {
            const auto line = signalLine(e, k);
            if (!line || line->length() < 1)
                continue;
            if (const double distance = distanceToSegment(p, *line); distance < bestDistance) {
                best = SignalRef { e.id, static_cast<int>(k) };
                bestDistance = distance;
            }
        }
    return best;
}

BondId ConnectionLayer::bondAt(QPointF p) const
{
    BondId best;
    double bestDistance = kPickDistance;
    for (const auto& [id, bond] : m_document.project().graph.bonds) {
        const auto line = between(bond.from, bond.to);
        if (!line || line->length() < 1)
            continue;
        if (const double distance = distanceToSegment(p, *line); distance < bestDistance) {
            best = id;
            bestDistance = distance;
        }
    }
    return best;
}

void ConnectionLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const causality::Assignment* causal = m_causality();
    const auto& graph = m_document.project().graph;
    for (const auto& [bondId, bond] : graph.bonds) {
        const auto line = between(bond.from, bond.to);
        if (!line || line->length() < 1)
            continue;
        const auto problem = m_problems.find(bondId);
        const QColor colour = m_selected.contains(bondId) ? QColor(0, 90, 200)
            : problem == m_problems.end()                 ? QColor(Qt::black)
            : problem->second                             ? QColor(200, 30, 30)
                                                          : QColor(215, 120, 0);
        painter->setPen(QPen(colour, m_selected.contains(bondId) || problem != m_problems.end() ? 2.2 : 1.2));
        painter->drawLine(*line);
        // Half-arrow at the head, on the left of the direction of power.
        const QPointF u = unit(*line);
        const QPointF normal(-u.y(), u.x());
        painter->drawLine(line->p2(), line->p2() - u * kHalfArrow + normal * kHalfArrow * 0.6);
        if (causal && causal->effortSetter.contains(bond.id)) {
            const QPointF at = causal->strokeEnd(bond.id) == causality::End::Head ? line->p2() : line->p1();
            painter->drawLine(at - normal * kStroke, at + normal * kStroke);
        }
        if (!bond.name.isEmpty()) {
            painter->setFont(QFont(painter->font().family(), 7));
            painter->drawText(line->center() + normal * 10 - QPointF(10, -3), bond.name);
        }
    }
    for (const auto& [elementId, e] : graph.elements)
        for (std::size_t k = 0; k < e.inputs.size(); ++k) {
            const auto line = signalLine(e, k);
            if (!line || line->length() < 1)
                continue;
            const bool selected = m_selectedSignals.contains(SignalRef { e.id, static_cast<int>(k) });
            const QColor colour = selected ? QColor(0, 90, 200) : QColor(60, 60, 160);
            painter->setPen(QPen(colour, selected ? 2.2 : 1.0, Qt::DashLine));
            painter->drawLine(*line);
            const QPointF u = unit(*line);
            const QPointF normal(-u.y(), u.x());
            const QPointF tip = line->p2();
            const QPointF head[3] = { tip, tip - u * 8 + normal * 3.5, tip - u * 8 - normal * 3.5 };
            painter->setPen(Qt::NoPen);
            painter->setBrush(colour);
            painter->drawPolygon(head, 3);
        }
}

} // namespace paynter::widgets
