#include "llm/ask.h"

#include <algorithm>

#include "dsl/scene_io.h"
#include "llm/json_extract.h"

namespace f2s::llm {

AskResult AskJson(LlmClient& client, std::vector<ChatMessage> messages, ChatRequest request,
                  const std::function<std::vector<std::string>(Json*)>& validate, const AskOptions& options) {
  AskResult result;
  std::string last_raw;
  auto save_raw = [&]() -> std::string {
    if (options.raw_answer_path.empty() || last_raw.empty()) return "";
    try {
      WriteFileAtomically(options.raw_answer_path, last_raw);
    } catch (const InputError&) {
      return "";
    }
    return options.raw_answer_path;
  };
  const int rounds = 1 + std::max(0, options.repair_rounds);
  std::vector<std::string> errors;
  for (int round = 1; round <= rounds; ++round) {
    request.messages = messages;
    ChatResponse answer;
    try {
      answer = client.Chat(request);
    } catch (const LlmError& e) {
      std::string saved = save_raw();
      throw AnswerFailure(std::string(e.what()) + (saved.empty() ? "" : "; the previous answer was saved to " + saved), saved);
    }
    last_raw = answer.content;
    result.rounds = round;

    errors.clear();
    Json doc;
    try {
      doc = ExtractJson(answer.content, options.label);
      if (!doc.is_object()) errors.push_back("the answer is JSON but not an object");
    } catch (const InputError& e) {
      errors.push_back(std::string("the answer is not a JSON object: ") + e.detail());
    }
    if (errors.empty()) {
      errors = validate(&doc);
      if (errors.empty()) {
        result.value = std::move(doc);
        return result;
      }
    }
    if (answer.finish_reason == "length")
      errors.push_back("the answer was cut off at the token limit (raise F2S_LLM_MAX_TOKENS, or use a model with a longer context)");
    if (round == rounds) break;
    result.repaired.insert(result.repaired.end(), errors.begin(), errors.end());
    std::string fix = "Your answer is not a valid " + options.what + ". The validator reported:\n";
    for (const auto& e : errors) fix += "- " + e + "\n";
    fix += "\nFix every error and answer with the complete corrected " + options.what +
           " (all of it, not only the fixed parts) as one JSON object, with no prose.";
    messages.push_back(ChatMessage::Text("assistant", StripThinking(answer.content)));
    messages.push_back(ChatMessage::Text("user", fix));
  }
  std::string saved = save_raw();
  std::string msg = "the model's " + options.what + " is invalid after " + std::to_string(result.rounds) +
                    (result.rounds == 1 ? " answer: " : " answers: ") + errors.front();
  if (errors.size() > 1) msg += " (and " + std::to_string(errors.size() - 1) + " more)";
  msg += saved.empty() ? "" : "; raw answer saved to " + saved;
  throw AnswerFailure(msg, saved);
}

}  // namespace f2s::llm
