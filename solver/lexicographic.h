#pragma once
// The tier-violation vector and its lexicographic order: fewer failures in
// tier 1 beats anything in later tiers, then less total violation, then tier 2...
#include <algorithm>
#include <array>

#include "checks/evaluate.h"

namespace f2s {

struct TierScore {
  std::array<int, 7> failures{};
  std::array<double, 7> violation{};
  // A failure counts as the requirements it stands for (a `reachable`
  // result: one per cut-off item, else the search would trade any number
  // of them for one other constraint of the tier).
  static TierScore Of(const Evaluation& e) {
    TierScore s{{}, e.violation_by_tier()};
    for (const auto& r : e.results)
      if (r.fail()) s.failures[r.tier] += std::max(1, r.failure_units);
    return s;
  }
  // The hygiene goals' score (solver/hygiene.h): as Of, but an overlap
  // failure counts its overlapping pairs, as the layout metrics do.
  static TierScore HygieneOf(const Evaluation& e) {
    TierScore s = Of(e);
    for (const auto& r : e.results)
      if (r.fail() && r.kind == "no_overlap" && r.data.contains("pairs"))
        s.failures[r.tier] += std::max(0, int(r.data["pairs"].size()) - std::max(1, r.failure_units));
    return s;
  }
  // Strictly better on tiers 1..max_tier.
  bool BetterThan(const TierScore& o, int max_tier = 6) const {
    for (int t = 1; t <= max_tier; ++t) {
      if (failures[t] != o.failures[t]) return failures[t] < o.failures[t];
      if (violation[t] < o.violation[t] - 1e-6) return true;
      if (violation[t] > o.violation[t] + 1e-6) return false;
    }
    return false;
  }
  // The hygiene order: failure counts tier by tier first, violations only
  // to break a tie of all of them (an overlap 1 cm deeper must not outrank
  // five items made reachable: the metrics count pairs and items).
  bool CountsBetterThan(const TierScore& o, int max_tier) const {
    for (int t = 1; t <= max_tier; ++t)
      if (failures[t] != o.failures[t]) return failures[t] < o.failures[t];
    return BetterThan(o, max_tier);
  }
};

}  // namespace f2s
