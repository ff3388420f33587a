#pragma once
// A chat-completions client for any OpenAI-compatible endpoint (OpenAI,
// llama.cpp's llama-server, Ollama, vLLM, LM Studio, hosted gateways):
// POST {base_url}/chat/completions over libcurl.
//
// Configuration comes from the environment (ConfigFromEnvironment) and may be
// overridden by explicit options:
//   F2S_LLM_BASE_URL         e.g. http://127.0.0.1:8080/v1 (required)
//   F2S_LLM_MODEL            model name sent as "model" (required)
//   F2S_LLM_API_KEY          bearer token; falls back to OPENAI_API_KEY
//   F2S_LLM_TIMEOUT          total seconds per HTTP request (default 600)
//   F2S_LLM_CONNECT_TIMEOUT  seconds to connect (default 10)
//   F2S_LLM_MAX_RETRIES      retries after 429, 5xx and transport errors (default 4)
//   F2S_LLM_STRUCTURED       0 to never send response_format (default 1)
//   F2S_LLM_MAX_TOKENS       "max_tokens" of every request (default: not sent)
//   F2S_LLM_TEMPERATURE      "temperature" of every request (default: not sent)
//
// Behaviour: 429 and 5xx answers and transport failures (refused, reset,
// timed out) are retried with exponential backoff (Retry-After or
// retry-after-ms honoured, bounded by max_backoff_s); other 4xx answers fail
// at once. A request with a JSON schema is sent with response_format
// {type: json_schema}; when the server rejects that (400/404/415/422/501 on a
// request that had it), the same request is re-sent without it, as plain
// text, and the client remembers not to send it again. Proxies come from the
// usual environment (http_proxy, https_proxy, no_proxy) except that loopback
// hosts always bypass them. The API key is sent only in the Authorization
// header and never appears in an error message.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/json_view.h"

namespace f2s::llm {

// Every failure to get an answer: configuration, transport, HTTP status, a
// body that is not a chat completion. Messages are one line, key redacted.
class LlmError : public std::runtime_error {
 public:
  LlmError(const std::string& what, int http_status = 0) : std::runtime_error(what), http_status_(http_status) {}
  int http_status() const { return http_status_; }  // 0: no HTTP answer

 private:
  int http_status_;
};

struct LlmConfig {
  std::string base_url;  // without the trailing /chat/completions (accepted too)
  std::string model;
  std::string api_key;   // empty: no Authorization header
  double connect_timeout_s = 10;
  double timeout_s = 600;         // total per HTTP request, including the answer
  int max_retries = 4;            // after the first attempt
  double initial_backoff_s = 1;   // doubled after each retry
  double max_backoff_s = 30;      // bound on every wait, Retry-After included
  bool structured_output = true;  // send response_format when a schema is given
  std::optional<int> max_tokens;
  std::optional<double> temperature;

  // Empty when usable, else what is missing (names the variables to set).
  std::string Problem() const;
  bool Configured() const { return Problem().empty(); }
};

// Reads the variables listed above. Malformed numbers throw LlmError naming
// the variable.
LlmConfig ConfigFromEnvironment();

// Explicit options over a base configuration; empty strings and unset
// optionals keep the base's value.
struct LlmOverrides {
  std::string base_url, model, api_key;
  std::optional<double> timeout_s, connect_timeout_s;
  std::optional<int> max_retries;
  std::optional<bool> structured_output;
  std::optional<int> max_tokens;
  std::optional<double> temperature;
};
LlmConfig ApplyOverrides(LlmConfig config, const LlmOverrides& o);

// One part of a message: text, or an image sent as a data URL
// (image_url content part) for vision models.
struct ContentPart {
  bool is_image = false;
  std::string text;        // text parts
  std::string image_bytes; // image parts: the raw file bytes (PNG, JPEG)
  std::string mime = "image/png";
};

struct ChatMessage {
  std::string role;  // system, user, assistant
  std::vector<ContentPart> parts;

  static ChatMessage Text(const std::string& role, const std::string& text);
  // A user message with text followed by one image.
  static ChatMessage TextAndImage(const std::string& text, const std::string& image_bytes,
                                  const std::string& mime = "image/png");
  // Content as the API wants it: a string for one text part, else an array.
  Json ContentJson() const;
};

struct ChatRequest {
  std::vector<ChatMessage> messages;
  // When set (and structured output is enabled and supported): response_format
  // {type: json_schema, json_schema: {name, schema, strict}}.
  std::optional<Json> json_schema;
  std::string schema_name = "answer";
  bool strict_schema = false;
  std::optional<int> max_tokens;       // overrides the configuration's
  std::optional<double> temperature;   // overrides the configuration's
  std::string purpose;                 // for error messages: "parse brief", ...
};

struct ChatResponse {
  std::string content;        // the assistant's text
  std::string finish_reason;  // "stop", "length", ...
  std::string model;          // as reported by the server
  int64_t prompt_tokens = 0, completion_tokens = 0;
  int attempts = 0;           // HTTP requests this call made
  bool structured = false;    // sent with response_format (and accepted)
  Json raw;                   // the whole response body
};

// What a run cost: logical calls, HTTP requests, retries, tokens (from each
// response's usage field; servers that omit it count as 0).
struct Usage {
  int calls = 0;
  int failed_calls = 0;
  int http_requests = 0;
  int retries = 0;
  int64_t prompt_tokens = 0, completion_tokens = 0;
  bool usage_missing = false;  // some response had no usage field

  Json ToJson() const;
  std::string Summary() const;  // "2 calls (3 HTTP requests, 1 retry), 1200 prompt + 300 completion tokens"
};

class LlmClient {
 public:
  explicit LlmClient(LlmConfig config);
  ~LlmClient();
  LlmClient(const LlmClient&) = delete;
  LlmClient& operator=(const LlmClient&) = delete;

  // Throws LlmError (when not configured, too).
  ChatResponse Chat(const ChatRequest& request);

  const LlmConfig& config() const { return config_; }
  const Usage& usage() const { return usage_; }
  // The endpoint as shown in messages: no credentials, no query string.
  std::string EndpointForDisplay() const;
  // `text` with the API key (and any Bearer token) replaced by [redacted].
  std::string Redact(const std::string& text) const;
  bool structured_supported() const { return structured_supported_; }

 private:
  struct HttpResult;
  HttpResult Post(const std::string& body);
  Json BuildBody(const ChatRequest& r, bool with_schema) const;

  LlmConfig config_;
  std::string url_;
  Usage usage_;
  bool structured_supported_ = true;
};

// Base64 (RFC 4648, padded) and the data URL of some bytes.
std::string Base64Encode(const std::string& bytes);
std::string DataUrl(const std::string& bytes, const std::string& mime);

}  // namespace f2s::llm
