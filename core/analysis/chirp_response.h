#pragma once
// The `sweep_response` experiment kind: drive the model with a sine sweep (linear or
// logarithmic chirp) in place of one of its signal sources, simulate, and estimate the
// frequency response from the recorded input and outputs (see frf_estimate.h for the
// estimator), as the paper did with 20-sim's 1-100 Hz sweep.
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "input": "force" or {"name": "force", "unit": "N"},
//     "outputs": ["displacement"],
//     "amplitude": 1, "f_start": 0.5, "f_stop": 5, "duration": 30, "mode": "linear" | "log",
//     "gate": true, "fmin": 0.5, "fmax": 5, "points": 200, "log": true }
#include "core/analysis/frequency_response.h"
#include "core/analysis/linear_analysis.h"

#include <atomic>

namespace paynter::analysis {

struct SweepResponseSettings {
    LinearInput input; // the signal source block driven by the chirp
    QStringList outputs; // empty: the experiment's outputs, or all
    // Chirp parameters as expressions over the parameter table; empty = keep the chirp
    // block's own (an error when the named block is not a chirp).
    QString amplitude, fStart, fStop, duration;
    QString mode; // "linear", "log", or empty = keep
    bool gate = true; // switch the chirp off at t = duration and record the free decay
    FrequencyGridSettings grid; // default: f_start to f_stop
};

// The settings a `sweep_response` experiment reads.
std::vector<kinds::SettingField> sweepResponseSettings();

Result<SweepResponseSettings> readSweepResponseSettings(const Experiment& experiment, Diagnostics& notes);

// The project with the chosen source replaced by (or set up as) the chirp and, when asked,
// multiplied by a gate: a step from 1 to 0 named `gate` (its time set by the caller).
// `recorded` receives the name of the signal to record as the input. Errors name the setting of
// the experiment `where` (analysis.input, analysis.f_start, ...).
Result<Project> chirpProject(const Project& project, const SweepResponseSettings& settings,
    const Subject& where, QString& recorded, QString& gate);

// The first time at or after the chirp's end at which its sine is zero (a whole number of
// half cycles), so that switching it off there leaves no jump in the signal.
double gateTime(double fStart, double fStop, double duration, bool logMode);

QStringList sweepResponseMetricKinds();

// `live` (may be null) is handed, while the chirp is simulated (at most every
// publishInterval), the FRF estimated from the record so far at the frequencies the chirp
// has passed (core/analysis/live_frf.h); its progress is the time simulated; at the end,
// the result itself.
Result<ExperimentResult> runSweepResponse(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    LiveResult* live = nullptr);

} // namespace paynter::analysis
