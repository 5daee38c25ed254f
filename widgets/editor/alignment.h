#pragma once
// Lining symbols up (Edit > Align): every selected symbol moves to the edge or centre line
// of the first one selected, the anchor, as in drawing programs; one move per symbol that
// is not there yet.
#include "widgets/editor/edit_commands.h"

#include <QRectF>

#include <vector>

namespace paynter::widgets {

enum class Alignment { Left, HorizontalCentre, Right, Top, VerticalCentre, Bottom };

struct PlacedSymbol {
    ElementId element;
    QPointF position; // the element's position
    QRectF symbol; // its symbol's rect in the scene
};

// `symbols` in selection order (the first is the anchor and does not move).
std::vector<ElementMove> alignmentMoves(const std::vector<PlacedSymbol>& symbols, Alignment how);

} // namespace paynter::widgets
