#pragma once
// Feeds a live view (core/experiment/live_result.h) while a sine sweep is simulated: every
// recorded sample goes into running Fourier integrals (frf_estimate.h) and, at most every
// LiveResult::publishInterval(), the FRF estimated from the record so far is published at
// the grid frequencies the chirp has passed, with the record so far as the table "signals":
// shaped like runSweepResponse()'s result, so its standard plot draws it. No metrics: the
// peak and its refinement belong to the final result, estimated from the whole record.
#include "core/analysis/frequency_response.h"
#include "core/analysis/frf_estimate.h"
#include "core/experiment/live_result.h"

#include <vector>

namespace paynter::analysis {

// The sweep of a chirp block, as core/equations/system_builder builds it: the frequency rises
// (or falls) from fStart at t = 0 to fStop at t = duration, linearly or logarithmically.
struct ChirpSweep {
    double fStart = 0.0, fStop = 0.0, duration = 0.0;
    bool logMode = false;

    // The chirp's frequency at time t (fStop from its duration on).
    double frequencyAt(double t) const;
    // Whether the chirp has reached (or gone beyond) frequency f by time t.
    bool hasPassed(double f, double t) const;
};

class LiveFrf {
public:
    // Starts the live view (LiveResult::begin over start..stop). `shape`: the result's
    // experiment, kind and independent variable; `responses`: one per recorded output, with
    // names and units but no values; `signals`: the record's table (time, the input, the
    // outputs) with its columns' names, units and scales but no values.
    LiveFrf(LiveResult& live, const ExperimentResult& shape, double start, double stop,
        const ChirpSweep& chirp, std::vector<double> grid, std::vector<FrequencyResponse> responses,
        ResultTable signals);

    // For solve::SimulationRequest::onRecord, whose columns are the input and then the
    // outputs (SI): takes the new samples and publishes when due.
    void record(const solve::SimulationResult& soFar);

private:
    ExperimentResult partial(const solve::SimulationResult& soFar) const;

    LiveResult& m_live;
    LiveThrottle m_throttle;
    ExperimentResult m_shape;
    ChirpSweep m_chirp;
    std::vector<double> m_grid;
    std::vector<FrequencyResponse> m_responses;
    ResultTable m_signals;
    GrowingFourierIntegrals m_integrals;
    std::vector<double> m_sample; // one row of the record, reused
};

} // namespace paynter::analysis
