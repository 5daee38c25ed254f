#pragma once
// What an experiment's standard plot shows, as plain data: panels stacked top to bottom,
// each with its axes (quantity, unit, linear or log) and series. No drawing here: the
// widgets library renders a PlotSpec (offscreen for `paynter-cli run --plot`, on screen in
// the GUI), so both show the same plot.
#include "core/experiment/transient.h"

#include <QString>

#include <vector>

namespace paynter::analysis {

struct PlotAxis {
    QString quantity; // "time", "magnitude", "phase"
    QString unit;     // "s", "dB", "deg"; "" = SI of an unknown dimension
    bool log = false;
    QString label() const; // "time [s]"
};

struct PlotSeries {
    QString name;
    std::vector<double> x;
    std::vector<double> y;
};

struct PlotPanel {
    QString title;
    PlotAxis x;
    PlotAxis y;
    std::vector<PlotSeries> series;
};

struct PlotSpec {
    QString title;
    std::vector<PlotPanel> panels;
};

// The standard plot of a result, by its kind: time responses for `transient`, Bode
// (magnitude in dB and unwrapped phase over a log frequency axis) for `linear`, Bode plus
// the recorded sweep for `sweep_response`; any other kind gets its columns against its
// independent variable, one panel per unit.
PlotSpec standardPlot(const ExperimentResult& result);

// The building blocks, for kinds that compose them.
// One panel per distinct unit of the columns, every column a series against `independent`.
std::vector<PlotPanel> columnPanels(const QString& xQuantity, const QString& xUnit, const std::vector<double>& x,
    const std::vector<OutputColumn>& columns, bool logX = false);
// Magnitude (dB columns) and phase (deg columns) panels over a log frequency axis.
std::vector<PlotPanel> bodePanels(const ExperimentResult& result);

} // namespace paynter::analysis
