#pragma once
// A proof of infeasibility that needs no search: the floor items a
// `no_overlap` keeps apart and an `inside_room` keeps in must fit side by
// side, so their footprints cannot add up to more than the floor. A solve
// of an over-furnished brief otherwise ends like an unlucky one (T1
// failing, overlaps traded for items pushed out); this says which it is.
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/json_view.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

struct FloorAreaExcess {
  std::string mode;
  std::string no_overlap, inside_room;  // the two constraints' ids
  int items = 0;                        // footprints counted
  double footprints_m2 = 0, floor_m2 = 0;
};

// Per mode, the first pair of a `no_overlap` and an `inside_room` whose
// common floor items (rugs, on: and ceiling items aside; of a pair the file
// lets tuck, only the larger) have more footprint than the floor has area.
// Empty when no pair is over (which proves nothing: shapes can still jam).
std::vector<FloorAreaExcess> FloorAreaExcesses(const Scene& scene, const RoomModel& room, const ConstraintSet& set);

// "mode M: the 14 floor items X keeps apart and Y keeps in need 13.66 m2 of
// footprint; the floor has 8.96 m2, so the two cannot both pass".
std::string Describe(const FloorAreaExcess& e);
// The reports' entry: {"mode", "no_overlap", "inside_room", "items",
// "footprints_m2", "floor_m2", "detail"} (docs/report.md).
Json ToJson(const FloorAreaExcess& e);

}  // namespace f2s
