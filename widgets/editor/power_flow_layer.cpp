#include "widgets/editor/power_flow_layer.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace paynter::widgets {

namespace {

    QPointF exitPoint(const QRectF& rect, QPointF target)
    {
        const QPointF c = rect.center();
        const QPointF d = target - c;
        const double sx = d.x() == 0 ? INFINITY : (rect.width() / 2) / std::abs(d.x());
        const double sy = d.y() == 0 ? INFINITY : (rect.height() / 2) / std::abs(d.y());
        return c + d * std::min({ sx, sy, 1.0 });
    }

    // Light yellow through orange to dark red as the share of the largest power grows.
    QColor powerColour(double share)
    {
        share = std::clamp(share, 0.0, 1.0);
        return QColor::fromHsvF(
            static_cast<float>(0.16 * (1.0 - share)), 0.9f, static_cast<float>(1.0 - 0.35 * share), 0.85f);
    }

} // namespace

PowerFlowLayer::PowerFlowLayer(ItemRect itemRect)
    : m_itemRect(std::move(itemRect))
{
    setZValue(0.5); // over the bonds, under the elements' labels
    setAcceptedMouseButtons(Qt::NoButton);
}

void PowerFlowLayer::setBalance(std::shared_ptr<const analysis::EnergyBalance> balance)
{
    prepareGeometryChange();
    m_balance = std::move(balance);
    m_row = 0;
    m_maxPower = 0.0;
    m_maxEnergy.clear();
    if (m_balance) {
        for (const auto& bond : m_balance->bonds)
            for (double p : bond.power)
                if (std::isfinite(p))
                    m_maxPower = std::max(m_maxPower, std::abs(p));
        for (const auto& series : m_balance->energyOverTime) {
            double largest = 0.0;
            for (double e : series)
                if (std::isfinite(e))
                    largest = std::max(largest, std::abs(e));
            m_maxEnergy.push_back(largest);
        }
    }
    update();
}

void PowerFlowLayer::setRow(std::size_t row)
{
    if (!m_balance || m_balance->times.empty())
        return;
    m_row = std::min(row, m_balance->times.size() - 1);
    update();
}

std::vector<PowerFlowLayer::DrawnBond> PowerFlowLayer::drawnBonds() const
{
    std::vector<DrawnBond> drawn;
    if (!m_balance || m_row >= m_balance->times.size())
        return drawn;
    for (const auto& bond : m_balance->bonds) {
        const QRectF a = m_itemRect(bond.from), b = m_itemRect(bond.to);
        if (a.isNull() || b.isNull() || a == b)
            continue;
        const double p = bond.power[m_row];
        QLineF line(exitPoint(a, b.center()), exitPoint(b, a.center()));
        if (p < 0.0)
            line = QLineF(line.p2(), line.p1()); // the power flows against the bond's direction now
        drawn.push_back({ line, p });
    }
    return drawn;
}

QRectF PowerFlowLayer::boundingRect() const
{
    QRectF bounds;
    if (m_balance) {
        for (const auto& bond : m_balance->bonds)
            for (const QString& end : { bond.from, bond.to })
                if (const QRectF r = m_itemRect(end); !r.isNull())
                    bounds = bounds.united(r);
    }
    return bounds.adjusted(-20, -20, 20, 20);
}

void PowerFlowLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    if (!m_balance || m_row >= m_balance->times.size())
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    // Storages and resistors first, under the bonds.
    for (std::size_t i = 0; i < m_balance->elements.size(); ++i) {
        const auto& element = m_balance->elements[i];
        if (element.role != analysis::EnergyRole::Storage && element.role != analysis::EnergyRole::Dissipator)
            continue;
        const QRectF r = m_itemRect(element.element);
        const double largest = i < m_maxEnergy.size() ? m_maxEnergy[i] : 0.0;
        const double e = m_balance->energyOverTime[i][m_row];
        if (r.isNull() || !(largest > 0.0) || !std::isfinite(e))
            continue;
        const double share = std::clamp(std::abs(e) / largest, 0.0, 1.0);
        const QColor fill = element.role == analysis::EnergyRole::Storage
            ? QColor(40, 110, 220, static_cast<int>(30 + 170 * share))
            : QColor(220, 60, 40, static_cast<int>(30 + 170 * share));
        painter->setPen(Qt::NoPen);
        painter->setBrush(fill);
        painter->drawRoundedRect(r.adjusted(-4, -4, 4, 4), 5, 5);
    }
    for (const DrawnBond& bond : drawnBonds()) {
        const double share = m_maxPower > 0.0 ? std::abs(bond.power) / m_maxPower : 0.0;
        const QColor colour = powerColour(share);
        painter->setPen(QPen(colour, 1.5 + 7.0 * share, Qt::SolidLine, Qt::RoundCap));
        painter->drawLine(bond.line);
        const double length = bond.line.length();
        if (length < 1.0)
            continue;
        const QPointF u = (bond.line.p2() - bond.line.p1()) / length;
        const QPointF normal(-u.y(), u.x());
        const double size = 9.0 + 5.0 * share;
        painter->setPen(QPen(colour.darker(140), 2.0 + 2.0 * share, Qt::SolidLine, Qt::RoundCap));
        painter->drawLine(bond.line.p2(), bond.line.p2() - u * size + normal * size * 0.6);
    }
}

} // namespace paynter::widgets
