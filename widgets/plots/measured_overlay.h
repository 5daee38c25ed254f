#pragma once
// Measured data (a CSV of time and value, core/io/measured_data) drawn over a time plot as
// markers, to compare a simulation with the bench: in the panel whose y axis has the data's
// dimension, converted to the units the panel shows. The units come from the CSV header
// ("time [s],x [um]"), as Paynter's own result files write them; a header without one takes
// seconds and the unit of the plot's first output.
#include "core/analysis/plot_spec.h"
#include "core/util/result.h"

#include <vector>

class QCustomPlot;

namespace paynter::widgets {

struct MeasuredOverlay {
    QString label; // "measured (step.csv)"
    QString timeUnit; // of `time` ("s", "ms")
    QString valueUnit; // of `value` ("" = SI)
    std::vector<double> time;
    std::vector<double> value;
};

// Reads the file; errors name the file and line. `fallbackUnit` is the value unit when the
// header states none.
Result<MeasuredOverlay> loadMeasuredOverlay(const QString& path, const QString& fallbackUnit);

// Draws each overlay into the first panel of `shown` (in display units, as drawn on `plot`)
// that has time on x and a y unit of the data's dimension; returns the labels of those no
// panel could take.
QStringList drawMeasured(
    QCustomPlot& plot, const analysis::PlotSpec& shown, const std::vector<MeasuredOverlay>& measured);

} // namespace paynter::widgets
