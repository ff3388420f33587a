// S3: distances, facing, alignment and cluster coherence between items.
#include <algorithm>
#include <cmath>
#include <limits>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"

namespace f2s {

namespace {
std::vector<std::vector<Vec2>> Shapes(const Constraint& c, const std::string& key, const CheckContext& ctx,
                                      std::vector<std::string>* names) {
  std::vector<std::vector<Vec2>> out;
  for (const auto& s : c.Sel(key)) {
    if (s.IsItemSet()) {
      for (int i : ResolveItems(s, ctx.scene, ctx.set)) {
        out.push_back(ctx.Footprint(i));
        if (names) names->push_back(ctx.Name(i));
      }
    } else {
      for (auto& sh : SelectorShapes(s, ctx)) {
        out.push_back(sh);
        if (names) names->push_back(s.text);
      }
    }
  }
  return out;
}

// Facing error of item `i` toward point p (degrees); axial items may use
// either end, symmetric items have none.
double FacingError(int i, const Vec2& p, const CheckContext& ctx) {
  const Item& it = ctx.scene.furniture[i];
  if (it.orientation == Orientation::kSymmetric) return 0;
  const ItemGeom& g = ctx.layout.items[i];
  Vec2 d = p - g.box.pose.center();
  if (d.norm() < 1e-9) return 0;
  double err = AngleDiffDeg(g.facing, DirToBearing(d));
  if (it.orientation == Orientation::kAxial) err = std::min(err, 180.0 - err);
  return err;
}
}  // namespace

CheckResult CheckNear(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  std::vector<std::string> an, bn;
  auto as = Shapes(c, "a", ctx, &an), bs = Shapes(c, "b", ctx, &bn);
  // Without max_m the spec's range has no upper end: at least min_m apart.
  const bool bounded = c.HasNum("max_m");
  double lo = c.Num("min_m"), hi = c.NumOr("max_m", std::numeric_limits<double>::infinity());
  double worst_margin = 1e9, worst = 0, excess = 0;
  for (size_t x = 0; x < as.size(); ++x) {
    double d = 1e9;
    for (size_t y = 0; y < bs.size(); ++y)
      if (an[x] != bn[y]) d = std::min(d, ShapeDistance(as[x], bs[y]));
    if (d == 1e9) continue;
    double m = std::min(d - lo, hi - d);
    if (m < -kContactTolerance) AddOffender(&r, an[x]);
    excess += std::max(0.0, -m);
    if (m < worst_margin) { worst_margin = m; worst = d; }
  }
  if (bounded) {
    FinishWithin(&r, worst, lo, hi);
  } else {
    FinishAtLeast(&r, worst, lo);
  }
  r.total_excess = excess;
  r.detail = "edge distance " + Fmt(worst) + " m, wanted " + (bounded ? "[" + Fmt(lo) + ", " + Fmt(hi) + "]" : ">= " + Fmt(lo));
  return r;
}

CheckResult CheckFacing(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  auto as = TargetItems(c, "a", ctx, "");
  Vec2 target = Vec2::Zero();
  int n = 0;
  std::vector<int> b_items;
  for (const auto& s : c.Sel("b")) {
    Vec2 p;
    if (SelectorPoint(s, ctx, &p)) { target += p; ++n; }
    for (int i : ResolveItems(s, ctx.scene, ctx.set)) b_items.push_back(i);
  }
  if (n == 0) {
    r.status = CheckStatus::kSkipped;
    r.detail = "b resolves to nothing";
    return r;
  }
  target /= n;
  double worst = 0, excess = 0;
  for (int i : as) {
    double err = FacingError(i, target, ctx);
    if (err > c.Num("angle_deg")) AddOffender(&r, ctx.Name(i));
    excess += std::max(0.0, err - c.Num("angle_deg"));
    worst = std::max(worst, err);
  }
  FinishAtMost(&r, worst, c.Num("angle_deg"), 1e-6);
  r.unit = "deg";
  r.margin = DegToRad(r.margin);
  r.total_excess = DegToRad(excess);
  r.detail = "largest facing error " + Fmt(worst, 1) + " deg";
  return r;
}

CheckResult CheckAligned(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  auto as = TargetItems(c, "a", ctx, ""), bs = TargetItems(c, "b", ctx, "");
  std::string rel = c.Str("relation", "parallel");
  double worst = 0, excess = 0;
  for (int i : as)
    for (int j : bs) {
      if (i == j) continue;
      double d = AngleDiffDeg(ctx.layout.items[i].facing, ctx.layout.items[j].facing);  // [0, 180]
      double p = std::min(d, 180.0 - d);                                                // [0, 90] from parallel
      double err = rel == "parallel" ? p : rel == "perpendicular" ? 90.0 - p : std::min(p, 90.0 - p);
      if (err > c.Num("angle_deg")) { AddOffender(&r, ctx.Name(i)); AddOffender(&r, ctx.Name(j)); }
      excess += std::max(0.0, err - c.Num("angle_deg"));
      worst = std::max(worst, err);
    }
  FinishAtMost(&r, worst, c.Num("angle_deg"), 1e-6);
  r.unit = "deg";
  r.margin = DegToRad(r.margin);
  r.total_excess = DegToRad(excess);
  r.detail = rel + " error " + Fmt(worst, 1) + " deg";
  return r;
}

// Each of the constraint's clusters: its members within the radius of the
// anchor, no foreign obstacle between; measured is the worst over them.
CheckResult CheckClusterCoherent(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  const double radius = c.Num("radius_m");
  double worst = 0, excess = 0;
  std::string worst_anchor;
  Json intruders = Json::array();
  for (const auto& id : c.ClusterIds()) {
    const Cluster* cl = ctx.set.FindCluster(id);
    const int anchor = cl ? ctx.scene.ItemIndex(cl->anchor) : -1;
    if (anchor < 0) continue;
    auto items = ClusterItems(*cl, ctx.scene);
    auto anchor_poly = ctx.Footprint(anchor);
    Vec2 ac = ctx.layout.items[anchor].box.pose.center();
    if (worst_anchor.empty()) worst_anchor = cl->anchor;
    for (int i : items) {
      if (i == anchor) continue;
      double d = ShapeDistance(ctx.Footprint(i), anchor_poly);
      if (d > radius + kContactTolerance) AddOffender(&r, ctx.Name(i));
      excess += std::max(0.0, d - radius);
      if (d > worst) {
        worst = d;
        worst_anchor = cl->anchor;
      }
      // A foreign obstacle on the segment between anchor and member.
      Vec2 mc = ctx.layout.items[i].box.pose.center();
      for (const auto& g : ctx.layout.items) {
        if (!g.obstacle || std::find(items.begin(), items.end(), g.index) != items.end()) continue;
        if (SegmentLengthInConvex(ac, mc, ctx.Footprint(g.index)) > 0.05) {
          AddOffender(&r, ctx.Name(g.index));
          intruders.push_back({{"between", ctx.Name(i)}, {"item", ctx.Name(g.index)}});
        }
      }
    }
  }
  FinishAtMost(&r, worst, radius);
  r.total_excess = excess;
  if (!intruders.empty()) {
    r.status = CheckStatus::kFail;
    r.margin = std::min(r.margin, -0.05);
    r.total_excess += 0.05 * double(intruders.size());
    r.data["intruders"] = intruders;
  }
  r.detail = "farthest member " + Fmt(worst) + " m from " + worst_anchor + (intruders.empty() ? "" : "; foreign items between members");
  return r;
}

}  // namespace f2s
