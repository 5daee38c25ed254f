#pragma once
// The canvas: shows a GraphScene fitted to the window until the user zooms (wheel with
// Ctrl) or pans, as a drawing program does.
#include <QGraphicsView>

namespace paynter::widgets {

class GraphView : public QGraphicsView {
    Q_OBJECT

public:
    explicit GraphView(QWidget* parent = nullptr);

    // Fits the whole graph and follows the window's size again.
    void fitGraph();

protected:
    void resizeEvent(QResizeEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    bool m_followSize = true;
};

} // namespace paynter::widgets
