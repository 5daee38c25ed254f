#pragma once
// The growing result of a transient run, for a view that plots it while the solver works:
// the run fills it on its own thread, the view takes snapshots on another. Only rows are
// added, so a snapshot is always a consistent prefix of the final result, in display units.
#include "core/experiment/transient.h"

#include <mutex>

namespace paynter {

class LiveResult {
public:
    // The columns (names, units, scales) of the run that starts; clears earlier rows.
    void begin(const ExperimentResult& shape);
    // Appends the rows of `soFar` (SI, as the solver records them) not seen yet.
    void update(const solve::SimulationResult& soFar);

    ExperimentResult snapshot() const;
    std::size_t rows() const;

private:
    mutable std::mutex m_mutex;
    ExperimentResult m_result;
};

} // namespace paynter
