#pragma once
// The table of experiment kinds this version knows, in the order menus show them.
#include "core/kinds/experiment_kind.h"

namespace paynter::kinds {

const std::vector<ExperimentKind>& experimentKinds();
// nullptr when no kind has that name.
const ExperimentKind* findExperimentKind(const QString& name);
QStringList experimentKindNames();

} // namespace paynter::kinds
