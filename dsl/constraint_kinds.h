#pragma once
// The table of constraint kinds: for each, its parameters (type, required,
// default) and whether it has an exact check and a Ceres surrogate. The
// loader validates against it, `f2s validate` and docs/format.md describe it.
#include <string>
#include <vector>

namespace f2s {

enum class ParamType {
  kNumber,     // number or persona reference
  kRange,      // [min, max] or persona reference to a range
  kSelector,   // selector or list of selectors
  kBool,
  kString,
  kEnum,
  kPairs,      // [[a, b], ...]
  kSize,       // [w, d]
};

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kNumber;
  bool required = false;
  std::string default_text;  // for docs; numeric defaults below
  double default_number = 0;
  bool has_default = false;
  std::vector<std::string> values;  // for kEnum
};

enum class KindClass { kNumeric, kCheckOnly, kJudged };

struct KindSpec {
  std::string name;
  KindClass cls = KindClass::kNumeric;
  std::vector<std::string> criteria;  // the spec table's criteria
  std::vector<ParamSpec> params;
  std::string summary;
};

const std::vector<KindSpec>& ConstraintKinds();
const KindSpec* FindKind(const std::string& name);
std::vector<std::string> KindNames();

// The 17 criteria and their default tiers (paper, Table 1).
const std::vector<std::string>& Criteria();
int DefaultTier(const std::string& criterion);  // 0 when unknown
std::string CriterionTitle(const std::string& criterion);

// The fields every constraint may carry besides its kind's parameters.
const std::vector<std::string>& CommonConstraintFields();

}  // namespace f2s
