#pragma once
// A power bond between two element ports. Power flows from `from` to `to` (the half-arrow
// sits at `to`); flows are positive in that direction, efforts do not depend on it.
#include "core/model/ids.h"

#include <QString>

namespace paynter {

struct PortRef {
    ElementId element;
    QString port; // "p" for one-ports and junctions, "p1"/"p2" for two-ports
    bool operator==(const PortRef&) const = default;
};

struct Bond {
    BondId id;
    QString name; // optional; outputs may refer to "<name>.e" / "<name>.f"
    PortRef from;
    PortRef to;
    bool operator==(const Bond&) const = default;
};

} // namespace paynter
