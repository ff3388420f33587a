#pragma once
// solver/hygiene: what no constraint file has to ask for but every layout
// metric measures (metrics/layout_metrics.h): no two items overlapping at
// all, the chairs a file lets tuck under their tables included; every floor
// item's use side reachable from the entry by a 0.52 m disc; the floor
// 1.2 m straight in from each door clear (most cut-off layouts are a pocket
// just past the door swing, and clearing it is progress before the next
// item becomes reachable); every use side reachable by a 0.62 m disc. The
// widths sit 2 cm above the 0.5 and 0.6 m an evaluator's agent is often
// given. The solver's last stage works on these on the base geometry,
// below the file's tiers 1..hygiene_rank (by default all of them)
// (docs/solver.md "Hygiene").
#include "dsl/constraints.h"
#include "dsl/room.h"

namespace f2s {

// The hygiene goals as a constraint set of their own, tiers 1-4 in the
// order above, on the scene's base geometry (one implicit mode); with the
// items at tier 2, every other door and open threshold of `room` reachable
// from the entry at 0.52 m.
ConstraintSet HygieneConstraints(const RoomModel& room);
constexpr int kHygieneTiers = 4;

}  // namespace f2s
