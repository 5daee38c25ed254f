#pragma once
// The linearised model x' = A x + B u, y = C x + D u about an operating point, its modes
// and its frequency response. A, B, C, D come from Tape::linearise, i.e. forward-mode
// automatic differentiation over the compiled equations: exact for linear graphs, the exact
// Jacobian at the operating point for nonlinear ones (no finite differences).
#include "core/analysis/frequency_response.h"
#include "core/experiment/compiled_model.h"

#include <Eigen/Dense>

#include <optional>

namespace paynter::analysis {

// The coefficients of the k-th time derivative of the inputs, u^(k), in the state equations
// (B_k) and the outputs (D_k).
struct InputDerivativeTerm {
    int order = 1;
    Eigen::MatrixXd b, d;
};

// With an input that forces a storage element into derivative causality (a current source
// driving an inductor: v = L di/dt), the model reads x' = A x + B u + sum_k B_k u^(k),
// y = C x + D u + sum_k D_k u^(k), so H(s) = C (sI - A)^-1 B(s) + D(s) with
// B(s) = B + sum_k s^k B_k and D(s) = D + sum_k s^k D_k: exact, nothing dropped.
struct LinearModel {
    Eigen::MatrixXd a, b, c, d;
    std::vector<InputDerivativeTerm>
        inputDerivatives; // by order; empty without derivative causality at an input
    double time = 0.0; // where the source values were taken
    std::vector<double> operatingPoint; // state values
};

enum class OperatingPoint {
    Initial, // the states' initial values
    Steady, // f(x, u(time)) = 0, by Newton's method from the initial values
};

// Linearises the compiled model at `time` about the chosen operating point, from the
// given input variables to the given output variables. A state without a finite initial value
// is an error of its element; the other errors (no steady state, a Jacobian that is not
// finite) name `where`, the analysis asked for.
Result<LinearModel> linearise(CompiledModel& model, OperatingPoint point, double time,
    const std::vector<int>& inputs, const std::vector<int>& outputs, const Subject& where);

struct Mode {
    Complex eigenvalue;
    double naturalFrequency = 0.0; // |lambda| / 2 pi, Hz
    double dampedFrequency = 0.0; // |Im lambda| / 2 pi, Hz
    double dampingRatio = 0.0; // -Re lambda / |lambda|; NaN for a zero eigenvalue
};

// Eigenvalues of A as modes, by natural frequency, then the positive imaginary part first.
std::vector<Mode> modesOf(const Eigen::MatrixXd& a);
// A lightly damped oscillation: Im lambda > 0 and damping ratio < 0.7.
bool isLightlyDamped(const Mode& mode);
// The n-th (1-based) lightly damped mode in order of natural frequency.
std::optional<Mode> lightlyDampedMode(const std::vector<Mode>& modes, int n = 1);

// H(s) = C (sI - A)^-1 B(s) + D(s) at s = j 2 pi f, outputs by inputs.
Eigen::MatrixXcd frequencyResponseAt(const LinearModel& model, double frequency);

} // namespace paynter::analysis
