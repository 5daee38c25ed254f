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
// inputs, an instance with an input port); a full input list is refused. A signal from an
// instance reads the output port the drag starts at (kept in the reader's "inputK" setting,
// as the file format has it), which may be left out when the instance has one output.
#include "core/model/project.h"
#include "core/util/result.h"

#include <functional>
#include <optional>

namespace paynter {

// The definition an instance element uses (local or from the library), or nullptr when it
// cannot be found; the editor resolves library components, the core does no file access. The
// definition is the lookup's own (the project's, or a cache's), not a copy: lookups run for
// every signal end at every repaint, and a definition holds a whole graph. It stays valid
// while the project and the lookup's cache are unchanged.
using DefinitionLookup = std::function<const SubmodelDefinition*(const Element& instance)>;

// A local definition, or nullptr (a library reference or an unknown name).
const SubmodelDefinition* localDefinition(const Project& project, const Element& instance);

// The power ports of an element: "p"; "p1", "p2"; or an instance's power ports.
QStringList powerPorts(const Element& element, const DefinitionLookup& definitions);

// True if a drag from `from` (at `fromPort`, "" = its outline) to `to` draws a signal
// connection rather than a bond: one end is a signal block, or an instance's signal port, or an
// instance with signal ports only.
bool isSignalConnection(const Element& from, const QString& fromPort, const Element& to,
    const QString& toPort, const DefinitionLookup& definitions);

// The bond a drag makes in `graph`; fromPort/toPort "" = choose.
Result<Bond> planBond(const Graph& graph, ElementId from, const QString& fromPort, ElementId to,
    const QString& toPort, const DefinitionLookup& definitions);

// The signal inputs of `to` after the drawn signal is connected: its inputs with the new one
// last, and the instance output each reads (Element::setInputs).
struct SignalPlan {
    std::vector<ElementId> inputs;
    std::vector<QString> sourcePorts;
};

// fromPort: the output of an instance `from` ("" = its only one); toPort: the input of an
// instance `to` ("" = the next free one; its inputs are fed in the order of its ports).
Result<SignalPlan> planSignal(const Graph& graph, ElementId from, const QString& fromPort, ElementId to,
    const QString& toPort, const DefinitionLookup& definitions);

// A signal connection: input `input` (0-based) of element `consumer`, read from
// consumer.inputs[input].
struct SignalRef {
    ElementId consumer;
    int input = 0;
    auto operator<=>(const SignalRef&) const = default;
};

// Where signal input k of `consumer` is drawn: the output port of its source when that is an
// instance, and the consumer's input port when it is one ("" for plain elements).
struct SignalEnds {
    QString sourcePort;
    QString inputPort;
};
SignalEnds signalEnds(
    const Graph& graph, const Element& consumer, std::size_t k, const DefinitionLookup& definitions);

} // namespace paynter
