#pragma once
// What any experiment kind produces: an independent variable with columns, typed metrics,
// secondary tables and kind-specific details, as results files and plots need them.
#include "core/experiment/metric.h"
#include "core/solve/simulation.h"
#include "core/util/diagnostic.h"

#include <QJsonObject>
#include <QStringList>

#include <utility>
#include <vector>

namespace paynter {

struct OutputColumn {
    QString name;
    QString unit; // display unit ("" = SI)
    double scale = 1.0; // SI value = scale * displayed value
    std::vector<double> values; // in the display unit
    QString siUnit {}; // the quantity's SI unit from its domain ("m/s"); "" if unknown
};

// A secondary table of a result (the modes of a linear analysis, the time record of a
// sweep, ...): written as NAME_<table>.csv and into NAME.json under "tables".
struct ResultTable {
    QString name;
    std::vector<OutputColumn> columns; // values in each column's unit; scale unused
};

struct ExperimentResult {
    QString experiment;
    QString kind;
    QString independentName = QStringLiteral("time");
    QString independentUnit = QStringLiteral("s");
    std::vector<double> independent;
    std::vector<OutputColumn> columns;
    Metrics metrics; // SI values; written by core/io/metric_json
    // Optional text column written first in NAME.csv, one label per row of `independent`
    // (a sensitivity ranking's parameter names); its header is `labelName`, without a unit.
    QString labelName;
    QStringList labels;
    // Further text columns written after the numeric ones in NAME.csv (a sensitivity's
    // method per metric): header and one entry per row of `independent`.
    std::vector<std::pair<QString, QStringList>> textColumns {};
    std::vector<ResultTable> tables; // kind-specific extra tables
    QJsonObject details; // kind-specific extra JSON (written under "details" when not empty)
    solve::SolverStatistics statistics;
    Diagnostics notes;
};

} // namespace paynter
