#pragma once
// One mode's evaluated layout: every item's footprint and heights with the
// mode's states and per-mode poses applied. Checks read this; the solver
// rebuilds it after moving items.
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "geometry/box.h"

namespace f2s {

struct ItemGeom {
  int index = -1;
  Box box;                 // footprint on the floor plane
  double bottom = 0, top = 0;
  double facing = 180;     // bearing of the item's front
  bool obstacle = false;   // blocks walking: floor items (not rugs, not on:), low wall items
  bool overlap_exempt = false;  // rugs and on: items
};

struct ModeLayout {
  std::string mode;
  std::vector<ItemGeom> items;  // indexed like scene.furniture
};

// Pose and geometry of item `index` in `mode` (states and per-mode poses).
ItemGeom ItemGeometry(const Scene& scene, int index, const Mode& mode);
ModeLayout BuildModeLayout(const Scene& scene, const Mode& mode);

// Does the item take a pose of its own in this mode?
bool ModeMovesItem(const Mode& mode, const std::string& item);

}  // namespace f2s
