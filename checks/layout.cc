#include "checks/layout.h"

#include <algorithm>

namespace f2s {

bool ModeMovesItem(const Mode& mode, const std::string& item) {
  return std::find(mode.moves.begin(), mode.moves.end(), item) != mode.moves.end();
}

ItemGeom ItemGeometry(const Scene& scene, int index, const Mode& mode) {
  const Item& it = scene.furniture[index];
  Eigen::Vector3d loc = it.location;
  double facing = it.facing;
  if (ModeMovesItem(mode, it.name)) {
    auto p = it.poses.find(mode.id);
    if (p != it.poses.end()) {
      loc = p->second.location;
      facing = p->second.facing;
    }
  }
  Eigen::Vector3d dims = it.dimensions;
  Pose2<double> pose = PoseFromFacing(loc.x(), loc.z(), facing);
  auto st = mode.states.find(it.name);
  if (st != mode.states.end()) {
    auto s = it.states.find(st->second);
    if (s != it.states.end()) {
      if (s->second.dimensions) dims = *s->second.dimensions;
      Vec2 c = pose.ToWorld(s->second.offset.x(), s->second.offset.z());
      pose.x = c.x();
      pose.z = c.y();
      loc.y() += s->second.offset.y();
      // A state that changes height keeps the item on its support.
      if (s->second.dimensions && it.placement.kind == PlacementKind::kFloor) loc.y() = 0.5 * dims.y();
    }
  }
  ItemGeom g;
  g.index = index;
  g.box = Box{pose, 0.5 * dims.x(), 0.5 * dims.z()};
  g.bottom = loc.y() - 0.5 * dims.y();
  g.top = loc.y() + 0.5 * dims.y();
  g.facing = facing;
  bool rug = it.category == "rug";
  bool on = it.placement.kind == PlacementKind::kOn;
  g.overlap_exempt = rug || on;
  // The spec's floor obstacles: floor items except rugs and on: items, plus
  // wall items whose bottom is below 1.0 m.
  g.obstacle = (it.placement.kind == PlacementKind::kFloor && !rug) ||
               (it.placement.kind == PlacementKind::kWall && g.bottom < 1.0);
  return g;
}

ModeLayout BuildModeLayout(const Scene& scene, const Mode& mode) {
  ModeLayout l;
  l.mode = mode.id;
  for (size_t i = 0; i < scene.furniture.size(); ++i) l.items.push_back(ItemGeometry(scene, int(i), mode));
  return l;
}

}  // namespace f2s
