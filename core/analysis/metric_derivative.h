#pragma once
// Derivatives of transient metrics (core/analysis/metrics.h) with respect to a parameter,
// from an output's samples y(t_i) and their sensitivities dy/dp(t_i) on the same times
// (SI). Each is the exact derivative of the metric as metrics.cpp defines it on the
// samples: the extreme sample's sensitivity for max/min/stroke, the last one for final,
// the trapezoidal rule's for rms, the quotient rule for overshoot, the linearly
// interpolated crossings for rise_time. That is what a central finite difference of the
// metric converges to while the extreme sample (or the crossing interval) stays the same.
//
// Not differentiated (the sensitivity kind falls back to finite differences): peak_time
// (a sample time: piecewise constant in p), settling_time (the band's last exit can jump
// between samples), damping_from_overshoot with a measured_overshoot, and the derived
// `<name>_b` damping coefficient (a function of table expressions, not of the outputs).
#include "core/model/experiment.h"

#include <QString>

#include <optional>
#include <vector>

namespace paynter::analysis {

// "" if the metric kind (with its options) has a derivative here, else why not.
QString metricDerivativeObstacle(const MetricSpec& spec);

struct MetricDerivative {
    std::optional<double> value; // d(metric) / dp in the metric's SI unit per SI unit of p
    QString reason; // why there is none
};

// t, y, dy: the whole record of the spec's output; the spec's window is cut here.
MetricDerivative metricDerivative(const MetricSpec& spec, const std::vector<double>& t,
    const std::vector<double>& y, const std::vector<double>& dy);

} // namespace paynter::analysis
