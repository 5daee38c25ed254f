#pragma once
// Experiment results on disk: NAME.csv (first column the independent variable, one
// column per output, header "name [unit]") and NAME.json (metrics and solver statistics).
#include "core/experiment/transient.h"

#include <QByteArray>

namespace paynter::io {

QByteArray resultCsv(const ExperimentResult& result);
QByteArray resultJson(const ExperimentResult& result);
QByteArray tableCsv(const ResultTable& table); // header "name [unit]", one row per value

// Also writes NAME_<table>.csv for each of the result's tables.

// Writes both files atomically into the directory (created if missing); returns the
// paths written, or errors naming the path.
Result<QStringList> writeResultFiles(const ExperimentResult& result, const QString& directory);

} // namespace paynter::io
