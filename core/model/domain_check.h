#pragma once
// Dimensional analysis of a flattened model: every parameter's expression against its
// declared unit, every element parameter against what its element needs in its domain,
// nonlinear laws against their port variables, and display units of outputs against their
// quantities. Also gives each output quantity its SI unit.
//
// Rules (see also core/units/dimension_check.h):
//  - A parameter with a unit and a constant expression ("45" [GPa]) has that unit's
//    dimension. With a formula, the formula's dimension must equal the unit's, and the
//    unit must be SI-scaled (a formula gives an SI value; "mm" would scale it by 1e-3).
//  - A parameter without a unit ("") and a constant expression is untyped: it fits any
//    dimension and nothing using it is checked. Write "1" to declare a dimensionless one.
//  - An element parameter that is a constant is in SI of what it needs (a bare "100" for
//    an R in translation is 100 N*s/m). A formula must have the needed dimension.
//  - TF: e1 = n*e2, so [n] = [e1]/[e2]; GY: e1 = r*f2, so [r] = [e1]/[f2].
//  - Bonds in a cluster whose domain is unresolved are not checked (a note says so).
#include "core/model/domain.h"
#include "core/model/project.h"

#include <QHash>

namespace paynter {

struct QuantityUnit {
    units::Dimension dimension;
    QString unit; // how to write it: "m/s", "N*m", "rad"
};

struct ModelDimensions {
    DomainAssignment domains;
    std::vector<std::optional<units::Dimension>> parameters; // per table entry; nullopt = untyped
    Diagnostics problems; // dimension errors: `check` fails on them, runs report them as warnings
    Diagnostics notes; // unresolved domains
    QHash<QString, QuantityUnit>
        quantities; // "mass.f", "TF1.p2.e", "spring.state", "B1.e", "b3.f", sensors, "t"

    std::optional<QuantityUnit> quantity(const QString& name) const;
};

// `flat` has no submodel instances; `table` is its built parameter table (globals,
// instance parameters and the element parameters "<element>.<parameter>").
ModelDimensions checkDimensions(const Project& flat, const params::ParameterTable& table);

} // namespace paynter
