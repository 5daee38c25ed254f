#pragma once
// What an experiment's standard plot shows, as plain data: panels in a grid (filled row by
// row), each with its axes (quantity, unit, linear or log) and series. No drawing here: the
// widgets library renders a PlotSpec (offscreen for `paynter-cli run --plot`, on screen in
// the GUI), so both show the same plot. Plots are built from a result's data alone (its
// columns, tables, metrics and details), so a merged or reloaded result plots the same.
#include "core/experiment/experiment_result.h"

#include <QString>

#include <utility>
#include <vector>

namespace paynter::analysis {

struct PlotAxis {
    QString quantity; // "time", "magnitude", "phase"
    QString unit; // "s", "dB", "deg"; "" = SI of an unknown dimension
    bool log = false;
    // Labelled ticks (a tornado's parameter names) in place of numbers; such an axis
    // counts categories and has no unit.
    std::vector<std::pair<double, QString>> ticks {};
    bool reversed = false; // values grow downwards / leftwards (rank 1 at the top)
    bool whole = false; // a count (iterations): ticks on whole numbers only
    QString label() const; // "time [s]"; a labelled-tick axis: just the quantity
};

enum class SeriesStyle {
    Line, // y against x, joined in the order of x
    Markers, // points, not joined (measured data, corners)
    LineMarkers, // a line with every point marked (the points of a sweep)
    Path, // points joined in the order given (an outline, which may turn back in x)
    Band, // the area between y (lower edge) and `upper`
    Bars, // a bar from 0 to y at each x, `width` wide (histograms, tornado charts)
};

struct PlotSeries {
    QString name; // "" = left out of the legend
    std::vector<double> x;
    std::vector<double> y; // Band: the lower edge
    SeriesStyle style = SeriesStyle::Line;
    std::vector<double> upper {}; // Band: the upper edge, one per x
    double width = 0.0; // Bars: bar width in x units
    bool horizontal = false; // Bars: x runs along the vertical axis, y along the horizontal one
    int colour = -1; // palette index; -1 = the series' position in its panel
};

struct PlotPanel {
    QString title;
    PlotAxis x;
    PlotAxis y;
    std::vector<PlotSeries> series;
    bool equalScale = false; // a unit as long on both axes (projections of a workspace)
};

struct PlotSpec {
    QString title;
    std::vector<PlotPanel> panels;
    int columns = 1; // panels per row
};

// The standard plot of a result, by its kind (the table core/kinds/experiment_kinds):
//   transient       one panel per unit of the outputs against time
//   linear          Bode: magnitude in dB and unwrapped phase over a log frequency axis
//   sweep_response  Bode plus the recorded sweep
//   parameter_sweep each metric against the (first) swept parameter, log when the sweep is;
//                   with two parameters one curve per value of the second
//   monte_carlo     percentile bands of the banded output (p5-p95, p25-p75, median, mean)
//                   and a histogram of each metric with its p5, p50 and p95
//   workspace       the projections (XY, XZ, YZ, ...) of the reachable box with its corners
//   sensitivity     a tornado chart (ranked horizontal bars of S) per metric
//   fit             measured data against the fitted (and initial) curve, and the residuals
//   variants        the output under every variant in one panel (log frequency for a linear child)
// Any other kind gets its columns against its independent variable, one panel per unit.
PlotSpec standardPlot(const ExperimentResult& result);

// The building blocks, for kinds that compose them.
// A line series; x and y are cut to the shorter of the two.
PlotSeries lineSeries(const QString& name, const std::vector<double>& x, const std::vector<double>& y);
// One panel per distinct unit of the columns, every column a series against `independent`.
std::vector<PlotPanel> columnPanels(const QString& xQuantity, const QString& xUnit,
    const std::vector<double>& x, const std::vector<OutputColumn>& columns, bool logX = false);
// Magnitude (dB columns) and phase (deg columns) panels over a log frequency axis.
std::vector<PlotPanel> bodePanels(const ExperimentResult& result);

// The kinds' own plots (core/analysis/plots/), for a result of that kind.
PlotSpec columnsPlot(const ExperimentResult& result); // every column against the independent variable
PlotSpec linearPlot(const ExperimentResult& result);
PlotSpec sweepResponsePlot(const ExperimentResult& result);
PlotSpec variantsPlot(const ExperimentResult& result);
PlotSpec parameterSweepPlot(const ExperimentResult& result);
PlotSpec monteCarloPlot(const ExperimentResult& result);
PlotSpec workspacePlot(const ExperimentResult& result);
PlotSpec sensitivityPlot(const ExperimentResult& result);
PlotSpec fitPlot(const ExperimentResult& result);

} // namespace paynter::analysis
