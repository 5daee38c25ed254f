#include "widgets/editor/alignment.h"

namespace paynter::widgets {

std::vector<ElementMove> alignmentMoves(const std::vector<PlacedSymbol>& symbols, Alignment how)
{
    std::vector<ElementMove> moves;
    if (symbols.size() < 2)
        return moves;
    const QRectF anchor = symbols.front().symbol;
    for (std::size_t i = 1; i < symbols.size(); ++i) {
        const PlacedSymbol& s = symbols[i];
        QPointF shift;
        switch (how) {
        case Alignment::Left:
            shift.setX(anchor.left() - s.symbol.left());
            break;
        case Alignment::HorizontalCentre:
            shift.setX(anchor.center().x() - s.symbol.center().x());
            break;
        case Alignment::Right:
            shift.setX(anchor.right() - s.symbol.right());
            break;
        case Alignment::Top:
            shift.setY(anchor.top() - s.symbol.top());
            break;
        case Alignment::VerticalCentre:
            shift.setY(anchor.center().y() - s.symbol.center().y());
            break;
        case Alignment::Bottom:
            shift.setY(anchor.bottom() - s.symbol.bottom());
            break;
        }
        if (!shift.isNull())
            moves.push_back({ s.element, s.position, s.position + shift });
    }
    return moves;
}

} // namespace paynter::widgets
