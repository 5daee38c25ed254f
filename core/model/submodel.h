#pragma once
// Submodels: a bond graph with named external ports and its own parameters, used as an
// element (kind Submodel, type "submodel") of other graphs. See docs/file-format.md.
//
// A definition is either local (in a project's "submodels" array) or a library component
// (a .bgproj file whose top-level graph, parameters and "ports" are the definition).
#include "core/model/graph.h"
#include "core/parameters/parameter_table.h"

#include <QString>

#include <vector>

namespace paynter {

enum class PortKind {
    Power, // bonds of the outer graph attach here
    Input, // a signal the outer graph feeds in (the instance's `inputs`, in port order)
    Output, // a signal the outer graph may read
};

// Where a port leads inside the definition.
//   Power:  `element` is a junction (any number of outer bonds join it), or a one-port or
//           two-port whose port `port` has no inner bond (exactly one outer bond takes it),
//           or an inner submodel instance whose power port `port` is re-exported.
//   Input:  `element` is a `constant` block; connected, the outer signal replaces it;
//           unconnected, its value is the default.
//   Output: `element` is a signal block, or an inner instance whose output `port` is
//           re-exported.
struct SubmodelPort {
    QString name;
    PortKind kind = PortKind::Power;
    QString domain; // power ports: "electrical", "translation", ... ("" = not stated)
    QString element;
    QString port;
    QString description;
    bool operator==(const SubmodelPort&) const = default;
};

struct SubmodelDefinition {
    QString name;
    QString description;
    std::vector<params::Parameter> parameters; // defaults; an instance may override any
    Graph graph;
    std::vector<SubmodelPort> ports;
    bool operator==(const SubmodelDefinition&) const = default;

    const SubmodelPort* port(const QString& portName) const;
};

QString portKindName(PortKind kind); // "power", "input", "output"
bool portKindFromName(const QString& name, PortKind& kind);

// Setting keys of an instance element.
inline constexpr QLatin1String kDefinitionSetting("definition"); // name of a local definition
inline constexpr QLatin1String kLibrarySetting("library"); // name of a library component file

} // namespace paynter
