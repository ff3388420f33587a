#pragma once
// solver/tiers + solver/search: the lexicographic driver. Tier k is solved
// with tiers 1..k-1 held by growing penalty multipliers (an augmented-
// Lagrangian-style outer loop that only raises the weight of an earlier term
// that is violated), re-planning the path surrogates between solves; after
// each tier the exact checks decide, and a tier that makes any earlier tier
// worse is rolled back. Jittered restarts of the items that still break T1
// unjam clusters. The result is never lexicographically worse than the input.
#include <atomic>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "checks/floor_area_bound.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

struct SolveOptions {
  unsigned seed = 1;
  double time_limit_s = 30;
  int restarts = 12;         // jittered restarts for T1
  int outer_iterations = 4;  // re-plans per tier
  bool verbose = false;      // progress on stderr
  int threads = 1;           // search candidates solved in parallel
  int search_rounds = 12;    // rounds without an accepted move before the search (or hygiene) stops
  int search_batch = 4;      // candidate moves per round
  // A search candidate is solved with only the items its move changed and
  // those within this distance of them free, the rest held where they are
  // (negative: every item free). Keeps a move's solve from dragging the
  // whole room off what the tier stages settled.
  double search_radius_m = 1.0;
  // solver/hygiene's circulation goals' place in the order: below the
  // file's tiers 1..rank, above the rest (1: right after the hard tier, as
  // the paper ranks circulation; 6: below every tier, never costing a pass).
  int hygiene_rank = 1;
  // Items square to the room's walls keep their yaw in every Ceres solve:
  // only discrete moves (quarter turns, facing moves, square-up) turn them.
  bool hold_square_yaw = true;
  // Independent starts with seeds seed, seed + 1, ..., from the input but
  // the third, which solves a layout built afresh (solver/constructive_start):
  // the search is local, and where it starts decides which layout a crowded
  // room ends in. The best (by the hygiene stage's order) is kept. A start after the
  // first begins only with at least half the first one's time left, and none
  // once a start meets every numeric constraint and hygiene goal.
  int starts = 1;  // the commands (f2s solve, f2s design) use kCommandStarts
  // Set (by a signal handler, another thread) to stop the solve at its next
  // time-limit check, as if the time were up: the result is the best layout
  // found so far, whole. Not owned; may be null.
  const std::atomic<bool>* cancel = nullptr;
};

struct IterationRecord {
  int tier = 0, outer = 0, iteration = 0;
  double cost = 0, time_s = 0;
};

struct TierRecord {
  int tier = 0;
  int iterations = 0, residual_evaluations = 0, terms = 0;
  double cost_before = 0, cost_after = 0, time_s = 0;
  double build_s = 0, check_s = 0;  // compiling terms, exact checks
  bool accepted = true;
  std::array<int, 7> failures_after{};
};

struct SolveResult {
  Scene scene;
  Evaluation before, after;
  std::vector<TierRecord> tiers;
  std::vector<IterationRecord> trace;
  double time_s = 0;
  int restarts_used = 0;
  int search_trials = 0, search_accepted = 0;
  // solver/hygiene's goals (overlap at all, reach at 0.52 and 0.62 m) on the
  // base geometry before and after its stage, and the moves it kept.
  Evaluation hygiene_before, hygiene_after;
  int hygiene_accepted = 0;
  bool timed_out = false;
  int starts_run = 1, start_chosen = 0;  // SolveOptions::starts; the kept one's index (its seed: seed + index)
  // Modes whose floor items cannot all fit (checks/floor_area_bound.h): T1
  // is then out of reach for any layout, not only for this search.
  std::vector<FloorAreaExcess> floor_area_excess;
};

// The starts `f2s solve` and `f2s design` run by default (`--starts`).
constexpr int kCommandStarts = 3;

SolveResult SolveLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, const SolveOptions& options);

// The command line's default for `threads`: the machine's cores, at most 4
// (a batch holds 4-9 candidates). The result does not depend on it; how much
// search fits in the time limit does.
int DefaultSolverThreads();

}  // namespace f2s
