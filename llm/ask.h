#pragma once
// One LLM step that must produce a JSON object: ask, extract the JSON from
// the answer, validate it, and on errors send them back for a bounded number
// of repair rounds; then fail clearly, with the last raw answer saved.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "llm/client.h"

namespace f2s::llm {

// A step that did not produce a valid answer (or could not ask). One line.
// `raw_answer_path` is where the last answer was saved, empty if nowhere.
class AnswerFailure : public std::runtime_error {
 public:
  AnswerFailure(const std::string& what, std::string raw_answer_path)
      : std::runtime_error(what), raw_answer_path_(std::move(raw_answer_path)) {}
  const std::string& raw_answer_path() const { return raw_answer_path_; }

 private:
  std::string raw_answer_path_;
};

struct AskOptions {
  std::string what;           // "constraint file", "room structure", ... for messages
  std::string label;          // file label of extraction errors
  int repair_rounds = 1;
  std::string raw_answer_path;  // where the last answer goes on failure; empty: not saved
};

struct AskResult {
  Json value;
  int rounds = 1;
  std::vector<std::string> repaired;  // errors of the answers that were repaired
};

// `validate` may normalize the document in place; it returns the problems
// (empty: accepted). The first message list is sent as is; each repair round
// appends the model's answer and a user turn listing the problems.
AskResult AskJson(LlmClient& client, std::vector<ChatMessage> messages, ChatRequest request,
                  const std::function<std::vector<std::string>(Json*)>& validate, const AskOptions& options);

}  // namespace f2s::llm
