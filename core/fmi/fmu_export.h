#pragma once
// An FMI 2.0 co-simulation FMU of a project's model (docs/interchange.md): a zip (libzip)
// holding modelDescription.xml (parameters with SI units, outputs, the default experiment),
// binaries/linux64/<modelIdentifier>.so — Paynter's FMU runtime (fmu/), which embeds the
// core — and resources/model.bgproj, the flattened model with the chosen experiment's
// solver settings and parameter values, which the runtime compiles at instantiation.
#include "core/fmi/fmu_variables.h"

#include <QByteArray>
#include <QString>

namespace paynter::fmi {

struct FmuOptions {
    QString model; // a submodel definition instead of the main graph
    QString experiment; // a transient experiment: its solver, times, outputs and parameters ("" = defaults)
    QString runtimeLibrary; // the FMU runtime shared library to embed
    QString generationTool = QStringLiteral("Paynter");
};

// What goes into the FMU besides the binary; pure, so tests can look at it.
struct FmuContents {
    QString modelIdentifier; // a C identifier, the binary's name
    QString guid;
    QByteArray modelDescription;
    QByteArray resourceProject; // resources/model.bgproj
};

// The model as the runtime will see it: flattened, the experiment's overrides applied.
Result<FmuContents> fmuContents(
    const Project& project, const FmuOptions& options, const QString& sourceDirectory);

// Writes the .fmu at `path` (atomically: a temporary file renamed at the end).
Diagnostics writeFmu(
    const Project& project, const FmuOptions& options, const QString& sourceDirectory, const QString& path);

// The experiment stored in resources/model.bgproj.
inline constexpr const char* kFmuExperiment = "fmu";

} // namespace paynter::fmi
