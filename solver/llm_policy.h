#pragma once
// The `llm` refinement policy: the paper's LLM-driven refinement step. For
// one failing constraint in one mode it sends the constraint's rule and IF
// FAIL text, the exact measurement (the CheckResult as JSON), the room and
// every item's pose in that mode, the paper's design standards and the
// earlier attempts on this constraint, and asks for one JSON move
//   {"item": "...", "dx": 0.2, "dz": 0, "rotate_deg": 0, "reason": "..."}
// (response_format json_schema when the server supports it; an empty item
// means "no local move can help"). The answer is parsed here; whether the
// move may be applied (the item exists and may move, finite numbers, a
// bounded step) is decided by ValidateMove in the loop, which rejects it
// otherwise and tells the model so in the next request.
#include <memory>
#include <optional>
#include <string>

#include "llm/client.h"
#include "solver/chat_transcript.h"
#include "solver/repair_policy.h"

namespace f2s {

struct LlmPolicyOptions {
  MoveLimits limits;           // stated in the prompt (the loop enforces its own)
  DesignStandards standards;
  std::optional<int> max_tokens = 400;
  int history_limit = 8;       // earlier attempts shown
};

// The request for one proposal (exposed for tests and the docs).
llm::ChatRequest LlmRepairRequest(const RepairRequest& request, const LlmPolicyOptions& options);
// The answer as a move: nullopt with `*why` for an explicit "no move";
// otherwise a move, with `invalid` set when the answer is unusable.
std::optional<RepairMove> ParseLlmMove(const std::string& answer, std::string* why);

std::unique_ptr<RepairPolicy> MakeLlmPolicy(ChatBackend& chat, const LlmPolicyOptions& options = {});

}  // namespace f2s
