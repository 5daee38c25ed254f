#include "core/model/connection_plan.h"

#include "core/util/text.h"

#include <algorithm>

namespace paynter {

namespace {

    Subject where(const Element& e)
    {
        return Subject::element(e.name);
    }

    const SubmodelPort* portNamed(const SubmodelDefinition& definition, const QString& name, PortKind kind)
    {
        const SubmodelPort* port = definition.port(name);
        return port && port->kind == kind ? port : nullptr;
    }

    // Whether the port takes any number of bonds: a junction's, or an instance port that
    // leads to an inner junction.
    bool takesMany(const Element& element, const QString& port, const DefinitionLookup& definitions)
    {
        if (isJunction(element.kind))
            return true;
        if (!isSubmodelInstance(element.kind) || !definitions)
            return false;
        const auto definition = definitions(element);
        const SubmodelPort* p = definition ? portNamed(*definition, port, PortKind::Power) : nullptr;
        const Element* inner = p ? definition->graph.elementByName(p->element) : nullptr;
        return inner && isJunction(inner->kind);
    }

    bool bonded(const Graph& graph, ElementId id, const QString& port)
    {
        return std::any_of(graph.bonds.begin(), graph.bonds.end(), [&](const auto& entry) {
            const Bond& b = entry.second;
            return (b.from.element == id && b.from.port == port) || (b.to.element == id && b.to.port == port);
        });
    }

    // The port the drag's `outgoing` end (its start) or incoming end takes, or why none.
    Result<QString> choosePort(const Graph& graph, const Element& element, const QString& asked,
        bool outgoing, const DefinitionLookup& definitions)
    {
        const QStringList ports = powerPorts(element, definitions);
        if (ports.isEmpty())
            return Result<QString>::failure(where(element),
                isSignalBlock(element.kind)
                    ? QStringLiteral("a signal block has no power port; draw a signal connection instead")
                    : QStringLiteral("has no power port (is its submodel definition found?)"));
        auto free = [&](const QString& port) {
            return takesMany(element, port, definitions) || !bonded(graph, element.id, port);
        };
        if (!asked.isEmpty()) {
            if (!ports.contains(asked))
                return Result<QString>::failure(where(element),
                    QStringLiteral("has no power port '%1' (ports: %2)")
                        .arg(asked, ports.join(QStringLiteral(", "))));
            if (!free(asked))
                return Result<QString>::failure(where(element),
                    QStringLiteral(
                        "port '%1' is bonded already; a port takes one bond (a junction any number)")
                        .arg(asked));
            return asked;
        }
        QStringList order = ports;
        if (isTwoPort(element.kind) && outgoing)
            std::reverse(order.begin(), order.end()); // power leaves a two-port at p2
        for (const QString& port : order)
            if (free(port))
                return port;
        return Result<QString>::failure(where(element),
            ports.size() == 1 ? QStringLiteral("is bonded already: a one-port takes one bond")
                              : QStringLiteral("every power port (%1) is bonded already")
                                    .arg(ports.join(QStringLiteral(", "))));
    }

    QStringList instancePorts(const Element& element, const DefinitionLookup& definitions, PortKind kind)
    {
        QStringList names;
        if (const auto definition = definitions ? definitions(element) : nullptr)
            for (const SubmodelPort& port : definition->ports)
                if (port.kind == kind)
                    names << port.name;
        return names;
    }

    int inputPortCount(const Element& element, const DefinitionLookup& definitions)
    {
        if (!isSubmodelInstance(element.kind))
            return kindInfo(element.kind).signalInputs;
        return static_cast<int>(instancePorts(element, definitions, PortKind::Input).size());
    }

    bool givesSignal(const Element& element, const DefinitionLookup& definitions)
    {
        if (!isSubmodelInstance(element.kind))
            return kindInfo(element.kind).hasSignalOutput;
        return !instancePorts(element, definitions, PortKind::Output).isEmpty();
    }

    // The instance output a signal from `from` reads: the one asked for, or its only one.
    Result<QString> chooseSourcePort(
        const Element& from, const QString& asked, const DefinitionLookup& definitions)
    {
        if (!isSubmodelInstance(from.kind))
            return QString();
        const QStringList outputs = instancePorts(from, definitions, PortKind::Output);
        if (asked.isEmpty()) {
            if (outputs.size() == 1)
                return outputs.front();
            return Result<QString>::failure(where(from),
                QStringLiteral("has the outputs %1: start the signal at one of them")
                    .arg(outputs.join(QStringLiteral(", "))));
        }
        if (!outputs.contains(asked))
            return Result<QString>::failure(where(from),
                QStringLiteral("has no output '%1' (outputs: %2)").arg(asked, text::listOrNone(outputs)));
        return asked;
    }

} // namespace

const SubmodelDefinition* localDefinition(const Project& project, const Element& instance)
{
    return project.submodel(instance.settings.value(kDefinitionSetting));
}

QStringList powerPorts(const Element& element, const DefinitionLookup& definitions)
{
    if (!isSubmodelInstance(element.kind))
        return portNames(element.kind);
    return instancePorts(element, definitions, PortKind::Power);
}

bool isSignalConnection(const Element& from, const QString& fromPort, const Element& to,
    const QString& toPort, const DefinitionLookup& definitions)
{
    if (isSignalBlock(from.kind) || isSignalBlock(to.kind))
        return true;
    // An instance's signal port, or an instance with signal ports only.
    auto signalOnly = [&](const Element& e, const QString& port, PortKind kind) {
        if (!isSubmodelInstance(e.kind))
            return false;
        if (!port.isEmpty())
            return instancePorts(e, definitions, kind).contains(port);
        return powerPorts(e, definitions).isEmpty() && !instancePorts(e, definitions, kind).isEmpty();
    };
    return signalOnly(from, fromPort, PortKind::Output) || signalOnly(to, toPort, PortKind::Input);
}

Result<Bond> planBond(const Graph& graph, ElementId fromId, const QString& fromPort, ElementId toId,
    const QString& toPort, const DefinitionLookup& definitions)
{
    const Element* from = graph.element(fromId);
    const Element* to = graph.element(toId);
    if (!from || !to)
        return Result<Bond>::failure(Subject {}, QStringLiteral("a bond needs an element at each end"));
    if (fromId == toId)
        return Result<Bond>::failure(where(*from), QStringLiteral("cannot be bonded to itself"));
    auto start = choosePort(graph, *from, fromPort, true, definitions);
    if (!start)
        return start.errors();
    auto end = choosePort(graph, *to, toPort, false, definitions);
    if (!end)
        return end.errors();
    Bond bond;
    bond.from = { fromId, start.value() };
    bond.to = { toId, end.value() };
    return bond;
}

Result<SignalPlan> planSignal(const Graph& graph, ElementId fromId, const QString& fromPort, ElementId toId,
    const QString& toPort, const DefinitionLookup& definitions)
{
    using R = Result<SignalPlan>;
    const Element* from = graph.element(fromId);
    const Element* to = graph.element(toId);
    if (!from || !to)
        return R::failure(Subject {}, QStringLiteral("a signal connection needs an element at each end"));
    if (fromId == toId)
        return R::failure(where(*from), QStringLiteral("cannot feed its own input"));
    if (!givesSignal(*from, definitions))
        return R::failure(
            where(*from), QStringLiteral("a %1 gives no signal").arg(kindInfo(from->kind).displayName));
    const int inputs = inputPortCount(*to, definitions);
    if (inputs == 0)
        return R::failure(
            where(*to), QStringLiteral("a %1 takes no signal input").arg(kindInfo(to->kind).displayName));
    auto sourcePort = chooseSourcePort(*from, fromPort, definitions);
    if (!sourcePort)
        return sourcePort.errors();
    std::vector<QString> ports = to->inputSourcePorts();
    for (std::size_t k = 0; k < to->inputs.size(); ++k)
        if (to->inputs[k] == fromId && ports[k] == sourcePort.value())
            return R::failure(where(*to),
                sourcePort->isEmpty() ? QStringLiteral("reads '%1' already").arg(from->name)
                                      : QStringLiteral("reads '%1.%2' already").arg(from->name, *sourcePort));
    if (inputs > 0 && static_cast<int>(to->inputs.size()) >= inputs)
        return R::failure(where(*to),
            QStringLiteral("every signal input is connected already (%1 of %1); delete one first")
                .arg(inputs));
    if (isSubmodelInstance(to->kind) && !toPort.isEmpty()) {
        // An instance's inputs are read in the order of its ports, so the next one is fed.
        const QStringList names = instancePorts(*to, definitions, PortKind::Input);
        if (!names.contains(toPort))
            return R::failure(where(*to),
                QStringLiteral("has no input '%1' (inputs: %2)")
                    .arg(toPort, names.join(QStringLiteral(", "))));
        const QString next = names[static_cast<qsizetype>(to->inputs.size())];
        if (toPort != next)
            return R::failure(where(*to),
                QStringLiteral("input '%1' is %2; its inputs are connected in order, and the next is '%3'")
                    .arg(toPort,
                        names.indexOf(toPort) < static_cast<qsizetype>(to->inputs.size())
                            ? QStringLiteral("connected already")
                            : QStringLiteral("not next"),
                        next));
    }
    SignalPlan plan;
    plan.inputs = to->inputs;
    plan.inputs.push_back(fromId);
    ports.push_back(sourcePort.value());
    plan.sourcePorts = std::move(ports);
    return plan;
}

SignalEnds signalEnds(
    const Graph& graph, const Element& consumer, std::size_t k, const DefinitionLookup& definitions)
{
    SignalEnds ends;
    if (k >= consumer.inputs.size())
        return ends;
    if (const Element* source = graph.element(consumer.inputs[k]);
        source && isSubmodelInstance(source->kind)) {
        ends.sourcePort = consumer.settings.value(inputSourcePortKey(k));
        if (ends.sourcePort.isEmpty())
            if (const QStringList outputs = instancePorts(*source, definitions, PortKind::Output);
                outputs.size() == 1)
                ends.sourcePort = outputs.front();
    }
    if (isSubmodelInstance(consumer.kind))
        if (const QStringList inputs = instancePorts(consumer, definitions, PortKind::Input);
            static_cast<qsizetype>(k) < inputs.size())
            ends.inputPort = inputs[static_cast<qsizetype>(k)];
    return ends;
}

} // namespace paynter
