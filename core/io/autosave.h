#pragma once
// Autosave and crash recovery, built from the ordinary file machinery so that they inherit
// its guarantees: an autosave is an atomic save (saveProjectFile) to a side file, so the
// side file on disk is always a complete old or new version; recovery is an ordinary load
// (loadProjectFile), which never writes. The editor decides when to autosave and how to
// offer recovery; nothing here shows anything.
//
// Where an autosave goes (autosavePath):
//  - no autosave folder given: next to the project, as ".<file name>.autosave"
//    ("model.bgproj" -> ".model.bgproj.autosave"), so nothing is written outside the
//    project's own folder;
//  - an autosave folder given (a per-user location chosen by the GUI): as
//    "<file name>.<8 hex digits>.autosave", the digits a hash of the project's absolute
//    path so that two "model.bgproj" in different folders do not collide, with a
//    "<same name>.origin" file beside it holding that absolute path (UTF-8);
//  - a document never saved has no path: it goes to the autosave folder as
//    "<untitled name>.untitled.autosave".
#include "core/io/project_format.h"
#include "core/model/project.h"
#include "core/util/result.h"

#include <QDateTime>
#include <QString>

#include <vector>

namespace paynter::io {

struct AutosaveSlot {
    QString projectPath; // the project's file; "" for a document never saved
    QString autosaveFolder; // "" = next to the project (then projectPath is required)
    QString untitledName; // for a document never saved: letters, digits, '-', '_' ("untitled-1")
};

// The side file's path, or why the slot names none (no path and no folder, a bad name).
Result<QString> autosavePath(const AutosaveSlot& slot);

// Saves the project atomically to the slot's side file (creating the autosave folder if
// needed), with the same writer as a save: given the project file's text (`previous`), the
// side file is that text with the unsaved edits, as the next save will write it. The
// project's own file is never touched.
Diagnostics writeAutosave(
    const Project& project, const AutosaveSlot& slot, const ProjectText* previous = nullptr);

// Removes the slot's side file (and origin file); a slot with no autosave is fine. Called
// after a successful save or when the user declines recovery.
Diagnostics discardAutosave(const AutosaveSlot& slot);

struct RecoverableFile {
    QString autosavePath;
    QString projectPath; // the project it belongs to; "" for a document never saved
    QDateTime autosaved; // when the side file was last written
    QDateTime projectModified; // invalid if the project file does not exist
    // The autosave holds edits the project file does not: it is newer, or the project is gone.
    bool newerThanProject = false;
};

// Every autosave in a folder (a project folder or the autosave folder), oldest first.
std::vector<RecoverableFile> findRecoverable(const QString& folder);

// Loads an autosave for the editor: an ordinary load of the side file, which is left as it
// is (the editor discards it once the recovered project is saved).
Result<Project> recoverAutosave(const QString& autosavePath, Diagnostics* notes = nullptr);

} // namespace paynter::io
