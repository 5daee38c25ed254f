#pragma once
// Frequency response estimated from a sampled input and output record.
//
// The estimate is H1 = Sxy / Sxx over the whole record as one segment, i.e.
// H(f) = Y(f) / X(f) with X(f) = integral x(t) e^{-j 2 pi f t} dt evaluated by the
// trapezoidal rule at each frequency of the grid (a sine correlation, so the grid need not
// be the FFT's). With one noise-free record, Welch averaging would only cost frequency
// resolution, which a lightly damped resonance cannot spare. The ratio is exact for a
// linear system that starts at rest when the record holds the whole response, so the
// sweep is switched off before the record ends and the free decay is recorded too.
#include "core/analysis/frequency_response.h"

#include <vector>

namespace paynter::analysis {

// Trapezoidal-rule Fourier integral of the samples at one frequency (Hz).
Complex fourierIntegral(const std::vector<double>& t, const std::vector<double>& x, double frequency);

// Y(f) / X(f) at one frequency.
Complex transferEstimate(const std::vector<double>& t, const std::vector<double>& x,
    const std::vector<double>& y, double frequency);

} // namespace paynter::analysis
