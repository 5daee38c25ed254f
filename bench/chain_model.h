#pragma once
// The scaling model of rows 3, 4 and 6: N mass-spring-damper modules in a line, driven by
// a step force on the first mass. Module i is a 1-junction (the velocity of mass i) with
// its mass (I) and damper to ground (R), and a 0-junction with the spring (C) to the next
// mass; the last spring holds the last mass to the ground. 5 elements, 5 bonds and 2
// states per module. Ids follow the chain, so the states come out in chain order.
#include "core/model/project.h"

namespace paynter::bench {

// `withLastBond` false leaves the last spring unbonded (row 6 adds that bond).
Project chainProject(int modules, bool withLastBond = true);

// The bond row 6 adds: from the last 0-junction to the last spring.
Bond lastChainBond(int modules);

} // namespace paynter::bench
