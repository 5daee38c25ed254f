#pragma once
// Where a new element goes: on the grid, at the nearest spot where it overlaps no element
// already drawn, so that a drop or a typed kind never lands on another element.
#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <vector>

namespace paynter::widgets {

inline constexpr double kGrid = 10.0;

QPointF snapToGrid(QPointF point, double grid = kGrid);

// The grid point nearest `wanted` at which a rectangle of `size` centred there keeps a margin
// of `gap` from every rectangle of `occupied`.
QPointF freeSpotNear(
    QPointF wanted, QSizeF size, const std::vector<QRectF>& occupied, double gap = 8.0, double grid = kGrid);

} // namespace paynter::widgets
