#pragma once
// The `variants` experiment kind: runs one child experiment under several named sets of
// parameter values (the readings a paper leaves open, a design alternative) and overlays
// one of its outputs, so the alternatives are compared in one table and one plot.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "travel-x", "output": "x",
//     "variants": [ { "name": "paper", "description": "...", "parameters": {} },
//                   { "name": "soft", "parameters": { "k": "0.5*k" } } ],
//     "threads": 0 }
// A variant's parameters are applied after the study's own and the caller's, as a sweep's
// values are. Metrics: VARIANT.METRIC for every metric of the child. CSV: the child's
// independent variable, then the output under each variant ("x (paper)").
#include "core/analysis/parallel_children.h"

namespace paynter::analysis {

struct Variant {
    QString name; // names its metrics (VARIANT.METRIC) and its column
    QString description;
    QMap<QString, QString> parameters; // name -> expression
};

struct VariantSettings {
    QString experiment;
    QString output;
    std::vector<Variant> variants;
};

// Reads and checks the settings; errors are located ("experiment 'compare':
// analysis.variants[1].name"); warnings (unknown keys) go to `notes`.
// The settings a `variants` experiment reads.
std::vector<kinds::SettingField> variantsSettings();

Result<VariantSettings> readVariantSettings(const Experiment& experiment, Diagnostics& notes);

// `live`, when given, receives the partial result (the variants finished so far) as they finish.
Result<ExperimentResult> runVariants(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
