// The chat client against the stand-in server: request shape, retries,
// timeouts, structured-output fallback, redaction, proxies, usage.
#include "llm/client.h"

#include <gtest/gtest.h>

#include <chrono>

#include "tests/llm/fake_server.h"

namespace f2s::llm {
namespace {

using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::ScopedEnv;
using nlohmann::json;

const char* kKey = "sk-test-5ecret-K3y-do-not-print";

LlmConfig ConfigFor(const FakeOpenAiServer& s) {
  LlmConfig c;
  c.base_url = s.base_url();
  c.model = "test-model";
  c.api_key = kKey;
  c.initial_backoff_s = 0.01;
  c.max_backoff_s = 2;
  c.timeout_s = 10;
  return c;
}

ChatRequest Simple(const std::string& text) {
  ChatRequest r;
  r.messages = {ChatMessage::Text("system", "You answer in JSON."), ChatMessage::Text("user", text)};
  return r;
}

TEST(LlmClient, RequestShape) {
  FakeOpenAiServer server(json::array({Answer("{\"ok\": true}", 120, 30)}));
  LlmClient client(ConfigFor(server));
  ChatRequest r = Simple("hello");
  r.json_schema = json{{"type", "object"}, {"properties", {{"ok", {{"type", "boolean"}}}}}, {"required", {"ok"}}};
  r.schema_name = "probe";
  r.strict_schema = true;
  r.temperature = 0.0;
  r.max_tokens = 256;
  // An image part travels as a data URL.
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  r.messages.push_back(ChatMessage::TextAndImage("look at this", png));
  ChatResponse a = client.Chat(r);
  EXPECT_EQ(a.content, "{\"ok\": true}");
  EXPECT_EQ(a.prompt_tokens, 120);
  EXPECT_EQ(a.completion_tokens, 30);
  EXPECT_TRUE(a.structured);
  EXPECT_EQ(a.attempts, 1);

  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 1u);
  const json& q = reqs[0];
  EXPECT_EQ(q["path"], "/v1/chat/completions");
  EXPECT_EQ(q["headers"]["authorization"], std::string("Bearer ") + kKey);
  EXPECT_EQ(q["headers"]["content-type"], "application/json");
  const json& b = q["body"];
  EXPECT_EQ(b["model"], "test-model");
  EXPECT_EQ(b["stream"], false);
  EXPECT_EQ(b["temperature"], 0.0);
  EXPECT_EQ(b["max_tokens"], 256);
  ASSERT_EQ(b["messages"].size(), 3u);
  EXPECT_EQ(b["messages"][0]["role"], "system");
  EXPECT_EQ(b["messages"][0]["content"], "You answer in JSON.");
  EXPECT_EQ(b["messages"][1]["content"], "hello");
  const json& parts = b["messages"][2]["content"];
  ASSERT_TRUE(parts.is_array());
  EXPECT_EQ(parts[0]["type"], "text");
  EXPECT_EQ(parts[0]["text"], "look at this");
  EXPECT_EQ(parts[1]["type"], "image_url");
  EXPECT_EQ(parts[1]["image_url"]["url"], "data:image/png;base64," + Base64Encode(png));
  EXPECT_EQ(parts[1]["image_url"]["url"], "data:image/png;base64,iVBORw0KGgoAAAANSUhEUg==");
  const json& rf = b["response_format"];
  EXPECT_EQ(rf["type"], "json_schema");
  EXPECT_EQ(rf["json_schema"]["name"], "probe");
  EXPECT_EQ(rf["json_schema"]["strict"], true);
  EXPECT_EQ(rf["json_schema"]["schema"]["required"][0], "ok");

  EXPECT_EQ(client.usage().calls, 1);
  EXPECT_EQ(client.usage().prompt_tokens, 120);
  EXPECT_EQ(client.usage().completion_tokens, 30);
  EXPECT_NE(client.usage().Summary().find("120 prompt + 30 completion tokens"), std::string::npos);
}

TEST(LlmClient, NoKeyNoAuthorizationHeaderAndBaseUrlForms) {
  FakeOpenAiServer server(json::array({Answer("a"), Answer("b")}));
  LlmConfig c = ConfigFor(server);
  c.api_key.clear();
  c.base_url = server.base_url() + "/";  // trailing slash
  LlmClient client(c);
  EXPECT_EQ(client.Chat(Simple("x")).content, "a");
  c.base_url = server.base_url() + "/chat/completions";  // full endpoint
  LlmClient client2(c);
  EXPECT_EQ(client2.Chat(Simple("x")).content, "b");
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 2u);
  for (const auto& q : reqs) {
    EXPECT_EQ(q["path"], "/v1/chat/completions");
    EXPECT_FALSE(q["headers"].contains("authorization"));
    EXPECT_FALSE(q["body"].contains("response_format"));  // no schema asked
    EXPECT_FALSE(q["body"].contains("temperature"));
  }
}

TEST(LlmClient, RetriesAfter429HonouringRetryAfterAnd500) {
  json script = json::array({
      {{"status", 429}, {"headers", {{"Retry-After", "1"}}}, {"body", {{"error", {{"message", "rate limited"}}}}}},
      {{"status", 500}, {"body", {{"error", {{"message", "boom"}}}}}},
      {{"status", 503}, {"raw_body", "<html>overloaded</html>"}},
      Answer("finally"),
  });
  FakeOpenAiServer server(script);
  LlmClient client(ConfigFor(server));
  auto t0 = std::chrono::steady_clock::now();
  ChatResponse a = client.Chat(Simple("x"));
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(a.content, "finally");
  EXPECT_EQ(a.attempts, 4);
  EXPECT_EQ(server.Requests().size(), 4u);
  EXPECT_GE(elapsed, 0.9);  // waited for Retry-After: 1
  EXPECT_EQ(client.usage().retries, 3);
  EXPECT_EQ(client.usage().http_requests, 4);
  EXPECT_EQ(client.usage().calls, 1);
}

TEST(LlmClient, RetryAfterIsBounded) {
  json script = json::array({
      {{"status", 429}, {"headers", {{"Retry-After", "3600"}}}, {"body", {{"error", "slow down"}}}},
      Answer("ok"),
  });
  FakeOpenAiServer server(script);
  LlmConfig c = ConfigFor(server);
  c.max_backoff_s = 0.2;
  LlmClient client(c);
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(client.Chat(Simple("x")).content, "ok");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(LlmClient, GivesUpAfterMaxRetries) {
  json script = json::array();
  for (int i = 0; i < 5; ++i) script.push_back({{"status", 502}, {"body", {{"error", {{"message", "bad gateway"}}}}}});
  FakeOpenAiServer server(script);
  LlmConfig c = ConfigFor(server);
  c.max_retries = 2;
  LlmClient client(c);
  try {
    client.Chat(Simple("x"));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("failed after 3 attempts"), std::string::npos) << m;
    EXPECT_NE(m.find("HTTP 502"), std::string::npos) << m;
    EXPECT_NE(m.find("bad gateway"), std::string::npos) << m;
    EXPECT_EQ(e.http_status(), 502);
  }
  EXPECT_EQ(server.Requests().size(), 3u);
  EXPECT_EQ(client.usage().failed_calls, 1);
}

TEST(LlmClient, NoRetryOnOther4xxAndKeyNeverInTheMessage) {
  // Some servers echo the key they were given; the message must not.
  json script = json::array({
      {{"status", 401},
       {"body", {{"error", {{"message", std::string("Incorrect API key provided: ") + kKey + ". Bearer " + kKey}}}}}},
      Answer("never reached"),
  });
  FakeOpenAiServer server(script);
  LlmClient client(ConfigFor(server));
  try {
    client.Chat(Simple("x"));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    std::string m = e.what();
    EXPECT_EQ(m.find(kKey), std::string::npos) << m;
    EXPECT_EQ(m.find("5ecret"), std::string::npos) << m;
    EXPECT_NE(m.find("HTTP 401"), std::string::npos) << m;
    EXPECT_NE(m.find("[redacted]"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
    EXPECT_EQ(e.http_status(), 401);
  }
  EXPECT_EQ(server.Requests().size(), 1u);
}

TEST(LlmClient, KeyInUrlNotShown) {
  LlmConfig c;
  c.base_url = "http://user:" + std::string(kKey) + "@127.0.0.1:1/v1?api-key=" + kKey;
  c.model = "m";
  c.api_key = kKey;
  LlmClient client(c);
  std::string shown = client.EndpointForDisplay();
  EXPECT_EQ(shown, "http://127.0.0.1:1/v1/chat/completions");
}

TEST(LlmClient, Timeout) {
  json script = json::array({{{"content", "late"}, {"delay_s", 3}}, {{"content", "late again"}, {"delay_s", 3}}});
  FakeOpenAiServer server(script);
  LlmConfig c = ConfigFor(server);
  c.timeout_s = 0.5;
  c.max_retries = 1;
  LlmClient client(c);
  auto t0 = std::chrono::steady_clock::now();
  try {
    client.Chat(Simple("x"));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("timed out"), std::string::npos) << m;
    EXPECT_NE(m.find("failed after 2 attempts"), std::string::npos) << m;
  }
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed, 2.9);
  EXPECT_EQ(server.Requests().size(), 2u);
}

TEST(LlmClient, ConnectionRefusedIsAClearError) {
  LlmConfig c;
  c.base_url = "http://127.0.0.1:1/v1";  // nothing listens on port 1
  c.model = "m";
  c.api_key = kKey;
  c.max_retries = 1;
  c.initial_backoff_s = 0.01;
  LlmClient client(c);
  try {
    client.Chat(Simple("x"));
    FAIL() << "expected LlmError";
  } catch (const LlmError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("127.0.0.1:1/v1/chat/completions"), std::string::npos) << m;
    EXPECT_NE(m.find("failed after 2 attempts"), std::string::npos) << m;
    EXPECT_EQ(m.find(kKey), std::string::npos) << m;
  }
}

TEST(LlmClient, StructuredOutputFallsBackToPlainText) {
  json script = json::array({
      {{"status", 400}, {"body", {{"error", {{"message", "response_format json_schema is not supported"}}}}}},
      Answer("```json\n{\"ok\": 1}\n```"),
      Answer("{\"ok\": 2}"),
  });
  FakeOpenAiServer server(script);
  LlmClient client(ConfigFor(server));
  ChatRequest r = Simple("x");
  r.json_schema = json{{"type", "object"}};
  ChatResponse a = client.Chat(r);
  EXPECT_FALSE(a.structured);
  EXPECT_EQ(a.attempts, 2);
  EXPECT_FALSE(client.structured_supported());
  client.Chat(r);  // remembered: no response_format this time
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 3u);
  EXPECT_TRUE(reqs[0]["body"].contains("response_format"));
  EXPECT_FALSE(reqs[1]["body"].contains("response_format"));
  EXPECT_FALSE(reqs[2]["body"].contains("response_format"));
  EXPECT_EQ(client.usage().retries, 0);  // a fallback is not a retry
}

TEST(LlmClient, StructuredOutputDisabledByConfig) {
  FakeOpenAiServer server(json::array({Answer("{}")}));
  LlmConfig c = ConfigFor(server);
  c.structured_output = false;
  LlmClient client(c);
  ChatRequest r = Simple("x");
  r.json_schema = json{{"type", "object"}};
  client.Chat(r);
  EXPECT_FALSE(server.Requests()[0]["body"].contains("response_format"));
}

TEST(LlmClient, MalformedBodiesAreErrors) {
  json script = json::array({
      {{"raw_body", "this is not json"}},
      {{"body", {{"object", "chat.completion"}}}},
      {{"content", ""}, {"finish_reason", "length"}},
      {{"content", "no usage here"}, {"usage", nullptr}},
  });
  FakeOpenAiServer server(script);
  LlmClient client(ConfigFor(server));
  try { client.Chat(Simple("x")); FAIL(); } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("not JSON"), std::string::npos) << e.what();
  }
  try { client.Chat(Simple("x")); FAIL(); } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("without choices"), std::string::npos) << e.what();
  }
  try { client.Chat(Simple("x")); FAIL(); } catch (const LlmError& e) {
    EXPECT_NE(std::string(e.what()).find("token limit"), std::string::npos) << e.what();
  }
  EXPECT_EQ(client.Chat(Simple("x")).content, "no usage here");
  EXPECT_TRUE(client.usage().usage_missing);
  EXPECT_EQ(client.usage().calls, 4);
  EXPECT_EQ(client.usage().failed_calls, 3);
}

TEST(LlmClient, LoopbackBypassesProxies) {
  FakeOpenAiServer server(json::array({Answer("direct")}));
  // A proxy that does not exist: a request through it would fail.
  ScopedEnv p1("http_proxy", "http://127.0.0.2:9");
  ScopedEnv p2("HTTPS_PROXY", "http://127.0.0.2:9");
  ScopedEnv p3("ALL_PROXY", "http://127.0.0.2:9");
  ScopedEnv p4("no_proxy", "example.invalid");
  LlmConfig c = ConfigFor(server);
  c.max_retries = 0;
  LlmClient client(c);
  EXPECT_EQ(client.Chat(Simple("x")).content, "direct");
}

TEST(LlmClient, NotConfigured) {
  LlmConfig c;
  EXPECT_FALSE(c.Configured());
  EXPECT_NE(c.Problem().find("F2S_LLM_BASE_URL"), std::string::npos);
  EXPECT_NE(c.Problem().find("F2S_LLM_MODEL"), std::string::npos);
  LlmClient client(c);
  EXPECT_THROW(client.Chat(Simple("x")), LlmError);
  c.base_url = "ftp://x";
  c.model = "m";
  EXPECT_NE(c.Problem().find("http://"), std::string::npos);
}

TEST(LlmConfig, FromEnvironment) {
  ScopedEnv a("F2S_LLM_BASE_URL", "http://127.0.0.1:8080/v1");
  ScopedEnv b("F2S_LLM_MODEL", "qwen");
  ScopedEnv k1("F2S_LLM_API_KEY", nullptr);
  ScopedEnv k2("OPENAI_API_KEY", "sk-fallback");
  ScopedEnv t("F2S_LLM_TIMEOUT", "42");
  ScopedEnv r("F2S_LLM_MAX_RETRIES", "2");
  ScopedEnv s("F2S_LLM_STRUCTURED", "0");
  ScopedEnv m("F2S_LLM_MAX_TOKENS", "4096");
  LlmConfig c = ConfigFromEnvironment();
  EXPECT_EQ(c.base_url, "http://127.0.0.1:8080/v1");
  EXPECT_EQ(c.model, "qwen");
  EXPECT_EQ(c.api_key, "sk-fallback");
  EXPECT_EQ(c.timeout_s, 42);
  EXPECT_EQ(c.max_retries, 2);
  EXPECT_FALSE(c.structured_output);
  EXPECT_EQ(c.max_tokens.value_or(0), 4096);
  {
    ScopedEnv k3("F2S_LLM_API_KEY", "sk-primary");
    EXPECT_EQ(ConfigFromEnvironment().api_key, "sk-primary");
  }
  LlmOverrides o;
  o.model = "llama";
  o.timeout_s = 5;
  LlmConfig d = ApplyOverrides(c, o);
  EXPECT_EQ(d.model, "llama");
  EXPECT_EQ(d.base_url, c.base_url);
  EXPECT_EQ(d.timeout_s, 5);
  {
    ScopedEnv bad("F2S_LLM_TIMEOUT", "soon");
    EXPECT_THROW(ConfigFromEnvironment(), LlmError);
  }
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(Base64Encode(""), "");
  EXPECT_EQ(Base64Encode("f"), "Zg==");
  EXPECT_EQ(Base64Encode("fo"), "Zm8=");
  EXPECT_EQ(Base64Encode("foo"), "Zm9v");
  EXPECT_EQ(Base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(DataUrl("foo", "image/png"), "data:image/png;base64,Zm9v");
}

}  // namespace
}  // namespace f2s::llm
