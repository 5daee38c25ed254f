#pragma once
// The scalar variables an FMU of a compiled model offers (FMI 2.0, docs/interchange.md), in
// value-reference order: every parameter-table entry (an entry given as a number is a
// `parameter` the importer may set before initialisation, a formula a `calculatedParameter`),
// then the outputs the experiment records (or all of the project's), `output`s in SI units
// ("outputs.NAME" where a parameter has the output's name).
// The exporter (core/fmi/fmu_export) and the FMU's runtime (fmu/) both derive the list from
// the same flat project, so value references agree.
#include "core/experiment/compiled_model.h"

#include <QString>

#include <vector>

namespace paynter::fmi {

enum class Causality { Parameter, CalculatedParameter, Output };

struct ScalarVariable {
    QString name;
    Causality causality = Causality::Parameter;
    int parameter = -1; // table index (parameters)
    int variable = -1; // equation-system variable (outputs)
    QString unit; // SI, "" if unknown or dimensionless
    QString description;
};

// Errors name an output whose quantity the model lacks.
Result<std::vector<ScalarVariable>> scalarVariables(
    const CompiledModel& model, const Project& project, const Experiment& experiment);

} // namespace paynter::fmi
