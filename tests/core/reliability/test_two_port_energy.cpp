// Property test, extending test_energy_balance (junction trees of C, I, R and one source)
// to the valid random trees of random_graphs.h: links through transformers and gyrators
// (which must neither create nor lose power), one or two sources, modulated sources driven
// by a sine block. Stored energy at the end equals what the sources delivered minus what
// the resistors dissipated, each power integrated by the model itself (sensor -> product ->
// gain -> integrator), so the check does not depend on the output grid.
#include "core/experiment/compiled_model.h"
#include "core/experiment/transient.h"
#include "core/kinds/run_experiment.h"
#include "core/reliability/random_graphs.h"
#include "support/project_support.h"

#include <QTest>

using namespace paynter;

namespace {

struct Accounting {
    QStringList delivered; // integrators of source power
    QStringList dissipated; // integrators of resistor power
};

// For every source and resistor, integrates the power it delivers (sources) or absorbs
// (resistors): e*f, signed by the direction of its bond.
Accounting addPowerIntegrators(Project& p)
{
    Accounting a;
    std::vector<std::pair<ElementId, Element>> originals(p.graph.elements.begin(), p.graph.elements.end());
    std::uint32_t next = p.graph.nextElementId().value;
    const auto add = [&](ElementKind kind, const QString& name, QMap<QString, QString> parameters,
                         std::vector<ElementId> inputs, QMap<QString, QString> settings) {
        Element e;
        e.id = ElementId { next++ };
        e.kind = kind;
        e.name = name;
        e.parameters = std::move(parameters);
        e.inputs = std::move(inputs);
        e.settings = std::move(settings);
        p.graph.elements[e.id] = e;
        return e.id;
    };
    for (const auto& [id, element] : originals) {
        const bool source = element.kind == ElementKind::Se || element.kind == ElementKind::Sf
            || element.kind == ElementKind::MSe || element.kind == ElementKind::MSf;
        if (!source && element.kind != ElementKind::R)
            continue;
        const auto bonds = p.graph.bondsOf(id);
        const Bond& bond = *p.graph.bond(bonds.front());
        const bool outward = bond.from.element == id;
        // A source delivers e*f when its bond points away; a resistor absorbs e*f when it points in.
        const double sign = source ? (outward ? 1.0 : -1.0) : (outward ? -1.0 : 1.0);
        const QString name = QStringLiteral("W_") + element.name;
        const ElementId e = add(ElementKind::Sensor, name + QStringLiteral("_e"), {}, {},
            { { QStringLiteral("of"), element.name },
                { QStringLiteral("quantity"), QStringLiteral("effort") } });
        const ElementId f = add(ElementKind::Sensor, name + QStringLiteral("_f"), {}, {},
            { { QStringLiteral("of"), element.name },
                { QStringLiteral("quantity"), QStringLiteral("flow") } });
        const ElementId product = add(ElementKind::Product, name + QStringLiteral("_p"), {}, { e, f }, {});
        const ElementId gain = add(ElementKind::Gain, name + QStringLiteral("_s"),
            { { QStringLiteral("k"), QString::number(sign) } }, { product }, {});
        add(ElementKind::Integrator, name, {}, { gain }, {});
        p.outputs.push_back({ name, name, QString() });
        (source ? a.delivered : a.dissipated) << name;
    }
    return a;
}

double storedEnergy(const Project& p, const ExperimentResult& r, const CompiledModel& model, std::size_t row)
{
    double energy = 0.0;
    for (const auto& [id, e] : p.graph.elements) {
        if (!isStorage(e.kind))
            continue;
        const double state = test::column(r, e.name).values[row];
        const QString parameter
            = e.name + (e.kind == ElementKind::C ? QStringLiteral(".C") : QStringLiteral(".I"));
        const double value = model.system.parameters.value(model.system.parameters.indexOf(parameter));
        energy += state * state / (2.0 * value);
    }
    return energy;
}

} // namespace

class TestTwoPortEnergy : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void treesWithTwoPortsConserveEnergy()
    {
        test::RandomGraphs random(11);
        int simulated = 0, refused = 0, withTwoPorts = 0, withModulated = 0, withTwoSources = 0;
        for (int trial = 0; trial < 300; ++trial) {
            Project p = random.tree();
            const Accounting accounting = addPowerIntegrators(p);
            auto compiled = CompiledModel::build(p);
            if (!compiled) {
                QVERIFY(!compiled.errorText().isEmpty()); // e.g. two sources in conflict
                ++refused;
                continue;
            }
            Experiment e;
            e.name = QStringLiteral("energy");
            e.stop = 1.0;
            e.outputInterval = 0.01;
            e.solver.relTol = 1e-10;
            e.solver.absTol = 1e-12;
            const auto r = runExperiment(p, e);
            QVERIFY2(r.ok(), qPrintable(r.errorText()));
            ++simulated;
            bool twoPort = false, modulated = false;
            for (const auto& [id, element] : p.graph.elements) {
                twoPort = twoPort || isTwoPort(element.kind);
                modulated = modulated || element.kind == ElementKind::MSe || element.kind == ElementKind::MSf;
            }
            withTwoPorts += twoPort ? 1 : 0;
            withModulated += modulated ? 1 : 0;
            withTwoSources += accounting.delivered.size() > 1 ? 1 : 0;

            const std::size_t last = r->independent.size() - 1;
            const double stored = storedEnergy(p, r.value(), compiled.value(), last)
                - storedEnergy(p, r.value(), compiled.value(), 0);
            double delivered = 0.0, lost = 0.0;
            for (const QString& w : accounting.delivered)
                delivered += test::column(r.value(), w).values.back();
            for (const QString& w : accounting.dissipated)
                lost += test::column(r.value(), w).values.back();
            // The error of integrated powers scales with the energy that moved, which a
            // sine source can move back and forth to end near zero: the peak stored
            // energy belongs to the scale.
            double scale = std::max(1.0, std::abs(delivered) + lost);
            for (std::size_t row = 0; row <= last; ++row)
                scale = std::max(scale, storedEnergy(p, r.value(), compiled.value(), row));
            QVERIFY2(lost >= -1e-9, "resistors must not generate energy");
            QVERIFY2(std::abs(stored - (delivered - lost)) <= 1e-6 * scale,
                qPrintable(QStringLiteral("trial %1: stored %2, delivered %3, dissipated %4")
                               .arg(trial)
                               .arg(stored)
                               .arg(delivered)
                               .arg(lost)));
        }
        qInfo("two-port energy balance: %d graphs simulated (%d with TF/GY, %d with a modulated source, %d "
              "with two "
              "sources), %d refused with a message",
            simulated, withTwoPorts, withModulated, withTwoSources, refused);
        QVERIFY(simulated >= 150);
        QVERIFY(withTwoPorts >= 30 && withModulated >= 30 && withTwoSources >= 10);
    }
};

QTEST_GUILESS_MAIN(TestTwoPortEnergy)
#include "test_two_port_energy.moc"
