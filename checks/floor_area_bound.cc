#include "checks/floor_area_bound.h"

#include <set>

#include "checks/check_context.h"
#include "checks/check_util.h"
#include "checks/layout.h"

namespace f2s {

std::vector<FloorAreaExcess> FloorAreaExcesses(const Scene& scene, const RoomModel& room, const ConstraintSet& set) {
  std::vector<FloorAreaExcess> out;
  const double floor_m2 = room.floor.Area();
  for (const Mode& mode : set.modes) {
    const ModeLayout layout = BuildModeLayout(scene, mode);
    const CheckContext ctx(scene, room, set, mode, layout);
    bool found = false;
    for (const Constraint& apart : set.constraints) {
      if (found || apart.kind != "no_overlap" || !apart.InMode(mode.id)) continue;
      for (const Constraint& inside : set.constraints) {
        if (found || inside.kind != "inside_room" || !inside.InMode(mode.id)) continue;
        const auto kept_in = TargetItems(inside, "targets", ctx);
        const std::set<int> in(kept_in.begin(), kept_in.end());
        std::set<int> counted;
        for (int i : TargetItems(apart, "targets", ctx)) {
          const ItemGeom& g = layout.items[i];
          const PlacementKind k = scene.furniture[i].placement.kind;
          if (in.count(i) && !g.overlap_exempt && k == PlacementKind::kFloor) counted.insert(i);
        }
        // A pair allowed to overlap may stand one inside the other.
        for (const auto& [a, b] : apart.allow_pairs) {
          int i = scene.ItemIndex(a), j = scene.ItemIndex(b);
          if (i < 0 || j < 0 || !counted.count(i) || !counted.count(j)) continue;
          counted.erase(layout.items[i].box.Area() < layout.items[j].box.Area() ? i : j);
        }
        double sum = 0;
        for (int i : counted) sum += layout.items[i].box.Area();
        if (sum <= floor_m2 + 1e-9) continue;
        out.push_back({mode.id, apart.id, inside.id, int(counted.size()), sum, floor_m2});
        found = true;
      }
    }
  }
  return out;
}

std::string Describe(const FloorAreaExcess& e) {
  return "mode " + e.mode + ": the " + std::to_string(e.items) + " floor items " + e.no_overlap + " keeps apart and " +
         e.inside_room + " keeps in need " + Fmt(e.footprints_m2, 2) + " m2 of footprint; the floor has " +
         Fmt(e.floor_m2, 2) + " m2, so the two cannot both pass";
}

Json ToJson(const FloorAreaExcess& e) {
  return {{"mode", e.mode},         {"no_overlap", e.no_overlap}, {"inside_room", e.inside_room}, {"items", e.items},
          {"footprints_m2", e.footprints_m2}, {"floor_m2", e.floor_m2}, {"detail", Describe(e)}};
}

}  // namespace f2s
