#include "solver/hygiene.h"

#include <algorithm>

#include "checks/evaluate.h"
#include "dsl/constraints_io.h"

namespace f2s {

ConstraintSet HygieneConstraints(const RoomModel& room, const ConstraintSet& file) {
  Json constraints = Json::parse(R"([
      {"id": "hygiene-no-overlap", "criterion": "S1", "tier": 1, "kind": "no_overlap", "on_items": true,
       "rule": "no two items overlap beyond the tucks the file allows, on: items included"},
      {"id": "hygiene-inside", "criterion": "S1", "tier": 1, "kind": "inside_room",
       "rule": "every footprint inside the floor, also where an item moves in every mode and no mode checks its base pose"},
      {"id": "hygiene-reach-0.52", "criterion": "E1", "tier": 2, "kind": "reachable", "min_width_m": 0.52,
       "rule": "every floor item's use side reachable from the entry at 0.52 m"},
      {"id": "hygiene-no-tuck", "criterion": "S1", "tier": 3, "kind": "no_overlap", "on_items": true,
       "rule": "no two items overlap, tucked chairs and on: items included"},
      {"id": "hygiene-navigable", "criterion": "E1", "tier": 4, "kind": "navigable", "min_width_m": 0.5,
       "rule": "every spot where a 0.5 m disc fits reachable from the entry: no pockets"},
      {"id": "hygiene-entry", "criterion": "E1", "tier": 5, "kind": "door_approach_clear", "depth_m": 1.2,
       "rule": "the floor 1.2 m straight in from every door is clear"},
      {"id": "hygiene-reach-0.62", "criterion": "E1", "tier": 6, "kind": "reachable", "min_width_m": 0.62,
       "rule": "every floor item's use side reachable from the entry at 0.62 m"}
  ])");
  Json allow = Json::array();
  for (const auto& c : file.constraints)
    if (c.kind == "no_overlap")
      for (const auto& [a, b] : c.allow_pairs) allow.push_back({a, b});
  if (!allow.empty()) constraints[0]["allow"] = allow;
  // Every other door and open threshold reachable from the entry (the
  // main door, else the first), with the items.
  const Opening* entry = room.Entry();
  for (const auto& o : room.openings)
    if (entry && &o != entry && (o.kind == OpeningKind::kDoor || o.kind == OpeningKind::kOpening))
      constraints.push_back({{"id", "hygiene-door-" + o.name}, {"criterion", "E1"}, {"tier", 2},
                             {"kind", "path_clearance"}, {"from", "door:" + entry->name}, {"to", "door:" + o.name},
                             {"min_width_m", 0.52}, {"rule", "the other doors reachable from the entry at 0.52 m"}});
  ConstraintSet goals =
      ParseConstraints({{"format", "function2scene/constraints@1"}, {"constraints", constraints}}, "<hygiene>");
  // A file with modes: the goals above hold on the base geometry, and every
  // floor item's use side is reachable in each of the file's modes whose
  // geometry differs from it too (a deployed bed cut off half a kid's room
  // by night), ranked with the circulation goals as reach is on the base;
  // so is every spot of floor, ranked as on the base (a deployed sofa bed
  // sealed off a quarter of a study by night, outside_rooms_6 F5).
  std::vector<std::string> mode_ids;  // the modes whose geometry is not the base's
  for (const auto& m : file.modes)
    if (!m.states.empty() || !m.moves.empty()) mode_ids.push_back(m.id);
  auto reach = std::find_if(goals.constraints.begin(), goals.constraints.end(),
                            [](const Constraint& c) { return c.id == "hygiene-reach-0.52"; });
  if (!mode_ids.empty() && reach != goals.constraints.end()) {
    Mode base;
    base.id = kHygieneBaseMode;
    goals.modes = {base};
    goals.modes.insert(goals.modes.end(), file.modes.begin(), file.modes.end());
    for (auto& c : goals.constraints) c.modes = {kHygieneBaseMode};
    Constraint per_mode = *reach;
    per_mode.id = "hygiene-reach-0.52-modes";
    per_mode.rule = "every floor item's use side reachable from the entry at 0.52 m in every mode with states or moves";
    per_mode.modes = mode_ids;
    goals.constraints.insert(reach + 1, per_mode);
    auto nav = std::find_if(goals.constraints.begin(), goals.constraints.end(),
                            [](const Constraint& c) { return c.id == "hygiene-navigable"; });
    if (nav != goals.constraints.end()) {
      Constraint nav_modes = *nav;
      nav_modes.id = "hygiene-navigable-modes";
      nav_modes.rule = "every spot where a 0.5 m disc fits reachable from the entry in every mode with states or moves";
      nav_modes.modes = mode_ids;
      goals.constraints.insert(nav + 1, nav_modes);
    }
  }
  return goals;
}

ConstraintSet GoalsThroughFirstFailing(const ConstraintSet& goals, const Evaluation& eval) {
  ConstraintSet out = goals;
  for (int t = 1; t <= kHygieneTiers; ++t)
    if (eval.tiers[t].failed > 0) {
      auto& cs = out.constraints;
      cs.erase(std::remove_if(cs.begin(), cs.end(), [&](const Constraint& c) { return c.tier > t; }), cs.end());
      break;
    }
  return out;
}

}  // namespace f2s
