#pragma once
// Layout metrics that need no constraint file: the measures scene-synthesis
// papers report for any layout (collisions, out-of-bounds, blocked door
// swings, clear path width, navigability, front accessibility), computed on
// the scene's base geometry (no mode states or per-mode poses) or on one
// mode's. `f2s metrics` prints them; the solver's last stage improves the
// accessibility ones without giving up any constraint (docs/metrics.md).
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/json_view.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

struct LayoutMetricsOptions {
  double agent_width = 0.5;  // diameter of the walking disc (m)
  double cell = 0.02;        // raster cell for navigability (m)
  double tolerance = 0.01;   // penetrations up to this are contact, not collision (m)
  bool widths = true;        // measure each item's widest access path (bisection; slower)
  const Mode* mode = nullptr;  // null: the base geometry
};

struct ItemAccess {
  std::string item;
  bool reachable = false;     // its use side, from the main door, at agent_width
  double widest_m = 0;        // widest disc that reaches it (0 if widths off or unreachable)
};

struct LayoutMetrics {
  int items = 0, floor_items = 0;
  struct Collision { std::string a, b; double depth_m; };
  std::vector<Collision> collisions;            // 3-D box overlaps deeper than tolerance
  struct OutOfBounds { std::string item; double depth_m; };
  std::vector<OutOfBounds> out_of_bounds;       // footprint outside the floor or top above the ceiling
  struct SwingBlock { std::string door, item; double depth_m; };
  std::vector<SwingBlock> door_swings_blocked;  // obstacles inside a hinged door's swing
  std::string entry;                            // the door navigation starts from ("" if none)
  double cell_m = 0;                            // raster cell used (the option's, coarser past 4M cells)
  double free_area_m2 = 0;                      // floor not covered by obstacles
  double standable_area_m2 = 0;                 // where the agent's centre fits
  double reachable_area_m2 = 0;                 // ... and can get to from the entry
  double navigability = 0;                      // reachable / standable (1 when no entry: largest region)
  std::vector<ItemAccess> access;               // floor obstacles (not rugs or curtains)
  int accessible = 0;
  double min_access_width_m = 0;                // smallest widest_m over the items (widths on)
  std::vector<std::string> doors_unreachable;   // other doors the agent cannot reach from the entry

  double accessibility() const { return access.empty() ? 1.0 : double(accessible) / double(access.size()); }
  bool collision_free() const { return collisions.empty(); }
};

LayoutMetrics ComputeLayoutMetrics(const Scene& scene, const RoomModel& room, const LayoutMetricsOptions& options = {});

Json ToJson(const LayoutMetrics& m, const LayoutMetricsOptions& options);

}  // namespace f2s
