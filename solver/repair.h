#pragma once
// solver/repair: the paper's check-and-repair loop ("Constraints-based
// Evaluation and Refinement", "Termination"), kept as the baseline the
// numeric solver is compared against.
//
//   for each constraint in tier order (file order within a tier), for each
//   of its modes:
//     check it with its exact check (FindCheck);
//     while it fails and the caps allow: ask the policy for one local move,
//       validate it, apply it to a copy, re-check the constraint, and re-check
//       every already satisfied higher-priority constraint in the modes the
//       move changed;
//       - a move that breaks one of those is undone and the constraint (in
//         this mode) is skipped, as the paper says;
//       - a move that makes this constraint pass is kept (repaired);
//       - a move that makes its violation grow is undone (the next proposal
//         takes another variant); one that leaves it no worse is kept.
//   finally re-check every T1 constraint in every mode and report it.
//
// "Higher priority" is a lower tier number (the paper's Table 1 and the
// project's brief); RepairOptions::protect can widen it to every constraint
// processed earlier. Either way a move for one mode of a constraint may not
// break the same constraint in a mode where it holds (that trades the
// violation, it does not resolve it). Only violations the move introduces
// count. Judged kinds (llm_check, vlm_check) have no exact check and are
// reported as not checked here.
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "solver/repair_policy.h"

namespace f2s {

enum class RepairProtect {
  kLowerTier,  // satisfied constraints of a lower tier number (the paper)
  kEarlier,    // every satisfied constraint processed before this one
};

struct RepairOptions {
  int max_actions_per_constraint = 12;  // proposals per (constraint, mode)
  int max_total_actions = 2000;         // proposals in the whole run
  double time_limit_s = 300;
  MoveLimits limits;                    // every proposal is validated against these
  RepairProtect protect = RepairProtect::kLowerTier;
  bool verbose = false;                 // progress on stderr
};

// What became of one (constraint, mode).
struct ConstraintOutcome {
  std::string id, kind, mode;
  int tier = 1;
  // passed       held when first checked
  // repaired     failed, then a kept move made it pass
  // failed       still fails: the caps were reached or every move was undone/rejected
  // skipped      a move would have broken a satisfied higher-priority constraint
  // no_action    the policy had no local action (e.g. size_ratio: replace, not move)
  // not_checked  a judged kind (no exact check), or the check does not apply
  // not_reached  the total cap or the time limit ended the run first
  std::string status;
  int actions = 0;
  std::string note;
  double violation_before = 0, violation_after = 0;
};

struct RepairStep {
  std::string constraint, mode;
  int tier = 1;
  RepairAttempt attempt;
};

struct RepairResult {
  std::string policy;
  Scene scene;
  Evaluation before, after;  // full evaluations for the report (not counted below)
  std::vector<ConstraintOutcome> outcomes;  // in processing order
  std::vector<RepairStep> steps;            // every proposal, in order
  std::vector<CheckResult> t1_recheck;      // the final T1 re-check, every mode
  bool t1_recheck_pass = false;
  int check_evaluations = 0;  // exact checks the loop ran, the final T1 re-check included
  int actions = 0;            // proposals
  int kept = 0, undone = 0, rejected = 0;
  int llm_calls = 0;
  long long prompt_tokens = 0, completion_tokens = 0;
  double time_s = 0;
  bool hit_total_cap = false, timed_out = false;
};

RepairResult RepairLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, RepairPolicy& policy,
                          const RepairOptions& options = {});

// The report written by `f2s repair --report` (format function2scene/report@1, method "repair").
Json RepairReport(const RepairResult& r, const std::string& scene, const std::string& constraints);

}  // namespace f2s
