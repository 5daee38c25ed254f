#pragma once
// Imports a BondGraphTools model file (.bg) as a Paynter project with the same state
// equations (docs/interchange.md).
//
// BondGraphTools orients every port's power into its component and lets a bond join any two
// ports; Paynter orients power along each bond. The import keeps the equations by choosing
// each bond's direction from the ports it joins:
// - a 1-junction's non_inverting port takes the bond in, its inverting port sends it out
//   (the flow into the junction is +f or -f of the common flow, efforts summed with the same
//   signs); a bond between two non_inverting (or two inverting) ports goes through a
//   two-bond 0-junction that flips the flow's sign;
// - 0-junctions and one-ports accept either direction (Paynter flips the port flow with it);
//   storage and resistors prefer power in, sources power out;
// - base/TF (e_1 = r e_0, f_0 = -r f_1, ports 0, 1) is a TF p1 = 0, p2 = 1 with n = 1/r;
//   base/GY (e_1 = -R f_0, e_0 = R f_1) is a GY with r = -R;
// - C (q = C e), I (p = L f), R (e = r f), Se (e), Sf (f out of the source) keep their
//   parameters; a source without a value (a BondGraphTools control variable) becomes a source
//   of 0, with a note;
// - a compound model is a submodel definition; each of its `ports` lines exposes an SS
//   component, which becomes a 0-junction of the same name carrying the port.
// Positions are laid out automatically (core/model/auto_layout). Anything else — another
// component library, base/PH, symbolic parameter values, unbonded ports — is an error naming
// the file and line.
#include "core/model/project.h"
#include "core/util/result.h"

#include <QByteArray>
#include <QString>

namespace paynter::io {

// `sourceName` (the file path) prefixes every location: "model.bg:12".
Result<Project> importBondGraphTools(
    const QByteArray& text, const QString& sourceName, Diagnostics* notes = nullptr);
Result<Project> importBondGraphToolsFile(const QString& path, Diagnostics* notes = nullptr);

} // namespace paynter::io
