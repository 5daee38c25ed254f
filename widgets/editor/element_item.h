#pragma once
// One element of the bond graph on the canvas, drawn as a bond graph is: its symbol and name
// ("C : spring"), under it the main parameter ("C = 1/K_p"); junctions as "0" and "1";
// submodels and signal blocks in a box, an instance with its ports on the box's edge: a
// connected port on the side that faces what it is connected to, in the order of those
// elements along the side so that lines do not cross; a free one where its kind goes by
// default (inputs left, outputs right, power ports at the bottom and top). Movable and
// selectable; a band
// around the symbol (and each port) is where a drag draws a bond or signal instead of moving
// the element. The scene records drags as undoable edits (GraphScene).
#include "core/model/element.h"

#include <QGraphicsItem>
#include <QStringList>

#include <map>
#include <optional>

namespace paynter::widgets {

struct InstancePorts {
    QStringList power, inputs, outputs;
};

class ElementItem : public QGraphicsItem {
public:
    enum { Type = UserType + 1 };
    explicit ElementItem(const Element& element);

    int type() const override { return Type; }
    ElementId elementId() const { return m_id; }
    void show(const Element& element); // name, kind or parameters changed
    void setPorts(InstancePorts ports);
    // Where the elements connected to each port are (scene coordinates, their mean for several).
    void setPortPartners(std::map<QString, QPointF> partners);
    const QString& label() const { return m_label; }
    QRectF symbolSceneRect() const { return mapRectToScene(m_rect); } // without the band and port names

    // A drag that starts here draws a connection: the band around the symbol, or a port.
    bool startsConnection(QPointF scenePosition) const;
    // The instance port drawn at (or next to) the point, "" if none.
    QString portAt(QPointF scenePosition) const;
    // Where a bond or signal to the port attaches, in scene coordinates.
    std::optional<QPointF> portAnchor(const QString& port) const;
    // The two lines of the label: the name ("C : spring") and the main parameter ("C = 1/k"),
    // which a double click edits in place.
    enum class LabelLine { Name, Parameter };
    // The line under the point (scene coordinates); a label without a parameter line is all name.
    std::optional<LabelLine> labelLineAt(QPointF scenePosition) const;
    QRectF labelLineSceneRect(LabelLine line) const;
    // Drawn as the target of a connection being dragged.
    void setHighlighted(bool highlighted);
    // A causality problem (conflict, derivative causality) shown in colour with its reason.
    void setProblem(const QString& problem, bool conflict);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    struct PortMark {
        QString name;
        QPointF at; // item coordinates
    };
    void layoutPorts();
    QRectF labelLineRect(LabelLine line) const; // item coordinates

    ElementId m_id;
    QString m_label;
    QString m_detail; // the main parameter
    QString m_toolTip;
    bool m_boxed = false;
    bool m_highlighted = false;
    bool m_conflict = false;
    QString m_problem;
    QRectF m_rect;
    QRectF m_symbolRect; // m_rect before it is widened for the ports
    InstancePorts m_ports;
    std::map<QString, QPointF> m_portPartners;
    std::vector<PortMark> m_marks;
};

} // namespace paynter::widgets
