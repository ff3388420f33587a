#include "solver/hygiene.h"

#include "dsl/constraints_io.h"

namespace f2s {

ConstraintSet HygieneConstraints() {
  static const char* kText = R"({
    "format": "function2scene/constraints@1",
    "constraints": [
      {"id": "hygiene-no-overlap", "criterion": "S1", "tier": 1, "kind": "no_overlap",
       "rule": "no two footprints overlap, tucked chairs included"},
      {"id": "hygiene-reach-0.52", "criterion": "E1", "tier": 2, "kind": "reachable", "min_width_m": 0.52,
       "rule": "every floor item's use side reachable from the entry at 0.52 m"},
      {"id": "hygiene-entry", "criterion": "E1", "tier": 3, "kind": "door_approach_clear", "depth_m": 1.2,
       "rule": "the floor 1.2 m straight in from every door is clear"},
      {"id": "hygiene-reach-0.62", "criterion": "E1", "tier": 4, "kind": "reachable", "min_width_m": 0.62,
       "rule": "every floor item's use side reachable from the entry at 0.62 m"}
    ]
  })";
  static const ConstraintSet set = ParseConstraints(Json::parse(kText), "<hygiene>");
  return set;
}

}  // namespace f2s
