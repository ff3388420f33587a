#include "solver/moves.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/sat.h"

namespace f2s {

namespace {

// Draws from the engine's raw output so that the same seed gives the same
// moves with any standard library.
double Uniform(std::mt19937* rng, double lo, double hi) {
  return lo + (hi - lo) * (double((*rng)()) / 4294967296.0);
}
int UniformInt(std::mt19937* rng, int n) { return int((*rng)() % uint32_t(n)); }

void Shift(Item* it, double dx, double dz) {
  it->location.x() += dx;
  it->location.z() += dz;
  for (auto& [mode, p] : it->poses) {
    p.location.x() += dx;
    p.location.z() += dz;
  }
}

// Does item i fit at (p, facing) without leaving the floor or touching
// another floor obstacle (5 cm kept)?
bool Fits(const Scene& scene, const RoomModel& room, int i, const Vec2& p, double facing) {
  const Item& it = scene.furniture[i];
  Box b{PoseFromFacing(p.x(), p.y(), facing), 0.5 * it.dimensions.x() + 0.05, 0.5 * it.dimensions.z() + 0.05};
  if (BoxOutsideDepth(Box{b.pose, b.half_w - 0.05, b.half_d - 0.05}, room.floor) > 0) return false;
  for (size_t j = 0; j < scene.furniture.size(); ++j) {
    const Item& o = scene.furniture[j];
    if (int(j) == i || o.placement.kind == PlacementKind::kOn || o.placement.kind == PlacementKind::kCeiling ||
        o.category == "rug")
      continue;
    if (std::min(it.top(), o.top()) - std::max(it.bottom(), o.bottom()) <= 0) continue;
    Box ob{PoseFromFacing(o.location.x(), o.location.z(), o.facing), 0.5 * o.dimensions.x(), 0.5 * o.dimensions.z()};
    if (BoxBoxPenetration(b, ob) > 0) return false;
  }
  return true;
}

}  // namespace

std::vector<Move> ProposeMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                               const Evaluation& eval, std::mt19937* rng, int max_moves) {
  // The lowest tier that still fails, and the items to blame there.
  int tier = 0;
  for (int t = 1; t <= 6 && !tier; ++t)
    if (eval.tiers[t].failed > 0) tier = t;
  std::vector<Move> moves;
  if (!tier) return moves;
  std::vector<std::string> offenders;
  std::set<std::string> against_wall;
  for (const auto& r : eval.results) {
    if (r.tier != tier || !r.fail()) continue;
    for (const auto& o : r.offenders)
      if (std::find(offenders.begin(), offenders.end(), o) == offenders.end()) offenders.push_back(o);
  }
  for (const auto& c : set.constraints)
    if (c.kind == "against_wall")
      for (const auto& s : c.Sel("targets")) against_wall.insert(s.name);
  std::vector<int> items;
  for (const auto& name : offenders) {
    int i = scene.ItemIndex(name);
    if (i < 0) continue;
    while (scene.furniture[i].placement.kind == PlacementKind::kOn) {
      int p = scene.ItemIndex(scene.furniture[i].placement.parent);
      if (p < 0 || p == i) break;
      i = p;
    }
    const Item& it = scene.furniture[i];
    if (it.fixed || it.placement.kind == PlacementKind::kCeiling) continue;
    if (std::find(items.begin(), items.end(), i) == items.end()) items.push_back(i);
  }
  if (items.empty()) return moves;
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  for (int attempt = 0; attempt < 4 * max_moves && int(moves.size()) < max_moves; ++attempt) {
    int i = items[UniformInt(rng, int(items.size()))];
    const Item& it = scene.furniture[i];
    Move m{"", scene};
    Item& mi = m.scene.furniture[i];
    int kind = UniformInt(rng, 4);
    bool wall_item = it.placement.kind == PlacementKind::kWall || against_wall.count(it.name) ||
                     it.category == "storage" || it.category == "bed" || it.category == "desk" || it.category == "sofa";
    if (kind == 0 && wall_item && !room.walls.empty()) {
      // Back against another wall, at a random place along it.
      const WallInfo& w = room.walls[UniformInt(rng, int(room.walls.size()))];
      double half = 0.5 * it.dimensions.x();
      if (w.length < 2 * half + 0.02) continue;
      // A free stretch of that wall if there is one.
      Vec2 c;
      for (int tries = 0; tries < 24; ++tries) {
        double u = Uniform(rng, -0.5 * w.length + half + 0.01, 0.5 * w.length - half - 0.01);
        c = w.inner_center + u * w.u_axis + (0.5 * it.dimensions.z() + 0.01) * w.normal;
        if (Fits(scene, room, i, c, w.facing)) break;
      }
      Shift(&mi, c.x() - it.location.x(), c.y() - it.location.z());
      mi.facing = w.facing;
      m.description = "move " + it.name + " to wall " + w.name;
    } else if (kind == 1 && it.orientation != Orientation::kSymmetric) {
      int q = 1 + UniformInt(rng, 3);
      mi.facing = NormalizeBearing(it.facing + 90.0 * q);
      m.description = "turn " + it.name + " by " + std::to_string(90 * q) + " deg";
    } else if (kind == 2) {
      // Swap with an item of similar footprint on the same support.
      double area = it.dimensions.x() * it.dimensions.z();
      std::vector<int> partners;
      for (size_t j = 0; j < scene.furniture.size(); ++j) {
        const Item& o = scene.furniture[j];
        double a = o.dimensions.x() * o.dimensions.z();
        if (int(j) != i && !o.fixed && o.placement.kind == it.placement.kind && a > 0.6 * area && a < 1.6 * area)
          partners.push_back(int(j));
      }
      if (partners.empty()) continue;
      int j = partners[UniformInt(rng, int(partners.size()))];
      Item& mj = m.scene.furniture[j];
      double dx = scene.furniture[j].location.x() - it.location.x(), dz = scene.furniture[j].location.z() - it.location.z();
      Shift(&mi, dx, dz);
      Shift(&mj, -dx, -dz);
      std::swap(mi.facing, mj.facing);
      m.description = "swap " + it.name + " and " + scene.furniture[j].name;
    } else {
      // A free spot (any quarter turn) if one turns up, else any spot inside.
      Vec2 p, any;
      bool ok = false, inside = false;
      double facing = it.facing;
      for (int tries = 0; tries < 80 && !ok; ++tries) {
        p = Vec2(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
        if (!room.floor.Contains(p)) continue;
        if (!inside) { any = p; inside = true; }
        double f = NormalizeBearing(it.facing + 90.0 * UniformInt(rng, 4));
        if (it.orientation == Orientation::kSymmetric) f = it.facing;
        if (Fits(scene, room, i, p, f)) { ok = true; facing = f; }
      }
      if (!ok && !inside) continue;
      if (!ok) p = any;
      Shift(&mi, p.x() - it.location.x(), p.y() - it.location.z());
      mi.facing = facing;
      m.description = "relocate " + it.name;
    }
    // on: children ride along with their parent.
    for (size_t k = 0; k < m.scene.furniture.size(); ++k) {
      Item& child = m.scene.furniture[k];
      if (child.placement.kind != PlacementKind::kOn || child.placement.parent != it.name) continue;
      Pose2<double> before = PoseFromFacing(it.location.x(), it.location.z(), it.facing);
      Pose2<double> after = PoseFromFacing(mi.location.x(), mi.location.z(), mi.facing);
      Vec2 local = before.ToLocal(Vec2(child.location.x(), child.location.z()));
      Vec2 c = after.ToWorld(local.x(), local.y());
      child.location.x() = c.x();
      child.location.z() = c.y();
      child.facing = NormalizeBearing(child.facing + (mi.facing - it.facing));
    }
    moves.push_back(std::move(m));
  }
  return moves;
}

}  // namespace f2s
