#pragma once
// Reading and writing .bgproj files on disk. Errors name the file; the core never shows a
// dialog, the caller decides how to present them.
#include "core/model/project.h"
#include "core/util/result.h"

#include <QString>

namespace paynter::io {

// Larger files are refused before reading them: no real project comes close, and reading
// an arbitrary huge file picked by mistake would stall the program.
inline constexpr qint64 kMaxProjectFileSize = qint64(64) * 1024 * 1024;

// Reads and parses a project file; never modifies it. File problems are reported at the
// file's path; format problems at their JSON path (see readProject). Warnings go to `notes`.
Result<Project> loadProjectFile(const QString& path, Diagnostics* notes = nullptr);

// Writes the project atomically: the old file stays intact unless the new one was written
// completely. Errors name the path and the operating system's reason.
Diagnostics saveProjectFile(const Project& project, const QString& path);

} // namespace paynter::io
