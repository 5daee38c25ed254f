#pragma once
// Flattening: a project whose graph contains submodel instances becomes one plain graph,
// so that validation, causality, equations and the tape never see the hierarchy.
//
// Naming: the elements and bonds of instance "pzt" become "pzt.Kp", "pzt.B1"; nested
// instances give "bridgeI.armA.k". A definition's parameters become table entries
// "<instance>.<name>" whose defaults resolve in the instance (inner names first, then
// outwards); the instance's `parameters` override them, or an inner element's parameter
// ("Kp.C"), or a nested instance's ("armA.k"), and are read in the scope the instance sits
// in. Unnamed inner bonds between two junctions are named "<instance>.b<id in definition>".
//
// Ids: elements and bonds of the top graph keep theirs; the content of instances gets new
// ids above them, level by level: a graph's plain elements in id order, then its instances
// in id order (depth first), then its bonds in id order.
//
// Ports: see core/model/submodel.h. A power port's domain becomes the "domain" (or
// "domain1"/"domain2") setting of the element it leads to. A connected input port's
// constant block is removed and its readers read the outer signal instead. A reader of an
// instance with several outputs names the one it reads with the setting "input<k>" (k =
// 1-based position in its `inputs`).
#include "core/model/project.h"
#include "core/util/result.h"

#include <functional>
#include <memory>

namespace paynter {

// A library component, loaded: the file it came from and its content (top-level graph,
// parameters and ports are the definition; its "submodels" are what it may use).
struct LibraryComponent {
    QString path;
    std::shared_ptr<const Project> project;
};

// Finds and loads the component `name`, searching `fromDirectory` (the folder of the file
// that refers to it) first. Errors name what was searched.
using LibraryResolver
    = std::function<Result<LibraryComponent>(const QString& name, const QString& fromDirectory)>;

struct FlattenOptions {
    QString model; // "" = the main graph; else a definition in project.submodels
    QString directory; // the project's folder, searched first for library components
    LibraryResolver library; // empty: library references are an error
    int maxDepth = 32; // nesting deeper than this is refused
    std::size_t maxElements = 1'000'000; // a flat graph larger than this is refused (fan-out multiplies)
};

// One instance of the hierarchy, for listings.
struct InstanceInfo {
    QString path; // "bridgeI.armA"
    QString definition; // the definition's name
    QString source; // "local" or the library file's path
    int depth = 1; // 1 = in the top graph
};

struct FlatModel {
    Project project; // plain graph; parameters = globals then instance parameters; no ports, no submodels
    std::vector<InstanceInfo> instances; // in expansion order (a parent before its children)
};

// Errors name the instance by its hierarchical path ("element 'bridgeI.armA'"): unknown
// definitions, missing library files, recursion, too deep nesting, unknown ports or
// overrides, ports that lead nowhere valid.
Result<FlatModel> flatten(const Project& project, const FlattenOptions& options);

// True if the graph has no submodel instances.
bool isFlat(const Graph& graph);
// False when flattening the model would only copy the project: the main graph, flat, and
// no port domains to state.
bool needsFlattening(const Project& project, const QString& model);

} // namespace paynter
