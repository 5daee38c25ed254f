#pragma once
// Row 2: the Bode response of the flagship at 1,000 log-spaced frequencies, by Paynter's
// `linear` experiment kind (or, when this build lacks it, by Eigen from Paynter's
// matrices, labelled so), against scipy.signal.freqresp on the same matrices.
#include "flagship_model.h"

#include <complex>

namespace paynter::bench {

struct FrequencyBench {
    QString label;
    Timing paynter;
    std::vector<double> hz;
    std::vector<std::complex<double>> h; // Paynter's, SI
    std::vector<std::complex<double>> reference; // C (jwI - A)^-1 B + D by full-pivoting LU
    double errorVsReference = 0.0;
    QString responseJson; // hz, Paynter's and the reference H, for the SciPy script
    QString error;
};

FrequencyBench benchFrequency(const BenchContext& context, const FlagshipModel& flagship);
void addFrequencyRows(BenchContext& context, const FrequencyBench& bench, const QJsonObject& scipy);

} // namespace paynter::bench
