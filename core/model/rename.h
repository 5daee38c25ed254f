#pragma once
// Renaming with every reference, so the model keeps working: a rename of an element of the
// main graph, a global parameter, an output or a submodel port rewrites, in one new Project,
// every place that names it:
//  - element `C1` -> `cap`: output quantities (`C1.e`), sensors' "of", the project's ports,
//    element-scoped names in expressions and in the main graph's experiments (`--set` style
//    overrides and study parameters such as a sweep's `C1.C`, a linear input's name);
//  - parameter `k`: every expression (parameters, element parameters and laws, instance
//    overrides, experiment overrides, metric options, study settings), override keys and
//    study parameter names; inside a local definition only where the definition does not
//    define `k` itself (there the name means its own entry);
//  - output `x`: experiments' outputs, metrics' and studies' outputs;
//  - port `p` of a local definition: the bond ends at instances of it.
// Names in expressions are replaced token by token, so the rest of the text is kept.
//
// A rename is refused, with the reason, if the new name is invalid or taken, or if anything
// refers to it already (a dangling reference would be merged with the renamed ones). So a
// rename back is its exact inverse, which is how undo restores everything.
#include "core/model/project.h"
#include "core/util/result.h"

namespace paynter {

Result<Project> renameElement(const Project& project, ElementId id, const QString& name);
Result<Project> renameParameter(const Project& project, const QString& from, const QString& to);
Result<Project> renameOutput(const Project& project, const QString& from, const QString& to);
// An element of a local definition: inside it as renameElement does on the main graph (its
// sensors, expressions, ports), and outside wherever an instance of it is reached, through
// instances of other definitions too: `Sub.C1.e` becomes `Sub.cap.e` in the outputs, the
// experiments, the main graph's and other definitions' sensors and expressions.
Result<Project> renameDefinitionElement(
    const Project& project, const QString& definition, ElementId id, const QString& name);
// The paths of the instances of local definition `definition` seen from `graph` ("Sub",
// "bridge.Sub"), through instances of other local definitions.
QStringList instancePathsOf(const Project& project, const Graph& graph, const QString& definition);
// `definition` is a local submodel definition's name, or "" for the project's own ports.
Result<Project> renamePort(
    const Project& project, const QString& definition, const QString& from, const QString& to);

// The rewriting of renameElement without its checks, for a name that may be hierarchical:
// making a submodel moves element `C1` into instance `sub`, and what stays outside then
// refers to `sub.C1`. Rewrites the main graph's elements, the global parameters, the
// outputs, the project's ports and the experiments on the main graph; not the definitions.
void rewriteElementReferences(Project& project, const QString& from, const QString& to);

} // namespace paynter
