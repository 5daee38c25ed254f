#include "core/experiment/transient.h"

#include "core/analysis/chirp_response.h"
#include "core/analysis/fit.h"
#include "core/analysis/linear_analysis.h"
#include "core/analysis/metrics.h"
#include "core/analysis/monte_carlo.h"
#include "core/analysis/parameter_sweep.h"
#include "core/analysis/sensitivity.h"
#include "core/analysis/variants.h"
#include "core/analysis/workspace.h"
#include "core/experiment/live_result.h"
#include "core/io/library.h"
#include "core/units/unit.h"

namespace paynter {

Result<ExperimentResult> runTransient(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live)
{
    QMap<QString, QString> combined = experiment.parameters;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        combined.insert(it.key(), it.value());
    auto compiled = CompiledModel::build(project, combined, experiment.model, sourceDirectory);
    if (!compiled)
        return Result<ExperimentResult>(compiled.errors());
    return runCompiledTransient(project, experiment, compiled.value(), cancel, live);
}

Result<ExperimentResult> runCompiledTransient(const Project& project, const Experiment& experiment, CompiledModel& model,
    const std::atomic<bool>* cancel, LiveResult* live)
{
    const QString where = QStringLiteral("experiment '%1'").arg(experiment.name);
    ExperimentResult result;
    result.experiment = experiment.name;
    result.kind = experiment.kind;
    result.notes = model.notes;
    for (const auto& problem : model.dimensions.problems) // deliberately inconsistent variants still run
        result.notes.warning(problem.location, problem.message);
    solve::SimulationRequest request;
    request.start = experiment.start;
    request.stop = experiment.stop;
    request.outputInterval = experiment.outputInterval;
    request.settings = experiment.solver;
    request.cancel = cancel;

    Diagnostics errors;
    const QStringList wanted = experiment.outputs;
    std::vector<const OutputSpec*> outputs;
    if (wanted.isEmpty()) {
        for (const auto& o : project.outputs)
            outputs.push_back(&o);
    } else {
        for (const QString& name : wanted) {
            const OutputSpec* spec = project.output(name);
            if (!spec)
                errors.error(where, QStringLiteral("unknown output '%1'").arg(name));
            else
                outputs.push_back(spec);
        }
    }
    for (const OutputSpec* spec : outputs) {
        const int variable = model.resolveQuantity(spec->quantity);
        if (variable < 0) {
            errors.error(QStringLiteral("output '%1'").arg(spec->name),
                QStringLiteral("unknown quantity '%1' (use ELEMENT.e, ELEMENT.f, ELEMENT.state, TWOPORT.p1.e, BOND.e or a signal block name)")
                    .arg(spec->quantity));
            continue;
        }
        OutputColumn column;
        column.name = spec->name;
        column.unit = spec->unit;
        if (const auto si = model.dimensions.quantity(spec->quantity))
            column.siUnit = si->unit;
        if (!spec->unit.isEmpty()) {
            auto unit = units::parse(spec->unit);
            if (!unit) {
                errors.error(QStringLiteral("output '%1'").arg(spec->name), unit.errorText());
                continue;
            }
            column.scale = unit->scale;
        }
        request.record.push_back(variable);
        result.columns.push_back(std::move(column));
    }
    // Metric specifications are checked before simulating, so a typo costs no run time.
    errors.append(analysis::checkTransientMetrics(experiment, result, model.system.parameters));
    if (errors.hasErrors())
        return Result<ExperimentResult>(errors);
    for (const auto& d : errors)
        result.notes.add(d);

    if (live) {
        live->begin(result, experiment.start, experiment.stop);
        request.onRecord = [live](const solve::SimulationResult& soFar) { live->update(soFar); };
    }
    auto simulated = solve::simulate(model.system, model.tape, request);
    if (!simulated) {
        Diagnostics failure;
        for (const auto& d : simulated.errors())
            failure.error(where, d.message);
        return Result<ExperimentResult>(failure);
    }
    result.independent = std::move(simulated->times);
    for (std::size_t i = 0; i < result.columns.size(); ++i) {
        auto& column = result.columns[i];
        column.values = std::move(simulated->columns[i]);
        for (double& v : column.values)
            v /= column.scale;
    }
    result.statistics = simulated->statistics;
    if (auto metrics = analysis::computeTransientMetrics(experiment, result, model.system.parameters); metrics.hasErrors())
        return Result<ExperimentResult>(metrics);
    return result;
}

Result<ExperimentResult> runExperiment(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live)
{
    // Analyses made of child experiments (sweeps, Monte Carlo, workspace, sensitivity) leave
    // flattening to each child, which may simulate another model of the project.
    const bool composite = experiment.kind == QLatin1String("parameter_sweep")
        || experiment.kind == QLatin1String("monte_carlo") || experiment.kind == QLatin1String("workspace")
        || experiment.kind == QLatin1String("sensitivity") || experiment.kind == QLatin1String("variants");
    if (!composite && (!experiment.model.isEmpty() || !isFlat(project.graph))) {
        auto flat = io::flattenProject(project, experiment.model, sourceDirectory);
        if (!flat)
            return Result<ExperimentResult>(flat.errors());
        for (auto& e : flat->project.experiments)
            e.model.clear();
        Experiment selected = experiment;
        selected.model.clear();
        return runExperiment(flat->project, selected, overrides, cancel, sourceDirectory, live);
    }
    if (experiment.kind == QLatin1String("transient"))
        return runTransient(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("linear"))
        return analysis::runLinear(project, experiment, overrides, cancel);
    if (experiment.kind == QLatin1String("sweep_response"))
        return analysis::runSweepResponse(project, experiment, overrides, cancel);
    if (experiment.kind == QLatin1String("parameter_sweep"))
        return analysis::runParameterSweep(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("monte_carlo"))
        return analysis::runMonteCarlo(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("workspace"))
        return analysis::runWorkspace(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("sensitivity"))
        return analysis::runSensitivity(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("variants"))
        return analysis::runVariants(project, experiment, overrides, cancel, sourceDirectory, live);
    if (experiment.kind == QLatin1String("fit"))
        return analysis::runFit(project, experiment, overrides, cancel, sourceDirectory);
    return Result<ExperimentResult>::failure(QStringLiteral("experiment '%1'").arg(experiment.name),
        QStringLiteral("unknown experiment kind '%1' (this version runs: transient, linear, sweep_response, "
                       "parameter_sweep, monte_carlo, workspace, sensitivity, variants, fit)")
            .arg(experiment.kind));
}

} // namespace paynter
