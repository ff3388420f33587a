#include "dsl/json_view.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace f2s {

std::string EscapePointerToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string JoinQuoted(const std::vector<std::string>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) s += ", ";
    s += "\"" + values[i] + "\"";
  }
  return s;
}

void JsonView::Fail(const std::string& what) const { throw InputError(file_, pointer_, what); }

void JsonView::FailAt(const std::string& key, const std::string& what) const {
  throw InputError(file_, pointer_ + "/" + EscapePointerToken(key), what);
}

const char* JsonView::TypeName() const { return value_->type_name(); }

void JsonView::ExpectObject() const {
  if (!value_->is_object()) Fail(std::string("expected an object, got ") + TypeName());
}
void JsonView::ExpectArray() const {
  if (!value_->is_array()) Fail(std::string("expected an array, got ") + TypeName());
}

bool JsonView::Has(const std::string& key) const {
  return value_->is_object() && value_->contains(key) && !(*value_)[key].is_null();
}

JsonView JsonView::At(const std::string& key) const {
  ExpectObject();
  auto it = value_->find(key);
  if (it == value_->end()) Fail("missing required key \"" + key + "\"");
  return JsonView(*it, file_, pointer_ + "/" + EscapePointerToken(key));
}

JsonView JsonView::At(size_t index) const {
  ExpectArray();
  if (index >= value_->size()) Fail("index " + std::to_string(index) + " out of range");
  return JsonView((*value_)[index], file_, pointer_ + "/" + std::to_string(index));
}

size_t JsonView::Size() const {
  ExpectArray();
  return value_->size();
}

std::vector<std::string> JsonView::UnknownKeys(const std::vector<std::string>& accepted) const {
  ExpectObject();
  std::vector<std::string> out;
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    const std::string& k = it.key();
    if (!k.empty() && k[0] == '_') continue;
    bool ok = false;
    for (const auto& a : accepted) ok = ok || a == k;
    if (!ok) out.push_back(k);
  }
  return out;
}

void JsonView::ExpectKeys(const std::vector<std::string>& accepted) const {
  for (const auto& k : UnknownKeys(accepted)) FailAt(k, "unknown key \"" + k + "\"; accepted keys: " + JoinQuoted(accepted));
}

std::string JsonView::String() const {
  if (!value_->is_string()) Fail(std::string("expected a string, got ") + TypeName());
  return value_->get<std::string>();
}

double JsonView::Number() const {
  if (!value_->is_number()) Fail(std::string("expected a number, got ") + TypeName());
  double v = value_->get<double>();
  if (!std::isfinite(v)) Fail("expected a finite number");
  // Magnitudes beyond a kilometre are not rooms; they overflow squared terms.
  if (std::fabs(v) > 1e6) Fail("number " + value_->dump() + " is out of range (|x| <= 1e6 expected)");
  return v;
}

bool JsonView::Bool() const {
  if (!value_->is_boolean()) Fail(std::string("expected true or false, got ") + TypeName());
  return value_->get<bool>();
}

int JsonView::Int() const {
  double v = Number();
  if (std::floor(v) != v) Fail("expected an integer, got " + value_->dump());
  return static_cast<int>(v);
}

double JsonView::PositiveNumber() const {
  double v = Number();
  if (!(v > 0)) Fail("expected a positive number, got " + value_->dump());
  return v;
}

double JsonView::NonNegativeNumber() const {
  double v = Number();
  if (v < 0) Fail("expected a non-negative number, got " + value_->dump());
  return v;
}

std::vector<double> JsonView::Numbers(size_t n) const {
  if (!value_->is_array() || value_->size() != n)
    Fail("expected an array of " + std::to_string(n) + " numbers, got " +
         (value_->is_array() ? "an array of " + std::to_string(value_->size()) : std::string(TypeName())));
  std::vector<double> out;
  for (size_t i = 0; i < n; ++i) out.push_back(At(i).Number());
  return out;
}

Eigen::Vector3d JsonView::Vec3() const {
  auto v = Numbers(3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d JsonView::PositiveVec3() const {
  auto v = Numbers(3);
  for (size_t i = 0; i < 3; ++i)
    if (!(v[i] > 0)) At(i).Fail("expected a positive dimension, got " + (*value_)[i].dump());
  return {v[0], v[1], v[2]};
}

std::vector<std::string> JsonView::Strings() const {
  if (value_->is_string()) return {String()};
  if (!value_->is_array()) Fail(std::string("expected a string or an array of strings, got ") + TypeName());
  std::vector<std::string> out;
  for (size_t i = 0; i < value_->size(); ++i) out.push_back(At(i).String());
  return out;
}

std::string JsonView::Enum(const std::vector<std::string>& accepted) const {
  std::string s = String();
  for (const auto& a : accepted)
    if (a == s) return s;
  Fail("unknown value \"" + s + "\"; accepted values: " + JoinQuoted(accepted));
}

std::optional<std::string> JsonView::OptString(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return At(key).String();
}
std::optional<double> JsonView::OptNumber(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return At(key).Number();
}
std::optional<bool> JsonView::OptBool(const std::string& key) const {
  if (!Has(key)) return std::nullopt;
  return At(key).Bool();
}

namespace {
// nlohmann reports parse errors with a byte position; add line and column.
std::string DescribeParseError(const std::string& text, const nlohmann::json::parse_error& e) {
  size_t pos = std::min<size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
  size_t line = 1, col = 1;
  for (size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  std::string msg = e.what();
  auto p = msg.find("syntax error");
  if (p != std::string::npos) msg = msg.substr(p);
  return "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + msg;
}
}  // namespace

Json ParseJsonText(const std::string& text, const std::string& file_label) {
  try {
    // Depth is bounded by nlohmann's recursive parser; reject absurd nesting
    // before it can exhaust the stack.
    int depth = 0, max_depth = 0;
    bool in_string = false, escape = false;
    for (char c : text) {
      if (in_string) {
        if (escape) escape = false;
        else if (c == '\\') escape = true;
        else if (c == '"') in_string = false;
        continue;
      }
      if (c == '"') in_string = true;
      else if (c == '[' || c == '{') max_depth = std::max(max_depth, ++depth);
      else if (c == ']' || c == '}') --depth;
    }
    if (max_depth > kMaxJsonNesting)
      throw InputError(file_label, "", "JSON nested " + std::to_string(max_depth) + " levels deep (at most " +
                                           std::to_string(kMaxJsonNesting) + " accepted)");
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file_label, "", DescribeParseError(text, e));
  } catch (const nlohmann::json::out_of_range& e) {
    // A literal like 1e400 overflows a double: nlohmann throws out_of_range
    // (406), not parse_error, and gives no position.
    std::string msg = e.what();
    auto p = msg.find("number overflow");
    throw InputError(file_label, "", "invalid JSON: " + (p == std::string::npos ? msg : msg.substr(p)));
  }
}

Json ReadJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  in.seekg(0, std::ios::end);
  auto size = in.tellg();
  // Scene and constraint files are kilobytes; refuse what cannot be one.
  if (size > std::streamoff(64) * 1024 * 1024)
    throw InputError(path, "", "file is " + std::to_string(size / (1024 * 1024)) + " MiB (at most 64 MiB accepted)");
  in.seekg(0);
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseJsonText(ss.str(), path);
}

}  // namespace f2s
