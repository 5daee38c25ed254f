#pragma once
// Helpers for tests that load projects and run experiments.
#include "core/experiment/transient.h"
#include "core/io/project_file.h"
#include "support/testsupport.h"

#include <QTest>

namespace paynter::test {

inline Project loadExample(const QString& relative)
{
    auto project = io::loadProjectFile(sourcePath(relative));
    if (!project)
        qFatal("cannot load %s: %s", qPrintable(relative), qPrintable(project.errorText()));
    return project.value();
}

inline const OutputColumn& column(const ExperimentResult& result, const QString& name)
{
    for (const auto& c : result.columns)
        if (c.name == name)
            return c;
    qFatal("no output column %s", qPrintable(name));
}

// Largest |actual - expected(t)| over the result's time points.
template <typename Exact>
double maxError(const ExperimentResult& result, const QString& name, Exact exact)
{
    const auto& values = column(result, name).values;
    double worst = 0.0;
    for (std::size_t i = 0; i < result.independent.size(); ++i)
        worst = std::max(worst, std::abs(values[i] - exact(result.independent[i])));
    return worst;
}

} // namespace paynter::test
