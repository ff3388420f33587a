// N1-N4: daylight, glare, acoustic separation, heat sources.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"

namespace f2s {

namespace {

std::vector<const Opening*> Windows(const Constraint& c, const CheckContext& ctx) {
  std::vector<const Opening*> out;
  if (c.HasSel("windows")) {
    for (const auto& s : c.Sel("windows"))
      if (const Opening* o = ctx.room.FindOpening(s.name)) out.push_back(o);
  } else {
    for (const auto& o : ctx.room.openings)
      if (o.kind == OpeningKind::kWindow) out.push_back(&o);
  }
  return out;
}

// Smallest angle between the ray from `eye` along `dir` and any point of
// the window's span (0 when the ray crosses it).
double AngleToWindow(const Vec2& eye, const Vec2& dir, const CheckContext& ctx, const Opening& w) {
  Vec2 a = ctx.room.OpeningJamb(w, false), b = ctx.room.OpeningJamb(w, true);
  Vec2 far = eye + 100.0 * dir;
  if (SegmentsIntersect(eye, far, a, b)) return 0.0;
  auto ang = [&](const Vec2& p) {
    Vec2 d = p - eye;
    return d.norm() < 1e-9 ? 0.0 : RadToDeg(std::acos(std::clamp(d.normalized().dot(dir), -1.0, 1.0)));
  };
  return std::min(ang(a), ang(b));
}

}  // namespace

// Share of the window's width that items above the sill block within `band` m.
double WindowObstructionRatio(const Opening& w, const CheckContext& ctx, double band, std::vector<std::string>* blockers) {
  const WallInfo& wall = ctx.room.walls[w.wall];
  Vec2 c = ctx.room.OpeningCenter(w);
  std::vector<std::pair<double, double>> spans;
  for (const auto& g : ctx.layout.items) {
    const Item& it = ctx.scene.furniture[g.index];
    if (it.category == "curtain" || it.category == "rug" || g.top <= w.sill() + 1e-6) continue;
    double u0 = 1e9, u1 = -1e9, n0 = 1e9;
    for (const auto& p : g.box.Corners()) {
      u0 = std::min(u0, (p - c).dot(wall.u_axis));
      u1 = std::max(u1, (p - c).dot(wall.u_axis));
      n0 = std::min(n0, (p - c).dot(wall.normal));
    }
    if (n0 > band) continue;
    double a = std::max(u0, -0.5 * w.width), b = std::min(u1, 0.5 * w.width);
    if (b > a) {
      spans.emplace_back(a, b);
      if (blockers) blockers->push_back(it.name);
    }
  }
  std::sort(spans.begin(), spans.end());
  double covered = 0, cursor = -0.5 * w.width;
  for (const auto& [a, b] : spans) {
    if (b <= cursor) continue;
    covered += b - std::max(a, cursor);
    cursor = b;
  }
  return covered / w.width;
}

CheckResult CheckDaylight(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  auto windows = Windows(c, ctx);
  if (windows.empty()) {
    r.status = CheckStatus::kFail;
    r.detail = "the room has no window";
    return r;
  }
  double worst_dist = 0;
  for (int i : TargetItems(c, "targets", ctx, "")) {
    double best = 1e9;
    auto fp = ctx.Footprint(i);
    for (const Opening* w : windows) {
      Vec2 a = ctx.room.OpeningJamb(*w, false), b = ctx.room.OpeningJamb(*w, true);
      for (size_t k = 0; k < fp.size(); ++k)
        best = std::min(best, SegmentSegmentDistance(fp[k], fp[(k + 1) % fp.size()], a, b));
    }
    if (best > c.Num("max_m") + kContactTolerance) AddOffender(&r, ctx.Name(i));
    worst_dist = std::max(worst_dist, best);
  }
  double worst_ratio = 0;
  std::vector<std::string> blockers;
  for (const Opening* w : windows) worst_ratio = std::max(worst_ratio, WindowObstructionRatio(*w, ctx, 0.5, &blockers));
  FinishAtMost(&r, worst_dist, c.Num("max_m"));
  r.data = {{"window_distance_m", worst_dist}, {"obstruction_ratio", worst_ratio}};
  if (worst_ratio > c.Num("max_ratio") + 1e-9) {
    r.status = CheckStatus::kFail;
    r.margin = std::min(r.margin, c.Num("max_ratio") - worst_ratio);
    for (const auto& b : blockers) AddOffender(&r, b);
  }
  r.detail = "farthest target " + Fmt(worst_dist, 2) + " m from a window; obstruction " + Fmt(100 * worst_ratio, 0) + "%";
  return r;
}

CheckResult CheckGlare(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  auto viewers = TargetItems(c, "viewer", ctx, "");
  auto screens = TargetItems(c, "screen", ctx, "");
  double cone = c.Num("angle_deg");
  double worst = 180;
  std::string why;
  for (int v : viewers) {
    Vec2 eye = ctx.layout.items[v].box.pose.center();
    Vec2 forward = BearingDir(ctx.layout.items[v].facing);
    if (!screens.empty()) {
      Vec2 sc = Vec2::Zero();
      for (int s : screens) sc += ctx.layout.items[s].box.pose.center();
      sc /= double(screens.size());
      if ((sc - eye).norm() > 1e-6) forward = (sc - eye).normalized();
    }
    double own = 180;  // this viewer's nearest window (worst is over all viewers)
    for (const Opening* w : Windows(c, ctx)) {
      double direct = AngleToWindow(eye, forward, ctx, *w);
      own = std::min(own, direct);
      if (direct < worst) { worst = direct; why = "window " + w->name + " in the forward view of " + ctx.Name(v); }
      if (!screens.empty()) {
        double reflected = AngleToWindow(eye, -forward, ctx, *w);
        own = std::min(own, reflected);
        if (reflected < worst) { worst = reflected; why = "window " + w->name + " behind " + ctx.Name(v) + " reflects in the screen"; }
      }
    }
    if (own < cone) AddOffender(&r, ctx.Name(v));
  }
  FinishAtLeast(&r, worst, cone, 1e-6);
  r.unit = "deg";
  r.margin = DegToRad(r.margin);
  r.detail = r.pass() ? "nearest window " + Fmt(worst, 1) + " deg off the view axis" : why + " (" + Fmt(worst, 1) + " deg)";
  return r;
}

CheckResult CheckAcousticSeparation(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  std::vector<std::vector<Vec2>> as, bs;
  for (const auto& s : c.Sel("a")) for (auto& sh : SelectorShapes(s, ctx)) as.push_back(sh);
  for (const auto& s : c.Sel("b")) for (auto& sh : SelectorShapes(s, ctx)) bs.push_back(sh);
  std::vector<int> ends = ResolveItems(c.Sel("a"), ctx.scene, ctx.set);
  for (int i : ResolveItems(c.Sel("b"), ctx.scene, ctx.set)) ends.push_back(i);
  double dist = 1e9;
  bool screened = true;
  for (const auto& a : as)
    for (const auto& b : bs) {
      dist = std::min(dist, ShapeDistance(a, b));
      Vec2 ca = Vec2::Zero(), cb = Vec2::Zero();
      for (const auto& p : a) ca += p;
      for (const auto& p : b) cb += p;
      ca /= double(a.size());
      cb /= double(b.size());
      bool blocked = false;
      for (const auto& g : ctx.layout.items) {
        if (!g.obstacle || g.top < c.Num("tall_m") || std::find(ends.begin(), ends.end(), g.index) != ends.end()) continue;
        if (SegmentLengthInConvex(ca, cb, ctx.Footprint(g.index)) > 0.02) blocked = true;
      }
      screened = screened && blocked;
    }
  if (dist == 1e9) dist = 0;
  FinishAtLeast(&r, dist, c.Num("min_m"));
  r.data = {{"distance_m", dist}, {"mass_between", screened}};
  if (!r.pass() && screened) {
    r.status = CheckStatus::kPass;
    r.margin = 0;
  }
  // Too close with nothing between: both ends offend (as zone_separation's anchors do).
  if (r.fail())
    for (int i : ends) AddOffender(&r, ctx.Name(i));
  r.detail = "separation " + Fmt(dist, 2) + " m" + (screened ? ", a tall item stands between" : "");
  return r;
}

CheckResult CheckHeatClearance(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double clearance = c.Num("clearance_m");
  double worst_margin = 1e9;
  // Heat sources: vents, radiators, and items of heating categories.
  std::vector<std::pair<std::string, std::vector<Vec2>>> sources;
  std::vector<double> source_bottom;
  for (const auto& h : ctx.room.heat_sources) {
    auto cs = h.footprint.Corners();
    sources.push_back({h.name, {cs[0], cs[1], cs[2], cs[3]}});
    source_bottom.push_back(h.bottom);
  }
  std::vector<int> heat_items;
  for (const auto& g : ctx.layout.items) {
    const std::string& cat = ctx.scene.furniture[g.index].category;
    if (cat == "stove" || cat == "oven" || cat == "fireplace" || cat == "heater") heat_items.push_back(g.index);
  }
  // 1. No floor item within clearance_m of a vent or radiator.
  for (size_t k = 0; k < sources.size(); ++k)
    for (const auto& g : ctx.layout.items) {
      if (!g.obstacle || g.top <= source_bottom[k]) continue;
      double d = ShapeDistance(ctx.Footprint(g.index), sources[k].second);
      if (d < clearance - kContactTolerance) AddOffender(&r, ctx.Name(g.index));
      worst_margin = std::min(worst_margin, d - clearance);
    }
  // 2. Targets at least min_m from every heat source.
  for (int i : TargetItems(c, "targets", ctx, "")) {
    for (const auto& [name, poly] : sources) {
      double d = ShapeDistance(ctx.Footprint(i), poly);
      if (d < c.Num("min_m") - kContactTolerance) AddOffender(&r, ctx.Name(i));
      worst_margin = std::min(worst_margin, d - c.Num("min_m"));
    }
    for (int h : heat_items) {
      if (h == i) continue;
      double d = ShapeDistance(ctx.Footprint(i), ctx.Footprint(h));
      if (d < c.Num("min_m") - kContactTolerance) AddOffender(&r, ctx.Name(i));
      worst_margin = std::min(worst_margin, d - c.Num("min_m"));
    }
  }
  if (worst_margin == 1e9) worst_margin = 0;
  r.measured = worst_margin;
  r.threshold = 0;
  r.relation = ">=";
  r.margin = worst_margin;
  r.status = worst_margin >= -kContactTolerance ? CheckStatus::kPass : CheckStatus::kFail;
  r.detail = "smallest heat clearance margin " + Fmt(worst_margin) + " m";
  return r;
}

}  // namespace f2s
