// S1, S2, S4, S5: containment, overlap, support, walls, proportion, balance.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"
#include "geometry/sat.h"

namespace f2s {

double ItemPenetration(const ItemGeom& a, const ItemGeom& b) {
  double vertical = std::min(a.top, b.top) - std::max(a.bottom, b.bottom);
  if (vertical <= 1e-4) return -1.0;
  return BoxBoxPenetration(a.box, b.box);
}

double ShapeDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() == 1 && b.size() == 1) return (a[0] - b[0]).norm();
  if (a.size() == 1) return PointConvexDistance(a[0], b);
  if (b.size() == 1) return PointConvexDistance(b[0], a);
  return ConvexConvexDistance(a, b);
}

CheckResult CheckInsideRoom(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double margin = c.Num("margin_m");
  double worst = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx)) {
    const ItemGeom& g = ctx.layout.items[i];
    if (ctx.scene.furniture[i].placement.kind == PlacementKind::kCeiling) continue;
    Box b = g.box;
    b.half_w += margin;
    b.half_d += margin;
    double d = BoxOutsideDepth(b, ctx.room.floor);
    if (d > kContactTolerance) {
      AddOffender(&r, ctx.Name(i));
      parts.push_back({{"item", ctx.Name(i)}, {"outside_m", d}});
    }
    worst = std::max(worst, d);
  }
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "every footprint inside the floor" : "largest excursion outside the floor " + Fmt(worst) + " m";
  if (!parts.empty()) r.data["outside"] = parts;
  return r;
}

std::vector<TuckFault> TuckFaults(int i, int j, double ratio, const CheckContext& ctx) {
  std::vector<TuckFault> out;
  const ItemGeom &a = ctx.layout.items[i], &b = ctx.layout.items[j];
  double pen = ItemPenetration(a, b);
  if (pen <= kContactTolerance) return out;
  // The tucked item is the smaller footprint (the chair, not the desk).
  bool a_tucked = a.box.Area() <= b.box.Area();
  int tucked = a_tucked ? i : j, partner = a_tucked ? j : i;
  const ItemGeom& t = ctx.layout.items[tucked];
  if (ratio < 1.0) out.push_back({tucked, partner, pen - ratio * 2.0 * std::min(t.box.half_w, t.box.half_d)});
  // What stands on the partner (monitors on the desk) is above the tucked
  // item's seat only if its box says so: a 3-D overlap with it is a collision.
  const std::string& pname = ctx.scene.furniture[partner].name;
  for (size_t k = 0; k < ctx.scene.furniture.size(); ++k) {
    const Item& it = ctx.scene.furniture[k];
    if (int(k) == tucked || it.placement.kind != PlacementKind::kOn || it.placement.parent != pname) continue;
    out.push_back({tucked, int(k), ItemPenetration(t, ctx.layout.items[k])});
  }
  return out;
}

CheckResult CheckNoOverlap(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  auto items = TargetItems(c, "targets", ctx);
  double margin = c.Num("margin_m");
  double worst = 0;
  Json pairs = Json::array();
  const bool on_items = c.Flag("on_items");
  for (size_t x = 0; x < items.size(); ++x)
    for (size_t y = x + 1; y < items.size(); ++y) {
      int i = items[x], j = items[y];
      const ItemGeom &a = ctx.layout.items[i], &b = ctx.layout.items[j];
      if (!OverlapCounted(i, j, on_items, ctx)) continue;
      const Item &ia = ctx.scene.furniture[i], &ib = ctx.scene.furniture[j];
      if (ia.placement.kind == PlacementKind::kCeiling || ib.placement.kind == PlacementKind::kCeiling) continue;
      bool allowed = false;
      for (const auto& [p, q] : c.allow_pairs)
        allowed = allowed || (p == ia.name && q == ib.name) || (p == ib.name && q == ia.name);
      if (allowed) {
        for (const TuckFault& f : TuckFaults(i, j, c.Num("tuck_depth_ratio"), ctx)) {
          double d = f.excess + margin;
          if (d > kContactTolerance) {
            AddOffender(&r, ctx.scene.furniture[f.tucked].name);
            AddOffender(&r, ctx.scene.furniture[f.other].name);
            pairs.push_back({{"a", ctx.scene.furniture[f.tucked].name}, {"b", ctx.scene.furniture[f.other].name},
                             {"depth_m", d}, {"tuck", f.other == i || f.other == j ? "too deep" : "into what stands on the partner"}});
          }
          worst = std::max(worst, d);
        }
        continue;
      }
      double d = ItemPenetration(a, b) + margin;
      if (d > kContactTolerance) {
        AddOffender(&r, ia.name);
        AddOffender(&r, ib.name);
        double ratio = ConvexIntersectionArea(ctx.Footprint(i), ctx.Footprint(j)) /
                       std::max(1e-12, std::min(a.box.Area(), b.box.Area()));
        pairs.push_back({{"a", ia.name}, {"b", ib.name}, {"depth_m", d}, {"overlap_ratio", ratio}});
      }
      worst = std::max(worst, d);
    }
  // Radiators are solid too (docs/format.md §3.5): no target's box may
  // overlap one in 3-D (a chest swallowing a radiator 0.15 m up passed).
  for (int i : items) {
    const ItemGeom& a = ctx.layout.items[i];
    if (!OverlapCounted(i, -1, on_items, ctx) || ctx.scene.furniture[i].placement.kind == PlacementKind::kCeiling) continue;
    for (const HeatSource& h : ctx.room.heat_sources) {
      if (!h.SolidAcross(a.bottom, a.top)) continue;
      double d = BoxBoxPenetration(a.box, h.footprint) + margin;
      if (d > kContactTolerance) {
        AddOffender(&r, ctx.Name(i));
        AddOffender(&r, "radiator");
        pairs.push_back({{"a", ctx.Name(i)}, {"b", h.name}, {"depth_m", d}});
      }
      worst = std::max(worst, d);
    }
  }
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "no two footprints overlap" : std::to_string(pairs.size()) + " overlapping pairs, deepest " + Fmt(worst) + " m";
  if (!pairs.empty()) r.data["pairs"] = pairs;
  return r;
}

namespace {
// Distance from the item's back face to the wall `w` and the angle between
// the item's facing and the wall's inward normal. `back_sign` -1 for the
// back face, +1 for the front face (axial items may stand either way).
void WallFit(const Box& b, double facing, const WallInfo& w, double back_sign, double* dist, double* angle) {
  Vec2 c0 = b.pose.ToWorld(-b.half_w, back_sign * b.half_d), c1 = b.pose.ToWorld(b.half_w, back_sign * b.half_d);
  *dist = std::max(PointSegmentDistance(c0, w.start, w.end), PointSegmentDistance(c1, w.start, w.end));
  double f = back_sign < 0 ? facing : facing + 180.0;
  *angle = AngleDiffDeg(f, w.facing);
}

// Best wall for the item: smallest distance subject to angle, either end for
// axial items, any side for symmetric ones.
void BestWallFit(const CheckContext& ctx, int item, const std::string& wall_name, double* best_dist, double* best_angle,
                 std::string* wall) {
  const ItemGeom& g = ctx.layout.items[item];
  const Item& it = ctx.scene.furniture[item];
  *best_dist = 1e9;
  *best_angle = 180;
  std::vector<std::pair<Box, double>> variants = {{g.box, g.facing}};
  if (it.orientation == Orientation::kSymmetric) {
    Box rot = g.box;
    std::swap(rot.half_w, rot.half_d);
    rot.pose.phi += 0.5 * kPi;
    variants.push_back({rot, g.facing - 90.0});
  }
  for (const auto& [box, facing] : variants)
    for (double sign : {-1.0, 1.0}) {
      if (sign > 0 && it.orientation == Orientation::kDirectional) continue;
      for (const auto& w : ctx.room.walls) {
        if (!wall_name.empty() && w.name != wall_name) continue;
        double d, a;
        WallFit(box, facing, w, sign, &d, &a);
        // Backed onto a radiator on that wall: against the wall.
        d = std::max(0.0, d - ctx.room.RadiatorSetback(w, box, sign, g.bottom, g.top));
        // Rank by distance, angles breaking ties: the wall it stands against.
        if (d + 0.01 * a < *best_dist + 0.01 * *best_angle) {
          *best_dist = d;
          *best_angle = a;
          *wall = w.name;
        }
      }
    }
}
}  // namespace

CheckResult CheckAgainstWall(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double gap = c.Num("gap_m"), max_angle = c.Num("angle_deg");
  double worst = -1e9;  // normalized violation: max(dist/gap, angle/max_angle)
  double worst_dist = 0, worst_angle = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx)) {
    double d, a;
    std::string wall;
    BestWallFit(ctx, i, c.Str("wall"), &d, &a, &wall);
    double score = std::max(d / std::max(gap, 1e-6), a / std::max(max_angle, 1e-6));
    if (d > gap + kContactTolerance || a > max_angle + 1e-6) AddOffender(&r, ctx.Name(i));
    parts.push_back({{"item", ctx.Name(i)}, {"wall", wall}, {"gap_m", d}, {"angle_deg", a}});
    if (score > worst) { worst = score; worst_dist = d; worst_angle = a; }
  }
  r.data["items"] = parts;
  FinishAtMost(&r, worst_dist, gap);
  if (worst_angle > max_angle + 1e-6) {
    r.status = CheckStatus::kFail;
    r.margin = std::min(r.margin, DegToRad(max_angle - worst_angle));
  }
  r.detail = "worst back gap " + Fmt(worst_dist) + " m at " + Fmt(worst_angle, 1) + " deg to its wall";
  return r;
}

CheckResult CheckSupported(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double tol = c.Num("tolerance_m");
  double worst = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx)) {
    const Item& it = ctx.scene.furniture[i];
    const ItemGeom& g = ctx.layout.items[i];
    double v = 0;
    std::string why;
    switch (it.placement.kind) {
      case PlacementKind::kFloor:
        v = std::fabs(g.bottom);
        why = "bottom off the floor";
        break;
      case PlacementKind::kCeiling:
        v = std::fabs(g.top - ctx.room.ceiling_height);
        why = "top off the ceiling";
        break;
      case PlacementKind::kWall: {
        double d, a;
        std::string wall;
        BestWallFit(ctx, i, "", &d, &a, &wall);
        v = std::max(d, g.bottom < -tol ? -g.bottom : 0.0);
        v = std::max(v, g.top > ctx.room.ceiling_height + tol ? g.top - ctx.room.ceiling_height : 0.0);
        if (a > 5.0 + 1e-6) v = std::max(v, 1.0);  // not flat against any wall
        why = "not flush to a wall";
        break;
      }
      case PlacementKind::kOn: {
        int p = ctx.scene.ItemIndex(it.placement.parent);
        const ItemGeom& pg = ctx.layout.items[p];
        v = std::fabs(g.bottom - pg.top);
        // Every corner over the parent's top.
        for (const auto& corner : g.box.Corners())
          v = std::max(v, std::max(0.0, PointBoxSignedDistance<double>(corner, pg.box)));
        why = "not resting on " + it.placement.parent;
        break;
      }
    }
    if (v > tol) {
      AddOffender(&r, it.name);
      parts.push_back({{"item", it.name}, {"off_m", v}, {"why", why}});
    }
    worst = std::max(worst, v);
  }
  FinishAtMost(&r, worst, tol, 1e-9);
  if (!parts.empty()) r.data["items"] = parts;
  r.detail = r.pass() ? "every item rests on its support" : std::to_string(parts.size()) + " items unsupported";
  return r;
}

CheckResult CheckWallMountSolid(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double worst = 0;
  for (int i : TargetItems(c, "targets", ctx, "wall")) {
    const Item& it = ctx.scene.furniture[i];
    if (it.placement.kind != PlacementKind::kWall) continue;
    // The exemption is a curtain's over its window (the paper: rails "span
    // the opening" by design); over a door it is in the way like any item.
    const bool curtain = it.category == "curtain";
    const ItemGeom& g = ctx.layout.items[i];
    Vec2 back = g.box.pose.ToWorld(0.0, -g.box.half_d);
    double dist;
    int wi = ctx.room.NearestWall(back, &dist);
    if (wi < 0) continue;
    const WallInfo& w = ctx.room.walls[wi];
    // The item's span along the wall, in the wall's u coordinate.
    double u0 = 1e9, u1 = -1e9;
    for (const auto& corner : g.box.Corners()) {
      double u = (corner - w.inner_center).dot(w.u_axis);
      u0 = std::min(u0, u);
      u1 = std::max(u1, u);
    }
    double v = std::max(0.0, std::max(u1 - 0.5 * w.length, -0.5 * w.length - u0));  // past the wall's ends
    for (const auto& o : ctx.room.openings) {
      if (o.wall != wi || (curtain && o.kind == OpeningKind::kWindow)) continue;
      double du = std::min(u1, o.u + 0.5 * o.width) - std::max(u0, o.u - 0.5 * o.width);
      double dv = std::min(g.top, o.top) - std::max(g.bottom, o.bottom);
      if (du > 0 && dv > 0) v = std::max(v, std::min(du, dv));
    }
    if (v > kContactTolerance) AddOffender(&r, it.name);
    worst = std::max(worst, v);
  }
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "wall items on solid wall" : "a wall item spans an opening or a corner by " + Fmt(worst) + " m";
  return r;
}

CheckResult CheckSizeRatio(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double floor_area = ctx.room.floor.Area();
  double worst = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx)) {
    double pct = 100.0 * ctx.layout.items[i].box.Area() / floor_area;
    parts.push_back({{"item", ctx.Name(i)}, {"percent", pct}});
    if (pct > c.Num("max_percent")) AddOffender(&r, ctx.Name(i));
    worst = std::max(worst, pct);
  }
  r.data["items"] = parts;
  FinishAtMost(&r, worst, c.Num("max_percent"), 1e-9);
  r.unit = "%";
  r.detail = "largest footprint " + Fmt(worst, 1) + "% of the floor";
  return r;
}

CheckResult CheckVisualBalance(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  Vec2 lo, hi;
  ctx.room.floor.BoundingBox(&lo, &hi);
  Vec2 center = ctx.room.floor.Centroid();
  double area = 0;
  Vec2 m = Vec2::Zero();
  for (int i : TargetItems(c, "targets", ctx, "floor")) {
    double a = ctx.layout.items[i].box.Area();
    area += a;
    m += a * ctx.layout.items[i].box.pose.center();
  }
  double ratio = 0;
  if (area > 0) {
    Vec2 d = m / area - center;
    ratio = std::max(std::fabs(d.x()) / (0.5 * (hi.x() - lo.x())), std::fabs(d.y()) / (0.5 * (hi.y() - lo.y())));
    r.data["centroid"] = {m.x() / area, m.y() / area};
  }
  FinishAtMost(&r, ratio, c.Num("max_offset_ratio"), 1e-9);
  r.unit = "ratio";
  r.detail = "visual-weight centroid offset " + Fmt(ratio) + " of the half extent";
  return r;
}

}  // namespace f2s
