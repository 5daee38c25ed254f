#include "core/model/domain.h"
#include "core/util/text.h"

#include <QStringList>

#include <numeric>

namespace paynter {

namespace {

    // Bonds joined through junctions, by union-find over bond positions.
    class Clusters {
    public:
        explicit Clusters(std::size_t count)
            : m_parent(count)
        {
            std::iota(m_parent.begin(), m_parent.end(), 0);
        }
        std::size_t find(std::size_t i)
        {
            while (m_parent[i] != i) {
                m_parent[i] = m_parent[m_parent[i]];
                i = m_parent[i];
            }
            return i;
        }
        void join(std::size_t a, std::size_t b) { m_parent[find(a)] = find(b); }

    private:
        std::vector<std::size_t> m_parent;
    };

    struct Statement {
        Domain domain;
        QString element;
        bool stated; // from a setting or port, not implied by a parameter
        QString reason; // for implied ones: "its I is kg"
    };

    using text::quoted;

} // namespace

std::optional<Domain> domainFromName(const QString& name)
{
    for (const auto& info : domains::kAll)
        if (name.trimmed().compare(QLatin1String(info.name), Qt::CaseInsensitive) == 0)
            return info.domain;
    return std::nullopt;
}

QStringList domainNames()
{
    QStringList names;
    for (const auto& info : domains::kAll)
        names << QLatin1String(info.name);
    return names;
}

std::vector<Domain> domainsWith(units::Dimension (DomainInfo::*which)() const, const units::Dimension& d)
{
    std::vector<Domain> result;
    for (const auto& info : domains::kAll)
        if ((info.*which)() == d)
            result.push_back(info.domain);
    return result;
}

std::optional<Domain> DomainAssignment::of(BondId bond) const
{
    const auto it = bonds.find(bond);
    return it == bonds.end() ? std::nullopt : it->second;
}

namespace {

    // The bonds in id order, the bond at each element port, and the clusters of bonds joined
    // through junctions (which share one domain).
    struct DomainBondTopology {
        std::vector<BondId> bondIds;
        std::map<ElementId, std::vector<std::pair<QString, std::size_t>>> portsOf; // port name, bond position
        Clusters clusters { 0 };

        // The bond at an element's port (any port when `port` is empty).
        std::optional<std::size_t> bondAt(ElementId id, const QString& port) const
        {
            const auto ports = portsOf.find(id);
            if (ports == portsOf.end())
                return std::nullopt;
            for (const auto& [name, bond] : ports->second)
                if (port.isEmpty() || name == port)
                    return bond;
            return std::nullopt;
        }
    };

    DomainBondTopology domainBondTopology(const Graph& graph)
    {
        DomainBondTopology topology;
        std::map<BondId, std::size_t> position;
        for (const auto& [id, bond] : graph.bonds) {
            position[id] = topology.bondIds.size();
            topology.bondIds.push_back(id);
        }
        for (const auto& [id, bond] : graph.bonds) {
            topology.portsOf[bond.from.element].emplace_back(bond.from.port, position[id]);
            topology.portsOf[bond.to.element].emplace_back(bond.to.port, position[id]);
        }
        topology.clusters = Clusters(topology.bondIds.size());
        for (const auto& [id, element] : graph.elements)
            if (isJunction(element.kind)) {
                const auto& ports = topology.portsOf[id];
                for (std::size_t i = 1; i < ports.size(); ++i)
                    topology.clusters.join(ports[0].second, ports[i].second);
            }
        return topology;
    }

    using DomainStatements = std::map<std::size_t, std::vector<Statement>>; // cluster root -> statements

    // The domains elements state with their settings `domain` (`domain1`, `domain2` at the two
    // sides of a two-port), by cluster; an unknown domain name is an error.
    DomainStatements statedDomains(const Graph& graph, DomainBondTopology& topology, Diagnostics& errors)
    {
        DomainStatements statements;
        const auto state = [&](const Element& element, const QString& key, const QString& port) {
            const auto setting = element.settings.constFind(key);
            if (setting == element.settings.constEnd())
                return;
            const std::optional<Domain> domain = domainFromName(*setting);
            if (!domain) {
                errors.error(QStringLiteral("element %1").arg(quoted(element.name)),
                    QStringLiteral("setting '%1': unknown domain %2; expected one of: %3")
                        .arg(key, quoted(*setting), domainNames().join(QStringLiteral(", "))));
                return;
            }
            if (const auto bond = topology.bondAt(element.id, port))
                statements[topology.clusters.find(*bond)].push_back({ *domain, element.name, true, {} });
        };
        for (const auto& [id, element] : graph.elements) {
            if (isSignalBlock(element.kind))
                continue;
            if (isTwoPort(element.kind)) {
                const bool sided = element.settings.contains(QStringLiteral("domain1"))
                    || element.settings.contains(QStringLiteral("domain2"));
                state(element, sided ? QStringLiteral("domain1") : QStringLiteral("domain"),
                    QStringLiteral("p1"));
                state(element, sided ? QStringLiteral("domain2") : QStringLiteral("domain"),
                    QStringLiteral("p2"));
            } else {
                state(element, QStringLiteral("domain"), QString());
            }
        }
        return statements;
    }

    // Each cluster's stated domain; two different ones in a cluster are an error.
    std::map<std::size_t, Domain> decideStatedDomains(const DomainStatements& statements, Diagnostics& errors)
    {
        std::map<std::size_t, Domain> decided;
        for (const auto& [root, list] : statements) {
            for (const Statement& s : list)
                if (s.domain != list.front().domain) {
                    errors.error(QStringLiteral("element %1").arg(quoted(s.element)),
                        QStringLiteral(
                            "domain %1 conflicts with domain %2 stated by element %3; they are joined "
                            "through junctions")
                            .arg(quoted(QLatin1String(domainInfo(s.domain).name)),
                                quoted(QLatin1String(domainInfo(list.front().domain).name)),
                                quoted(list.front().element)));
                    break;
                }
            decided[root] = list.front().domain;
        }
        return decided;
    }

    // The domains that the units of one-port elements' parameters imply for clusters no element
    // states a domain for (a C of 1/k in m/N is mechanical), by cluster.
    DomainStatements domainsImpliedByUnits(const Graph& graph, DomainBondTopology& topology,
        const ParameterDimension& parameterDimension, const std::map<std::size_t, Domain>& decided)
    {
        using Which = units::Dimension (DomainInfo::*)() const;
        struct Implication {
            ElementKind kind;
            const char* parameter;
            Which which;
        };
        const Implication implications[] = {
            { ElementKind::C, "C", &DomainInfo::compliance },
            { ElementKind::C, "q0", &DomainInfo::displacement },
            { ElementKind::I, "I", &DomainInfo::inertance },
            { ElementKind::I, "p0", &DomainInfo::momentum },
            { ElementKind::R, "R", &DomainInfo::resistance },
        };
        DomainStatements implied;
        const auto imply = [&](const Element& element, const QString& parameter, std::vector<Domain> matches,
                               std::size_t root) {
            if (matches.size() != 1)
                return;
            const auto d = parameterDimension(element, parameter);
            implied[root].push_back({ matches.front(), element.name, false,
                QStringLiteral("its %1 is %2").arg(parameter, d ? units::format(*d) : QString()) });
        };
        for (const auto& entry : graph.elements) {
            // Not a structured binding: clang 14 cannot capture one in the lambda below.
            const auto& id = entry.first;
            const Element& element = entry.second;
            if (kindInfo(element.kind).ports != PortArity::OnePort)
                continue;
            const auto bond = topology.bondAt(id, QString());
            if (!bond || decided.contains(topology.clusters.find(*bond)))
                continue;
            const std::size_t root = topology.clusters.find(*bond);
            for (const auto& i : implications)
                if (i.kind == element.kind)
                    if (const auto d = parameterDimension(element, QLatin1String(i.parameter)))
                        imply(element, QLatin1String(i.parameter), domainsWith(i.which, *d), root);
            const auto sourceDimension
                = [&](const char* parameter, const units::Dimension DomainInfo::*member) {
                      const auto d = parameterDimension(element, QLatin1String(parameter));
                      if (!d)
                          return;
                      std::vector<Domain> matches;
                      for (const auto& info : domains::kAll)
                          if (info.*member == *d)
                              matches.push_back(info.domain);
                      imply(element, QLatin1String(parameter), matches, root);
                  };
            if (element.kind == ElementKind::Se)
                sourceDimension("effort", &DomainInfo::effort);
            if (element.kind == ElementKind::Sf)
                sourceDimension("flow", &DomainInfo::flow);
        }
        return implied;
    }

    // Decides the clusters whose implied domains agree; disagreeing ones are problems.
    void decideImpliedDomains(
        const DomainStatements& implied, std::map<std::size_t, Domain>& decided, Diagnostics& problems)
    {
        for (const auto& [root, list] : implied) {
            bool agree = true;
            for (const Statement& s : list)
                if (s.domain != list.front().domain) {
                    agree = false;
                    problems.error(QStringLiteral("element %1").arg(quoted(s.element)),
                        QStringLiteral(
                            "its parameters say %1 (%2) but element %3 joined to it through junctions says "
                            "%4 (%5); "
                            "one of them has the wrong unit, or state the domain with the setting 'domain'")
                            .arg(QLatin1String(domainInfo(s.domain).name), s.reason,
                                quoted(list.front().element),
                                QLatin1String(domainInfo(list.front().domain).name), list.front().reason));
                    break;
                }
            if (agree)
                decided[root] = list.front().domain;
        }
    }

    // Every bond's domain (its cluster's, or none), and a note per cluster left without one.
    void assignClusterDomains(const Graph& graph, DomainBondTopology& topology,
        const std::map<std::size_t, Domain>& decided, DomainAssignment& result)
    {
        std::map<std::size_t, QStringList> unresolved;
        for (std::size_t i = 0; i < topology.bondIds.size(); ++i) {
            const std::size_t root = topology.clusters.find(i);
            const auto found = decided.find(root);
            result.bonds[topology.bondIds[i]]
                = found == decided.end() ? std::nullopt : std::optional<Domain>(found->second);
            if (found == decided.end()) {
                const Bond& bond = graph.bonds.at(topology.bondIds[i]);
                for (ElementId end : { bond.from.element, bond.to.element })
                    if (const Element* e = graph.element(end); e && !unresolved[root].contains(e->name))
                        unresolved[root] << e->name;
            }
        }
        for (auto& [root, names] : unresolved) {
            const QString first = names.front();
            QStringList shown = names.mid(0, 4);
            if (names.size() > 4)
                shown << QStringLiteral("...");
            result.notes.warning(QStringLiteral("element %1").arg(quoted(first)),
                QStringLiteral(
                    "the domain of the bonds joining %1 is neither stated nor implied by units; treated as "
                    "generic and not checked (state it with the setting 'domain')")
                    .arg(shown.join(QStringLiteral(", "))));
        }
    }

} // namespace

Result<DomainAssignment> assignDomains(const Graph& graph, const ParameterDimension& parameterDimension)
{
    DomainBondTopology topology = domainBondTopology(graph);
    Diagnostics errors;
    const DomainStatements statements = statedDomains(graph, topology, errors);
    if (errors.hasErrors())
        return errors;
    std::map<std::size_t, Domain> decided = decideStatedDomains(statements, errors);
    if (errors.hasErrors())
        return errors;
    DomainAssignment result;
    if (parameterDimension)
        decideImpliedDomains(
            domainsImpliedByUnits(graph, topology, parameterDimension, decided), decided, result.problems);
    assignClusterDomains(graph, topology, decided, result);
    return result;
}

} // namespace paynter
