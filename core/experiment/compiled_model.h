#pragma once
// The whole path from a project to something that can be simulated: structure check,
// causality, equations, tape. The CLI's `check`, `equations` and `run` and the GUI all
// go through here, so they agree on every number.
#include "core/causality/causality.h"
#include "core/equations/equation_system.h"
#include "core/equations/tape.h"
#include "core/model/domain_check.h"
#include "core/model/project.h"

#include <QMap>

#include <optional>

namespace paynter {

struct CompiledModel {
    causality::Assignment causality;
    equations::EquationSystem system;
    equations::Tape tape; // parameters already set
    Diagnostics notes; // warnings: derivative causality, algebraic loops
    Project flat {}; // what was compiled: the chosen model with its submodels flattened
    ModelDimensions dimensions {}; // domains, SI units of quantities, dimension problems

    // Flattens first (core/model/flatten.h): `model` names a submodel definition of the
    // project to compile instead of the main graph; library components are searched in
    // `sourceDirectory` (the project's folder) first. Dimension problems do not stop the
    // build: they are in `dimensions.problems` (`check` fails on them, runs warn).
    static Result<CompiledModel> build(const Project& project, const QMap<QString, QString>& overrides = {},
        const QString& model = {}, const QString& sourceDirectory = {});

    // This model with the expressions of some parameters (names as in `overrides`) changed:
    // the parameter table re-evaluated from the changed entries on, the tape's values, the
    // input breakpoints, the value checks and the dimensions refilled; the graph, causality,
    // equations and tape program are kept. Only values can change, so the result equals
    // build() with the same overrides, value for value (tests/core/experiment/
    // test_compiled_model_parameters). nullopt when an expression does not apply (an
    // unknown name, a syntax error, a cycle, a value check failing): build() then says why.
    std::optional<CompiledModel> withParameters(const QMap<QString, QString>& expressions) const;

    // Resolves an output quantity ("C1.e", "C1.state", "u_in", ...) to a variable.
    int resolveQuantity(const QString& quantity) const;

    // `notes` is structureNotes, then the value checks' notes, then causalityNotes.
    Diagnostics structureNotes {};
    Diagnostics causalityNotes {};
};

} // namespace paynter
