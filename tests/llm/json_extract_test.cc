#include "llm/json_extract.h"

#include <gtest/gtest.h>

namespace f2s::llm {
namespace {

std::string Get(const std::string& answer) {
  std::string text, why;
  EXPECT_TRUE(ExtractJsonText(answer, &text, &why)) << why;
  return text;
}

std::string Why(const std::string& answer) {
  std::string text, why;
  EXPECT_FALSE(ExtractJsonText(answer, &text, &why)) << text;
  return why;
}

TEST(ExtractJson, WholeAnswer) {
  EXPECT_EQ(Get("  {\"a\": 1}\n"), "{\"a\": 1}");
  EXPECT_EQ(Get("[1, 2]"), "[1, 2]");
}

TEST(ExtractJson, Fences) {
  EXPECT_EQ(Get("Here you go:\n```json\n{\"a\": 1}\n```\nEnjoy."), "{\"a\": 1}");
  EXPECT_EQ(Get("```\n{\"a\": 2}\n```"), "{\"a\": 2}");
  // A first fence that is not JSON, a second that is.
  EXPECT_EQ(Get("```text\nnot json\n```\nthen\n```json\n{\"b\": 3}\n```"), "{\"b\": 3}");
}

TEST(ExtractJson, LeadingProseAndBalancedObject) {
  EXPECT_EQ(Get("Sure! The constraints are {\"a\": {\"b\": \"}{\"}} and that is all."), "{\"a\": {\"b\": \"}{\"}}");
  // Braces in prose before the object.
  EXPECT_EQ(Get("Use {curly} braces like {this}. {\"x\": [1, {\"y\": 2}]}"), "{\"x\": [1, {\"y\": 2}]}");
  // Escaped quotes inside strings.
  EXPECT_EQ(Get("ok: {\"q\": \"say \\\"}\\\" twice\"} trailing"), "{\"q\": \"say \\\"}\\\" twice\"}");
}

TEST(ExtractJson, ThinkingRemoved) {
  EXPECT_EQ(Get("<think>maybe {\"wrong\": 1}?</think>\n{\"right\": 2}"), "{\"right\": 2}");
  EXPECT_EQ(StripThinking("reasoning only</think> {\"a\":1}"), "{\"a\":1}");
  EXPECT_EQ(StripThinking("<think>never closed {\"a\":1}"), "");
}

TEST(ExtractJson, Failures) {
  EXPECT_NE(Why("").find("empty"), std::string::npos);
  EXPECT_NE(Why("I cannot help with that.").find("no JSON object"), std::string::npos);
  EXPECT_NE(Why("{\"a\": 1, \"b\": [1, 2").find("not closed"), std::string::npos);
  std::string why = Why("Result: {\"a\": 1,, \"b\": 2}");
  EXPECT_NE(why.find("parses"), std::string::npos) << why;
  EXPECT_THROW(ExtractJson("nothing", "answer"), InputError);
  EXPECT_EQ(ExtractJson("x {\"k\": true} y", "answer")["k"], true);
}

}  // namespace
}  // namespace f2s::llm
