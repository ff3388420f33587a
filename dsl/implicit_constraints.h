#pragma once
// The paper's T1 holds for every layout whether or not a file spells it
// out: a constraint file that has no inside_room, no_overlap,
// door_swing_clear or supported constraint gets one over every item (ids
// "implicit-...",
// rule text saying so). Commands add them unless told not to
// (--no-implicit); docs/format.md lists this as an extension. (Reachability
// of every item, kind `reachable`, is not added: measured on the examples
// it cost more explicit paths than it won, docs/solver.md.)
#include "dsl/constraints.h"

namespace f2s {

// Returns how many constraints were added.
int AddImplicitConstraints(ConstraintSet* set);

}  // namespace f2s
