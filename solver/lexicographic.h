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
};

// Whether a's failure counts on tiers 1..max_tier are lexicographically
// worse than b's (violations aside): what HygieneOrderBetter's first span
// decides.
inline bool CountsWorse(const TierScore& a, const TierScore& b, int max_tier) {
  for (int t = 1; t <= max_tier; ++t)
    if (a.failures[t] != b.failures[t]) return a.failures[t] > b.failures[t];
  return false;
}

// The hygiene stage's order (solver/hygiene.h) of two layouts, each scored
// on the file (TierScore::Of) and on the hygiene goals (HygieneOf), count
// by count: the file's tiers 1..rank, the hygiene tiers 1..circulation, the
// file's other tiers, the remaining hygiene tiers up to hygiene_tiers; only
// when every count ties, the hygiene violations, then the file's.
inline bool HygieneOrderBetter(const TierScore& file_a, const TierScore& hyg_a, const TierScore& file_b,
                               const TierScore& hyg_b, int rank, int circulation, int hygiene_tiers) {
  struct Span { const TierScore *a, *b; int from, to; };
  for (Span s : {Span{&file_a, &file_b, 1, rank}, Span{&hyg_a, &hyg_b, 1, circulation},
                 Span{&file_a, &file_b, rank + 1, 6}, Span{&hyg_a, &hyg_b, circulation + 1, hygiene_tiers}})
    for (int t = s.from; t <= s.to; ++t)
      if (s.a->failures[t] != s.b->failures[t]) return s.a->failures[t] < s.b->failures[t];
  if (hyg_a.BetterThan(hyg_b, hygiene_tiers)) return true;
  if (hyg_b.BetterThan(hyg_a, hygiene_tiers)) return false;
  return file_a.BetterThan(file_b);
}

}  // namespace f2s
