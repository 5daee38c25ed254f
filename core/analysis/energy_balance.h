#pragma once
// Where the energy of a transient run goes, element by element: what each source supplied,
// what each resistor dissipated, what each storage held at the start and at the end, and
// the balance residual supplied - dissipated - (stored at the end - stored at the start),
// which is zero for the exact solution (junctions, TF and GY conserve power) and so
// measures the solver's and the quadrature's error. Computed from the effort and the flow
// of every bond, recorded at the experiment's output times (power P = e f, positive in
// the bond's direction), so it also gives the power on every bond at every time for a
// replay on the diagram.
//
// Energies are integrals of power over the output times by composite Simpson's rule
// (trapezoid on a last odd interval): the output interval must resolve the power, as it
// must resolve the outputs. A storage's energy at a time is e q / 2 for a C and f p / 2 for
// an I (exact for a linear element, whose co-energy equals its energy); a storage with a
// nonlinear law gets its change from the power it took in and no start value, and it is
// left out of the residual (which it would otherwise satisfy by construction).
#include "core/experiment/transient.h"

#include <atomic>

namespace paynter::analysis {

enum class EnergyRole { Source, Storage, Dissipator, Conserving };

struct ElementEnergy {
    QString element; // flattened name ("pzt_I.C_p")
    QString type; // "Se", "C", "TF", ...
    EnergyRole role = EnergyRole::Conserving;
    double supplied = 0.0; // J, sources: integral of the power given out
    double dissipated = 0.0; // J, resistors: integral of the power taken in
    double storedStart = 0.0; // J, storages (NaN for a nonlinear one)
    double storedEnd = 0.0; // J, storages (NaN for a nonlinear one)
    double netIn = 0.0; // J, integral of the power taken in through all its bonds
    bool fromState = false; // a storage whose energy comes from its state (linear)
};

// The power on one bond of the flattened model over the run.
struct BondPower {
    BondId bond; // in the flattened graph (the main graph's ids when it was flat)
    QString from, to; // element names at its ends
    std::vector<double> power; // W at every time, positive from `from` to `to`
};

struct EnergyBalance {
    std::vector<ElementEnergy> elements; // in the flattened graph's element order
    double supplied = 0.0; // sum over sources
    double dissipated = 0.0; // sum over resistors
    double storedChange = 0.0; // sum over linear storages of end - start
    double residual = 0.0; // supplied - dissipated - storedChange
    // |residual| over the largest of |supplied|, |dissipated|, the largest stored energy
    // (a run that only moves stored energy around has supplied near zero).
    double relativeResidual = 0.0;
    std::vector<double> times;
    std::vector<BondPower> bonds;
    // Per element over time (same order as `elements`): stored energy for a storage
    // (NaN when nonlinear), energy dissipated so far for a resistor, supplied so far for a
    // source, 0 for the rest.
    std::vector<std::vector<double>> energyOverTime;
};

// Integral of `values` over `times` (composite Simpson on pairs of intervals, which may be
// unequal; a last odd interval by the trapezoid rule). Exact for quadratics.
double integrate(const std::vector<double>& times, const std::vector<double>& values);

// Runs the transient `experiment` (with `overrides`) recording every bond and computes the
// balance. Errors: not a transient, or the run's own errors.
Result<EnergyBalance> computeEnergyBalance(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr,
    const QString& sourceDirectory = {});

// The balance as a result (one row per element: supplied, dissipated, stored start/end,
// net in; metrics supplied, dissipated, stored_change, residual, relative_residual), for
// the result files and the window's table.
ExperimentResult energyTable(const EnergyBalance& balance, const QString& experiment);

} // namespace paynter::analysis
