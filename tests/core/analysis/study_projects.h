#pragma once
// Small projects for the analysis tests, with closed-form answers.
#include "core/io/project_format.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

namespace paynter::test {

// A force F on a spring k with a damper b, starting at rest: b x' = F - k x, so the
// displacement settles to F/k with time constant b/k = 10 ms; after 0.5 s the remaining
// transient is exp(-50) of the step. The child "static" reports metric "deflection", the
// final displacement (SI, m). `experiments` are appended to it.
inline QByteArray springProjectJson(const QString& experiments = QString())
{
    QString json = QStringLiteral(R"({
  "formatVersion": 1,
  "name": "spring under a force",
  "parameters": [
    { "name": "F", "expression": "10", "unit": "N" },
    { "name": "k", "expression": "100", "unit": "N/m" },
    { "name": "b", "expression": "1", "unit": "N*s/m" }
  ],
  "elements": [
    { "id": 1, "type": "Se", "name": "force", "parameters": { "effort": "F" } },
    { "id": 2, "type": "1", "name": "node" },
    { "id": 3, "type": "C", "name": "spring", "parameters": { "C": "1/k" } },
    { "id": 4, "type": "R", "name": "damper", "parameters": { "R": "b" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
    { "id": 2, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 3, "from": { "element": 2 }, "to": { "element": 4 } }
  ],
  "outputs": [ { "name": "displacement", "quantity": "spring.state", "unit": "mm" } ],
  "experiments": [
    { "name": "static", "kind": "transient", "start": 0, "stop": 0.5, "outputInterval": 0.01,
      "solver": { "method": "bdf", "relTol": 1e-10, "absTol": 1e-14 },
      "metrics": [ { "name": "deflection", "kind": "final", "output": "displacement" } ] }%1
  ]
})");
    return json.arg(experiments.isEmpty() ? QString() : QStringLiteral(",\n") + experiments).toUtf8();
}

inline Project springProject(const QString& experiments = QString())
{
    auto project = io::readProject(springProjectJson(experiments), QStringLiteral("spring.bgproj"));
    if (!project)
        qFatal("spring project: %s", qPrintable(project.errorText()));
    return project.value();
}

// The mass-spring-damper m = 1 kg, k = 100 N/m, b = 2 N*s/m under a 10 N step at t = 0
// (omega0 = 10 rad/s, zeta = 0.1); the child "step" records the displacement in mm for
// 3 s every 10 ms. `experiments` are appended to it.
inline Project massSpringDamperProject(const QString& experiments = QString())
{
    QString json = QStringLiteral(R"({
  "formatVersion": 1,
  "name": "mass-spring-damper",
  "parameters": [
    { "name": "m", "expression": "1", "unit": "kg" },
    { "name": "k", "expression": "100", "unit": "N/m" },
    { "name": "b", "expression": "2", "unit": "N*s/m" },
    { "name": "F0", "expression": "10", "unit": "N" }
  ],
  "elements": [
    { "id": 1, "type": "step", "name": "force", "parameters": { "amplitude": "F0", "time": "0" } },
    { "id": 2, "type": "MSe", "name": "F", "inputs": [1] },
    { "id": 3, "type": "1", "name": "v_mass" },
    { "id": 4, "type": "I", "name": "mass", "parameters": { "I": "m" } },
    { "id": 5, "type": "C", "name": "spring", "parameters": { "C": "1/k" } },
    { "id": 6, "type": "R", "name": "damper", "parameters": { "R": "b" } }
  ],
  "bonds": [
    { "id": 1, "from": { "element": 2 }, "to": { "element": 3 } },
    { "id": 2, "from": { "element": 3 }, "to": { "element": 4 } },
    { "id": 3, "from": { "element": 3 }, "to": { "element": 5 } },
    { "id": 4, "from": { "element": 3 }, "to": { "element": 6 } }
  ],
  "outputs": [ { "name": "displacement", "quantity": "spring.state", "unit": "mm" } ],
  "experiments": [
    { "name": "step", "kind": "transient", "start": 0, "stop": 3, "outputInterval": 0.01,
      "solver": { "method": "adams", "relTol": 1e-10, "absTol": 1e-13 } }%1
  ]
})");
    auto project = io::readProject(
        json.arg(experiments.isEmpty() ? QString() : QStringLiteral(",\n") + experiments).toUtf8(),
        QStringLiteral("msd.bgproj"));
    if (!project)
        qFatal("mass-spring-damper project: %s", qPrintable(project.errorText()));
    return project.value();
}

} // namespace paynter::test
