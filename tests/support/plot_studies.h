#pragma once
// One small study of every kind with a standard plot of its own, on the spring of
// core/analysis/study_projects.h (x = F/k = 0.1 m after 0.5 s): for the plot definition,
// export and command-line tests.
#include "core/analysis/study_projects.h"
#include "core/kinds/run_experiment.h"
#include "support/project_support.h"

#include <QDir>
#include <QFile>

namespace paynter::test {

inline QString plotStudiesJson()
{
    return QStringLiteral(R"(
    { "name": "sweep_k", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "parameters": [ { "name": "k", "from": 50, "to": 200, "points": 3, "spacing": "log" } ] } },
    { "name": "sweep_kF", "kind": "parameter_sweep",
      "analysis": { "experiment": "static", "parameters": [ { "name": "k", "values": [50, 100, 200] }, { "name": "F", "values": [5, 10] } ] } },
    { "name": "tolerance", "kind": "monte_carlo",
      "analysis": { "experiment": "static", "samples": 40, "seed": 3, "output": "displacement",
                    "parameters": [ { "name": "k", "tolerance": "20%", "distribution": "uniform" } ] } },
    { "name": "push_y", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "parameters": { "F": "4", "k": "50" },
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "stroke", "kind": "stroke", "output": "displacement" } ] },
    { "name": "push_z", "kind": "transient", "stop": 0.5, "outputInterval": 0.01, "parameters": { "F": "1", "k": "1000" },
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "stroke", "kind": "stroke", "output": "displacement" } ] },
    { "name": "reach", "kind": "workspace",
      "analysis": { "axes": [
        { "axis": "x", "experiment": "static", "metric": "deflection", "symmetric": true, "unit": "mm" },
        { "axis": "y", "experiment": "push_y", "metric": "stroke", "unit": "um" },
        { "axis": "z", "experiment": "push_z", "metric": "stroke", "symmetric": true } ] } },
    { "name": "reach_xy", "kind": "workspace",
      "analysis": { "axes": [
        { "axis": "x", "experiment": "static", "metric": "deflection", "symmetric": true, "unit": "mm" },
        { "axis": "y", "experiment": "push_y", "metric": "stroke", "unit": "mm" } ] } },
    { "name": "tornado", "kind": "sensitivity", "analysis": { "experiment": "static" } },
    { "name": "identify", "kind": "fit",
      "analysis": { "experiment": "static", "output": "displacement", "data": "measured.csv",
                    "parameters": [ { "name": "k", "initial": 80, "min": 1, "max": 1000 } ] } })");
}

inline Project plotStudiesProject()
{
    return springProject(plotStudiesJson());
}

// The spring's displacement at k = 125 N/m (x = 80 mm), exactly as the model computes it,
// written as DIR/measured.csv for the fit; so the fit finds k = 125 with zero residuals.
inline void writeMeasuredData(const Project& project, const QString& directory)
{
    auto run = runExperiment(project, *project.experiment(QStringLiteral("static")),
        { { QStringLiteral("k"), QStringLiteral("125") } });
    if (!run)
        qFatal("%s", qPrintable(run.errorText()));
    const auto& values = column(run.value(), QStringLiteral("displacement")).values;
    QByteArray csv = "time [s],measured\n";
    for (std::size_t i = 0; i < run->independent.size(); ++i)
        csv += QByteArray::number(run->independent[i], 'g', 17) + ',' + QByteArray::number(values[i], 'g', 17)
            + '\n';
    QFile file(QDir(directory).filePath(QStringLiteral("measured.csv")));
    if (!file.open(QIODevice::WriteOnly) || file.write(csv) != csv.size())
        qFatal("cannot write the measured data into %s", qPrintable(directory));
}

// Runs study `name`; `directory` holds the fit's measured data.
inline ExperimentResult runPlotStudy(const Project& project, const QString& name, const QString& directory)
{
    auto r = runExperiment(project, *project.experiment(name), {}, nullptr, directory);
    if (!r)
        qFatal("study %s: %s", qPrintable(name), qPrintable(r.errorText()));
    return r.value();
}

} // namespace paynter::test
