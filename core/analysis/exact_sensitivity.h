#pragma once
// The exact path of the `sensitivity` kind: one CVODES run of a transient child with
// forward sensitivities to all chosen parameters (core/solve/forward_sensitivity.h), then
// the metrics' derivatives from the outputs' sensitivities (core/analysis/metric_derivative.h).
//
// A parameter's direction in parameter space is the exact tangent of the whole table
// (params::tableTangent: symbolic derivatives of the formulas chained in dependency
// order), so derived parameters (spring.C = 1/k) and initial states given as parameter
// expressions (dx0/dp) follow it.
//
// planExact() says beforehand what can be exact, so the caller can start the finite
// differences it needs in parallel; runExact() fills in the derivatives, and may still
// find a pair it cannot differentiate (an rms of 0).
#include "core/experiment/compiled_model.h"
#include "core/solve/simulation.h"

#include <atomic>
#include <optional>
#include <vector>

namespace paynter::analysis {

struct ExactPlan {
    QString obstacle; // why the child cannot run with sensitivities at all ("" = it can)
    QString stateSwitch; // an element whose equations switch on a model variable ("" = none)
    std::vector<int> parameters; // table indices of the chosen parameters
    std::vector<QString> parameterObstacle; // per parameter: why its direction is not exact
    std::vector<QString> metrics; // the child's metric names
    std::vector<const MetricSpec*> specs; // per metric: its spec (nullptr: a derived metric)
    std::vector<int> variables; // per metric: the output variable (-1: none)
    std::vector<QString> metricObstacle; // per metric: why it is not differentiated
    std::vector<std::vector<double>> tangents; // per parameter: tangent of the whole table
    bool exact(std::size_t metric, std::size_t parameter) const
    {
        return obstacle.isEmpty() && metricObstacle[metric].isEmpty()
            && parameterObstacle[parameter].isEmpty();
    }
};

ExactPlan planExact(const CompiledModel& model, const Experiment& child, const std::vector<int>& parameters,
    const std::vector<QString>& metrics);

struct ExactSensitivities {
    // [metric][parameter]: d(metric)/d(parameter) in SI, nullopt where not exact, with the
    // reason in `reasons`.
    std::vector<std::vector<std::optional<double>>> derivatives;
    std::vector<std::vector<QString>> reasons;
    solve::SolverStatistics statistics;
    long sensitivityRhsEvaluations = 0;
};

// Runs the child's simulation with sensitivities on `model` (compiled with the child's
// overrides). Errors are the solver's, as errors of `where` (the study).
Result<ExactSensitivities> runExact(CompiledModel& model, const Experiment& child, const ExactPlan& plan,
    const std::atomic<bool>* cancel, const Subject& where);

} // namespace paynter::analysis
