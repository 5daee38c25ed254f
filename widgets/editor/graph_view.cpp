#include "widgets/editor/graph_view.h"

#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace paynter::widgets {

GraphView::GraphView(QWidget* parent)
    : QGraphicsView(parent)
{
    setRenderHint(QPainter::Antialiasing);
    setDragMode(QGraphicsView::RubberBandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setAcceptDrops(true);
    setMouseTracking(true); // the scene knows the cursor, where a typed kind is placed
    // The diagram is drawn on paper, as it is exported: its ink stays readable in a dark theme.
    setBackgroundBrush(QColor(255, 255, 255));
}

void GraphView::fitGraph()
{
    m_followSize = true;
    if (!scene())
        return;
    // A small graph is not blown up beyond 150 %; a blank one shows at 100 %.
    const QRectF bounds = scene()->itemsBoundingRect().adjusted(-30, -30, 30, 30);
    if (bounds.width() < 80) { // blank: the origin in the middle at 100 %
        setTransform({});
        centerOn(0, 0);
        return;
    }
    fitInView(bounds, Qt::KeepAspectRatio);
    if (transform().m11() > 1.5) {
        setTransform(QTransform::fromScale(1.5, 1.5));
        centerOn(bounds.center());
    }
}

double GraphView::zoom() const
{
    return transform().m11();
}

void GraphView::setZoom(double zoom)
{
    m_followSize = false;
    zoom = std::clamp(zoom, 0.05, 20.0);
    setTransform(QTransform::fromScale(zoom, zoom));
}

void GraphView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (m_followSize)
        fitGraph();
}

void GraphView::wheelEvent(QWheelEvent* event)
{
    if (!(event->modifiers() & Qt::ControlModifier)) {
        QGraphicsView::wheelEvent(event);
        return;
    }
    m_followSize = false;
    const double factor = std::pow(1.0015, event->angleDelta().y());
    scale(factor, factor);
    event->accept();
}

} // namespace paynter::widgets
