#include "core/analysis/exact_sensitivity.h"

#include "core/analysis/metric_derivative.h"
#include "core/parameters/parameter_tangent.h"
#include "core/solve/forward_sensitivity.h"

#include <algorithm>
#include <cmath>

namespace paynter::analysis {

ExactPlan planExact(const CompiledModel& model, const Experiment& child, const std::vector<int>& parameters,
    const std::vector<QString>& metrics)
{
    ExactPlan plan;
    plan.parameters = parameters;
    plan.metrics = metrics;
    const auto& table = model.system.parameters;
    if (child.kind != QLatin1String("transient"))
        plan.obstacle = QStringLiteral("the child is a '%1' experiment, not a transient").arg(child.kind);
    else if (child.solver.method == SolverMethod::Rk4)
        plan.obstacle = QStringLiteral("the child uses the rk4 solver; CVODES needs adams or bdf");

    for (int index : parameters) {
        plan.tangents.push_back(params::tableTangent(table, index));
        const auto& tangent = plan.tangents.back();
        QString obstacle;
        if (std::any_of(tangent.begin(), tangent.end(), [](double v) { return !std::isfinite(v); }))
            obstacle = QStringLiteral("the derivative of a parameter formula depending on it is not finite");
        else if (const auto moves = solve::switchingDependence(model.system, tangent);
                 !moves.parameterMoves.isEmpty())
            obstacle = QStringLiteral(
                "it moves a switching condition of element '%1' (a jump the sensitivity equations miss)")
                           .arg(moves.parameterMoves);
        plan.parameterObstacle.push_back(obstacle);
    }
    plan.stateSwitch = solve::switchingDependence(
        model.system, std::vector<double>(static_cast<std::size_t>(table.size()), 0.0))
                           .stateMoves;

    for (const QString& name : metrics) {
        const MetricSpec* spec = nullptr;
        for (const auto& m : child.metrics)
            if (m.name == name)
                spec = &m;
        int variable = -1;
        QString obstacle;
        if (!spec)
            obstacle = QStringLiteral("it is derived from parameter expressions, not from the outputs");
        else if (obstacle = metricDerivativeObstacle(*spec); obstacle.isEmpty()) {
            const OutputSpec* output = model.flat.output(spec->output);
            variable = output ? model.resolveQuantity(output->quantity) : -1;
            if (variable < 0)
                obstacle = QStringLiteral("its output '%1' is not a model variable").arg(spec->output);
        }
        plan.specs.push_back(spec);
        plan.variables.push_back(variable);
        plan.metricObstacle.push_back(obstacle);
    }
    return plan;
}

Result<ExactSensitivities> runExact(CompiledModel& model, const Experiment& child, const ExactPlan& plan,
    const std::atomic<bool>* cancel, const Subject& where)
{
    const auto& table = model.system.parameters;
    // Only the exact parameter directions and the outputs of the exact metrics are solved for.
    std::vector<std::size_t> directions;
    for (std::size_t j = 0; j < plan.parameters.size(); ++j)
        if (plan.parameterObstacle[j].isEmpty())
            directions.push_back(j);
    solve::SensitivityRequest request;
    request.simulation.start = child.start;
    request.simulation.stop = child.stop;
    request.simulation.outputInterval = child.outputInterval;
    request.simulation.settings = child.solver;
    request.simulation.cancel = cancel;
    std::vector<int> column(plan.metrics.size(), -1); // per metric: its entry in `record`
    for (std::size_t m = 0; m < plan.metrics.size(); ++m) {
        if (!plan.metricObstacle[m].isEmpty())
            continue;
        auto& record = request.simulation.record;
        const auto found = std::find(record.begin(), record.end(), plan.variables[m]);
        column[m] = static_cast<int>(found - record.begin());
        if (found == record.end())
            record.push_back(plan.variables[m]);
    }
    for (std::size_t j : directions) {
        request.parameterTangents.push_back(plan.tangents[j]);
        request.parameterScales.push_back(std::abs(table.value(plan.parameters[j])));
    }
    auto solved = solve::simulateSensitivities(model.system, model.tape, request);
    if (!solved) {
        Diagnostics errors;
        for (const auto& d : solved.errors())
            errors.error(where, d.message);
        return Result<ExactSensitivities>(errors);
    }

    ExactSensitivities exact;
    exact.statistics = solved->nominal.statistics;
    exact.sensitivityRhsEvaluations = solved->sensitivityRhsEvaluations;
    exact.derivatives.assign(plan.metrics.size(), std::vector<std::optional<double>>(plan.parameters.size()));
    exact.reasons.assign(plan.metrics.size(), std::vector<QString>(plan.parameters.size()));
    for (std::size_t m = 0; m < plan.metrics.size(); ++m)
        for (std::size_t j = 0; j < plan.parameters.size(); ++j) {
            if (!plan.exact(m, j)) {
                exact.reasons[m][j] = plan.obstacle.isEmpty()
                    ? (plan.metricObstacle[m].isEmpty() ? plan.parameterObstacle[j] : plan.metricObstacle[m])
                    : plan.obstacle;
                continue;
            }
            const std::size_t k = static_cast<std::size_t>(
                std::find(directions.begin(), directions.end(), j) - directions.begin());
            const auto c = static_cast<std::size_t>(column[m]);
            const auto derivative = metricDerivative(*plan.specs[m], solved->nominal.times,
                solved->nominal.columns[c], solved->sensitivities[k][c]);
            exact.derivatives[m][j] = derivative.value;
            exact.reasons[m][j] = derivative.reason;
        }
    return exact;
}

} // namespace paynter::analysis
