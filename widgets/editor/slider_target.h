#pragma once
// What a slider's parameter name ("t_h", "C1.C", "pzt_I.K_p", "Sub.R1.R") stands for in the
// document: a global parameter, an element's own parameter, or an override on a submodel
// instance (the part after the instance's name is the override's key, as the flattener reads
// it: a definition parameter, an inner element's "R1.R", a nested instance's "armA.k"). The
// slider's value is the document's expression there: the override when the instance has
// one, else what the definition says; the edit on release sets that expression.
#include "core/model/connection_plan.h"
#include "core/model/project.h"

#include <QString>

#include <optional>

namespace paynter::widgets {

struct SliderTarget {
    enum class Kind { Global, ElementOwn, InstanceOverride };
    Kind kind = Kind::Global;
    int parameterIndex = -1; // Global: into project.parameters
    ElementId element; // ElementOwn, InstanceOverride: the element that gets the edit
    QString key; // its parameter, or the instance's override key
    QString expression; // what the document says now (the definition's default when not overridden)
    QString unit; // the expression's unit; empty for SI
};

// The target of `parameter`, or why there is none (`why`, for the status bar).
std::optional<SliderTarget> sliderTarget(const Project& project, const QString& parameter,
    const DefinitionLookup& definitions, QString* why = nullptr);

} // namespace paynter::widgets
