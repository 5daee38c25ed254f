#pragma once
// The outputs an analysis reports, resolved to model variables with their display units.
#include "core/experiment/compiled_model.h"
#include "core/units/unit.h"

#include <QStringList>

#include <vector>

namespace paynter::analysis {

struct ResolvedOutput {
    QString name;
    QString unit; // display unit ("" = SI)
    double scale = 1.0; // SI value = scale * displayed value
    QString siUnit; // SI unit text: of the display unit, else of the quantity's domain; "" when unknown
    bool dimensionKnown = false;
    units::Dimension dimension;
    int variable = -1;
};

// `names` (empty: the experiment's outputs, or all of the project's) resolved against the
// compiled model. A name the project lacks is an error of `where` (the setting that lists it);
// an output the model cannot compute is an error of the output.
Result<std::vector<ResolvedOutput>> resolveOutputs(const Project& project, const CompiledModel& model,
    const QStringList& names, const QStringList& experimentOutputs, const Subject& where);

// The display unit of a ratio output/input, e.g. "mm/N"; "" when both are SI.
QString ratioUnit(const QString& numerator, const QString& denominator);

} // namespace paynter::analysis
