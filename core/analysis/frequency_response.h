#pragma once
// What the `linear` and `sweep_response` kinds share: the frequency grid, phase
// unwrapping, resonance peak search and the CSV columns of a frequency response.
#include "core/analysis/analysis_settings.h"
#include "core/experiment/transient.h"
#include "core/kinds/setting_field.h"

#include <complex>
#include <functional>
#include <optional>
#include <vector>

namespace paynter::analysis {

using Complex = std::complex<double>;

// "fmin", "fmax" (Hz), "points", "log" of an experiment's analysis settings. An absent fmin
// or fmax is left for the analysis to choose.
struct FrequencyGridSettings {
    std::optional<double> fmin;
    std::optional<double> fmax;
    QString fminExpression; // "f0/10": evaluated over the model's parameters by evaluateGridBounds
    QString fmaxExpression;
    int points = 200;
    bool log = true;
    std::vector<double> frequencies; // "frequencies": explicit points (Hz, increasing) in place of the grid
};

FrequencyGridSettings readFrequencyGrid(SettingsReader& reader);
// Sets fmin and fmax from their expressions over the compiled model's parameters; errors
// (a bad expression, a bound not above 0) name the setting: where.at("analysis.fmin").
Diagnostics evaluateGridBounds(
    FrequencyGridSettings& grid, const params::ParameterTable& table, const Subject& where);
// The grid's settings as the kinds describe them; `fminDefault`, `fmaxDefault` say what
// applies when fmin or fmax is absent.
std::vector<kinds::SettingField> frequencyGridSettings(
    const QString& fminDefault, const QString& fmaxDefault);
// The explicit frequencies when given, else the grid from fmin to fmax (their defaults
// `fmin`, `fmax` when absent).
// Errors name `where` (the setting the grid is blamed on, e.g. the experiment's analysis.fmin).
Result<std::vector<double>> frequencyPoints(
    const FrequencyGridSettings& grid, double fmin, double fmax, const Subject& where);
// The grid points; errors (fmin >= fmax, fmin <= 0 on a log grid) name `where`.
Result<std::vector<double>> frequencyGrid(
    double fmin, double fmax, int points, bool log, const Subject& where);

// Phase in degrees, unwrapped along the grid: each point is shifted by whole turns so that
// it differs from its predecessor by at most 180 degrees; the first lies in (-180, 180].
std::vector<double> unwrappedPhaseDegrees(const std::vector<Complex>& h);

struct Peak {
    double frequency = 0.0; // Hz
    double magnitude = 0.0; // |H| (SI)
    bool interior = false; // false: the largest |H| is at an end of the grid, no resonance inside
};

// The largest |H| on the grid, refined by golden-section search on |H(f)| between the
// neighbouring grid points when `evaluate` is given (on log f for a log grid).
Peak findPeak(const std::vector<double>& frequencies, const std::vector<Complex>& h, bool logGrid,
    const std::function<Complex(double)>& evaluate = {});

// One input-to-output frequency response, H in SI units (output SI per input SI).
struct FrequencyResponse {
    QString output;
    QString input;
    QString magnitudeUnit; // display unit of |H| (see docs/file-format.md)
    double displayScale = 1.0; // |H| display = |H| SI * displayScale
    QString siUnit; // SI unit text of H, "" when the dimensions are unknown
    std::vector<Complex> h;
};

// Appends the columns "<label> |H|", "<label> dB", "<label> phase" (unit deg) where label
// is the output, or "output/input" when there are several inputs.
void appendResponseColumns(ExperimentResult& result, const FrequencyResponse& response, bool severalInputs);

// A metric of |H| (a peak's magnitude, SI), shown in |H|'s display unit.
Metric magnitudeMetric(const QString& name, double magnitude, const FrequencyResponse& response);

} // namespace paynter::analysis
