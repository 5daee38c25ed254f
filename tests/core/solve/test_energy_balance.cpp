// Property test: on many random bond graphs (trees of 0- and 1-junctions with C, I, R
// and a source, random bond directions), stored energy at the end equals the energy the
// source delivered minus what the resistors dissipated. The powers are integrated by the
// model itself (sensor -> product -> integrator blocks), so the check is independent of
// the output grid. Graphs include derivative causality and algebraic loops.
#include "core/experiment/transient.h"
#include "core/io/project_format.h"
#include "core/kinds/run_experiment.h"

#include "support/project_support.h"
#include <QFile>

#include <QTest>

#include <random>

using namespace paynter;

namespace {

struct RandomGraph {
    Project project;
    std::uint32_t nextElement = 1;
    std::uint32_t nextBond = 1;
    QStringList storageC, storageI; // element names
    QStringList powerIntegrals; // integrator names: energy delivered (+) or dissipated (-)
    QStringList dissipated;

    ElementId add(ElementKind kind, const QString& name, QMap<QString, QString> parameters = {},
        std::vector<ElementId> inputs = {}, QMap<QString, QString> settings = {})
    {
        Element e;
        e.id = ElementId { nextElement++ };
        e.kind = kind;
        e.name = name;
        e.parameters = std::move(parameters);
        e.inputs = std::move(inputs);
        e.settings = std::move(settings);
        project.graph.elements[e.id] = e;
        return e.id;
    }

    void bond(ElementId from, ElementId to)
    {
        const BondId id { nextBond++ };
        project.graph.bonds[id] = Bond { id, QString(), PortRef { from, QStringLiteral("p") },
            PortRef { to, QStringLiteral("p") } };
    }

    // Adds sensors and an integrator of e*f*sign for the element's bond.
    void integratePower(const QString& element, double sign, const QString& name)
    {
        const auto e = add(ElementKind::Sensor, name + QStringLiteral("_e"), {}, {},
            { { QStringLiteral("of"), element }, { QStringLiteral("quantity"), QStringLiteral("effort") } });
        const auto f = add(ElementKind::Sensor, name + QStringLiteral("_f"), {}, {},
            { { QStringLiteral("of"), element }, { QStringLiteral("quantity"), QStringLiteral("flow") } });
        const auto p = add(ElementKind::Product, name + QStringLiteral("_p"), {}, { e, f });
        const auto s = add(ElementKind::Gain, name + QStringLiteral("_s"),
            { { QStringLiteral("k"), QString::number(sign) } }, { p });
        add(ElementKind::Integrator, name, {}, { s });
        project.outputs.push_back({ name, name, QString() });
    }
};

RandomGraph generate(std::mt19937& rng)
{
    RandomGraph g;
    std::uniform_real_distribution<double> value(0.5, 2.0);
    std::uniform_int_distribution<int> coin(0, 1);
    const auto number = [&] { return QString::number(value(rng), 'g', 17); };
    const int junctions = std::uniform_int_distribution<int>(1, 5)(rng);
    std::vector<ElementId> js;
    for (int j = 0; j < junctions; ++j) {
        js.push_back(g.add(
            coin(rng) ? ElementKind::ZeroJunction : ElementKind::OneJunction, QStringLiteral("J%1").arg(j)));
        if (j > 0) {
            const ElementId parent = js[std::uniform_int_distribution<int>(0, j - 1)(rng)];
            coin(rng) ? g.bond(parent, js.back()) : g.bond(js.back(), parent);
        }
    }
    const bool effortSource = coin(rng);
    const QString sourceName = QStringLiteral("S");
    const ElementId source = g.add(effortSource ? ElementKind::Se : ElementKind::Sf, sourceName,
        { { effortSource ? QStringLiteral("effort") : QStringLiteral("flow"), number() } });
    const bool sourceOut = coin(rng);
    sourceOut ? g.bond(source, js[0]) : g.bond(js[0], source);
    g.integratePower(sourceName, sourceOut ? 1.0 : -1.0, QStringLiteral("W_in"));
    int count = 0;
    for (const ElementId j : js) {
        const int children = std::uniform_int_distribution<int>(1, 3)(rng);
        for (int c = 0; c < children; ++c) {
            const int kind = std::uniform_int_distribution<int>(0, 2)(rng);
            const QString name = QStringLiteral("E%1").arg(count++);
            const bool into = coin(rng);
            ElementId e;
            if (kind == 0) {
                e = g.add(ElementKind::C, name, { { QStringLiteral("C"), number() } });
                g.storageC << name;
            } else if (kind == 1) {
                e = g.add(ElementKind::I, name, { { QStringLiteral("I"), number() } });
                g.storageI << name;
            } else {
                e = g.add(ElementKind::R, name, { { QStringLiteral("R"), number() } });
                // power absorbed by R = e * (flow into R)
                g.integratePower(name, into ? 1.0 : -1.0, QStringLiteral("W_") + name);
                g.dissipated << QStringLiteral("W_") + name;
            }
            into ? g.bond(j, e) : g.bond(e, j);
        }
    }
    for (const QString& name : g.storageC + g.storageI)
        g.project.outputs.push_back({ name, name + QStringLiteral(".state"), QString() });
    return g;
}

} // namespace

class TestEnergyBalance : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void randomGraphsConserveEnergy()
    {
        std::mt19937 rng(20261212);
        int simulated = 0, refused = 0, withDerivative = 0;
        for (int trial = 0; trial < 300; ++trial) {
            RandomGraph g = generate(rng);
            auto compiled = CompiledModel::build(g.project);
            if (!compiled) {
                // Invalid random graphs are fine, but each must come with a message.
                QVERIFY(!compiled.errorText().isEmpty());
                ++refused;
                continue;
            }
            withDerivative += compiled->causality.derivativeStorage.empty() ? 0 : 1;
            Experiment e;
            e.name = QStringLiteral("energy");
            e.stop = 2.0;
            e.outputInterval = 0.5;
            e.solver.relTol = 1e-10;
            e.solver.absTol = 1e-12;
            auto r = runExperiment(g.project, e);
            QVERIFY2(r.ok(), qPrintable(r.errorText()));
            ++simulated;
            const auto final
                = [&](const QString& name) { return test::column(r.value(), name).values.back(); };
            // Storage in derivative causality starts with the energy its constraint imposes.
            const auto storedAt = [&](std::size_t row) {
                double energy = 0.0;
                for (const QString& c : g.storageC) {
                    const double q = test::column(r.value(), c).values[row];
                    energy += q * q
                        / (2
                            * g.project.graph.elementByName(c)
                                  ->parameters.value(QStringLiteral("C"))
                                  .toDouble());
                }
                for (const QString& i : g.storageI) {
                    const double p = test::column(r.value(), i).values[row];
                    energy += p * p
                        / (2
                            * g.project.graph.elementByName(i)
                                  ->parameters.value(QStringLiteral("I"))
                                  .toDouble());
                }
                return energy;
            };
            const double stored = storedAt(r->independent.size() - 1) - storedAt(0);
            double lost = 0.0;
            for (const QString& w : g.dissipated)
                lost += final(w);
            const double delivered = final(QStringLiteral("W_in"));
            QVERIFY2(lost >= -1e-9, "resistors must not generate energy");
            if (std::abs(stored - (delivered - lost)) > 1e-6 * std::max(1.0, std::abs(delivered))
                && qEnvironmentVariableIsSet("PAYNTER_DUMP")) {
                QFile dump(QStringLiteral("/tmp/energy-trial.bgproj"));
                if (dump.open(QIODevice::WriteOnly))
                    dump.write(io::writeProject(g.project));
            }
            QVERIFY2(std::abs(stored - (delivered - lost)) <= 1e-6 * std::max(1.0, std::abs(delivered)),
                qPrintable(QStringLiteral("trial %1: stored %2, delivered %3, dissipated %4")
                               .arg(trial)
                               .arg(stored)
                               .arg(delivered)
                               .arg(lost)));
        }
        qInfo("energy balance: %d graphs simulated, %d refused with a message, %d with derivative causality",
            simulated, refused, withDerivative);
        QVERIFY(simulated >= 100);
        QVERIFY(withDerivative >= 5);
    }
};

QTEST_GUILESS_MAIN(TestEnergyBalance)
#include "test_energy_balance.moc"
