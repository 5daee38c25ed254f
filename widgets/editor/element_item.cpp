#include "widgets/editor/element_item.h"

#include "core/model/element_kind.h"
#include "widgets/editor/graph_scene.h"

#include <QFontMetricsF>
#include <QGraphicsSceneMouseEvent>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

namespace paynter::widgets {

namespace {

    QFont labelFont()
    {
        QFont font;
        font.setPointSizeF(10);
        return font;
    }

} // namespace

ElementItem::ElementItem(const Element& element)
    : m_id(element.id)
{
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setZValue(1);
    setPos(element.position);
    show(element);
}

void ElementItem::show(const Element& element)
{
    prepareGeometryChange();
    const bool junction = element.kind == ElementKind::ZeroJunction || element.kind == ElementKind::OneJunction;
    const QString type = kindInfo(element.kind).typeName;
    m_boxed = isSignalBlock(element.kind) || isSubmodelInstance(element.kind);
    // Bond graph notation for power elements ("C : spring"); blocks and submodels are boxes
    // named by their instance (the kind is in the tool tip).
    m_label = junction ? type : m_boxed ? element.name : QStringLiteral("%1 : %2").arg(type, element.name);
    setToolTip(QStringLiteral("%1 '%2'").arg(kindInfo(element.kind).displayName, element.name));
    const QFontMetricsF metrics(labelFont());
    const QSizeF size(metrics.horizontalAdvance(m_label) + 12, metrics.height() + 8);
    m_rect = QRectF(QPointF(-size.width() / 2, -size.height() / 2), size);
    update();
}

QRectF ElementItem::boundingRect() const
{
    return m_rect.adjusted(-1, -1, 1, 1);
}

void ElementItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setFont(labelFont());
    const bool selected = option->state & QStyle::State_Selected;
    if (m_boxed || selected) {
        painter->setPen(QPen(selected ? QColor(0, 90, 200) : QColor(90, 90, 90), selected ? 1.6 : 1.0));
        painter->setBrush(m_boxed ? QBrush(QColor(245, 247, 250)) : QBrush(Qt::NoBrush));
        painter->drawRoundedRect(m_rect, 4, 4);
    }
    painter->setPen(Qt::black);
    painter->drawText(m_rect, Qt::AlignCenter, m_label);
}

void ElementItem::mousePressEvent(QGraphicsSceneMouseEvent* event)
{
    m_pressPosition = pos();
    QGraphicsItem::mousePressEvent(event);
}

void ElementItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    QGraphicsItem::mouseReleaseEvent(event);
    if (pos() != m_pressPosition)
        if (auto* graph = dynamic_cast<GraphScene*>(scene()))
            graph->elementDragged(m_id, m_pressPosition, pos());
}

QVariant ElementItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    // Bonds follow while dragging; the document learns the position when the drag ends.
    if (auto* graph = dynamic_cast<GraphScene*>(scene())) {
        if (change == ItemPositionHasChanged)
            graph->refreshConnections();
        else if (change == ItemSelectedHasChanged)
            graph->selectionOf(m_id, value.toBool());
    }
    return QGraphicsItem::itemChange(change, value);
}

} // namespace paynter::widgets
