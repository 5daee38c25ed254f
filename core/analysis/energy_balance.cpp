#include "core/analysis/energy_balance.h"
#include "core/util/numbers.h"

#include "core/analysis/parallel_children.h"
#include "core/model/element_kind.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace paynter::analysis {

namespace {

    EnergyRole roleOf(ElementKind kind)
    {
        switch (kind) {
        case ElementKind::Se:
        case ElementKind::Sf:
        case ElementKind::MSe:
        case ElementKind::MSf:
            return EnergyRole::Source;
        case ElementKind::C:
        case ElementKind::I:
            return EnergyRole::Storage;
        case ElementKind::R:
            return EnergyRole::Dissipator;
        case ElementKind::TF:
        case ElementKind::MTF:
        case ElementKind::GY:
        case ElementKind::MGY:
        case ElementKind::ZeroJunction:
        case ElementKind::OneJunction:
        case ElementKind::Constant:
        case ElementKind::Step:
        case ElementKind::Ramp:
        case ElementKind::Sine:
        case ElementKind::CycloidalStep:
        case ElementKind::Chirp:
        case ElementKind::Table:
        case ElementKind::Gain:
        case ElementKind::Sum:
        case ElementKind::Product:
        case ElementKind::Integrator:
        case ElementKind::Sensor:
        case ElementKind::Submodel:
            return EnergyRole::Conserving;
        }
        return EnergyRole::Conserving;
    }

    // Running integral of `values` by the trapezoid rule (for the replay's colours).
    std::vector<double> cumulative(const std::vector<double>& times, const std::vector<double>& values)
    {
        std::vector<double> sum(values.size(), 0.0);
        for (std::size_t i = 1; i < values.size(); ++i)
            sum[i] = sum[i - 1] + 0.5 * (times[i] - times[i - 1]) * (values[i] + values[i - 1]);
        return sum;
    }

    Metric joule(const QString& name, double value)
    {
        return { .name = name, .value = value, .unit = QStringLiteral("J") };
    }

} // namespace

double integrate(const std::vector<double>& times, const std::vector<double>& values)
{
    const std::size_t n = std::min(times.size(), values.size());
    double sum = 0.0;
    std::size_t i = 0;
    for (; i + 2 < n; i += 2) {
        // Simpson's rule on [t0, t2] with unequal halves h0, h1 (exact for quadratics; for
        // cubics when h0 = h1, as on an output grid).
        const double h0 = times[i + 1] - times[i];
        const double h1 = times[i + 2] - times[i + 1];
        if (h0 <= 0.0 || h1 <= 0.0) {
            sum += 0.5 * h0 * (values[i] + values[i + 1]) + 0.5 * h1 * (values[i + 1] + values[i + 2]);
            continue;
        }
        const double h = h0 + h1;
        sum += h / 6.0
            * ((2.0 - h1 / h0) * values[i] + h * h / (h0 * h1) * values[i + 1]
                + (2.0 - h0 / h1) * values[i + 2]);
    }
    if (i + 1 < n)
        sum += 0.5 * (times[i + 1] - times[i]) * (values[i] + values[i + 1]);
    return sum;
}

Result<EnergyBalance> computeEnergyBalance(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory)
{
    const Subject where = Subject::experiment(experiment.name);
    if (experiment.kind != QLatin1String("transient"))
        return Result<EnergyBalance>::failure(where,
            QStringLiteral("an energy balance needs a transient experiment, not '%1'").arg(experiment.kind));
    QMap<QString, QString> combined = experiment.parameters;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        combined.insert(it.key(), it.value());
    auto compiled = CompiledModel::build(project, combined, experiment.model, sourceDirectory);
    if (!compiled)
        return Result<EnergyBalance>(located(where, compiled.errors()));
    CompiledModel& model = compiled.value();
    const Graph& graph = model.flat.graph;

    // Columns: effort and flow of every bond, then the state of every storage.
    solve::SimulationRequest request;
    request.start = experiment.start;
    request.stop = experiment.stop;
    request.outputInterval = experiment.outputInterval;
    request.settings = experiment.solver;
    request.cancel = cancel;
    std::vector<BondId> bondIds;
    for (const auto& [id, bond] : graph.bonds) {
        const int e = model.system.findVariable(QStringLiteral("b%1.e").arg(id.value));
        const int f = model.system.findVariable(QStringLiteral("b%1.f").arg(id.value));
        if (e < 0 || f < 0)
            return Result<EnergyBalance>::failure(
                where, QStringLiteral("bond %1 has no effort or flow variable").arg(id.value));
        request.record.push_back(e);
        request.record.push_back(f);
        bondIds.push_back(id);
    }
    std::map<ElementId, std::size_t> stateColumn;
    for (const auto& [id, element] : graph.elements)
        if (isStorage(element.kind))
            if (const int s = model.system.findVariable(element.name + QStringLiteral(".state")); s >= 0) {
                stateColumn[id] = request.record.size();
                request.record.push_back(s);
            }
    auto run = solve::simulate(model.system, model.tape, request);
    if (!run)
        return Result<EnergyBalance>(located(where, run.errors()));

    EnergyBalance balance;
    balance.times = run->times;
    const std::size_t rows = balance.times.size();
    std::map<ElementId, std::vector<double>> powerIn; // W into each element at every time
    for (std::size_t b = 0; b < bondIds.size(); ++b) {
        const Bond& bond = graph.bonds.at(bondIds[b]);
        BondPower bp;
        bp.bond = bond.id;
        bp.from = graph.element(bond.from.element) ? graph.element(bond.from.element)->name : QString();
        bp.to = graph.element(bond.to.element) ? graph.element(bond.to.element)->name : QString();
        bp.power.resize(rows);
        const auto& e = run->columns[2 * b];
        const auto& f = run->columns[2 * b + 1];
        auto& into = powerIn[bond.to.element];
        auto& outOf = powerIn[bond.from.element];
        into.resize(rows, 0.0);
        outOf.resize(rows, 0.0);
        for (std::size_t r = 0; r < rows; ++r) {
            bp.power[r] = e[r] * f[r];
            into[r] += bp.power[r];
            outOf[r] -= bp.power[r];
        }
        balance.bonds.push_back(std::move(bp));
    }

    double largestStored = 0.0;
    for (const auto& [id, element] : graph.elements) {
        if (isSignalBlock(element.kind))
            continue;
        ElementEnergy energy;
        energy.element = element.name;
        energy.type = kindInfo(element.kind).typeName;
        energy.role = roleOf(element.kind);
        std::vector<double> in = powerIn.count(id) ? powerIn[id] : std::vector<double>(rows, 0.0);
        energy.netIn = integrate(balance.times, in);
        std::vector<double> overTime(rows, 0.0);
        switch (energy.role) {
        case EnergyRole::Source: {
            energy.supplied = -energy.netIn;
            overTime = cumulative(balance.times, in);
            for (double& v : overTime)
                v = -v;
            balance.supplied += energy.supplied;
            break;
        }
        case EnergyRole::Dissipator:
            energy.dissipated = energy.netIn;
            overTime = cumulative(balance.times, in);
            balance.dissipated += energy.dissipated;
            break;
        case EnergyRole::Storage: {
            const auto bonds = graph.bondsOf(id);
            const auto column = stateColumn.find(id);
            energy.fromState
                = element.law.trimmed().isEmpty() && bonds.size() == 1 && column != stateColumn.end();
            if (!energy.fromState) {
                energy.storedStart = kNotANumber;
                energy.storedEnd = kNotANumber;
                overTime.assign(rows, kNotANumber);
                break;
            }
            // e q / 2 (C) or f p / 2 (I) from the bond's effort or flow and the state.
            const auto b = static_cast<std::size_t>(
                std::find(bondIds.begin(), bondIds.end(), bonds.front()) - bondIds.begin());
            const auto& conjugate = run->columns[2 * b + (element.kind == ElementKind::C ? 0 : 1)];
            const auto& state = run->columns[column->second];
            for (std::size_t r = 0; r < rows; ++r)
                overTime[r] = 0.5 * conjugate[r] * state[r];
            energy.storedStart = rows ? overTime.front() : 0.0;
            energy.storedEnd = rows ? overTime.back() : 0.0;
            for (double v : overTime)
                largestStored = std::max(largestStored, std::abs(v));
            balance.storedChange += energy.storedEnd - energy.storedStart;
            break;
        }
        case EnergyRole::Conserving:
            break;
        }
        balance.elements.push_back(std::move(energy));
        balance.energyOverTime.push_back(std::move(overTime));
    }
    balance.residual = balance.supplied - balance.dissipated - balance.storedChange;
    const double scale
        = std::max({ std::abs(balance.supplied), std::abs(balance.dissipated), largestStored });
    balance.relativeResidual = scale > 0.0 ? std::abs(balance.residual) / scale : 0.0;
    return balance;
}

ExperimentResult energyTable(const EnergyBalance& balance, const QString& experiment)
{
    ExperimentResult result;
    result.experiment = experiment;
    result.kind = QStringLiteral("energy");
    result.independentName = QStringLiteral("element");
    result.independentUnit = QString();
    result.labelName = QStringLiteral("name");
    OutputColumn supplied { QStringLiteral("supplied"), QStringLiteral("J"), 1.0, {} };
    OutputColumn dissipated { QStringLiteral("dissipated"), QStringLiteral("J"), 1.0, {} };
    OutputColumn start { QStringLiteral("stored_start"), QStringLiteral("J"), 1.0, {} };
    OutputColumn end { QStringLiteral("stored_end"), QStringLiteral("J"), 1.0, {} };
    OutputColumn net { QStringLiteral("net_in"), QStringLiteral("J"), 1.0, {} };
    QStringList types;
    for (std::size_t i = 0; i < balance.elements.size(); ++i) {
        const ElementEnergy& e = balance.elements[i];
        result.independent.push_back(static_cast<double>(i + 1));
        result.labels << e.element;
        types << e.type;
        supplied.values.push_back(e.role == EnergyRole::Source ? e.supplied : 0.0);
        dissipated.values.push_back(e.role == EnergyRole::Dissipator ? e.dissipated : 0.0);
        start.values.push_back(e.role == EnergyRole::Storage ? e.storedStart : 0.0);
        end.values.push_back(e.role == EnergyRole::Storage ? e.storedEnd : 0.0);
        net.values.push_back(e.netIn);
    }
    result.columns = { supplied, dissipated, start, end, net };
    result.textColumns.emplace_back(QStringLiteral("type"), types);
    result.metrics.set(joule(QStringLiteral("supplied"), balance.supplied));
    result.metrics.set(joule(QStringLiteral("dissipated"), balance.dissipated));
    result.metrics.set(joule(QStringLiteral("stored_change"), balance.storedChange));
    result.metrics.set(joule(QStringLiteral("residual"), balance.residual));
    result.metrics.set({ .name = QStringLiteral("relative_residual"),
        .value = balance.relativeResidual,
        .unit = QStringLiteral("1") });
    return result;
}

} // namespace paynter::analysis
