#pragma once
// The flagship benchmark's model as plain matrices: x' = A x + B u + e, y = C x + D u with
// one sine input u = U0 + U1 sin(w t + phi), exported from Paynter's compiled equations by
// forward-mode differentiation of the tape (Tape::linearise), so that the hand-written
// CVODE program and the SciPy script solve exactly the model Paynter solves. The export
// checks that the model is linear (f(t, x) = A x + B u(t) + e at random points) and that
// the sine it read from the parameter table is the input the tape computes.
//
// Also the exact solution at the output times, in long double: the particular
// (steady-state) solution from one complex linear solve (the constant part by the
// minimum-norm solution, since A may be singular) plus the homogeneous part
// exp(A (t - t0)) (x0 - x_p(t0)), and, as an independent check of it, the exponential of
// the augmented matrix of [x; 1; sin; cos].
#include "core/model/project.h"
#include "core/util/result.h"

#include <Eigen/Dense>
#include <QJsonObject>

#include <vector>

namespace paynter::bench {

struct SineInput {
    double offset = 0.0; // U0
    double amplitude = 0.0; // U1
    double omega = 0.0; // rad/s
    double phase = 0.0; // rad
    double at(double t) const;
};

struct StateSpace {
    QString experiment;
    QString inputName; // the sine block
    QString outputName; // the recorded output
    QString outputUnit; // its display unit
    double outputScale = 1.0; // SI per display unit
    QStringList stateNames;
    Eigen::MatrixXd a, b, c, d;
    Eigen::VectorXd e, x0;
    SineInput input;
    double start = 0.0, stop = 1.0, outputInterval = 0.01;
    QString method; // "adams" or "bdf"
    double relTol = 1e-6, absTol = 1e-9;
    long maxSteps = 100000;
    double maxStep = 0.0;
};

Result<StateSpace> exportStateSpace(const Project& project, const Experiment& experiment);
QJsonObject stateSpaceJson(const StateSpace& model);
Result<StateSpace> stateSpaceFromJson(const QJsonObject& json);

// The output times Paynter uses (core/solve/simulation.cpp): start + k * interval, plus
// stop when it does not fall on the grid.
std::vector<double> outputTimes(double start, double stop, double interval);

// y (SI) of the exact solution at the given times.
std::vector<double> exactOutput(const StateSpace& model, const std::vector<double>& times);
std::vector<double> exactOutputAugmented(const StateSpace& model, const std::vector<double>& times);

// max |y - exact| / max |exact| (both SI); NaN when the sizes differ.
double maxRelativeError(const std::vector<double>& y, const std::vector<double>& exact);

} // namespace paynter::bench
