#pragma once
// Brief -> constraint file (function2scene/constraints@1), after the paper's
// parser (Method, "Parsing"): one prompt made of a task description, the
// output format, and a one-shot example (the spare room's brief and its
// constraints.json, read at run time). The reference part of the prompt —
// the 17 criteria with their default tiers, every constraint kind with its
// parameters, the persona parameters — is generated from the tables in
// dsl/, so it cannot drift from what the loader accepts.
//
// The answer is extracted (fences, prose), validated with ParseConstraints
// (and BindToScene when a scene is given); when that fails, the errors go
// back to the model for one more round; when that fails too, the raw answer
// is saved beside the output and a ParseFailure says where.
#include <optional>
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/scene.h"
#include "llm/ask.h"
#include "llm/client.h"

namespace f2s::llm {

// A parse that did not produce a valid file (see llm/ask.h).
using ParseFailure = AnswerFailure;

struct OneShotExample {
  std::string dir;
  std::string brief;
  Json constraints;         // without its "scene" key
  std::optional<Json> scene;  // scene.json, when the directory has one
};

// examples/spare_room, looked for beside the executable (../examples,
// ../../examples, ../share/function2scene/examples) and then in the source
// tree this was built from. Throws InputError when none has brief.md and
// constraints.json.
std::string DefaultExampleDir();
OneShotExample LoadOneShotExample(const std::string& dir);

// Prompt parts, generated from dsl/ tables.
std::string CriteriaReference();   // "S1 Geometry validity: default tier T1", ...
std::string KindReference();       // every kind, its class, criteria and parameters
std::string PersonaReference();    // bodies, mobilities, parameters
std::string SelectorReference();
// The JSON schema sent as response_format (structure and vocabularies; the
// loader does the rest).
Json ConstraintFileSchema();

// Compact but line-per-entry JSON for prompts: one array element per line.
std::string PromptJson(const Json& j);

struct ParseOptions {
  std::string example_dir;  // empty: DefaultExampleDir()
  std::string scene_path;   // optional: bind to this scene, show it to the model
  // Where the constraint file will be written: labels messages, sets the
  // relative "scene"/"brief" keys, and on failure the raw answer goes to
  // output_path + ".raw.txt".
  std::string output_path;
  std::string brief_path;   // for the "brief" key; may be empty
  int repair_rounds = 1;
  int max_reported_errors = 20;
};

struct ParseResult {
  Json constraints;                  // as it should be written
  ConstraintSet set;                 // parsed (and bound, with a scene)
  int rounds = 1;                    // model answers used
  std::vector<std::string> repaired; // errors of the answers that were repaired
};

// The chat of round one (system prompt, one-shot pair, the brief).
std::vector<ChatMessage> BuildParseMessages(const std::string& brief, const OneShotExample& example,
                                            const std::optional<Json>& scene_json);

// Every problem the loader finds in `j` (up to `max_errors`): the first error
// of the whole file, then each constraint checked on its own so one round
// trip can fix them all. Empty when valid; `*out` is then set.
std::vector<std::string> ValidateConstraintJson(const Json& j, const std::string& label, const Scene* scene,
                                                int max_errors, ConstraintSet* out);

ParseResult ParseBrief(LlmClient& client, const std::string& brief, const ParseOptions& options);

}  // namespace f2s::llm
