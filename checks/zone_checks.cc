// A1, A3, A4: free activity zones, zone separation, workflow length.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"
#include "geometry/sat.h"

namespace f2s {

namespace {

// A witness: the nearest lattice point (10 cm) around the anchor whose
// rectangle passes the exact containment, overlap and distance tests. A
// witness proves the zone free; only without one does the exact polygon
// construction decide (it also proves infeasibility).
// Lattice offsets within `n` steps, nearest first (ties in lattice order),
// built once per size and thread: the sort was a tenth of a solve.
const std::vector<std::pair<double, Vec2>>& SortedLattice(int n, double step) {
  thread_local std::map<int, std::vector<std::pair<double, Vec2>>> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  std::vector<std::pair<double, Vec2>> cand;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      Vec2 o(i * step, j * step);
      if (o.norm() <= n * step) cand.emplace_back(o.norm(), o);
    }
  std::stable_sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (cand.size() > 1500) cand.resize(1500);
  return cache.emplace(n, std::move(cand)).first->second;
}

// A lower bound on the distance between two convex polygons: their gap
// along the edge normals of `axes_of` (the separating-axis gap, <= 0 when
// they overlap along one of them).
double ProjectedGap(const std::vector<Vec2>& a, const std::vector<Vec2>& b, const std::vector<Vec2>& axes_of) {
  double gap = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < axes_of.size(); ++k) {
    Vec2 e = axes_of[(k + 1) % axes_of.size()] - axes_of[k];
    if (e.norm() < 1e-12) continue;
    Vec2 u(-e.y() / e.norm(), e.x() / e.norm());
    double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0;
    for (const auto& p : a) a0 = std::min(a0, p.dot(u)), a1 = std::max(a1, p.dot(u));
    for (const auto& p : b) b0 = std::min(b0, p.dot(u)), b1 = std::max(b1, p.dot(u));
    gap = std::max(gap, std::max(b0 - a1, a0 - b1));
  }
  return gap;
}

bool FindWitness(const Box& anchor, double angle, double hw, double hd, double max_distance,
                 const std::vector<ConvexPolygon>& obstacles, const Polygon& floor, Vec2* center) {
  std::vector<Vec2> anchor_poly = BoxPolygon(anchor);
  double anchor_r = std::hypot(anchor.half_w, anchor.half_d), rect_r = std::hypot(hw, hd);
  double reach = anchor_r + max_distance + rect_r;
  const double step = 0.1;
  int n = int(std::ceil(reach / step));
  // Bounding circles of the obstacles: most are far from any one candidate.
  std::vector<std::pair<Vec2, double>> circles;
  for (const auto& o : obstacles) {
    Vec2 c = Vec2::Zero();
    for (const auto& p : o) c += p;
    c /= double(std::max<size_t>(1, o.size()));
    double r = 0;
    for (const auto& p : o) r = std::max(r, (p - c).norm());
    circles.emplace_back(c, r);
  }
  // Centres closer to the anchor than both inscribed radii overlap it.
  double skip = std::min(anchor.half_w, anchor.half_d) + std::min(hw, hd);
  for (const auto& [dist, offset] : SortedLattice(n, step)) {
    if (dist < skip || dist > reach) continue;
    Vec2 c = anchor.pose.center() + offset;
    Box rect{Pose2<double>{c.x(), c.y(), -angle}, hw, hd};
    if (BoxBoxPenetration(rect, anchor) > 0) continue;
    auto poly = BoxPolygon(rect);
    // Too far from the anchor by a gap along an axis of either box (a lower
    // bound on their distance): the exact distance is the dearest test, and last.
    if (ProjectedGap(poly, anchor_poly, poly) > max_distance || ProjectedGap(poly, anchor_poly, anchor_poly) > max_distance)
      continue;
    bool ok = true;
    for (size_t k = 0; k < obstacles.size() && ok; ++k)
      if ((circles[k].first - c).norm() < circles[k].second + rect_r && ConvexPenetration<double>(poly, obstacles[k]) > 0)
        ok = false;
    if (!ok || BoxOutsideBy(rect, floor, 0.0) || ConvexConvexDistance(poly, anchor_poly) > max_distance) continue;
    *center = c;
    return true;
  }
  return false;
}

}  // namespace

FreeRectangle BestZoneRectangle(const Zone& z, double w, double d, double max_distance, const CheckContext& ctx) {
  int anchor = ctx.scene.ItemIndex(z.anchor);
  FreeRectangle best;
  if (anchor < 0) return best;
  std::vector<ConvexPolygon> obstacles;
  for (auto& [id, poly] : ctx.Obstacles()) obstacles.push_back(poly);
  const Box& ab = ctx.layout.items[anchor].box;
  // A witness found earlier in this context for the same zone, re-verified.
  std::string key = z.id + "|" + std::to_string(w) + "|" + std::to_string(d) + "|" + std::to_string(max_distance);
  auto hit = ctx.zone_witnesses.find(key);
  if (hit != ctx.zone_witnesses.end()) {
    const auto& k = hit->second;
    Box rect{Pose2<double>{k.center.x(), k.center.y(), -k.angle}, k.hw, k.hd};
    auto poly = BoxPolygon(rect);
    bool ok = !BoxOutsideBy(rect, ctx.room.floor, 0.0) && ConvexConvexDistance(poly, BoxPolygon(ab)) <= max_distance;
    for (size_t o = 0; ok && o < obstacles.size(); ++o) ok = ConvexPenetration<double>(poly, obstacles[o]) <= 0;
    if (ok) {
      best.found = true;
      best.center = k.center;
      best.angle = k.angle + (k.hw == 0.5 * w ? 0.0 : 0.5 * kPi);
      best.feasible_area = -1;
      return best;
    }
  }
  auto remember = [&](const Vec2& c, double angle, double hw, double hd) {
    ctx.zone_witnesses[key] = CheckContext::ZoneWitness{c, angle, hw, hd};
  };
  // Anchor-aligned and world-aligned, either way round. The yaw of a box's
  // width axis in (x, z) is -phi (local +X maps to (cos phi, -sin phi)).
  const double angles[2] = {-ab.pose.phi, 0.0};
  for (double angle : angles)
    for (bool swap : {false, true}) {
      double hw = 0.5 * (swap ? d : w), hd = 0.5 * (swap ? w : d);
      Vec2 c;
      if (FindWitness(ab, angle, hw, hd, max_distance, obstacles, ctx.room.floor, &c)) {
        remember(c, angle, hw, hd);
        best.found = true;
        best.center = c;
        best.angle = angle + (swap ? 0.5 * kPi : 0.0);
        best.feasible_area = -1;  // not measured: a witness suffices
        return best;
      }
    }
  for (double angle : angles)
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
  r.data = {{"zone", z->id}, {"size_m", {w, d}}};
  if (fr.feasible_area >= 0) r.data["feasible_centre_area_m2"] = fr.feasible_area;
  if (fr.found) r.data["rectangle"] = {{"center", {fr.center.x(), fr.center.y()}}, {"angle_deg", RadToDeg(fr.angle)}};
  r.status = fr.found ? CheckStatus::kPass : CheckStatus::kFail;
  r.measured = fr.found ? 1 : 0;
  r.threshold = 1;
  r.relation = ">=";
  r.unit = "found";
  r.margin = fr.found ? 0.0 : -0.1;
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
