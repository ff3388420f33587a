#pragma once
// solver/search, aimed moves: one failing constraint at a time, a discrete
// change that makes it pass outright and leaves the rest to the next Ceres
// solve — a seat set beside its table and turned to it, a coffee table
// brought to its sofa, an outlying cluster member put next to its anchor, an
// item turned to face or align with its partner or set in front of it (a
// sofa before its screen, its coffee table carried along), an item that blocks a path
// or a clearance zone moved to a free spot nearby, an overlapping pair parted
// (a seat pulled straight back from what it faces), a blocker at a
// `reachable` bottleneck pushed away from it, an item pushed out of a door's
// approach box, a wall item over a window or door hung on a solid stretch of
// wall, a wall item out of reach hung lower (heights are not solver
// variables). Ceres alone cannot make
// these: the partner is often behind other furniture, and the overlap
// barrier holds the item on the wrong side.
#include <random>
#include <vector>

#include "solver/moves.h"

namespace f2s {

std::vector<Move> ProposeTargetedMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                                       const Evaluation& eval, int tier, std::mt19937* rng, int max_moves);

}  // namespace f2s
