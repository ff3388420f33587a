#pragma once
// Runs every exact check of a constraint file on a scene, mode by mode, and
// summarizes per tier. Judged kinds come back `skipped` (llm/judge fills
// them in when an endpoint is configured).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "checks/check_result.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

struct TierSummary {
  int passed = 0, failed = 0, skipped = 0;
};

struct Evaluation {
  std::vector<CheckResult> results;
  std::array<TierSummary, 7> tiers;  // index 1..6
  // false when EvaluateOptions::stop_after ended it early: `results` then
  // holds only the tiers evaluated (still in mode-major order).
  bool complete = true;
  bool t1_all_pass() const { return tiers[1].failed == 0; }
  int numeric_total() const;
  int numeric_passed() const;
  // Sum of violations per tier: the solver's lexicographic objective.
  std::array<double, 7> violation_by_tier() const;
  std::array<int, 7> failures_by_tier() const;
};

struct EvaluateOptions {
  std::string only_mode;  // empty: every mode
  bool want_paths = true; // compute the shortest path of each path constraint
  // The widest passage of a passing path_clearance (false: a pass is only
  // known to pass, one connectivity query instead of a bisection; what a
  // solver's candidate needs, its violation being 0 either way).
  bool measure_passes = true;
  // Called after each tier t (every mode's results of tiers 1..t in hand);
  // true stops the evaluation there. A search keeps only candidates better
  // than its incumbent, and one already worse on tiers 1..t is worse
  // whatever its later tiers hold.
  std::function<bool(int tier, const Evaluation& so_far)> stop_after;
};

Evaluation Evaluate(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                    const EvaluateOptions& options = {});

Json ToJson(const Evaluation& e);

}  // namespace f2s
