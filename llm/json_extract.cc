#include "llm/json_extract.h"

#include <algorithm>
#include <vector>

namespace f2s::llm {

namespace {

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

// Bodies of ``` fenced blocks, in order. The info string (json, JSON, jsonc)
// is skipped; an unterminated last fence runs to the end of the answer.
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

// The balanced {...} starting at `open` (which holds '{'), or "" when the
// text ends first or `*budget` characters have been scanned. Strings are
// skipped with their escapes.
std::string BalancedObject(const std::string& s, size_t open, size_t* budget) {
  int depth = 0;
  bool in_string = false, escape = false;
  for (size_t i = open; i < s.size(); ++i) {
    if (*budget == 0) return "";
    --*budget;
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

// Every '{' of `s` in order, with the balanced object BalancedObject would
// find there, in linear time. One scan from the start of `s` matches the
// braces it sees outside strings with a stack: a scan started at such a brace
// is in the same state (outside a string, no pending escape), so it closes
// exactly where this one pops the brace. Braces this scan sees inside a
// string (after a stray quote in prose, or in a string value) are scanned on
// their own, within a budget of a few passes over the text. Scanning each
// '{' on its own was quadratic: 40 KB of '{' took 100 s under ASan.
struct Candidate {
  size_t open = 0, close = std::string::npos;  // npos: not closed
  int depth = 0;                               // nesting inside, itself included
  bool in_string = false;                      // scanned on its own
};

std::vector<Candidate> Candidates(const std::string& s) {
  std::vector<Candidate> out;
  struct Open {
    long candidate;  // index into out, -1 for '['
    int inner;       // deepest nesting closed inside so far
  };
  std::vector<Open> stack;
  bool in_string = false, escape = false;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (in_string) {
      if (c == '{') {
        Candidate cand;
        cand.open = i;
        cand.in_string = true;
        out.push_back(cand);
      }
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      long index = -1;
      if (c == '{') {
        Candidate cand;
        cand.open = i;
        out.push_back(cand);
        index = long(out.size()) - 1;
      }
      stack.push_back({index, 0});
    } else if ((c == '}' || c == ']') && !stack.empty()) {
      Open o = stack.back();
      stack.pop_back();
      int depth = o.inner + 1;
      if (o.candidate >= 0) {
        out[o.candidate].close = i;
        out[o.candidate].depth = depth;
      }
      if (!stack.empty()) stack.back().inner = std::max(stack.back().inner, depth);
    }
  }
  return out;
}

}  // namespace

std::string StripThinking(const std::string& answer) {
  std::string s = answer;
  for (const char* tag : {"think", "thinking", "reasoning"}) {
    std::string open = std::string("<") + tag + ">", close = std::string("</") + tag + ">";
    size_t b;
    while ((b = s.find(open)) != std::string::npos) {
      size_t e = s.find(close, b);
      s.erase(b, e == std::string::npos ? std::string::npos : e + close.size() - b);
    }
    // A closing tag without its opening one: the reasoning started before
    // the content we were given (some servers strip the opening tag).
    size_t e = s.find(close);
    if (e != std::string::npos) s.erase(0, e + close.size());
  }
  return Trim(s);
}

bool ExtractJsonText(const std::string& answer, std::string* json_text, std::string* why) {
  const std::string s = StripThinking(answer);
  if (s.empty()) {
    if (why) *why = "the answer is empty";
    return false;
  }
  // The error worth reporting is a fenced block's or an object's, not the
  // whole answer's (which fails on the prose).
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
  // Balanced objects from the left; a candidate that fails to parse (prose
  // with a stray brace) moves the search to the next '{'.
  bool any_object = false;
  size_t budget = 8 * s.size() + (size_t(1) << 20);
  for (const Candidate& c : Candidates(s)) {
    std::string obj;
    if (c.in_string) {
      obj = BalancedObject(s, c.open, &budget);
    } else if (c.close != std::string::npos) {
      if (c.depth > kMaxJsonNesting) {
        // ParseJsonText would refuse it after reading it all; so would every
        // object around it, which is what made this loop quadratic.
        any_object = true;
        if (first_error.empty())
          first_error = "JSON nested " + std::to_string(c.depth) + " levels deep (at most " +
                        std::to_string(kMaxJsonNesting) + " accepted)";
        continue;
      }
      obj = s.substr(c.open, c.close - c.open + 1);
    }
    if (obj.empty()) continue;
    any_object = true;
    if (attempt(obj)) return true;
  }
  if (first_error.empty()) first_error = whole_error;
  if (why) {
    if (!any_object && s.find('{') != std::string::npos)
      *why = "the answer's JSON object is not closed (truncated answer?): " + first_error;
    else if (!any_object)
      *why = "the answer contains no JSON object";
    else
      *why = "no JSON object in the answer parses: " + first_error;
  }
  return false;
}

Json ExtractJson(const std::string& answer, const std::string& label) {
  std::string text, why;
  if (!ExtractJsonText(answer, &text, &why)) throw InputError(label, "", why);
  return ParseJsonText(text, label);
}

}  // namespace f2s::llm
