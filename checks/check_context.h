#pragma once
// Everything a check reads: the scene, its room, the constraint file, one
// mode and that mode's layout, plus per-layout caches (the exact clearance
// solver is built once and shared by every path constraint of the mode).
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "checks/layout.h"
#include "geometry/clearance.h"

namespace f2s {

struct CheckContext {
  const Scene& scene;
  const RoomModel& room;
  const ConstraintSet& set;
  const Mode& mode;
  const ModeLayout& layout;
  bool want_paths = true;  // shortest paths for reports and surrogates; pass/fail never needs them
  bool measure_passes = true;  // EvaluateOptions::measure_passes
  // zone_free witnesses found in this context, re-verified before reuse
  // (several constraints may test one zone). Per context, so results never
  // depend on what was evaluated before.
  struct ZoneWitness { Vec2 center; double angle, hw, hd; };
  mutable std::map<std::string, ZoneWitness> zone_witnesses;

  CheckContext(const Scene& s, const RoomModel& r, const ConstraintSet& c, const Mode& m, const ModeLayout& l)
      : scene(s), room(r), set(c), mode(m), layout(l) {}

  // Exact clearance over every obstacle of the layout.
  const ClearanceSolver& Clearance() const;

  std::vector<Vec2> Footprint(int item) const;
  // Footprints of obstacles, minus `exclude` (item indices).
  std::vector<std::pair<int, std::vector<Vec2>>> Obstacles(const std::set<int>& exclude = {}) const;
  const std::string& Name(int item) const { return scene.furniture[item].name; }
  // The item an `on:` item stands on (itself otherwise).
  int SupportRoot(int item) const;

 private:
  mutable std::shared_ptr<ClearanceSolver> clearance_;
};

}  // namespace f2s
