#pragma once
// solver/hygiene: what no constraint file has to ask for but every layout
// metric measures (metrics/layout_metrics.h): no two items overlapping
// beyond the tucks the file allows (in 3-D, on: items included: a monitor
// on a desk into a wall-hung TV is a collision the file's no_overlap
// exempts and a metric counts), and every footprint inside the floor
// (the base pose of an item every mode moves is checked by no mode, yet it
// is the `location` an evaluator reads); every floor item's use side reachable
// from the entry by a 0.52 m disc; no overlap at all, the tucked chairs
// included (an evaluator counts box overlaps; the paper lets a chair tuck,
// it does not ask it to); every spot of the floor a 0.5 m disc fits in
// reachable (no pockets: the navigability metric); the floor 1.2 m
// straight in from each door clear (most cut-off layouts are a pocket just
// past the door swing, and clearing it is progress before the next item
// becomes reachable); every use side reachable by a 0.62 m disc. The reach
// widths sit 2 cm above the 0.5 and 0.6 m an evaluator's agent is often
// given. The solver's last stage works on these on the base geometry
// (docs/solver.md "Hygiene").
#include "dsl/constraints.h"
#include "dsl/room.h"

namespace f2s {

struct Evaluation;

// The hygiene goals as a constraint set of their own, tiers 1-6 in the
// order above, on the scene's base geometry; with the items at tier 2,
// every other door and open threshold of `room` reachable from the entry at
// 0.52 m, and, when `file` has modes with states or moves of their own, the
// items reachable at 0.52 m in each of them (the base geometry is then the
// goals' mode kHygieneBaseMode, the file's modes follow). Tier 1 allows the
// pairs `file`'s `no_overlap` constraints allow.
ConstraintSet HygieneConstraints(const RoomModel& room, const ConstraintSet& file);
inline constexpr const char* kHygieneBaseMode = "(base)";
// Tiers 1..kHygieneCirculationTiers (what the metrics count: overlaps and
// items cut off at 0.5 m) rank at the solver's `hygiene_rank`, after the
// file's tiers 1..rank; the others (no pockets, the door approaches, the
// wider reach) below every tier of the file.
constexpr int kHygieneCirculationTiers = 3;
constexpr int kHygieneTiers = 6;

// The goals whose terms a solved hygiene candidate gets: those up to the
// first that fails in `eval` (all of them when none does). A later goal's
// terms measured worse: with every goal's terms, the generated rooms ended
// with fewer items reachable (docs/benchmarks.md, session 8).
ConstraintSet GoalsThroughFirstFailing(const ConstraintSet& goals, const Evaluation& eval);

}  // namespace f2s
