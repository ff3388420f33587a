#pragma once
// Where the llm repair policy's chat requests go, and how an LLM session is
// made reproducible: a live endpoint (llm::LlmClient), a recorder that keeps
// a JSONL transcript of every call (request digest + answer), and a replayer
// that answers from such a transcript without any endpoint.
//
// Transcript lines (format function2scene/llm-transcript@1), one per call:
//   {"format": ..., "seq": 1, "digest": "sha256:<hex>", "purpose": "repair move",
//    "context": {"constraint": "S1-no-overlap", "mode": "day", "attempt": 0},
//    "answer": "<the assistant's text>", "finish_reason": "stop", "model": "...",
//    "prompt_tokens": 812, "completion_tokens": 41}
// The digest covers what was asked (every message's role and text, image
// bytes by their own digest, the JSON schema and its name), not the endpoint
// or model, so a replay needs no configuration. Replay answers a request with
// the next unused record of the same digest; a request that was never
// recorded is an error naming its context (the scene, the constraints or the
// prompt differ from the recorded run).
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/json_view.h"
#include "llm/client.h"

namespace f2s {

std::string Sha256Hex(const std::string& bytes);
// "sha256:<hex>" of a request's canonical text.
std::string RequestDigest(const llm::ChatRequest& request);

class ChatBackend {
 public:
  virtual ~ChatBackend() = default;
  // `context` is kept in the transcript for people (constraint, mode, attempt).
  virtual llm::ChatResponse Chat(const llm::ChatRequest& request, const Json& context) = 0;
};

class LiveChat : public ChatBackend {
 public:
  explicit LiveChat(llm::LlmClient& client) : client_(client) {}
  llm::ChatResponse Chat(const llm::ChatRequest& request, const Json& context) override;

 private:
  llm::LlmClient& client_;
};

// A request the transcript has no answer for.
class ReplayMiss : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReplayChat : public ChatBackend {
 public:
  // Throws InputError (file, line) for a file that is not a transcript.
  explicit ReplayChat(const std::string& path);
  llm::ChatResponse Chat(const llm::ChatRequest& request, const Json& context) override;
  int records() const { return records_; }
  int used() const { return used_; }

 private:
  std::string path_;
  std::map<std::string, std::deque<Json>> by_digest_;
  int records_ = 0, used_ = 0;
};

class RecordingChat : public ChatBackend {
 public:
  explicit RecordingChat(ChatBackend& inner) : inner_(inner) {}
  llm::ChatResponse Chat(const llm::ChatRequest& request, const Json& context) override;
  const std::vector<Json>& records() const { return records_; }
  std::string Jsonl() const;
  // Whole or not at all (WriteFileAtomically).
  void Write(const std::string& path) const;

 private:
  ChatBackend& inner_;
  std::vector<Json> records_;
};

}  // namespace f2s
