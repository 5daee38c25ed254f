#pragma once
// Embedding a library component: the instance stops referring to the component's file and
// uses a copy of it among the project's own definitions, which the project then carries (and
// the editor edits in place). The definitions the component uses come along; a name already
// taken by a different definition gets a free one ("pzt_actuator_2"), an identical one is
// shared. The instance keeps its name, its bonds, its inputs and its overrides: the copy has
// the same ports and parameters.
#include "core/model/flatten.h"

namespace paynter {

struct EmbeddedComponent {
    Project project;
    QString definition; // the local definition the instance uses now
};

// Errors: `instance` is not a library instance of the project's graph, or the component's
// file is not `component` (another name).
Result<EmbeddedComponent> embedLibraryComponent(
    const Project& project, ElementId instance, const LibraryComponent& component);

} // namespace paynter
