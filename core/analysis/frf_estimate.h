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

// The integrals of fourierIntegral() at fixed frequencies over records that grow sample by
// sample (a sine sweep being simulated): a sample costs one term per frequency and signal,
// so a live view shows the estimate from the record so far without integrating it again.
// value() is the trapezoidal rule over the samples appended, the last one as the record's
// end (half an interval); it equals fourierIntegral() of those samples up to rounding.
class GrowingFourierIntegrals {
public:
    GrowingFourierIntegrals(std::vector<double> frequencies, std::size_t signals);
    // One sample: time `t` (after the last one) and the value of every signal.
    void append(double t, const std::vector<double>& values);
    std::size_t samples() const { return m_samples; }
    // The integral of signal `signal` at frequency number `frequency`.
    Complex value(std::size_t signal, std::size_t frequency) const;

private:
    std::vector<double> m_omega; // 2 pi f
    std::size_t m_signals;
    std::vector<Complex> m_sums; // signal-major: every sample but the last, whole weights
    std::vector<Complex> m_lastPhasors; // e^{-j w t} of the last sample, per frequency
    std::vector<double> m_lastValues; // the last sample, per signal
    double m_lastTime = 0.0, m_lastHalfStep = 0.0; // half the interval before the last sample
    std::size_t m_samples = 0;
};

} // namespace paynter::analysis
