#pragma once
// The `fit` experiment kind: estimates parameters so that a model output matches measured
// data (least squares), with bounds, and reports the estimates, their standard errors,
// the residual RMS and the fitted curve.
//
// Method: our own bounded Levenberg-Marquardt (Eigen's unsupported LevenbergMarquardt has
// no bounds). Each iteration solves (J^T J + lambda diag(J^T J)) d = -J^T r in parameters
// scaled by their initial magnitudes, projects the step onto the bounds, and accepts it
// if the sum of squares falls; lambda follows Nielsen's rule (times max(1/3, 1 - (2 rho -
// 1)^3) on success, times 2, 4, 8, ... on failure). J is a central finite-difference
// Jacobian (relative step `step`, default 1e-6; one-sided at a bound), its 2n child runs
// in parallel. The model is the child's output interpolated linearly at the measured
// times, so the child's output interval should resolve the data.
// Standard errors: the square roots of the diagonal of s^2 (J^T J)^-1 at the optimum,
// s^2 = (sum of squared residuals) / (points - parameters); they assume independent
// errors of equal variance and, for an estimate at a bound, that it were free.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "step", "output": "displacement", "data": "measured.csv", "unit": "mm",
//     "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 }, { "name": "b" } ],
//     "maxIterations": 100, "tolerance": 1e-10, "step": 1e-6, "threads": 0 }
// "data" is resolved against the project file's folder; its values are in "unit"
// (default: the output's display unit).
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

struct FitParameter {
    QString name;
    std::optional<double> initial; // in the parameter's unit; default its nominal value
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
};

struct FitSettings {
    QString experiment;
    QString output;
    QString data;
    QString unit;
    std::vector<FitParameter> parameters;
    int maxIterations = 100;
    double tolerance = 1e-10; // relative decrease of the sum of squares, and relative step
    double step = 1e-6; // finite-difference step relative to the parameter
};

// The settings a `fit` experiment reads.
std::vector<kinds::SettingField> fitSettings();

Result<FitSettings> readFitSettings(const Experiment& experiment, Diagnostics& notes);

// CSV: time, measured, fitted, residual (= fitted - measured) and the initial model, in
// the data's unit. Metrics: each parameter's estimate and NAME.stderr (SI), residual_rms
// (SI), iterations.
// `live` (may be null) is handed, after each iteration (at most every publishInterval),
// the result at the estimate so far, with a table "iterations" (iteration, residual rms in
// the data's unit, each estimate in its unit, from iteration 0 = the initial values); its
// progress counts iterations of maxIterations; at the end, the result itself.
Result<ExperimentResult> runFit(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
