#pragma once
// A slider whose drag can be taken back: Escape while the handle is held puts it back where
// the drag began and ignores the mouse until the button is released, so nothing is
// committed. It reports a drag as it goes (dragged), its end (dragReleased, not after
// Escape) and its cancellation (dragEscaped); changes by keys, wheel or a click on the
// track, which have no drag to take back, come as stepped.
#include <QSlider>

namespace paynter::widgets {

class DragSlider : public QSlider {
    Q_OBJECT

public:
    explicit DragSlider(QWidget* parent = nullptr);

    bool isDragging() const { return m_dragging; }

Q_SIGNALS:
    void dragged(int position);
    void dragReleased(int position);
    void dragEscaped(int restoredPosition);
    void stepped(int position);

protected:
    bool event(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    void escape();

    bool m_dragging = false; // between the handle's press and its release
    bool m_escaped = false; // Escape came during this press: the mouse is ignored until release
    int m_dragStart = 0;
};

} // namespace paynter::widgets
