#pragma once
// The `sensitivity` experiment kind: normalised sensitivities S = d ln(metric) / d ln(p)
// of every metric of a child experiment to every parameter p, ranked for a tornado chart.
// S = 0.3 means a 1 % increase of p raises the metric by 0.3 %.
//
// Method: central finite differences of the child's metrics with a relative step h
// (default 1e-4): S = (M(p (1 + h)) - M(p (1 - h))) / (2 h M(p)). The truncation error is
// O(h^2) (for M = p^n it is n (n - 1)(n - 2) h^2 / 6), the solver's error enters divided by
// h, so the child should be solved to a tolerance well below h. The 2 runs per parameter
// and the nominal run go in parallel. (Exact forward sensitivities with CVODES are not
// implemented.)
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "static", "parameters": ["F", "k"], "metrics": ["deflection"],
//     "step": 1e-4, "rankBy": "deflection", "threads": 0 }
// Without "parameters": every entry of the parameter table whose expression is a number
// (not a formula of other parameters) and not zero. Without "metrics": all of the child's.
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

inline constexpr double kDefaultSensitivityStep = 1e-4;

struct SensitivitySettings {
    QString experiment;
    QStringList parameters; // empty: every independent, non-zero entry of the table
    QStringList metrics;    // empty: all of the child's metrics
    double step = kDefaultSensitivityStep;
    QString rankBy; // metric that orders the table; "": the largest |S| over the metrics
};

Result<SensitivitySettings> readSensitivitySettings(const Experiment& experiment, Diagnostics& notes);

// CSV: one row per parameter, ranked: parameter, rank, nominal value (SI), then one column
// S_<metric> per metric. Metrics: "S.<metric>.<parameter>". details.rankings lists each
// metric's parameters by decreasing |S|.
Result<ExperimentResult> runSensitivity(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory);

} // namespace paynter::analysis
