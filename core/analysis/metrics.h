#pragma once
// Metrics of time responses (stroke, overshoot, settling time, ...) and the closed-form
// damping estimate from a measured overshoot (eq. 17 of the flagship paper).
//
// All functions work on SI values over a time window. "Initial" is the first sample in
// the window and "final" the last, so a window that starts at a step and ends once the
// response has settled measures that step.
#include "core/experiment/transient.h"
#include "core/model/experiment.h"
#include "core/parameters/parameter_table.h"

#include <optional>
#include <vector>

namespace paynter::analysis {

// The samples of a signal with from <= t <= to.
struct Trace {
    std::vector<double> t;
    std::vector<double> y;
    double start = 0.0; // window start: max(from, first sample time); times are measured from it
};

Trace cutWindow(const std::vector<double>& t, const std::vector<double>& y, double from, double to);

double stroke(const Trace& trace); // max - min
double maximum(const Trace& trace);
double minimum(const Trace& trace);
double finalValue(const Trace& trace);
// Root mean square over the window's duration (trapezoidal rule on y^2; |y| for one sample).
double rms(const Trace& trace);

// The index of the extreme sample in the direction of the step (y's last minus first value).
std::size_t peakIndex(const Trace& trace);
// The first index from `from` at which y has reached `level` in the step direction.
std::optional<std::size_t> firstReaching(const Trace& trace, double level, std::size_t from);

// 100 * (peak - final) / (final - initial), the peak taken in the direction of the step.
Result<double> overshootPercent(const Trace& trace);
// Time from the window start of the peak in the direction of the step.
Result<double> peakTime(const Trace& trace);
// Time from the window start after which the signal stays within
// final +- band * |final - initial| (the crossing interpolated linearly).
Result<double> settlingTime(const Trace& trace, double band);
// Time the signal takes from 10 % to 90 % of the step from initial to final, both crossings
// interpolated linearly (the first crossing of each level).
Result<double> riseTime(const Trace& trace, double low = 0.1, double high = 0.9);

// xi = -ln(Mp) / sqrt(pi^2 + ln^2(Mp)), Mp = overshoot / 100 (0 < Mp <= 1), eq. 17.
Result<double> dampingFromOvershoot(double overshootPercentValue);

// The metric kinds computeTransientMetrics knows, for messages and documentation.
QStringList transientMetricKinds();

// Checks the experiment's metric specifications against the columns it will record (kind,
// output, options) before anything is simulated; warnings for unused options.
Diagnostics checkTransientMetrics(
    const Experiment& experiment, const ExperimentResult& result, const params::ParameterTable& parameters);

// Computes the experiment's metrics on its result and stores them in result.metrics in SI;
// a metric in the output's own quantity (stroke, max, min, final, rms) has the output's
// display unit. `parameters` evaluates options that name
// parameters (damping_from_overshoot's "stiffness" and "mass"). Errors name the
// experiment and the metric. Option warnings come from checkTransientMetrics only.
Diagnostics computeTransientMetrics(
    const Experiment& experiment, ExperimentResult& result, const params::ParameterTable& parameters);

} // namespace paynter::analysis
