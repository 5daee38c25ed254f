#pragma once
// Gestures on the editor's canvas as a user makes them: real mouse, key and drop events on
// the view's viewport (QTest cannot run a platform drag, so a palette drop is the drag-enter,
// move and drop events the viewport would receive, carrying the palette's own drag data).
// Every gesture counts one user action, for the scenario's `actions: N`.
#include "widgets/editor/editor_window.h"
#include "widgets/editor/element_item.h"
#include "widgets/editor/graph_scene.h"
#include "widgets/editor/graph_view.h"
#include "widgets/editor/palette.h"

#include <QApplication>
#include <QDropEvent>
#include <QMimeData>
#include <QTest>

#include <memory>

namespace paynter::test {

// The id of the element of the main graph named `name`; none when there is no such element.
inline ElementId named(const Document& document, const QString& name)
{
    const Element* e = document.project().graph.elementByName(name);
    return e ? e->id : ElementId {};
}

class Canvas {
public:
    explicit Canvas(widgets::EditorWindow& window)
        : m_window(window)
    {
    }

    int actions() const { return m_actions; }
    // Gestures aimed outside the visible canvas (the window system would deliver them elsewhere).
    int offCanvas() const { return m_offCanvas; }
    void countAction(int n = 1) { m_actions += n; }
    QWidget* viewport() const { return m_window.view()->viewport(); }
    QPoint toView(QPointF scene)
    {
        const QPoint p = m_window.view()->mapFromScene(scene);
        if (!viewport()->rect().contains(p)) {
            ++m_offCanvas;
            qWarning("scene point (%g, %g) is outside the visible canvas", scene.x(), scene.y());
        }
        return p;
    }

    // On the graph shown: the project's, or the definition opened from an instance.
    widgets::ElementItem* item(ElementId id) const { return m_window.shownScene()->itemFor(id); }
    QPointF centre(ElementId id) const { return item(id)->symbolSceneRect().center(); }
    // A point in the band around the symbol where a drag draws a connection (its right edge).
    QPointF band(ElementId id) const
    {
        const QRectF r = item(id)->symbolSceneRect();
        return { r.right() + 3, r.center().y() };
    }

    // Drags a palette entry onto the canvas and drops it at `scene`; returns the new element.
    ElementId drop(const QString& kind, QPointF scene)
    {
        ++m_actions;
        widgets::Palette* palette = m_window.palette();
        QTreeWidgetItem* entry = palette->entry(kind);
        if (!entry)
            return {};
        const std::unique_ptr<QMimeData> data(palette->dragData(entry));
        const auto before = m_window.document()->project().graph.elements;
        const QPoint at = toView(scene);
        QDragEnterEvent enter(at, Qt::CopyAction, data.get(), Qt::LeftButton, {});
        QApplication::sendEvent(viewport(), &enter);
        QDragMoveEvent move(at, Qt::CopyAction, data.get(), Qt::LeftButton, {});
        QApplication::sendEvent(viewport(), &move);
        QDropEvent dropped(at, Qt::CopyAction, data.get(), Qt::LeftButton, {});
        QApplication::sendEvent(viewport(), &dropped);
        for (const auto& [id, e] : m_window.document()->project().graph.elements)
            if (!before.contains(id))
                return id;
        return {};
    }

    // A mouse drag from one scene point to another (pressed, moved in steps, released).
    void drag(QPointF from, QPointF to, Qt::KeyboardModifiers modifiers = {},
        Qt::MouseButton button = Qt::LeftButton)
    {
        ++m_actions;
        const QPoint a = toView(from), b = toView(to);
        QTest::mouseMove(viewport(), a);
        QTest::mousePress(viewport(), button, modifiers, a);
        for (int step = 1; step <= 4; ++step)
            QTest::mouseMove(viewport(), a + (b - a) * step / 4);
        QTest::mouseRelease(viewport(), button, modifiers, b);
    }

    // A drag from an element's band to another element: a bond or a signal connection.
    void connect(ElementId from, ElementId to) { drag(band(from), centre(to)); }

    void click(QPointF scene, Qt::KeyboardModifiers modifiers = {})
    {
        ++m_actions;
        QTest::mouseClick(viewport(), Qt::LeftButton, modifiers, toView(scene));
    }

    void type(const QString& text)
    {
        ++m_actions;
        QTest::keyClicks(viewport(), text);
    }

private:
    widgets::EditorWindow& m_window;
    int m_actions = 0;
    int m_offCanvas = 0;
};

} // namespace paynter::test
