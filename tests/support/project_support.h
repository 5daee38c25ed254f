#pragma once
// Helpers for tests that load projects and run experiments.
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "core/io/result_files.h"
#include "support/testsupport.h"

#include <QTest>

#include <cmath>

namespace paynter::test {

inline Project loadExample(const QString& relative)
{
    auto project = io::loadProjectFile(sourcePath(relative));
    if (!project)
        qFatal("cannot load %s: %s", qPrintable(relative), qPrintable(project.errorText()));
    return project.value();
}

// True when the two results write the same files, byte for byte (CSV, JSON and tables).
inline bool sameResultFiles(const ExperimentResult& a, const ExperimentResult& b)
{
    if (io::resultCsv(a) != io::resultCsv(b) || io::resultJson(a) != io::resultJson(b)
        || a.tables.size() != b.tables.size())
        return false;
    for (std::size_t t = 0; t < a.tables.size(); ++t)
        if (io::tableCsv(a.tables[t]) != io::tableCsv(b.tables[t]))
            return false;
    return true;
}

// A metric's SI value in a result; NaN when it has none.
inline double metricValue(const ExperimentResult& result, const QString& name)
{
    return result.metrics.value(name).value_or(std::nan(""));
}

inline const OutputColumn& column(const ExperimentResult& result, const QString& name)
{
    for (const auto& c : result.columns)
        if (c.name == name)
            return c;
    qFatal("no output column %s", qPrintable(name));
}

// Largest |actual - expected(t)| over the result's time points.
template <typename Exact> double maxError(const ExperimentResult& result, const QString& name, Exact exact)
{
    const auto& values = column(result, name).values;
    double worst = 0.0;
    for (std::size_t i = 0; i < result.independent.size(); ++i)
        worst = std::max(worst, std::abs(values[i] - exact(result.independent[i])));
    return worst;
}

} // namespace paynter::test
