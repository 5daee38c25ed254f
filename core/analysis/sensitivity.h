#pragma once
// The `sensitivity` experiment kind: normalised sensitivities S = d ln(metric) / d ln(p)
// of every metric of a child experiment to every parameter p, ranked for a tornado chart.
// S = 0.3 means a 1 % increase of p raises the metric by 0.3 %. S = (dM/dp) p / M.
//
// Two methods, chosen per metric and parameter ("method", default "auto"):
// - "cvodes": exact forward sensitivities of a transient child with CVODES
//   (core/analysis/exact_sensitivity.h): one run integrates the model and dx/dp for all
//   parameters; dM/dp follows from the outputs' sensitivities. Derived parameters follow
//   their inputs through the exact tangent of the parameter table (symbolic derivatives).
//   The sensitivities carry the solver's relative error (relTol), no truncation error.
// - "finite-difference": central differences of the child's metrics with a relative step h
//   (default 1e-4): S = (M(p (1 + h)) - M(p (1 - h))) / (2 h M(p)). The truncation error is
//   O(h^2) (for M = p^n it is n (n - 1)(n - 2) h^2 / 6), the solver's error enters divided
//   by h, so the child should be solved to a tolerance well below h. The 2 runs per
//   parameter go in parallel.
// "auto" takes CVODES where it is defined: a transient child with adams or bdf, a metric
// with a derivative (metric_derivative.h), a parameter that moves no switching condition
// (a step time), a model whose equations do not switch on its variables. Elsewhere it
// takes finite differences. "cvodes" is strict: any pair it cannot do exactly is an error
// (a switch on a model variable only warns). "check": true also runs the finite
// differences for every parameter and reports the largest difference as the metric
// "check.max_rel_diff" (|S_cvodes - S_fd| over the metric's largest |S|, maximised over
// metrics and parameters).
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "static", "parameters": ["F", "k"], "metrics": ["deflection"],
//     "step": 1e-4, "rankBy": "deflection", "threads": 0, "method": "auto", "check": false }
// Without "parameters": every entry of the parameter table whose expression is a number
// (not a formula of other parameters) and not zero. Without "metrics": all of the child's.
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

inline constexpr double kDefaultSensitivityStep = 1e-4;

enum class SensitivityMethod { Auto, Cvodes, FiniteDifference };

struct SensitivitySettings {
    QString experiment;
    QStringList parameters; // empty: every independent, non-zero entry of the table
    QStringList metrics; // empty: all of the child's metrics
    double step = kDefaultSensitivityStep;
    QString rankBy; // metric that orders the table; "": the largest |S| over the metrics
    SensitivityMethod method = SensitivityMethod::Auto;
    bool check = false; // also run the finite differences and compare
};

// The settings a `sensitivity` experiment reads.
std::vector<kinds::SettingField> sensitivitySettings();

Result<SensitivitySettings> readSensitivitySettings(const Experiment& experiment, Diagnostics& notes);

// CSV: one row per parameter, ranked: parameter, rank, nominal value (SI), then one column
// S_<metric> per metric, with "check" one column fd_<metric> per metric (the finite
// differences), then one text column method_<metric> per metric ("cvodes" or
// "finite-difference"). Metrics: "S.<metric>.<parameter>" (and "check.max_rel_diff").
// details: rankings (each metric's parameters by decreasing |S|), methods (per metric:
// "cvodes", "finite-difference" or "mixed"), fallbacks (why a pair is not exact), check.
// `live`, when given, receives the ranked table as the finite differences finish, one
// parameter's pair at a time (the exact sensitivities arrive with the first).
Result<ExperimentResult> runSensitivity(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
