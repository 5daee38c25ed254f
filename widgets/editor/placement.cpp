#include "widgets/editor/placement.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace paynter::widgets {

QPointF snapToGrid(QPointF point, double grid)
{
    return { std::round(point.x() / grid) * grid, std::round(point.y() / grid) * grid };
}

QPointF freeSpotNear(
    QPointF wanted, QSizeF size, const std::vector<QRectF>& occupied, double gap, double grid)
{
    const QPointF origin = snapToGrid(wanted, grid);
    auto isFree = [&](QPointF centre) {
        const QRectF rect(centre - QPointF(size.width() / 2 + gap, size.height() / 2 + gap),
            QSizeF(size.width() + 2 * gap, size.height() + 2 * gap));
        return std::none_of(
            occupied.begin(), occupied.end(), [&](const QRectF& r) { return r.intersects(rect); });
    };
    // Square rings of grid points around the wanted point, nearest candidate of the first
    // ring that has one (a ring's points are all about as far as each other).
    constexpr int kMaxRings = 400;
    for (int ring = 0; ring <= kMaxRings; ++ring) {
        std::optional<QPointF> best;
        double bestDistance = 0;
        auto consider = [&](int i, int j) {
            const QPointF candidate = origin + QPointF(i * grid, j * grid);
            const double distance = std::hypot(candidate.x() - wanted.x(), candidate.y() - wanted.y());
            if ((!best || distance < bestDistance) && isFree(candidate)) {
                best = candidate;
                bestDistance = distance;
            }
        };
        for (int i = -ring; i <= ring; ++i) {
            consider(i, -ring);
            if (ring > 0)
                consider(i, ring);
        }
        for (int j = -ring + 1; j <= ring - 1; ++j) {
            consider(-ring, j);
            consider(ring, j);
        }
        if (best)
            return *best;
    }
    return origin; // a canvas full for 4,000 px around: overlap rather than fail
}

} // namespace paynter::widgets
