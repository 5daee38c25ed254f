#include "chain_model.h"

namespace paynter::bench {

namespace {

    std::uint32_t junctionId(int module)
    {
        return 3 + 5 * static_cast<std::uint32_t>(module);
    } // 1-junction
    std::uint32_t zeroId(int module)
    {
        return junctionId(module) + 3;
    }
    std::uint32_t springId(int module)
    {
        return junctionId(module) + 4;
    }

} // namespace

Project chainProject(int modules, bool withLastBond)
{
    Project p;
    p.name = QStringLiteral("Chain of %1 mass-spring-damper modules").arg(modules);
    p.parameters = {
        { QStringLiteral("m"), QStringLiteral("1"), QStringLiteral("kg"),
            QStringLiteral("mass of each module") },
        { QStringLiteral("k"), QStringLiteral("100"), QStringLiteral("N/m"),
            QStringLiteral("spring of each module") },
        { QStringLiteral("b"), QStringLiteral("2"), QStringLiteral("N*s/m"),
            QStringLiteral("damper of each module") },
        { QStringLiteral("F0"), QStringLiteral("1"), QStringLiteral("N"), QStringLiteral("step force") },
    };
    const auto add
        = [&](std::uint32_t id, ElementKind kind, const QString& name, double x, double y) -> Element& {
        Element e;
        e.id = ElementId { id };
        e.kind = kind;
        e.name = name;
        e.position = QPointF(x, y);
        return p.graph.elements[e.id] = e;
    };
    add(1, ElementKind::Step, QStringLiteral("force"), -200, 0).parameters
        = { { QStringLiteral("amplitude"), QStringLiteral("F0") } };
    add(2, ElementKind::MSe, QStringLiteral("F"), -100, 0).inputs = { ElementId { 1 } };
    std::uint32_t bondId = 1;
    const auto bond = [&](std::uint32_t from, std::uint32_t to) {
        Bond b;
        b.id = BondId { bondId++ };
        b.from = { ElementId { from }, QStringLiteral("p") };
        b.to = { ElementId { to }, QStringLiteral("p") };
        p.graph.bonds[b.id] = b;
    };
    for (int i = 0; i < modules; ++i) {
        const double x = 200.0 * i;
        const QString n = QString::number(i + 1);
        add(junctionId(i), ElementKind::OneJunction, QStringLiteral("v") + n, x, 0);
        add(junctionId(i) + 1, ElementKind::I, QStringLiteral("m") + n, x, -80).parameters
            = { { QStringLiteral("I"), QStringLiteral("m") } };
        add(junctionId(i) + 2, ElementKind::R, QStringLiteral("b") + n, x, 80).parameters
            = { { QStringLiteral("R"), QStringLiteral("b") } };
        add(zeroId(i), ElementKind::ZeroJunction, QStringLiteral("s") + n, x + 100, 0);
        add(springId(i), ElementKind::C, QStringLiteral("k") + n, x + 100, -80).parameters
            = { { QStringLiteral("C"), QStringLiteral("1/k") } };
        bond(i == 0 ? 2 : zeroId(i - 1), junctionId(i));
        bond(junctionId(i), junctionId(i) + 1);
        bond(junctionId(i), junctionId(i) + 2);
        bond(junctionId(i), zeroId(i));
        if (withLastBond || i + 1 < modules)
            bond(zeroId(i), springId(i));
    }
    const QString last = QString::number(modules);
    p.outputs = {
        { QStringLiteral("v_first"), QStringLiteral("m1.f"), QStringLiteral("m/s") },
        { QStringLiteral("x_last"), QStringLiteral("k") + last + QStringLiteral(".state"),
            QStringLiteral("mm") },
    };
    Experiment e;
    e.name = QStringLiteral("sim");
    e.description
        = QStringLiteral("1 s after a step force, CVODE BDF with the automatic (banded) linear solver");
    e.start = 0.0;
    e.stop = 1.0;
    e.outputInterval = 0.01;
    e.solver.method = SolverMethod::Bdf;
    e.solver.linearSolver = LinearSolverKind::Auto;
    p.experiments = { e };
    return p;
}

Bond lastChainBond(int modules)
{
    Bond b; // no id: the Document assigns a fresh one
    b.from = { ElementId { zeroId(modules - 1) }, QStringLiteral("p") };
    b.to = { ElementId { springId(modules - 1) }, QStringLiteral("p") };
    return b;
}

} // namespace paynter::bench
