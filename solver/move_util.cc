#include "solver/move_util.h"

#include <algorithm>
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

double NearestRoomAxis(const RoomModel& room, double yaw) {
  double best = yaw, off = 1e9;
  for (const auto& w : room.walls) {
    double q = 0.5 * kPi, ref = FacingToYaw(w.facing);
    double axis = ref + std::round((yaw - ref) / q) * q;
    if (std::fabs(axis - yaw) < off) {
      off = std::fabs(axis - yaw);
      best = axis;
    }
  }
  return best;
}

void LiftItem(Scene* scene, int i, double dy) {
  Item& it = scene->furniture[i];
  it.location.y() += dy;
  for (auto& [mode, p] : it.poses) p.location.y() += dy;
  for (size_t k = 0; k < scene->furniture.size(); ++k) {
    const Item& child = scene->furniture[k];
    if (child.placement.kind == PlacementKind::kOn && child.placement.parent == it.name && int(k) != i)
      LiftItem(scene, int(k), dy);
  }
}

bool Fits(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing, double margin, int ignore) {
  return FitsIgnoring(scene, room, i, p, facing, margin, ignore < 0 ? std::vector<int>{} : std::vector<int>{ignore});
}

bool FitsIgnoring(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing, double margin,
                  const std::vector<int>& ignore) {
  const Item& it = scene.furniture[i];
  Box core{PoseFromFacing(p.x(), p.y(), facing), 0.5 * it.dimensions.x(), 0.5 * it.dimensions.z()};
  if (BoxOutsideBy(core, room.floor, 0.0)) return false;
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
    if (int(j) == i || std::find(ignore.begin(), ignore.end(), int(j)) != ignore.end() ||
        o.placement.kind == PlacementKind::kOn ||
        o.placement.kind == PlacementKind::kCeiling || o.category == "rug")
      continue;
    if (std::min(it.top(), o.top()) - std::max(it.bottom(), o.bottom()) <= 0) continue;
    Box ob{PoseFromFacing(o.location.x(), o.location.z(), o.facing), 0.5 * o.dimensions.x(), 0.5 * o.dimensions.z()};
    if (BoxBoxPenetration(b, ob) > 0) return false;
  }
  return true;
}

std::vector<char> ItemsNearMove(const Scene& before, const Scene& after, double radius) {
  const size_t n = after.furniture.size();
  std::vector<char> moved(n, 0), near(n, 0);
  auto same = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-9; };
  for (size_t i = 0; i < n && i < before.furniture.size(); ++i) {
    const Item &a = before.furniture[i], &b = after.furniture[i];
    bool changed = !same(a.location, b.location) || AngleDiffDeg(a.facing, b.facing) > 1e-9 || a.poses.size() != b.poses.size();
    for (const auto& [mode, p] : b.poses) {
      auto q = a.poses.find(mode);
      changed = changed || q == a.poses.end() || !same(q->second.location, p.location);
    }
    moved[i] = near[i] = changed;
  }
  auto reach = [](const Item& it) { return 0.5 * std::hypot(it.dimensions.x(), it.dimensions.z()); };
  for (size_t i = 0; i < n; ++i) {
    if (!moved[i]) continue;
    const Item& m = after.furniture[i];
    for (size_t j = 0; j < n; ++j) {
      const Item& o = after.furniture[j];
      double d = std::hypot(m.location.x() - o.location.x(), m.location.z() - o.location.z());
      if (d - reach(m) - reach(o) < radius) near[j] = 1;
    }
  }
  return near;
}

bool SpotAgainstWall(const WallInfo& w, const Item& it, std::mt19937* rng, Vec2* centre) {
  double half = 0.5 * it.dimensions.x();
  if (w.length < 2 * half + 0.02) return false;
  double u = Uniform(rng, -0.5 * w.length + half + 0.01, 0.5 * w.length - half - 0.01);
  *centre = w.inner_center + u * w.u_axis + (0.5 * it.dimensions.z() + 0.01) * w.normal;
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
