#include "widgets/editor/drag_slider.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace paynter::widgets {

DragSlider::DragSlider(QWidget* parent)
    : QSlider(Qt::Horizontal, parent)
{
    setFocusPolicy(Qt::StrongFocus);
    connect(this, &QSlider::sliderPressed, this, [this] {
        m_dragging = true;
        m_escaped = false;
        m_dragStart = value();
    });
    connect(this, &QSlider::sliderMoved, this, [this](int position) {
        if (m_dragging && !m_escaped)
            Q_EMIT dragged(position);
    });
    connect(this, &QSlider::sliderReleased, this, [this] {
        const bool escaped = m_escaped;
        m_dragging = false;
        m_escaped = false;
        if (!escaped)
            Q_EMIT dragReleased(value());
    });
    // Keys, the wheel and a click on the track move the value without a drag.
    connect(this, &QSlider::actionTriggered, this, [this](int action) {
        if (action != SliderMove && action != SliderNoAction)
            QMetaObject::invokeMethod(
                this, [this] { Q_EMIT stepped(value()); }, Qt::QueuedConnection);
    });
}

bool DragSlider::event(QEvent* event)
{
    // Escape during a drag is the slider's, not the window's shortcut (which stops a run).
    if (event->type() == QEvent::ShortcutOverride && m_dragging
        && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
        event->accept();
        return true;
    }
    return QSlider::event(event);
}

void DragSlider::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Escape && m_dragging) {
        escape();
        event->accept();
        return;
    }
    if (m_dragging) { // no key steps under a held handle
        event->accept();
        return;
    }
    QSlider::keyPressEvent(event);
}

void DragSlider::escape()
{
    if (m_escaped)
        return;
    m_escaped = true;
    {
        const QSignalBlocker quiet(this); // putting it back is not a move to report as one
        setSliderPosition(m_dragStart);
        setValue(m_dragStart);
    }
    update();
    Q_EMIT dragEscaped(m_dragStart);
}

void DragSlider::mouseMoveEvent(QMouseEvent* event)
{
    if (m_escaped) {
        event->accept();
        return;
    }
    QSlider::mouseMoveEvent(event);
}

void DragSlider::mouseReleaseEvent(QMouseEvent* event)
{
    QSlider::mouseReleaseEvent(event); // sliderReleased ends the drag (or the escaped one)
    m_escaped = false;
}

} // namespace paynter::widgets
