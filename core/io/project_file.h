#pragma once
// Reading and writing .bgproj files on disk. Errors name the file; the core never shows a
// dialog, the caller decides how to present them.
#include "core/io/project_format.h"
#include "core/model/project.h"
#include "core/util/result.h"

#include <QString>

#include <optional>

namespace paynter::io {

// Larger files are refused before reading them: no real project comes close, and reading
// an arbitrary huge file picked by mistake would stall the program.
inline constexpr qint64 kMaxProjectFileSize = qint64(64) * 1024 * 1024;

// Reads and parses a project file; never modifies it. File problems are reported at the
// file's path; format problems at their JSON path (see readProject). Warnings go to `notes`.
Result<Project> loadProjectFile(const QString& path, Diagnostics* notes = nullptr);

// The file's bytes, with every check loadProjectFile makes before parsing them (a folder,
// a missing file, the size limit), and its errors.
Result<QByteArray> readProjectFileBytes(const QString& path);

// A project opened for editing, and what opening it did.
struct OpenedProject {
    Project project;
    int fileVersion = kFormatVersion; // the format version the file was written in
    QString backupPath; // the copy made before migrating it; "" if none was needed
    // The file's bytes and the project read from them, for a save that changes only what was
    // edited (writeProject with a previous text). An upgraded file has none: its text is of
    // an older format, so its first save writes the current version afresh.
    std::optional<ProjectText> text;
};

// What the editor calls (Document::open does): loadProjectFile, except that a file of an
// older format version is first copied, byte for byte and atomically, to a backup next to
// it, "<file>.v<version>.bak" (or "<file>.v<version>-2.bak", ... if that name holds other
// bytes), before it is migrated in memory; saving then writes the current version over the
// original, and the backup keeps what an older Paynter can read. If the backup cannot be
// written the file is not opened. The file itself is never modified. `chain` and
// `currentVersion` exist for tests of the backup before a real format version 2 exists.
Result<OpenedProject> openProjectForEditing(const QString& path, Diagnostics* notes = nullptr);
Result<OpenedProject> openProjectForEditing(
    const QString& path, Diagnostics* notes, std::span<const Migration> chain, int currentVersion);

// The file's text and the project read from it, if it is a readable project of the current
// format version (what a recovered autosave is saved against); nullopt otherwise.
std::optional<ProjectText> readProjectText(const QString& path);

// Writes the project atomically: the old file stays intact unless the new one was written
// completely. Errors name the path and the operating system's reason. With `previous` (the
// text the project was opened from or last saved as), the file is written as an edit of that
// text, so only the lines of what changed differ; `written`, if given, receives the bytes
// written on success.
Diagnostics saveProjectFile(const Project& project, const QString& path,
    const ProjectText* previous = nullptr, QByteArray* written = nullptr);

} // namespace paynter::io
