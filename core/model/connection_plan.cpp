#include "core/model/connection_plan.h"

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

    int inputPortCount(const Element& element, const DefinitionLookup& definitions)
    {
        if (!isSubmodelInstance(element.kind))
            return kindInfo(element.kind).signalInputs;
        const auto definition = definitions ? definitions(element) : std::nullopt;
        if (!definition)
            return 0;
        return static_cast<int>(std::count_if(definition->ports.begin(), definition->ports.end(),
            [](const SubmodelPort& p) { return p.kind == PortKind::Input; }));
    }

    bool givesSignal(const Element& element, const DefinitionLookup& definitions)
    {
        if (!isSubmodelInstance(element.kind))
            return kindInfo(element.kind).hasSignalOutput;
        const auto definition = definitions ? definitions(element) : std::nullopt;
        return definition
            && std::any_of(definition->ports.begin(), definition->ports.end(),
                [](const SubmodelPort& p) { return p.kind == PortKind::Output; });
    }

} // namespace

std::optional<SubmodelDefinition> localDefinition(const Project& project, const Element& instance)
{
    const SubmodelDefinition* definition = project.submodel(instance.settings.value(kDefinitionSetting));
    return definition ? std::optional(*definition) : std::nullopt;
}

QStringList powerPorts(const Element& element, const DefinitionLookup& definitions)
{
    if (!isSubmodelInstance(element.kind))
        return portNames(element.kind);
    QStringList ports;
    if (const auto definition = definitions ? definitions(element) : std::nullopt)
        for (const SubmodelPort& port : definition->ports)
            if (port.kind == PortKind::Power)
                ports << port.name;
    return ports;
}

bool isSignalConnection(const Element& from, const Element& to)
{
    return isSignalBlock(from.kind) || isSignalBlock(to.kind);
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

Result<std::vector<ElementId>> planSignal(
    const Graph& graph, ElementId fromId, ElementId toId, const DefinitionLookup& definitions)
{
    using R = Result<std::vector<ElementId>>;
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
    if (std::find(to->inputs.begin(), to->inputs.end(), fromId) != to->inputs.end())
        return R::failure(where(*to), QStringLiteral("reads '%1' already").arg(from->name));
    if (inputs > 0 && static_cast<int>(to->inputs.size()) >= inputs)
        return R::failure(where(*to),
            QStringLiteral("every signal input is connected already (%1 of %1); delete one first")
                .arg(inputs));
    std::vector<ElementId> result = to->inputs;
    result.push_back(fromId);
    return result;
}

} // namespace paynter
