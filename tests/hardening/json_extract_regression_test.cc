// llm/json_extract on hostile answers. The search for balanced objects used
// to rescan the rest of the answer from every '{': quadratic, so a 40 KB
// answer of unclosed braces took 100 s in the fuzz build (and seconds in
// Release). It is now linear; this checks the time on such answers and,
// against the old algorithm kept here as a reference, that every answer
// still gives the same text or the same reason.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "dsl/input_error.h"
#include "dsl/json_view.h"
#include "llm/json_extract.h"

namespace f2s::llm {
namespace {

// The extraction as it was before the linear search (10944a9), verbatim but
// for names.
namespace reference {

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool Parses(const std::string& text, std::string* error) {
  try {
    (void)ParseJsonText(text, "answer");
    return true;
  } catch (const InputError& e) {
    if (error) *error = e.detail();
    return false;
  }
}

std::vector<std::string> FencedBlocks(const std::string& s) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (true) {
    size_t open = s.find("```", pos);
    if (open == std::string::npos) break;
    size_t line_end = s.find('\n', open + 3);
    if (line_end == std::string::npos) break;
    size_t close = s.find("```", line_end + 1);
    if (close == std::string::npos) {
      out.push_back(s.substr(line_end + 1));
      break;
    }
    out.push_back(s.substr(line_end + 1, close - line_end - 1));
    pos = close + 3;
  }
  return out;
}

std::string BalancedObject(const std::string& s, size_t open) {
  int depth = 0;
  bool in_string = false, escape = false;
  for (size_t i = open; i < s.size(); ++i) {
    char c = s[i];
    if (in_string) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '{' || c == '[') ++depth;
    else if (c == '}' || c == ']') {
      if (--depth == 0) return s.substr(open, i - open + 1);
      if (depth < 0) return "";
    }
  }
  return "";
}

bool ExtractJsonText(const std::string& answer, std::string* json_text, std::string* why) {
  const std::string s = StripThinking(answer);
  if (s.empty()) {
    *why = "the answer is empty";
    return false;
  }
  std::string whole_error, first_error;
  auto attempt = [&](const std::string& candidate) {
    std::string t = Trim(candidate), err;
    if (t.empty()) return false;
    if (Parses(t, &err)) {
      *json_text = t;
      return true;
    }
    if (first_error.empty()) first_error = err;
    return false;
  };
  if (attempt(s)) return true;
  whole_error.swap(first_error);
  for (const auto& block : FencedBlocks(s))
    if (attempt(block)) return true;
  bool any_object = false;
  for (size_t open = s.find('{'); open != std::string::npos; open = s.find('{', open + 1)) {
    std::string obj = BalancedObject(s, open);
    if (obj.empty()) continue;
    any_object = true;
    if (attempt(obj)) return true;
  }
  if (first_error.empty()) first_error = whole_error;
  if (!any_object && s.find('{') != std::string::npos)
    *why = "the answer's JSON object is not closed (truncated answer?): " + first_error;
  else if (!any_object)
    *why = "the answer contains no JSON object";
  else
    *why = "no JSON object in the answer parses: " + first_error;
  return false;
}

}  // namespace reference

double SecondsToExtract(const std::string& answer) {
  auto t0 = std::chrono::steady_clock::now();
  std::string text, why;
  (void)ExtractJsonText(answer, &text, &why);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(JsonExtractHardening, UnclosedBracesTakeLinearTime) {
  // Each took minutes under ASan before; now milliseconds (5 s leaves room
  // for a sanitizer build on a loaded machine).
  EXPECT_LT(SecondsToExtract(std::string(40000, '{')), 5.0);
  std::string keys;
  for (int i = 0; i < 20000; ++i) keys += "{\"a\":";
  EXPECT_LT(SecondsToExtract(keys), 5.0);
  std::string prose;
  for (int i = 0; i < 20000; ++i) prose += "x{";
  EXPECT_LT(SecondsToExtract(prose + "}"), 5.0);
  // Balanced but far too deep, with trailing prose so the whole answer fails.
  EXPECT_LT(SecondsToExtract(std::string(30000, '{') + std::string(30000, '}') + " done"), 5.0);
  // Braces inside strings (after a stray quote) are scanned one by one within a budget.
  EXPECT_LT(SecondsToExtract("\"" + std::string(40000, '{')), 5.0);
  std::string text, why;
  EXPECT_FALSE(ExtractJsonText(std::string(40000, '{'), &text, &why));
  EXPECT_NE(why.find("not closed"), std::string::npos) << why;
  // The objects deeper than the limit are refused unread with the parser's reason.
  std::string deep = std::string(100, '{') + "x" + std::string(100, '}') + " done";
  EXPECT_FALSE(ExtractJsonText(deep, &text, &why));
  EXPECT_NE(why.find("nested 100 levels deep"), std::string::npos) << why;
  std::string ref_text, ref_why;
  EXPECT_FALSE(reference::ExtractJsonText(deep, &ref_text, &ref_why));
  EXPECT_EQ(why, ref_why);
}

TEST(JsonExtractHardening, SameAnswersAsTheQuadraticSearch) {
  // Short random answers over the characters that matter, plus words.
  const std::vector<std::string> atoms = {"{", "}", "[", "]", "\"", "\\", ":", ",", " ", "1", "x", "\"a\"",
                                          "{\"k\": 1}", "```json\n", "\n```", "<think>", "</think>", "\n"};
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> len(0, 40), pick(0, int(atoms.size()) - 1);
  int extracted = 0;
  for (int n = 0; n < 20000; ++n) {
    std::string answer;
    for (int k = len(rng); k > 0; --k) answer += atoms[pick(rng)];
    std::string t1, w1, t2, w2;
    bool ok1 = ExtractJsonText(answer, &t1, &w1);
    bool ok2 = reference::ExtractJsonText(answer, &t2, &w2);
    ASSERT_EQ(ok1, ok2) << answer;
    if (ok1) {
      ASSERT_EQ(t1, t2) << answer;
      ++extracted;
    } else {
      ASSERT_EQ(w1, w2) << answer;
    }
  }
  EXPECT_GT(extracted, 1000);  // the comparison covered successes too
}

}  // namespace
}  // namespace f2s::llm
