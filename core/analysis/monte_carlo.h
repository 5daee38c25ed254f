#pragma once
// The `monte_carlo` experiment kind: samples parameters with tolerances, runs a child
// experiment per sample in parallel and reports each metric's mean, standard deviation,
// extremes and percentiles, and percentile bands of a time output.
//
// Reproducible by construction: sample i (from 0) draws from its own std::mt19937_64
// seeded with sampleSeed(seed, i), independent of the other samples, of the thread count
// and of sharding. The draws are made here, not with std::uniform_real_distribution or
// std::normal_distribution, whose algorithms differ between standard libraries:
//   u = (engine() >> 11) * 2^-53                         uniform in [0, 1)
//   uniform: nominal + w (2u - 1), w = tolerance         one draw
//   normal:  nominal + w sqrt(-2 ln(1 - u1)) cos(2 pi u2) two draws (Box-Muller); w = one
//            standard deviation, as params::Distribution::Normal says
// A relative tolerance t gives w = t |nominal|. Parameters draw in the order listed.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "experiment": "static", "samples": 500, "seed": 1, "output": "displacement",
//     "parameters": [ { "name": "k", "tolerance": "20%", "distribution": "uniform" } ] }
// Without "parameters", every parameter of the table with a tolerance varies.
#include "core/analysis/parallel_children.h"

#include <cstdint>

namespace paynter::analysis {

inline constexpr std::uint64_t kDefaultMonteCarloSeed = 1;

struct VariedParameter {
    QString name;
    double tolerance = 0.0; // fraction of the nominal value when relative, else in the entry's unit
    bool relative = true;
    params::Distribution distribution = params::Distribution::Uniform;
};

struct MonteCarloSettings {
    QString experiment;
    int samples = 100;
    std::uint64_t seed = kDefaultMonteCarloSeed;
    std::vector<VariedParameter> parameters; // empty: those of the table with a tolerance
    QString output; // time output for percentile bands ("" = none)
};

// splitmix64(splitmix64(seed) + index): well-mixed, distinct seeds for neighbouring indices.
std::uint64_t sampleSeed(std::uint64_t seed, std::uint64_t index);

// The values of one sample, in the parameters' order: nominal[j] scattered by varied[j].
std::vector<double> drawSample(std::uint64_t seed, std::uint64_t index,
    const std::vector<VariedParameter>& varied, const std::vector<double>& nominal);

// Linear interpolation between order statistics (the "type 7" definition of R and numpy):
// h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). `sorted` ascending.
double percentile(const std::vector<double>& sorted, double p);

// The settings a `monte_carlo` experiment reads.
std::vector<kinds::SettingField> monteCarloSettings();

Result<MonteCarloSettings> readMonteCarloSettings(const Experiment& experiment, Diagnostics& notes);

Result<PointPlan> planMonteCarlo(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const QString& sourceDirectory = {});

// CSV: one row per sample (its number from 1, the sampled values, every child metric).
// Metrics NAME.mean, .std (n - 1 in the denominator), .min, .max, .p5, .p50, .p95 over the
// samples with a finite value. Table "bands" (NAME_bands.csv) when an output is chosen:
// time, then its p5, p50, p95, mean, p25 and p75 across samples at every time.
ExperimentResult aggregateMonteCarlo(const PointPlan& plan, const Experiment& experiment,
    const std::vector<int>& indices, const std::vector<PointResult>& points);

// `live`, when given, receives the partial result (the samples finished so far) as samples finish.
Result<ExperimentResult> runMonteCarlo(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides, const std::atomic<bool>* cancel, const QString& sourceDirectory,
    LiveResult* live = nullptr, WorkerPool* pool = nullptr);

} // namespace paynter::analysis
