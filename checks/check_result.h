#pragma once
// What an exact check returns: the measured value against the threshold,
// pass or fail, the margin and the offending items, for one constraint in
// one mode. The same record feeds reports, the repair loop and the solver's
// acceptance test.
#include <algorithm>
#include <string>
#include <vector>

#include "dsl/json_view.h"

namespace f2s {

enum class CheckStatus { kPass, kFail, kSkipped };
const char* ToString(CheckStatus s);

struct CheckResult {
  std::string id, kind, criterion, mode;
  int tier = 1;
  double weight = 1;
  CheckStatus status = CheckStatus::kPass;
  double measured = 0, threshold = 0;
  std::string relation = "<=";  // measured <= threshold, ">=", or "in" [lo, hi]
  double threshold_hi = 0;      // for "in"
  std::string unit = "m";
  // How far inside the threshold (>= 0 passes); the violation when negative.
  double margin = 0;
  std::vector<std::string> offenders;
  std::string detail;
  Json data = Json::object();   // kind-specific: path, bottleneck, ratios...
  // How many requirements a failure stands for in the solver's
  // lexicographic score (reachable: one per unreachable item); reports
  // count every result once. Not written to reports.
  int failure_units = 1;
  // Kinds over several targets (facing, near, aligned, cluster_coherent):
  // the excess summed over every target that misses, in the margin's unit.
  // It is the violation the solver compares, so a candidate that mends one
  // of five chairs facing away is progress although the worst one still
  // fails. Negative: unset, the violation is the worst target's. Not
  // written to reports.
  double total_excess = -1;

  bool pass() const { return status == CheckStatus::kPass; }
  bool fail() const { return status == CheckStatus::kFail; }
  double violation() const {
    if (status != CheckStatus::kFail) return 0.0;
    return std::max({0.0, -margin, total_excess});
  }
};

Json ToJson(const CheckResult& r);

}  // namespace f2s
