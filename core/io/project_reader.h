#pragma once
// Internal to core/io: the JSON object -> Project mapping behind readProject, applied after
// the JSON has been parsed, its version checked and migrated to the current one.
#include "core/model/project.h"
#include "core/util/diagnostic.h"

#include <QJsonObject>

namespace paynter::io {

// Reads a root object of the current format version, collecting every error it finds in
// `errors` (the returned Project is then incomplete and must not be used) and warnings in
// `notes` if given.
Project readProjectObject(const QJsonObject& root, Diagnostics& errors, Diagnostics* notes);

} // namespace paynter::io
