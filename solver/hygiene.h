#pragma once
// solver/hygiene: what no constraint file has to ask for but every layout
// metric measures (metrics/layout_metrics.h): no two items overlapping at
// all, the chairs a file lets tuck under their tables included; every floor
// item's use side reachable from the entry by a 0.45 m disc, then by a
// 0.6 m one. The solver's last stage works on these on the base geometry,
// accepting a change only when no tier of the user's constraints loses a
// pass, so they order layouts the constraints cannot tell apart
// (docs/solver.md "Hygiene").
#include "dsl/constraints.h"

namespace f2s {

// The hygiene goals as a constraint set of their own, tiers 1-3 in the
// order above, on the scene's base geometry (one implicit mode).
ConstraintSet HygieneConstraints();

}  // namespace f2s
