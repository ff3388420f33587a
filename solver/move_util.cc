#include "solver/move_util.h"

#include <cmath>

#include "geometry/sat.h"

namespace f2s {

void PlaceItem(Scene* scene, int i, double x, double z, double facing) {
  Item& it = scene->furniture[i];
  Pose2<double> before = PoseFromFacing(it.location.x(), it.location.z(), it.facing);
  Pose2<double> after = PoseFromFacing(x, z, facing);
  double turn = facing - it.facing;
  for (auto& [mode, p] : it.poses) {
    p.location.x() += x - it.location.x();
    p.location.z() += z - it.location.z();
  }
  it.location.x() = x;
  it.location.z() = z;
  it.facing = NormalizeBearing(facing);
  // on: children (and theirs) keep their place on the support.
  for (size_t k = 0; k < scene->furniture.size(); ++k) {
    Item& child = scene->furniture[k];
    if (child.placement.kind != PlacementKind::kOn || child.placement.parent != it.name || int(k) == i) continue;
    Vec2 local = before.ToLocal(Vec2(child.location.x(), child.location.z()));
    Vec2 c = after.ToWorld(local.x(), local.y());
    PlaceItem(scene, int(k), c.x(), c.y(), child.facing + turn);
  }
}

bool Fits(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing, double margin, int ignore) {
  const Item& it = scene.furniture[i];
  Box core{PoseFromFacing(p.x(), p.y(), facing), 0.5 * it.dimensions.x(), 0.5 * it.dimensions.z()};
  if (BoxOutsideDepth(core, room.floor) > 0) return false;
  Box b{core.pose, core.half_w + margin, core.half_d + margin};
  // Door swings and the floor just inside each door stay clear (T1 everywhere).
  if (it.bottom() < 1.0) {
    auto poly = BoxPolygon(b);
    for (const auto& o : room.openings) {
      if (o.kind != OpeningKind::kDoor && o.kind != OpeningKind::kOpening) continue;
      if (ConvexPenetration(poly, BoxPolygon(room.OpeningFrontBox(o, 0.6, o.width))) > 0) return false;
      auto sector = room.SwingSector(o, 8);
      if (sector.size() >= 3 && ConvexPenetration(poly, sector) > 0) return false;
    }
  }
  for (size_t j = 0; j < scene.furniture.size(); ++j) {
    const Item& o = scene.furniture[j];
    if (int(j) == i || int(j) == ignore || o.placement.kind == PlacementKind::kOn ||
        o.placement.kind == PlacementKind::kCeiling || o.category == "rug")
      continue;
    if (std::min(it.top(), o.top()) - std::max(it.bottom(), o.bottom()) <= 0) continue;
    Box ob{PoseFromFacing(o.location.x(), o.location.z(), o.facing), 0.5 * o.dimensions.x(), 0.5 * o.dimensions.z()};
    if (BoxBoxPenetration(b, ob) > 0) return false;
  }
  return true;
}

int RootItem(const Scene& scene, int i) {
  for (size_t guard = 0; guard <= scene.furniture.size() && scene.furniture[i].placement.kind == PlacementKind::kOn;
       ++guard) {
    int p = scene.ItemIndex(scene.furniture[i].placement.parent);
    if (p < 0 || p == i) break;
    i = p;
  }
  return i;
}

}  // namespace f2s
