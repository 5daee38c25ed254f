#pragma once
// The rule for paths a project file mentions. A project is data: whatever it names may be
// read only from where the user put the project, and results are written only where the
// user asked. docs/reliability.md states the rule; this is its one implementation.
//
//  - A data file a project refers to (e.g. a fit's "analysis.data") is a relative path,
//    resolved against the project's folder, that must stay inside that folder (sub-folders
//    are fine). Absolute paths, ".." that leaves the folder and symbolic links that lead out
//    of it are refused; a missing file is reported with the path that was looked for.
//  - A library component is referred to by name, never by path (core/io/library.h), and
//    is searched only in the library roots.
//  - A file written for a project (results NAME.csv) takes its name from the project, so
//    that name must be a plain file name: no folder separators, not "." or "..", not empty.
#include "core/util/result.h"

#include <QString>

namespace paynter::io {

// The absolute path of `reference` inside `projectDirectory`, or an error at `location`
// (e.g. "experiment 'fit': analysis.data") saying why it is refused or missing. An empty
// projectDirectory means the current folder.
Result<QString> resolveProjectDataFile(
    const QString& projectDirectory, const QString& reference, const QString& location);

// `name` + `suffix` as a file in `directory`, or an error at `location` when the name is
// not a plain file name.
Result<QString> fileInDirectory(
    const QString& directory, const QString& name, const QString& suffix, const QString& location);

} // namespace paynter::io
