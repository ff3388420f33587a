#pragma once
// A read-only view of one JSON value with its file and JSON pointer, so every
// accessor can throw an InputError that says exactly where and what.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dsl/input_error.h"

namespace f2s {

using Json = nlohmann::json;

class JsonView {
 public:
  JsonView(const Json& value, std::string file, std::string pointer = "")
      : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

  const Json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& pointer() const { return pointer_; }

  [[noreturn]] void Fail(const std::string& what) const;
  [[noreturn]] void FailAt(const std::string& key, const std::string& what) const;

  bool Has(const std::string& key) const;
  JsonView At(const std::string& key) const;   // throws when missing
  JsonView At(size_t index) const;
  size_t Size() const;                          // array size; throws if not an array

  // Object keys not in `accepted` are errors listing the accepted keys.
  // Keys starting with '_' are comments and always accepted.
  void ExpectKeys(const std::vector<std::string>& accepted) const;
  // The object's keys outside `accepted`, `_`-prefixed comment keys aside.
  std::vector<std::string> UnknownKeys(const std::vector<std::string>& accepted) const;
  void ExpectObject() const;
  void ExpectArray() const;

  std::string String() const;
  double Number() const;  // finite
  bool Bool() const;
  int Int() const;
  double PositiveNumber() const;
  double NonNegativeNumber() const;
  std::vector<double> Numbers(size_t n) const;  // exactly n finite numbers
  Eigen::Vector3d Vec3() const;
  Eigen::Vector3d PositiveVec3() const;  // dimensions
  std::vector<std::string> Strings() const;  // a string or an array of strings

  // Accepts only values in `accepted`, listing them otherwise.
  std::string Enum(const std::vector<std::string>& accepted) const;

  std::optional<std::string> OptString(const std::string& key) const;
  std::optional<double> OptNumber(const std::string& key) const;
  std::optional<bool> OptBool(const std::string& key) const;

 private:
  const char* TypeName() const;
  const Json* value_;
  std::string file_, pointer_;
};

std::string EscapePointerToken(const std::string& token);
std::string JoinQuoted(const std::vector<std::string>& values);

// Deepest nesting of arrays and objects ParseJsonText accepts (deeper text
// is refused before nlohmann's parser sees it).
constexpr int kMaxJsonNesting = 64;

// Reads and parses a JSON file; parse errors name the byte offset and line.
Json ReadJsonFile(const std::string& path);
// Parses JSON text (used for LLM answers and tests).
Json ParseJsonText(const std::string& text, const std::string& file_label);

}  // namespace f2s
