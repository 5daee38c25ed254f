#pragma once
// The component library: finding library components (`{"library": "NAME"}` instances) on
// disk, and flattening a project loaded from a file with them.
//
// NAME.bgproj is searched, in order, in: the folder of the file that refers to it (for a
// project, the folder it was loaded from); each folder of the environment variable
// PAYNTER_LIBRARY_PATH (':'-separated); and the shipped library (core/io/install_paths.h:
// <program folder>/../share/paynter/library when installed, else the source tree's
// resources/library, so an installed program never reads a source tree). NAME is a file
// name without folders.
#include "core/model/flatten.h"

#include <QStringList>

namespace paynter::io {

QStringList librarySearchPath(const QString& fromDirectory);

// Loads NAME.bgproj from the first folder of the search path that has it. Errors: an
// invalid name, a component found nowhere (listing every path tried), or the file's own
// read errors (prefixed with its path).
Result<LibraryComponent> findLibraryComponent(const QString& name, const QString& fromDirectory);

// flatten() with library components from disk, `projectDirectory` searched first.
Result<FlatModel> flattenProject(
    const Project& project, const QString& model, const QString& projectDirectory);

} // namespace paynter::io
