#pragma once
// Part of a graph taken out and put back: the editor's copy, cut, paste and duplicate. A
// fragment is a project of its own (so the clipboard carries ordinary project JSON, which
// another window or a text editor can read): the chosen elements, the bonds between them,
// and the submodel definitions their instances use.
#include "core/model/project.h"

#include <QPointF>

#include <vector>

namespace paynter {

Project fragmentOf(const Project& project, const std::vector<ElementId>& elements);

// What pasting a fragment into `target` adds: the fragment's elements with new ids (after
// the target's), names made unique as a user would ("C1" becomes "C2", "pump" "pump_2"),
// positions moved by `offset`; bonds, signal inputs and sensors' "of" mapped to the new
// elements; inputs from elements outside the fragment dropped. Instances of a definition
// the target does not have are left out, each with a note.
struct PastePlan {
    std::vector<Element> elements;
    std::vector<Bond> bonds;
    QStringList notes;
};
// `firstElement` and `firstBond` are the ids the target gives out next (Document never reuses one).
PastePlan planPaste(
    const Project& target, const Project& fragment, QPointF offset, ElementId firstElement, BondId firstBond);

} // namespace paynter
