#pragma once
// Judges for what has no number: `llm_check` and `vlm_check` constraints,
// evaluated after solving, reported, never optimized. Each tool is the
// paper's (appendix "Evaluation Tools"), with its return vocabulary mapped to
// pass or fail:
//
//   size_check              normal                     | big, small
//   reach_check             reachable                  | too_high, too_low, too_deep
//   posture_check           fits                       | too_tight, poor_posture
//   object_in_zone          correctly_placed           | misplaced, missing
//   activity_support_check  supported                  | unsupported, undersized, oversized
//   workflow_check          optimal, suboptimal        | backtracking, cross_path
//   multi_activity_check    compatible                 | conflict  (+ conflicting_pair)
//   glare_check             no_risk                    | glare_risk
//   acoustic_check          separated                  | acoustic_risk
//   visual_balance_check    balanced                   | imbalanced (+ free-text assessment)
//
// `suboptimal` passes: the paper's A3 rule fails only on backtracking or a
// cross-path collision. The paper's visual_balance_check returns free text;
// the VLM is asked for that text and for a balanced/imbalanced verdict
// against the rule's PASS IF ("no extreme visual weight imbalance").
//
// Without a configured endpoint every judged constraint is `skipped`, never
// passed; a vlm_check without a plan image is `skipped` too; an endpoint
// failure or an answer outside the vocabulary is `error`.
#include <optional>
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/scene.h"
#include "llm/client.h"

namespace f2s::llm {

enum class JudgeStatus { kPass, kFail, kSkipped, kError };
const char* ToString(JudgeStatus s);

struct JudgeTool {
  std::string name;
  bool vision = false;                 // judged on the rendered plan
  std::string signature;               // the paper's, for the prompt
  std::string judges;                  // what it judges
  std::vector<std::string> pass, fail; // the return vocabulary
};

const std::vector<JudgeTool>& JudgeTools();
const JudgeTool* FindJudgeTool(const std::string& name);
// kPass or kFail for a word of the vocabulary, kError otherwise.
JudgeStatus MapVerdict(const JudgeTool& tool, const std::string& verdict);
// The tools and their vocabularies, for the parse prompt.
std::string JudgeToolReference();

struct JudgeResult {
  std::string id, kind, tool, criterion;
  int tier = 0;
  JudgeStatus status = JudgeStatus::kSkipped;
  std::string verdict;      // the tool's word, empty when skipped
  std::string explanation;  // the model's justification, or why skipped/error
  std::vector<std::string> conflicting_pair;  // multi_activity_check
  Json ToJson() const;
};

// The structured scene data every judge sees (the paper's object_info() for
// every object, the openings, personas with their resolved parameters,
// activities, modes, clusters, zones).
Json SceneFacts(const Scene& scene, const ConstraintSet& set);

// Reads a PNG (the plan renderer's output); throws InputError when the file
// is missing or not a PNG.
std::string ReadPng(const std::string& path);

// `client` may be null or unconfigured: everything is skipped then.
// `plan_png` holds the PNG bytes of the top-down plan for vlm_check.
JudgeResult JudgeConstraint(LlmClient* client, const Constraint& c, const ConstraintSet& set, const Scene& scene,
                            const std::optional<std::string>& plan_png);
// Every llm_check and vlm_check of the set, in file order.
std::vector<JudgeResult> JudgeConstraints(LlmClient* client, const ConstraintSet& set, const Scene& scene,
                                          const std::optional<std::string>& plan_png);

}  // namespace f2s::llm
