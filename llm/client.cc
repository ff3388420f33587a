#include "llm/client.h"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

namespace f2s::llm {

namespace {

constexpr size_t kMaxBodyBytes = 64u << 20;  // a chat answer is never this big

void GlobalInit() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

double EnvNumber(const char* name, double fallback, bool positive) {
  std::string v = Env(name);
  if (v.empty()) return fallback;
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(x) || (positive ? x <= 0 : x < 0))
    throw LlmError(std::string(name) + " must be a " + (positive ? "positive" : "non-negative") + " number, got \"" + v +
                   "\"");
  return x;
}

std::string Lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string OneLine(std::string s, size_t max_len) {
  for (auto& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  // Collapse runs of spaces.
  std::string out;
  for (char c : s)
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  if (out.size() > max_len) out = out.substr(0, max_len) + "...";
  return out;
}

std::string Seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str() + " s";
}

size_t WriteBody(char* data, size_t size, size_t n, void* user) {
  auto* body = static_cast<std::string*>(user);
  size_t len = size * n;
  if (body->size() + len > kMaxBodyBytes) return 0;  // aborts the transfer
  body->append(data, len);
  return len;
}

size_t WriteHeader(char* data, size_t size, size_t n, void* user) {
  auto* headers = static_cast<std::map<std::string, std::string>*>(user);
  size_t len = size * n;
  std::string line(data, len);
  if (line.rfind("HTTP/", 0) == 0) {
    headers->clear();  // a new response (after 100 Continue, say)
    return len;
  }
  size_t colon = line.find(':');
  if (colon == std::string::npos) return len;
  std::string name = Lower(line.substr(0, colon));
  std::string value = line.substr(colon + 1);
  size_t b = value.find_first_not_of(" \t"), e = value.find_last_not_of(" \t\r\n");
  (*headers)[name] = b == std::string::npos ? "" : value.substr(b, e - b + 1);
  return len;
}

// Seconds the server asked us to wait, or a negative number.
double RetryAfterSeconds(const std::map<std::string, std::string>& headers) {
  auto ms = headers.find("retry-after-ms");
  if (ms != headers.end()) {
    char* end = nullptr;
    double v = std::strtod(ms->second.c_str(), &end);
    if (end != ms->second.c_str() && std::isfinite(v) && v >= 0) return v / 1000.0;
  }
  auto it = headers.find("retry-after");
  if (it == headers.end() || it->second.empty()) return -1;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (end != it->second.c_str() && *end == '\0' && std::isfinite(v) && v >= 0) return v;
  time_t when = curl_getdate(it->second.c_str(), nullptr);  // an HTTP date
  if (when < 0) return -1;
  return std::max(0.0, std::difftime(when, std::time(nullptr)));
}

// The server's own words about an error, from the usual shapes:
// {"error": {"message": ...}}, {"error": "..."}, {"detail": ...}, {"message": ...}.
std::string ServerErrorMessage(const std::string& body) {
  Json j = Json::parse(body, nullptr, false);
  if (!j.is_discarded() && j.is_object()) {
    if (j.contains("error")) {
      const Json& e = j["error"];
      if (e.is_object() && e.contains("message") && e["message"].is_string()) return e["message"].get<std::string>();
      if (e.is_string()) return e.get<std::string>();
      return e.dump();
    }
    for (const char* k : {"detail", "message"})
      if (j.contains(k)) return j[k].is_string() ? j[k].get<std::string>() : j[k].dump();
  }
  return body;
}

double Jitter() {
  thread_local std::mt19937 rng{std::random_device{}()};
  return std::uniform_real_distribution<double>(0.8, 1.2)(rng);
}

// no_proxy from the environment plus the loopback hosts: setting
// CURLOPT_NOPROXY replaces the variable, so both go in.
std::string NoProxyList() {
  std::string list = Env("no_proxy");
  if (list.empty()) list = Env("NO_PROXY");
  if (list == "*") return list;
  std::string loopback = "127.0.0.1,localhost,::1";
  return list.empty() ? loopback : list + "," + loopback;
}

}  // namespace

// ---------------------------------------------------------------------------
// Configuration.

std::string LlmConfig::Problem() const {
  std::vector<std::string> missing;
  if (base_url.empty())
    missing.push_back("no LLM endpoint: set F2S_LLM_BASE_URL (e.g. http://127.0.0.1:8080/v1) or pass --base-url");
  else if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0)
    missing.push_back("the LLM base URL must start with http:// or https://");
  if (model.empty()) missing.push_back("no model: set F2S_LLM_MODEL or pass --model");
  std::string out;
  for (const auto& m : missing) out += (out.empty() ? "" : "; ") + m;
  return out;
}

LlmConfig ConfigFromEnvironment() {
  LlmConfig c;
  c.base_url = Env("F2S_LLM_BASE_URL");
  c.model = Env("F2S_LLM_MODEL");
  c.api_key = Env("F2S_LLM_API_KEY");
  if (c.api_key.empty()) c.api_key = Env("OPENAI_API_KEY");
  c.timeout_s = EnvNumber("F2S_LLM_TIMEOUT", c.timeout_s, true);
  c.connect_timeout_s = EnvNumber("F2S_LLM_CONNECT_TIMEOUT", c.connect_timeout_s, true);
  double retries = EnvNumber("F2S_LLM_MAX_RETRIES", c.max_retries, false);
  if (retries != std::floor(retries) || retries > 20)
    throw LlmError("F2S_LLM_MAX_RETRIES must be a whole number from 0 to 20, got \"" + Env("F2S_LLM_MAX_RETRIES") + "\"");
  c.max_retries = int(retries);
  std::string s = Lower(Env("F2S_LLM_STRUCTURED"));
  if (!s.empty()) {
    if (s == "0" || s == "false" || s == "no" || s == "off") c.structured_output = false;
    else if (s == "1" || s == "true" || s == "yes" || s == "on") c.structured_output = true;
    else throw LlmError("F2S_LLM_STRUCTURED must be 0 or 1, got \"" + Env("F2S_LLM_STRUCTURED") + "\"");
  }
  if (!Env("F2S_LLM_MAX_TOKENS").empty()) {
    double m = EnvNumber("F2S_LLM_MAX_TOKENS", 0, true);
    if (m != std::floor(m) || m > 1e7) throw LlmError("F2S_LLM_MAX_TOKENS must be a whole number");
    c.max_tokens = int(m);
  }
  if (!Env("F2S_LLM_TEMPERATURE").empty()) c.temperature = EnvNumber("F2S_LLM_TEMPERATURE", 0, false);
  return c;
}

LlmConfig ApplyOverrides(LlmConfig c, const LlmOverrides& o) {
  if (!o.base_url.empty()) c.base_url = o.base_url;
  if (!o.model.empty()) c.model = o.model;
  if (!o.api_key.empty()) c.api_key = o.api_key;
  if (o.timeout_s) c.timeout_s = *o.timeout_s;
  if (o.connect_timeout_s) c.connect_timeout_s = *o.connect_timeout_s;
  if (o.max_retries) c.max_retries = *o.max_retries;
  if (o.structured_output) c.structured_output = *o.structured_output;
  if (o.max_tokens) c.max_tokens = *o.max_tokens;
  if (o.temperature) c.temperature = *o.temperature;
  return c;
}

// ---------------------------------------------------------------------------
// Messages.

std::string Base64Encode(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8) | uint8_t(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    uint32_t v = (uint32_t(uint8_t(bytes[i])) << 16) | (uint32_t(uint8_t(bytes[i + 1])) << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string DataUrl(const std::string& bytes, const std::string& mime) {
  return "data:" + mime + ";base64," + Base64Encode(bytes);
}

ChatMessage ChatMessage::Text(const std::string& role, const std::string& text) {
  ChatMessage m;
  m.role = role;
  ContentPart p;
  p.text = text;
  m.parts.push_back(p);
  return m;
}

ChatMessage ChatMessage::TextAndImage(const std::string& text, const std::string& image_bytes, const std::string& mime) {
  ChatMessage m = Text("user", text);
  ContentPart img;
  img.is_image = true;
  img.image_bytes = image_bytes;
  img.mime = mime;
  m.parts.push_back(img);
  return m;
}

Json ChatMessage::ContentJson() const {
  if (parts.size() == 1 && !parts[0].is_image) return parts[0].text;
  Json arr = Json::array();
  for (const auto& p : parts) {
    if (p.is_image)
      arr.push_back({{"type", "image_url"}, {"image_url", {{"url", DataUrl(p.image_bytes, p.mime)}}}});
    else
      arr.push_back({{"type", "text"}, {"text", p.text}});
  }
  return arr;
}

// ---------------------------------------------------------------------------
// Usage.

Json Usage::ToJson() const {
  return {{"calls", calls},
          {"failed_calls", failed_calls},
          {"http_requests", http_requests},
          {"retries", retries},
          {"prompt_tokens", prompt_tokens},
          {"completion_tokens", completion_tokens},
          {"total_tokens", prompt_tokens + completion_tokens},
          {"usage_missing", usage_missing}};
}

std::string Usage::Summary() const {
  std::ostringstream o;
  o << calls << (calls == 1 ? " call" : " calls");
  o << " (" << http_requests << (http_requests == 1 ? " HTTP request" : " HTTP requests");
  if (retries) o << ", " << retries << (retries == 1 ? " retry" : " retries");
  if (failed_calls) o << ", " << failed_calls << " failed";
  o << "), " << prompt_tokens << " prompt + " << completion_tokens << " completion tokens";
  if (usage_missing) o << " (some answers reported no usage)";
  return o.str();
}

// ---------------------------------------------------------------------------
// The client.

struct LlmClient::HttpResult {
  CURLcode code = CURLE_OK;
  std::string transport_error;
  long status = 0;
  std::string body;
  std::map<std::string, std::string> headers;
};

LlmClient::LlmClient(LlmConfig config) : config_(std::move(config)) {
  GlobalInit();
  // {base}/chat/completions, keeping a query string (api-version=...) last.
  std::string base = config_.base_url, query;
  size_t q = base.find('?');
  if (q != std::string::npos) {
    query = base.substr(q);
    base = base.substr(0, q);
  }
  while (!base.empty() && base.back() == '/') base.pop_back();
  const std::string suffix = "/chat/completions";
  bool has_suffix = base.size() >= suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0;
  url_ = (has_suffix ? base : base + suffix) + query;
}

LlmClient::~LlmClient() = default;

std::string LlmClient::EndpointForDisplay() const {
  std::string u = url_;
  size_t q = u.find_first_of("?#");
  if (q != std::string::npos) u = u.substr(0, q);
  size_t scheme = u.find("://");
  if (scheme != std::string::npos) {
    size_t host = scheme + 3;
    size_t slash = u.find('/', host);
    size_t at = u.rfind('@', slash == std::string::npos ? std::string::npos : slash);
    if (at != std::string::npos && at >= host) u.erase(host, at + 1 - host);
  }
  return Redact(u);
}

std::string LlmClient::Redact(const std::string& text) const {
  std::string s = text;
  const std::string& key = config_.api_key;
  if (key.size() >= 4) {
    for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p)) {
      s.replace(p, key.size(), "[redacted]");
      p += 10;
    }
  }
  // Any bearer token, whoever put it there.
  for (size_t p = s.find("Bearer "); p != std::string::npos; p = s.find("Bearer ", p + 7)) {
    size_t b = p + 7, e = b;
    while (e < s.size() && !std::isspace(static_cast<unsigned char>(s[e])) && s[e] != '"' && s[e] != '\'') ++e;
    if (e > b && s.compare(b, e - b, "[redacted]") != 0) s.replace(b, e - b, "[redacted]");
  }
  return s;
}

Json LlmClient::BuildBody(const ChatRequest& r, bool with_schema) const {
  Json body;
  body["model"] = config_.model;
  Json msgs = Json::array();
  for (const auto& m : r.messages) msgs.push_back({{"role", m.role}, {"content", m.ContentJson()}});
  body["messages"] = msgs;
  body["stream"] = false;
  if (with_schema && r.json_schema) {
    body["response_format"] = {{"type", "json_schema"},
                               {"json_schema", {{"name", r.schema_name}, {"strict", r.strict_schema}, {"schema", *r.json_schema}}}};
  }
  std::optional<int> max_tokens = r.max_tokens ? r.max_tokens : config_.max_tokens;
  std::optional<double> temperature = r.temperature ? r.temperature : config_.temperature;
  if (max_tokens) body["max_tokens"] = *max_tokens;
  if (temperature) body["temperature"] = *temperature;
  return body;
}

LlmClient::HttpResult LlmClient::Post(const std::string& body) {
  HttpResult res;
  CURL* curl = curl_easy_init();
  if (!curl) {
    res.code = CURLE_FAILED_INIT;
    res.transport_error = "cannot initialize libcurl";
    return res;
  }
  char errbuf[CURL_ERROR_SIZE] = {0};
  struct curl_slist* headers = nullptr;
  headers = curl_slist_append(headers, "Content-Type: application/json");
  headers = curl_slist_append(headers, "Accept: application/json");
  headers = curl_slist_append(headers, "Expect:");  // no 100-continue round trip for big prompts
  std::string auth;
  if (!config_.api_key.empty()) {
    auth = "Authorization: Bearer " + config_.api_key;
    headers = curl_slist_append(headers, auth.c_str());
  }
  const std::string no_proxy = NoProxyList();
  curl_easy_setopt(curl, CURLOPT_URL, url_.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, WriteBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &res.body);
  curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, WriteHeader);
  curl_easy_setopt(curl, CURLOPT_HEADERDATA, &res.headers);
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errbuf);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(config_.connect_timeout_s * 1000));
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(config_.timeout_s * 1000));
  curl_easy_setopt(curl, CURLOPT_NOPROXY, no_proxy.c_str());
  curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");
  curl_easy_setopt(curl, CURLOPT_USERAGENT, "f2s/0.1 (function2scene)");
  curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L);
#if LIBCURL_VERSION_NUM >= 0x075500
  curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
#endif
  res.code = curl_easy_perform(curl);
  if (res.code != CURLE_OK) {
    res.transport_error = errbuf[0] ? std::string(errbuf) : std::string(curl_easy_strerror(res.code));
  } else {
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &res.status);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  // The header list held the key; wipe our copy.
  std::fill(auth.begin(), auth.end(), '\0');
  return res;
}

ChatResponse LlmClient::Chat(const ChatRequest& request) {
  std::string problem = config_.Problem();
  if (!problem.empty()) throw LlmError(problem);
  ++usage_.calls;
  const std::string what = request.purpose.empty() ? std::string() : " (" + request.purpose + ")";
  auto fail = [&](const std::string& msg, int status) -> LlmError {
    ++usage_.failed_calls;
    return LlmError(Redact(OneLine(msg, 600)), status);
  };

  bool with_schema = request.json_schema && config_.structured_output && structured_supported_;
  bool fell_back = false;
  int retries = 0, attempts = 0;
  while (true) {
    const std::string body = BuildBody(request, with_schema).dump();
    ++attempts;
    ++usage_.http_requests;
    HttpResult r = Post(body);

    double wait = -1;
    std::string retry_reason;
    if (r.code != CURLE_OK) {
      if (r.code == CURLE_WRITE_ERROR) throw fail("LLM endpoint " + EndpointForDisplay() + what + " sent an answer larger than 64 MiB", 0);
      retry_reason = r.code == CURLE_OPERATION_TIMEDOUT
                         ? "timed out (connect timeout " + Seconds(config_.connect_timeout_s) + ", total timeout " +
                               Seconds(config_.timeout_s) + "; raise F2S_LLM_TIMEOUT or --timeout for slow local models)"
                         : r.transport_error;
    } else if (r.status == 429 || r.status >= 500) {
      retry_reason = "HTTP " + std::to_string(r.status) + ": " + OneLine(ServerErrorMessage(r.body), 300);
      wait = RetryAfterSeconds(r.headers);
    } else if (r.status >= 400) {
      bool schema_refused = with_schema && (r.status == 400 || r.status == 404 || r.status == 415 ||
                                            r.status == 422 || r.status == 501);
      if (schema_refused) {
        // The server may not know response_format/json_schema: ask again in
        // plain text (the prompt describes the format anyway).
        with_schema = false;
        fell_back = true;
        continue;
      }
      throw fail("LLM endpoint " + EndpointForDisplay() + what + " answered HTTP " + std::to_string(r.status) + ": " +
                     OneLine(ServerErrorMessage(r.body), 300) + (fell_back ? " (also without response_format)" : ""),
                 int(r.status));
    } else if (r.status < 200 || r.status >= 300) {
      throw fail("LLM endpoint " + EndpointForDisplay() + what + " answered HTTP " + std::to_string(r.status), int(r.status));
    }

    if (!retry_reason.empty()) {
      if (retries >= config_.max_retries)
        throw fail("LLM request to " + EndpointForDisplay() + what + " failed after " + std::to_string(attempts) +
                       (attempts == 1 ? " attempt: " : " attempts: ") + retry_reason,
                   int(r.status));
      double backoff = std::min(config_.max_backoff_s, config_.initial_backoff_s * std::pow(2.0, retries)) * Jitter();
      double delay = wait >= 0 ? wait : backoff;
      delay = std::clamp(delay, 0.0, config_.max_backoff_s);
      ++retries;
      ++usage_.retries;
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
      continue;
    }

    // 2xx: a chat completion.
    ChatResponse out;
    out.attempts = attempts;
    out.structured = with_schema;
    Json j = Json::parse(r.body, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw fail("LLM endpoint " + EndpointForDisplay() + what + " answered HTTP " + std::to_string(r.status) +
                     " with a body that is not JSON: " + OneLine(r.body, 200),
                 int(r.status));
    if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty() || !j["choices"][0].is_object())
      throw fail("LLM endpoint " + EndpointForDisplay() + what + " answered without choices: " + OneLine(r.body, 200),
                 int(r.status));
    const Json& choice = j["choices"][0];
    const Json msg = choice.value("message", Json::object());
    if (msg.contains("content") && msg["content"].is_string()) {
      out.content = msg["content"].get<std::string>();
    } else if (msg.contains("content") && msg["content"].is_array()) {
      for (const auto& part : msg["content"])
        if (part.is_object() && part.contains("text") && part["text"].is_string()) out.content += part["text"].get<std::string>();
    }
    if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
      out.finish_reason = choice["finish_reason"].get<std::string>();
    if (j.contains("model") && j["model"].is_string()) out.model = j["model"].get<std::string>();
    if (j.contains("usage") && j["usage"].is_object()) {
      const Json& u = j["usage"];
      if (u.contains("prompt_tokens") && u["prompt_tokens"].is_number_integer()) out.prompt_tokens = u["prompt_tokens"].get<int64_t>();
      if (u.contains("completion_tokens") && u["completion_tokens"].is_number_integer())
        out.completion_tokens = u["completion_tokens"].get<int64_t>();
    } else {
      usage_.usage_missing = true;
    }
    usage_.prompt_tokens += out.prompt_tokens;
    usage_.completion_tokens += out.completion_tokens;
    if (fell_back) structured_supported_ = false;
    if (out.content.empty()) {
      std::string why = msg.contains("refusal") && msg["refusal"].is_string()
                            ? "the model refused: " + msg["refusal"].get<std::string>()
                        : out.finish_reason == "length"
                            ? "the answer hit the token limit before any content (raise F2S_LLM_MAX_TOKENS)"
                            : "the answer has no content";
      throw fail("LLM endpoint " + EndpointForDisplay() + what + ": " + why, int(r.status));
    }
    out.raw = std::move(j);
    return out;
  }
}

}  // namespace f2s::llm
