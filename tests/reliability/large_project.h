#pragma once
// A large, valid project (a long chain of junctions with storage and dissipation, every
// element with parameters) in two versions that differ throughout, for the save-kill test
// and its child process.
#include "core/model/project.h"

namespace paynter::test {

inline Project largeProject(int version, int junctions = 500)
{
    Project p;
    p.name = QStringLiteral("large project, version %1").arg(version);
    p.description = QStringLiteral("Saved over and over while being killed.");
    p.parameters
        = { { QStringLiteral("k"), QStringLiteral("%1").arg(100 + version), QStringLiteral("N/m"), {} },
              { QStringLiteral("m"), QStringLiteral("1e-3"), QStringLiteral("kg"), {} } };
    std::uint32_t nextElement = 1, nextBond = 1;
    const auto add = [&](ElementKind kind, const QString& name, QMap<QString, QString> parameters) {
        Element e;
        e.id = ElementId { nextElement++ };
        e.kind = kind;
        e.name = name;
        e.position = QPointF(10.0 * e.id.value, version);
        e.parameters = std::move(parameters);
        p.graph.elements.emplace(e.id, e);
        return e.id;
    };
    const auto bond = [&](ElementId from, ElementId to) {
        const BondId id { nextBond++ };
        p.graph.bonds.emplace(id,
            Bond {
                id, QString(), PortRef { from, QStringLiteral("p") }, PortRef { to, QStringLiteral("p") } });
    };
    ElementId previous = add(
        ElementKind::Se, QStringLiteral("source"), { { QStringLiteral("effort"), QStringLiteral("1") } });
    for (int j = 0; j < junctions; ++j) {
        const ElementId junction = add(
            j % 2 ? ElementKind::ZeroJunction : ElementKind::OneJunction, QStringLiteral("J%1").arg(j), {});
        bond(previous, junction);
        const ElementId storage = j % 2
            ? add(ElementKind::C, QStringLiteral("C%1").arg(j),
                { { QStringLiteral("C"), QStringLiteral("1/k*%1").arg(j + version) } })
            : add(ElementKind::I, QStringLiteral("I%1").arg(j),
                { { QStringLiteral("I"), QStringLiteral("m*%1").arg(j + version) } });
        bond(junction, storage);
        previous = junction;
    }
    return p;
}

} // namespace paynter::test
