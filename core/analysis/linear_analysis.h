#pragma once
// The `linear` experiment kind: linearise about an operating point, report the modes
// (natural frequencies and damping ratios) and the frequency response from the chosen
// inputs to the chosen outputs (20-sim's linear system analysis).
//
// Settings (Experiment::analysis), documented in docs/file-format.md:
//   { "inputs": ["force"] or [{"name": "force", "unit": "N"}],
//     "outputs": ["displacement"], "operatingPoint": "initial" | "steady", "time": 0,
//     "fmin": 0.1, "fmax": 100, "points": 200, "log": true }
#include "core/analysis/frequency_response.h"
#include "core/analysis/linear_model.h"
#include "core/units/unit.h"

#include <atomic>

namespace paynter::analysis {

struct LinearInput {
    QString name; // a source variable: a signal source block ("force"), "Vs.e" of an Se, "Is.f" of an Sf
    QString unit; // display unit of the input for |H| ("" = SI)
    double scale = 1.0;
    QString siUnit;
    bool dimensionKnown = false;
    units::Dimension dimension;
};

struct LinearSettings {
    std::vector<LinearInput> inputs;
    QStringList outputs; // empty: the experiment's outputs, or all
    OperatingPoint operatingPoint = OperatingPoint::Initial;
    double time = 0.0; // when the source values are taken (default: the experiment's start)
    FrequencyGridSettings grid;
};

// An input given as "name" or {"name": ..., "unit": ...}.
// Errors name `where` (the setting), or its ".name" or ".unit".
Result<LinearInput> readInputSpec(const QJsonValue& value, const Subject& where);

// The settings a `linear` experiment reads.
std::vector<kinds::SettingField> linearSettings();

// Reads and checks the settings; warnings (unknown keys) go to `notes`.
Result<LinearSettings> readLinearSettings(const Experiment& experiment, Diagnostics& notes);

// Resolves an input name to a source variable of the model; errors name `where` (the setting
// that names the input) and explain what can be one.
Result<int> resolveInputVariable(const CompiledModel& model, const QString& name, const Subject& where);

// The metric kinds a `linear` experiment's "metrics" list may use.
QStringList linearMetricKinds();

// What runLinear would refuse before linearising (settings, model, inputs, outputs), or its notes.
Diagnostics checkLinear(
    const Project& project, const Experiment& experiment, const QMap<QString, QString>& overrides = {});

Result<ExperimentResult> runLinear(const Project& project, const Experiment& experiment,
    const QMap<QString, QString>& overrides = {}, const std::atomic<bool>* cancel = nullptr);

} // namespace paynter::analysis
