#pragma once
// Small pieces the search's move proposals share: seeded draws that do not
// depend on the standard library, rigid shifts that carry mode poses and
// on: children along, and a quick free-spot test.
#include <cstdint>
#include <random>
#include <vector>

#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

// Draws from the engine's raw output so that the same seed gives the same
// moves with any standard library.
inline double Uniform(std::mt19937* rng, double lo, double hi) {
  return lo + (hi - lo) * (double((*rng)()) / 4294967296.0);
}
inline int UniformInt(std::mt19937* rng, int n) { return int((*rng)() % uint32_t(n)); }

// Moves item i of `scene` to (x, z, facing); its per-mode poses shift with
// it and its on: children ride along rigidly.
void PlaceItem(Scene* scene, int i, double x, double z, double facing);
// The room axis nearest `yaw` (radians): the closest quarter turn of any
// wall's direction; yaw itself in a room without walls.
double NearestRoomAxis(const RoomModel& room, double yaw);
// Raises (dy > 0) or lowers item i, its per-mode poses and its on: children.
void LiftItem(Scene* scene, int i, double dy);

// Does item i fit at (p, facing) without leaving the floor or touching
// another floor obstacle, `margin` kept? Items in `ignore` (indices) do not
// count (a chair's own table, say).
bool Fits(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing, double margin = 0.05,
          int ignore = -1);
// The same with several items that do not count (a cluster moving as one).
bool FitsIgnoring(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing, double margin,
                  const std::vector<int>& ignore);

// Per item of `after`: whether a move from `before` changed its pose (or a
// per-mode pose), or it stands within `radius` of one that changed
// (bounding circles). A candidate is solved with only these items free.
std::vector<char> ItemsNearMove(const Scene& before, const Scene& after, double radius);

// A floor item the search may move (not fixed; wall, ceiling and on: items
// move otherwise or ride along).
inline bool FloorMovable(const Item& it) { return !it.fixed && it.placement.kind == PlacementKind::kFloor; }

// A random centre for `it` with its back against wall `w`, 1 cm off it and
// its ends 1 cm inside the wall's; false (nothing drawn) when the wall is
// too short.
bool SpotAgainstWall(const WallInfo& w, const Item& it, std::mt19937* rng, Vec2* centre);

// The item an on: chain rests on (i itself when it stands on its own).
int RootItem(const Scene& scene, int i);

}  // namespace f2s
