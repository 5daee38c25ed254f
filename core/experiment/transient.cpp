#include "core/experiment/transient.h"

#include "core/analysis/metrics.h"
#include "core/experiment/live_result.h"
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

namespace {

    // The result's columns and the simulation request, with every problem a run would meet
    // before simulating: unknown outputs and quantities, bad units, bad metric settings.
    Diagnostics prepareTransient(const Project& project, const Experiment& experiment, CompiledModel& model,
        ExperimentResult& result, solve::SimulationRequest& request)
    {
        const Subject where = Subject::experiment(experiment.name);
        result.experiment = experiment.name;
        result.kind = experiment.kind;
        result.notes = model.notes;
        for (Diagnostic problem : model.dimensions.problems) { // deliberately inconsistent variants still run
            problem.severity = Severity::Warning;
            result.notes.add(std::move(problem));
        }
        request.start = experiment.start;
        request.stop = experiment.stop;
        request.outputInterval = experiment.outputInterval;
        request.settings = experiment.solver;

        Diagnostics errors;
        std::vector<const OutputSpec*> outputs;
        if (experiment.outputs.isEmpty()) {
            for (const auto& o : project.outputs)
                outputs.push_back(&o);
        } else {
            for (const QString& name : experiment.outputs) {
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
                errors.error(Subject::output(spec->name),
                    QStringLiteral("unknown quantity '%1' (use ELEMENT.e, ELEMENT.f, ELEMENT.state, "
                                   "TWOPORT.p1.e, BOND.e or a signal block name)")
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
                    errors.error(Subject::output(spec->name), unit.errorText());
                    continue;
                }
                column.scale = unit->scale;
            }
            request.record.push_back(variable);
            result.columns.push_back(std::move(column));
        }
        // Metric specifications are checked before simulating, so a typo costs no run time.
        errors.append(analysis::checkTransientMetrics(experiment, result, model.system.parameters));
        return errors;
    }

} // namespace

Diagnostics checkTransient(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& sourceDirectory)
{
    QMap<QString, QString> combined = experiment.parameters;
    for (auto it = overrides.begin(); it != overrides.end(); ++it)
        combined.insert(it.key(), it.value());
    auto compiled = CompiledModel::build(project, combined, experiment.model, sourceDirectory);
    if (!compiled)
        return compiled.errors();
    ExperimentResult result;
    solve::SimulationRequest request;
    return prepareTransient(project, experiment, compiled.value(), result, request);
}

Result<ExperimentResult> runCompiledTransient(const Project& project, const Experiment& experiment,
    CompiledModel& model, const std::atomic<bool>* cancel, LiveResult* live)
{
    const Subject where = Subject::experiment(experiment.name);
    ExperimentResult result;
    solve::SimulationRequest request;
    const Diagnostics errors = prepareTransient(project, experiment, model, result, request);
    request.cancel = cancel;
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
    if (auto metrics = analysis::computeTransientMetrics(experiment, result, model.system.parameters);
        metrics.hasErrors())
        return Result<ExperimentResult>(metrics);
    return result;
}

} // namespace paynter
