#pragma once
// solver/compile: turns (scene, constraints, current layout) into Ceres
// terms, one group per (constraint, mode), each remembering its tier and
// the blocks it reads. Surrogates that depend on the layout (path
// waypoints, open-floor centroids, nearest walls, broad-phase pairs) are
// taken from the exact checks of the current layout and rebuilt between solves.
#include <ceres/ceres.h>

#include <memory>
#include <string>
#include <vector>

#include "dsl/room.h"
#include "solver/pose_table.h"

namespace f2s {

struct Term {
  std::string constraint;
  std::string mode;
  int tier = 1;
  double weight = 1;
  ceres::CostFunction* cost = nullptr;  // owned by the problem once added
  std::vector<int> slots;
};

struct TermOptions {
  int max_tier = 1;              // build terms of tiers 1..max_tier
  double hard_margin = 0.01;     // metres kept between items in T1 terms
};

std::vector<Term> BuildTerms(const Scene& scene, const RoomModel& room, const ConstraintSet& set, PoseTable* poses,
                             const TermOptions& options);

}  // namespace f2s
