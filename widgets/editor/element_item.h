#pragma once
// One element of the bond graph on the canvas: its type and name as a bond graph is drawn
// ("0", "1", "C : spring"; submodels and signal blocks in a box). Movable; a drag ends in
// GraphScene::elementDragged, which records it as an undoable edit.
#include "core/model/element.h"

#include <QGraphicsItem>

namespace paynter::widgets {

class ElementItem : public QGraphicsItem {
public:
    explicit ElementItem(const Element& element);

    ElementId elementId() const { return m_id; }
    void show(const Element& element); // name or kind changed
    const QString& label() const { return m_label; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    ElementId m_id;
    QString m_label;
    bool m_boxed = false;
    QRectF m_rect;
    QPointF m_pressPosition;
};

} // namespace paynter::widgets
