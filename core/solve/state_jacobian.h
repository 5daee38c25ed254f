#pragma once
// The exact state Jacobian J = d(dx/dt)/dx of a compiled model, by forward-mode automatic
// differentiation of the tape, for CVODE's Newton iteration. CVODE's own difference
// quotients lose digits on lightly damped stiff models (the flagship's bridge modes): their
// rounding decided whether BDF resolved or damped the ringing, and the step count varied
// 18-fold with the summation order of one and the same right-hand side (docs/performance.md,
// row 1). A banded Jacobian is evaluated by column groups (Curtis-Powell-Reed): columns
// upper + lower + 1 apart cannot meet in a row, so they share one AD pass, and a chain of
// any length costs upper + lower + 1 passes.
#include "core/equations/tape.h"

#include <optional>
#include <vector>

namespace paynter::solve {

struct HalfBandwidths {
    int upper = 0; // J(i, j) may be non-zero for j - i <= upper ...
    int lower = 0; // ... and i - j <= lower
};

class StateJacobian {
public:
    // `band` empty: dense, one pass per state.
    StateJacobian(int states, std::optional<HalfBandwidths> band);

    int passes() const { return static_cast<int>(m_seeds.size()); }
    // J at (t, state). False when the tape fails (its failure() says why).
    bool evaluate(equations::Tape& tape, double t, const double* state);
    // J(row, column) of the last evaluation; row within the band of column.
    double entry(int row, int column) const
    {
        return m_columns[static_cast<std::size_t>(column % passes())][static_cast<std::size_t>(row)];
    }
    // The rows of `column` that can be non-zero: [first, last].
    int firstRow(int column) const;
    int lastRow(int column) const;

private:
    int m_states = 0;
    std::optional<HalfBandwidths> m_band;
    std::vector<std::vector<double>> m_seeds; // pass k seeds the states j with j % passes == k
    std::vector<std::vector<double>> m_columns;
    std::vector<const double*> m_seedPointers;
    std::vector<double*> m_columnPointers;
};

} // namespace paynter::solve
