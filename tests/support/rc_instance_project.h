#pragma once
// A project with a local submodel definition and one instance of it, for the tests of
// instances in the window: an RC load as the definition "rc" (its capacitance "Cap" a
// definition parameter, its resistor's R a plain number inside), one instance "Sub" charged
// from a source. `overrides` are the instance's parameters, `ui` the project's ui section.
#include <QByteArray>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace paynter::test {

inline QString writeRcInstanceProject(
    const QTemporaryDir& dir, const QByteArray& ui = "{}", const QByteArray& overrides = "{}")
{
    const QByteArray json = R"j({ "formatVersion": 1, "name": "RC load",
  "parameters": [ { "name": "V0", "expression": "5", "unit": "V", "description": "source voltage" } ],
  "elements": [
    { "id": 1, "type": "Se", "name": "Vs", "position": [0, 0], "parameters": { "effort": "V0" } },
    { "id": 2, "type": "submodel", "name": "Sub", "position": [160, 0], "settings": { "definition": "rc" }, "parameters": )j"
        + overrides + R"j( } ],
  "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2, "port": "p" } } ],
  "submodels": [ { "name": "rc", "description": "R and C in series",
    "parameters": [ { "name": "Cap", "expression": "1000", "unit": "uF", "description": "capacitance" } ],
    "ports": [ { "name": "p", "kind": "power", "domain": "electrical", "element": "loop" } ],
    "elements": [
      { "id": 1, "type": "1", "name": "loop", "position": [0, 0] },
      { "id": 2, "type": "R", "name": "R1", "position": [0, -80], "parameters": { "R": "1000" } },
      { "id": 3, "type": "C", "name": "C1", "position": [100, 0], "parameters": { "C": "Cap" } } ],
    "bonds": [ { "id": 1, "from": { "element": 1 }, "to": { "element": 2 } },
               { "id": 2, "from": { "element": 1 }, "to": { "element": 3 } } ] } ],
  "outputs": [ { "name": "v_C", "quantity": "Sub.C1.e", "unit": "V" } ],
  "experiments": [ { "name": "charge", "kind": "transient", "start": 0, "stop": 5, "outputInterval": 0.01,
      "solver": { "method": "bdf", "relTol": 1e-8, "absTol": 1e-10 } } ],
  "ui": )j"
        + ui + "}\n";
    const QString path = dir.filePath(QStringLiteral("rc-load.bgproj"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size())
        return {};
    return path;
}

} // namespace paynter::test
