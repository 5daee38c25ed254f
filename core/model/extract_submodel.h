#pragma once
// Making a submodel from a selection (the editor's Edit > Make submodel from selection): the
// chosen elements of the main graph and the bonds between them become a new local
// definition (Project::submodels), and one instance of it takes their place, so that the
// flattened model, and with it every simulation, is the one it was.
//
//  - A bond that crosses the selection border stays in the main graph, now ending at a
//    power port of the instance; the port leads to the inner element the bond reached (a
//    junction, a one- or two-port whose port has no other bond, or a nested instance's
//    port). Ports are named after that element ("C1", "TF1_p2", "J1_2" for a second bond
//    into J1).
//  - A signal read across the border becomes a port: an outer block read inside is an
//    input port (a constant block of the block's name inside, replaced by the outer signal
//    when flattened), an inner block read outside an output port.
//  - The global parameters the moved elements use (and those these use) are copied into
//    the definition as its defaults, and the instance overrides each with the global of the
//    same name, so the parameter table still drives the moved elements.
//  - Whatever outside names a moved element or bond (outputs "C1.e", sensors, expressions
//    "C1.C", experiments' overrides) is rewritten to the flattened name "sub.C1".
//
// Refused, with a diagnostic naming the element: an empty selection, an invalid or taken
// definition name, an element that is not in the main graph, a signal between an
// instance and the other side of the border, a sensor inside that measures something
// outside, and the project's own ports leading to a moved element.
#include "core/model/project.h"
#include "core/util/result.h"

#include <utility>
#include <vector>

namespace paynter {

struct SubmodelExtraction {
    Project project; // with the new definition and its instance
    ElementId instance; // the instance in project.graph
    // What the moved elements are called outside now ("C1" -> "sub.C1"), for the editor's
    // own references (its sliders in Project::ui).
    std::vector<std::pair<QString, QString>> renamed;
};

// `instanceId` is the id the instance gets (the document's next id); invalid = the graph's next.
Result<SubmodelExtraction> extractSubmodel(const Project& project, const std::vector<ElementId>& selection,
    const QString& definitionName, ElementId instanceId = {});

} // namespace paynter
