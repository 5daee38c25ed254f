#include "widgets/editor/element_item.h"

#include "core/model/element_kind.h"
#include "widgets/editor/graph_scene.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <array>
#include <cmath>

namespace paynter::widgets {

namespace {

    constexpr double kBand = 6.0; // the connection band around the symbol
    constexpr double kPortRadius = 3.5;

    QFont labelFont()
    {
        QFont font;
        font.setPointSizeF(10);
        return font;
    }

    QFont detailFont()
    {
        QFont font;
        font.setPointSizeF(7.5);
        return font;
    }

} // namespace

ElementItem::ElementItem(const Element& element)
    : m_id(element.id)
{
    setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
    setAcceptHoverEvents(true);
    setZValue(1);
    setPos(element.position);
    show(element);
}

void ElementItem::show(const Element& element)
{
    prepareGeometryChange();
    const QString type = kindInfo(element.kind).typeName;
    m_boxed = isSignalBlock(element.kind) || isSubmodelInstance(element.kind);
    // Bond graph notation for power elements ("C : spring"); blocks and submodels are boxes
    // named by their instance (the kind is in the tool tip).
    m_label = isJunction(element.kind) ? type
        : m_boxed                      ? element.name
                                       : QStringLiteral("%1 : %2").arg(type, element.name);
    const auto& parameters = kindInfo(element.kind).parameters;
    m_detail.clear();
    if (!parameters.empty() && element.parameters.contains(parameters.front().name))
        m_detail = QStringLiteral("%1 = %2").arg(
            parameters.front().name, element.parameters.value(parameters.front().name));
    else if (isSubmodelInstance(element.kind))
        m_detail = element.settings.value(
            QStringLiteral("library"), element.settings.value(QStringLiteral("definition")));
    if (m_detail.size() > 24)
        m_detail = m_detail.left(22) + QStringLiteral("...");
    m_toolTip = QStringLiteral("%1 '%2'").arg(kindInfo(element.kind).displayName, element.name);
    const QFontMetricsF metrics(labelFont());
    const QFontMetricsF small(detailFont());
    const double width = std::max(metrics.horizontalAdvance(m_label),
                             m_detail.isEmpty() ? 0.0 : small.horizontalAdvance(m_detail))
        + 12;
    const double height = metrics.height() + 8 + (m_detail.isEmpty() ? 0.0 : small.height());
    m_symbolRect = QRectF(QPointF(-width / 2, -height / 2), QSizeF(width, height));
    layoutPorts();
    setToolTip(m_problem.isEmpty() ? m_toolTip : m_toolTip + QStringLiteral("\n") + m_problem);
    update();
}

QRectF ElementItem::labelLineRect(LabelLine line) const
{
    if (m_detail.isEmpty())
        return line == LabelLine::Name ? m_rect : QRectF();
    QRectF name = m_rect;
    name.setHeight(QFontMetricsF(labelFont()).height() + 6);
    if (line == LabelLine::Name)
        return name;
    return { m_rect.left(), name.bottom() - 3, m_rect.width(), m_rect.bottom() - name.bottom() + 2 };
}

std::optional<ElementItem::LabelLine> ElementItem::labelLineAt(QPointF scenePosition) const
{
    const QPointF at = mapFromScene(scenePosition);
    if (!m_detail.isEmpty() && labelLineRect(LabelLine::Parameter).contains(at))
        return LabelLine::Parameter;
    if (labelLineRect(LabelLine::Name).contains(at))
        return LabelLine::Name;
    return std::nullopt;
}

QRectF ElementItem::labelLineSceneRect(LabelLine line) const
{
    return mapRectToScene(labelLineRect(line));
}

void ElementItem::setPorts(InstancePorts ports)
{
    prepareGeometryChange();
    m_ports = std::move(ports);
    layoutPorts();
    update();
}

void ElementItem::setPortPartners(std::map<QString, QPointF> partners)
{
    if (partners == m_portPartners)
        return;
    prepareGeometryChange();
    m_portPartners = std::move(partners);
    layoutPorts();
    update();
}

void ElementItem::layoutPorts()
{
    m_marks.clear();
    m_rect = m_symbolRect;
    enum Side { Bottom, Top, Left, Right };
    struct Placed {
        QString name;
        double along; // where its partner is along the side; free ports after the others
    };
    std::array<std::vector<Placed>, 4> sides;
    auto place = [&](const QString& name, Side byDefault) {
        const auto partner = m_portPartners.find(name);
        if (partner == m_portPartners.end()) {
            sides[byDefault].push_back({ name, INFINITY });
            return;
        }
        const QPointF d = partner->second - pos();
        // The side the partner is on, split at 45 degrees (as bonds are drawn: level, upright or
        // diagonal).
        const bool horizontal = std::abs(d.x()) >= std::abs(d.y());
        const Side side = horizontal ? (d.x() < 0 ? Left : Right) : (d.y() < 0 ? Top : Bottom);
        sides[side].push_back({ name, horizontal ? d.y() : d.x() });
    };
    for (qsizetype i = 0; i < m_ports.power.size(); ++i)
        place(m_ports.power[i], i % 2 == 0 ? Bottom : Top);
    for (const QString& name : m_ports.inputs)
        place(name, Left);
    for (const QString& name : m_ports.outputs)
        place(name, Right);
    for (auto& side : sides)
        std::stable_sort(
            side.begin(), side.end(), [](const Placed& a, const Placed& b) { return a.along < b.along; });
    // Room for the ports' names along the edges.
    const double width = 28.0 * double(std::max<std::size_t>({ 1, sides[Bottom].size(), sides[Top].size() }));
    if (m_rect.width() < width)
        m_rect.adjust(-(width - m_rect.width()) / 2, 0, (width - m_rect.width()) / 2, 0);
    const double height = 16.0 * double(std::max(sides[Left].size(), sides[Right].size()) + 1);
    if (m_rect.height() < height)
        m_rect.adjust(0, -(height - m_rect.height()) / 2, 0, (height - m_rect.height()) / 2);
    auto spread = [this](const std::vector<Placed>& ports, QPointF a, QPointF b) {
        for (std::size_t i = 0; i < ports.size(); ++i)
            m_marks.push_back({ ports[i].name, a + (b - a) * (double(i + 1) / double(ports.size() + 1)) });
    };
    spread(sides[Bottom], m_rect.bottomLeft(), m_rect.bottomRight());
    spread(sides[Top], m_rect.topLeft(), m_rect.topRight());
    spread(sides[Left], m_rect.topLeft(), m_rect.bottomLeft());
    spread(sides[Right], m_rect.topRight(), m_rect.bottomRight());
}

bool ElementItem::startsConnection(QPointF scenePosition) const
{
    const QPointF p = mapFromScene(scenePosition);
    return !portAt(scenePosition).isEmpty()
        || (m_rect.adjusted(-kBand, -kBand, kBand, kBand).contains(p)
            && !m_rect.adjusted(2, 2, -2, -2).contains(p));
}

QString ElementItem::portAt(QPointF scenePosition) const
{
    const QPointF p = mapFromScene(scenePosition);
    QString best;
    double bestDistance = 9.0; // generous: the marks are small
    for (const PortMark& mark : m_marks) {
        const double d = QLineF(p, mark.at).length();
        if (d < bestDistance) {
            best = mark.name;
            bestDistance = d;
        }
    }
    return best;
}

std::optional<QPointF> ElementItem::portAnchor(const QString& port) const
{
    for (const PortMark& mark : m_marks)
        if (mark.name == port)
            return mapToScene(mark.at);
    return std::nullopt;
}

void ElementItem::setHighlighted(bool highlighted)
{
    if (m_highlighted != highlighted) {
        m_highlighted = highlighted;
        update();
    }
}

void ElementItem::setProblem(const QString& problem, bool conflict)
{
    if (m_problem == problem && m_conflict == conflict)
        return;
    m_problem = problem;
    m_conflict = conflict;
    setToolTip(m_problem.isEmpty() ? m_toolTip : m_toolTip + QStringLiteral("\n") + m_problem);
    update();
}

QRectF ElementItem::boundingRect() const
{
    return m_rect.adjusted(-kBand - 16, -kBand - 12, kBand + 16, kBand + 12); // room for port names
}

QPainterPath ElementItem::shape() const
{
    QPainterPath path;
    path.addRect(m_rect.adjusted(-kBand, -kBand, kBand, kBand));
    return path;
}

void ElementItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    const bool selected = option->state & QStyle::State_Selected;
    const bool hovered = option->state & QStyle::State_MouseOver;
    const QColor problemColour = m_conflict ? QColor(200, 30, 30) : QColor(215, 120, 0);
    if (m_highlighted || hovered) {
        // The connection band: where a drag starts a bond, and the target of one.
        painter->setPen(Qt::NoPen);
        painter->setBrush(m_highlighted ? QColor(60, 160, 60, 90) : QColor(0, 90, 200, 28));
        painter->drawRoundedRect(m_rect.adjusted(-kBand, -kBand, kBand, kBand), 6, 6);
    }
    if (m_boxed || selected || !m_problem.isEmpty()) {
        const QColor pen = selected ? QColor(0, 90, 200)
            : !m_problem.isEmpty()  ? problemColour
                                    : QColor(90, 90, 90);
        painter->setPen(QPen(pen, selected || !m_problem.isEmpty() ? 1.6 : 1.0));
        painter->setBrush(m_boxed ? QBrush(QColor(245, 247, 250)) : QBrush(Qt::NoBrush));
        painter->drawRoundedRect(m_rect, 4, 4);
    }
    painter->setFont(labelFont());
    painter->setPen(m_problem.isEmpty() ? QColor(Qt::black) : problemColour);
    painter->drawText(labelLineRect(LabelLine::Name), Qt::AlignCenter, m_label);
    if (!m_detail.isEmpty()) {
        painter->setFont(detailFont());
        painter->setPen(QColor(100, 100, 100));
        painter->drawText(labelLineRect(LabelLine::Parameter), Qt::AlignCenter, m_detail);
    }
    painter->setFont(detailFont());
    for (const PortMark& mark : m_marks) {
        painter->setPen(QPen(QColor(40, 40, 40), 1.0));
        painter->setBrush(m_ports.power.contains(mark.name) ? QColor(40, 40, 40) : QColor(60, 60, 160));
        painter->drawEllipse(mark.at, kPortRadius, kPortRadius);
        painter->setPen(QColor(60, 60, 60));
        const bool below = mark.at.y() >= m_rect.bottom() - 0.5;
        const bool above = mark.at.y() <= m_rect.top() + 0.5;
        // Beside the mark, off the line that leaves it.
        const QRectF text = below ? QRectF(mark.at.x() + 4, mark.at.y() + 1, 60, 10)
            : above               ? QRectF(mark.at.x() + 4, mark.at.y() - 11, 60, 10)
            : mark.at.x() < 0     ? QRectF(mark.at.x() - 64, mark.at.y() - 13, 60, 10)
                                  : QRectF(mark.at.x() + 4, mark.at.y() - 13, 60, 10);
        painter->drawText(text,
            below                 ? (Qt::AlignLeft | Qt::AlignTop)
                : above           ? (Qt::AlignLeft | Qt::AlignBottom)
                : mark.at.x() < 0 ? (Qt::AlignRight | Qt::AlignBottom)
                                  : (Qt::AlignLeft | Qt::AlignBottom),
            mark.name);
    }
}

QVariant ElementItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    // Bonds follow while dragging; the scene records the move when the drag ends.
    if (auto* graph = dynamic_cast<GraphScene*>(scene())) {
        if (change == ItemPositionHasChanged)
            graph->refreshConnections();
        else if (change == ItemSelectedHasChanged)
            graph->selectionOf(m_id, value.toBool());
    }
    return QGraphicsItem::itemChange(change, value);
}

} // namespace paynter::widgets
