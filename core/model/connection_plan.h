#pragma once
// What the editor's drag from one element to another makes: a power bond (which port of each
// end it takes) or a signal connection (which input it feeds). Decided here, not in the
// canvas, so the rules are tested without a window and every refusal is a message naming the
// element and its port.
//
// Power bonds: power flows from the drag's start to its end. A one-port or a junction has the
// port "p"; a two-port takes power in at p1 and gives it out at p2, so by default the drag's
// start takes p2 and its end p1, or the other port where that one is bonded; a submodel
// instance offers its definition's power ports, the first free one by default. A port asked
// for by name (the user grabbed it) is used or refused, never swapped. Junctions, and instance
// ports that lead to an inner junction, take any number of bonds; every other port one.
//
// Signals: the drag's start must give a signal (a block with an output, a sensor, an instance
// with an output port) and its end take one (a modulated source or two-port, a block with
// inputs, an instance with an input port); a full input list is refused.
#include "core/model/project.h"
#include "core/util/result.h"

#include <functional>
#include <optional>

namespace paynter {

// The definition an instance element uses (local or from the library), or nullopt when it
// cannot be found; the editor resolves library components, the core does no file access.
using DefinitionLookup = std::function<std::optional<SubmodelDefinition>(const Element& instance)>;

// A local definition, or nullopt (a library reference or an unknown name).
std::optional<SubmodelDefinition> localDefinition(const Project& project, const Element& instance);

// The power ports of an element: "p"; "p1", "p2"; or an instance's power ports.
QStringList powerPorts(const Element& element, const DefinitionLookup& definitions);

// True if a drag from `from` to `to` draws a signal connection rather than a bond.
bool isSignalConnection(const Element& from, const Element& to);

// The bond a drag makes in `graph`; fromPort/toPort "" = choose.
Result<Bond> planBond(const Graph& graph, ElementId from, const QString& fromPort, ElementId to,
    const QString& toPort, const DefinitionLookup& definitions);

// The inputs of `to` after the signal of `from` is connected to it.
Result<std::vector<ElementId>> planSignal(
    const Graph& graph, ElementId from, ElementId to, const DefinitionLookup& definitions);

} // namespace paynter
