#pragma once
// From a causal bond graph to its flat equation system: one equation per bond variable
// from the element that sets it, junction sums, signal blocks, states, and the time
// derivatives that derivative causality needs (built symbolically, so no numerical
// differentiation ever happens).
#include "core/causality/causality.h"
#include "core/equations/equation_system.h"
#include "core/model/project.h"

#include <QMap>

namespace paynter::equations {

// overrides: parameter name -> expression, applied over the project's table (global
// parameters and element parameters "C1.C"); an unknown name is an error.
Result<EquationSystem> buildSystem(const Project& project, const causality::Assignment& causality,
    const QMap<QString, QString>& overrides = {});

} // namespace paynter::equations
