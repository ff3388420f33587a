#pragma once
// solver/repair's refinement policies: given one failing constraint in one
// mode, its exact measurement (the CheckResult) and the scene, propose one
// local move of one item. The loop (solver/repair.h) applies it, re-checks,
// and keeps or undoes it; the policy only proposes.
//
// Two policies share the interface:
//   scripted  the IF FAIL actions of the paper's appendix as deterministic
//             local moves keyed by the constraint kind (MakeScriptedPolicy);
//   llm       the constraint's rule and IF FAIL text, the measurements and
//             the scene sent to a chat model that answers with a JSON move
//             (solver/llm_policy.h).
// Every proposal, whatever its source, passes ValidateMove before it is
// applied: the item exists and may move, every number is finite, the step is
// bounded.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "checks/check_context.h"
#include "checks/check_result.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

// One local refinement action: translate `item` by (dx, dy, dz) metres in
// world axes (+X east, +Y up, +Z south) and turn it by `rotate_deg`
// (clockwise seen from above, like the compass bearing `facing`). `group`
// items are translated with it (a cluster moved as a whole); items standing
// `on:` a moved item ride along. The pose edited is the item's own pose in
// `mode` when that mode `moves` the item, else its shared pose.
struct RepairMove {
  std::string item;
  double dx = 0, dy = 0, dz = 0, rotate_deg = 0;
  std::vector<std::string> group;
  std::string mode;
  std::string description;  // what the policy meant, for the report
  // Non-empty: the policy's answer was unusable (why). The loop records it
  // as rejected and never applies it.
  std::string invalid;
};

Json ToJson(const RepairMove& m);

// What became of one proposal.
enum class AttemptOutcome {
  kRepaired,  // applied; the constraint now passes
  kKept,      // applied; still failing, not worse
  kWorse,     // undone: the constraint's violation grew
  kBroke,     // undone: an already satisfied higher-priority constraint failed
  kRejected,  // never applied: ValidateMove refused it (or the answer was unusable)
};
const char* ToString(AttemptOutcome o);

struct RepairAttempt {
  RepairMove move;
  AttemptOutcome outcome = AttemptOutcome::kKept;
  std::string note;  // why rejected, which constraint broke
  double violation_before = 0, violation_after = 0;
};

// Everything a policy sees for one proposal.
struct RepairRequest {
  const CheckContext& ctx;          // the current scene in the failing mode
  const Constraint& constraint;
  const CheckResult& result;        // the failing exact check
  const std::vector<RepairAttempt>& history;  // earlier attempts on this (constraint, mode)
};

class RepairPolicy {
 public:
  virtual ~RepairPolicy() = default;
  virtual std::string name() const = 0;
  // One move, or nothing when the policy has no local action for this
  // failure (the paper's "flag for replacement" cases: size, body fit).
  // `why` says why not.
  virtual std::optional<RepairMove> Propose(const RepairRequest& request, std::string* why) = 0;
  // Chat calls and tokens spent (0 for policies that call nothing).
  virtual int calls() const { return 0; }
  virtual long long prompt_tokens() const { return 0; }
  virtual long long completion_tokens() const { return 0; }
};

struct MoveLimits {
  double max_step_m = 1.0;      // |dx|, |dy|, |dz|
  double max_rotate_deg = 180;  // |rotate_deg|
};

// Empty when the move may be applied, else the reason (unknown item, a fixed
// item, a non-finite number, a step out of bounds, an unknown group member,
// a mode that does not exist, a move that changes nothing).
std::string ValidateMove(const RepairMove& move, const Scene& scene, const ConstraintSet& set, const MoveLimits& limits);

// Applies a validated move in place. Returns the modes whose layout changed
// (a shared pose changes every mode that does not give the item a pose of its own).
std::vector<std::string> ApplyMove(const RepairMove& move, Scene* scene, const ConstraintSet& set);

// The paper's design standards (Panero & Zelnik, cited by the paper's
// refinement step): what the scripted actions fall back on where a
// constraint leaves a figure open, and what the LLM is told.
struct DesignStandards {
  double circulation_m = 0.914;       // 36" primary circulation path
  double bed_side_min_m = 0.61;       // 2'0" - 3'0" side clearance around a bed
  double bed_side_max_m = 0.914;
  double behind_diners_m = 1.016;     // 3'4" behind seated diners
  double conversation_max_m = 2.438;  // conversation groups within 8 ft
  double door_swing_margin_m = 0.05;  // kept clear beyond a door's swing arc
};
std::string DesignStandardsText(const DesignStandards& s);

struct ScriptedPolicyOptions {
  double max_step_m = 0.6;   // one action never moves an item farther
  double clearance_m = 0.01; // moved this far past the contact
  DesignStandards standards;
};
std::unique_ptr<RepairPolicy> MakeScriptedPolicy(const ScriptedPolicyOptions& options = {});

}  // namespace f2s
