// A1, A3, A4: free activity zones, zone separation, workflow length.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"

namespace f2s {

FreeRectangle BestZoneRectangle(const Zone& z, double w, double d, double max_distance, const CheckContext& ctx) {
  int anchor = ctx.scene.ItemIndex(z.anchor);
  FreeRectangle best;
  if (anchor < 0) return best;
  std::vector<ConvexPolygon> obstacles;
  for (auto& [id, poly] : ctx.Obstacles()) obstacles.push_back(poly);
  const Box& ab = ctx.layout.items[anchor].box;
  // Anchor-aligned and world-aligned, either way round. The yaw of a box's
  // width axis in (x, z) is -phi (local +X maps to (cos phi, -sin phi)).
  for (double angle : {-ab.pose.phi, 0.0})
    for (bool swap : {false, true}) {
      double hw = 0.5 * (swap ? d : w), hd = 0.5 * (swap ? w : d);
      Vec2 ax(std::cos(angle), std::sin(angle)), az(-std::sin(angle), std::cos(angle));
      ConvexPolygon rect = {hw * ax + hd * az, -hw * ax + hd * az, -hw * ax - hd * az, hw * ax - hd * az};
      ConvexPolygon region = MinkowskiSum(MinkowskiSum(ctx.Footprint(anchor), rect), DiscPolygon(Vec2::Zero(), max_distance, 16));
      FreeRectangle fr = FindFreeRectangle(ctx.room.floor, obstacles, angle, hw, hd, region);
      if (fr.found && fr.feasible_area > best.feasible_area) {
        best = fr;
        best.angle = angle + (swap ? 0.5 * kPi : 0.0);
      }
    }
  return best;
}

CheckResult CheckZoneFree(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  const Zone* z = ctx.set.FindZone(c.Sel("targets")[0].name);
  double w = z->width, d = z->depth;
  auto sz = c.sizes.find("size_m");
  if (sz != c.sizes.end()) { w = sz->second.first; d = sz->second.second; }
  double maxd = c.HasNum("max_distance_m") ? c.Num("max_distance_m") : z->max_distance;
  FreeRectangle fr = BestZoneRectangle(*z, w, d, maxd, ctx);
  auto hull = ZoneHull(*z, ctx);
  std::vector<ConvexPolygon> obstacles;
  for (auto& [id, poly] : ctx.Obstacles()) obstacles.push_back(poly);
  FreeRegion in_zone = hull.size() >= 3 ? FreeArea(ctx.room.floor, hull, obstacles) : FreeRegion{};
  r.data = {{"zone", z->id}, {"size_m", {w, d}}, {"free_floor_area_m2", in_zone.area}, {"feasible_centre_area_m2", fr.feasible_area}};
  if (fr.found) r.data["rectangle"] = {{"center", {fr.center.x(), fr.center.y()}}, {"angle_deg", RadToDeg(fr.angle)}};
  r.status = fr.found ? CheckStatus::kPass : CheckStatus::kFail;
  r.measured = fr.feasible_area;
  r.threshold = 0;
  r.relation = ">";
  r.unit = "m2";
  r.margin = fr.found ? std::sqrt(fr.feasible_area) : -0.1;
  if (!fr.found) AddOffender(&r, z->anchor);
  r.detail = fr.found ? "a free " + Fmt(w, 2) + " x " + Fmt(d, 2) + " m area fits near " + z->anchor
                      : "no free " + Fmt(w, 2) + " x " + Fmt(d, 2) + " m area within " + Fmt(maxd, 2) + " m of " + z->anchor;
  return r;
}

CheckResult CheckZoneSeparation(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  const Zone* za = ctx.set.FindZone(c.Sel("a")[0].name);
  const Zone* zb = ctx.set.FindZone(c.Sel("b")[0].name);
  auto ha = ZoneHull(*za, ctx), hb = ZoneHull(*zb, ctx);
  double dist = (ha.size() >= 3 && hb.size() >= 3) ? ConvexConvexDistance(ha, hb) : 0.0;
  FinishAtLeast(&r, dist, c.Num("min_m"));
  if (!r.pass()) { AddOffender(&r, za->anchor); AddOffender(&r, zb->anchor); }
  r.detail = "zones " + za->id + " and " + zb->id + " are " + Fmt(dist) + " m apart";
  return r;
}

CheckResult CheckWorkflow(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  std::vector<Vec2> pts;
  for (const auto& s : c.Sel("sequence")) {
    Vec2 p;
    if (s.kind == SelectorKind::kItem) {
      int i = ctx.scene.ItemIndex(s.name);
      if (i < 0) continue;
      p = ItemAccessPoint(i, ctx);
    } else if (!SelectorPoint(s, ctx, &p)) {
      continue;
    }
    pts.push_back(p);
  }
  double len = 0;
  for (size_t k = 1; k < pts.size(); ++k) len += (pts[k] - pts[k - 1]).norm();
  Json jp = Json::array();
  for (const auto& p : pts) jp.push_back({p.x(), p.y()});
  r.data["points"] = jp;
  if (c.HasNum("max_length_m")) {
    FinishAtMost(&r, len, c.Num("max_length_m"));
  } else {
    r.measured = len;
    r.relation = "min";
    r.status = CheckStatus::kPass;
  }
  r.detail = "sequence length " + Fmt(len, 2) + " m";
  return r;
}

}  // namespace f2s
