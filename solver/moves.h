#pragma once
// solver/search's neighbourhood: discrete changes Ceres cannot make by
// itself (it is local), proposed for the items that break the lowest failing
// tier: another wall for items that stand against one, quarter turns,
// swapping two items of similar size, a jump to a random free spot, an
// askew item squared up to its nearest wall; a whole cluster moved rigidly
// (solver/group_moves.h); and
// about half of each batch aimed at single failing constraints
// (solver/targeted_moves.h).
#include <random>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

struct Move {
  std::string description;
  Scene scene;
};

// Moves aimed at the lowest tier from `from_tier` on that fails and has a
// move to offer (its failures' items are not all fixed); *aimed_at gets
// that tier (0: no move).
std::vector<Move> ProposeMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                               const Evaluation& eval, std::mt19937* rng, int max_moves, int from_tier = 1,
                               int* aimed_at = nullptr);

}  // namespace f2s
