#pragma once
// The input signals of a linear model as outputs of linear generators z' = G z, w = P z,
// for the exact solver (core/solve/exact_linear.h). Between two input discontinuities a
// step is a constant, a ramp and a table a straight line, a sine a rotation, a cycloidal
// step a line minus a sine: their generators reproduce them exactly, and only the
// generator's state is set afresh at each discontinuity. Any other state-free signal (a
// chirp, a chirp switched off by a gate) is interpolated on every step by a polynomial
// of degree p at Chebyshev–Lobatto points, whose generator is a chain of integrators; the
// degree is chosen from the highest source frequency for an interpolation error below
// 1e-13 of the amplitude, and checked at one more point every step.
#include "core/equations/equation_system.h"
#include "core/equations/tape.h"

#include <Eigen/Dense>

#include <vector>

namespace paynter::solve {

struct Generator {
    enum class Kind { Constant, Line, Sine, Cycloid, Interpolated };
    Kind kind = Kind::Constant;
    int signal = -1; // index into the signals (LinearStructure::signals)
    int variable = -1; // the signal's variable
    int offset = 0; // first row of its state in z
    int size = 1;
    const equations::SourceSignal* source = nullptr; // exact kinds from a source; nullptr: time
    double omega = 0.0; // Sine, Cycloid: angular frequency
};

class SignalGenerators {
public:
    // `signals` are the variables w; the shapes come from system.sources. `timeStep` is the
    // longest step the solver will take (the output interval).
    SignalGenerators(const equations::EquationSystem& system, const equations::Tape& tape,
        const std::vector<int>& signals, double timeStep);

    int size() const { return m_size; } // rows of z
    int signalCount() const { return static_cast<int>(m_generators.size()); }
    const std::vector<Generator>& generators() const { return m_generators; }
    bool interpolates() const { return m_interpolates; }
    int degree() const { return m_degree; }
    // Steps of at most this length keep the interpolation error bound (infinity if no signal
    // is interpolated).
    double longestStep() const { return m_longestStep; }

    // w = P z (signals x size()).
    const Eigen::MatrixXd& output() const { return m_output; }
    // G for steps of length h (the interpolating generators are scaled to the step).
    Eigen::MatrixXd dynamics(double h) const;

    // Sets the exact generators' state for the smooth piece of the inputs from `start`,
    // in which `inside` lies (which branch of a step, ramp, table applies). Parameters are
    // read from the tape.
    void startPiece(const equations::Tape& tape, double start, double inside, double* z) const;

    // Interpolated signals over [start, start + h]: evaluates them at the nodes through the
    // tape (`state` any; the signals depend on no state) and sets their generators' state.
    // `endInside` evaluates the last node just before start + h (an input may jump there).
    // Returns false if the tape fails; `error` receives the largest interpolation error
    // found at the check point, relative to the signal's size so far.
    bool interpolate(equations::Tape& tape, const double* state, double start, double h, bool endInside,
        double* z, double& error, long& evaluations);

    // Times at which some exact generator's formula changes branch (a cycloidal step
    // starting at t = 0) besides the system's breakpoints.
    std::vector<double> extraBreakpoints(const equations::Tape& tape) const;

private:
    void chooseDegree(const equations::Tape& tape, double timeStep);

    const equations::EquationSystem& m_system;
    std::vector<Generator> m_generators;
    Eigen::MatrixXd m_output;
    Eigen::MatrixXd m_fixedDynamics; // exact generators' G; interpolated blocks filled by dynamics(h)
    int m_size = 0;
    int m_degree = 0;
    bool m_interpolates = false; // some signal is interpolated (a chirp)
    double m_longestStep = 0.0;
    Eigen::MatrixXd m_nodesToState; // (p+1) x (p+1): node values -> generator state at the start
    Eigen::RowVectorXd m_checkRow; // node values -> interpolant at the check point
    std::vector<double> m_nodes; // in [0, 1]
    double m_checkNode = 0.0;
    std::vector<double> m_scale; // per signal: largest |w| seen
    std::vector<double> m_values; // scratch: node values, node-major, one per interpolated signal
    std::vector<double> m_derivative; // scratch for tape evaluations
};

} // namespace paynter::solve
