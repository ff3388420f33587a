// S2 around openings: door swings, door approaches, open thresholds, windows.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "geometry/distance.h"
#include "geometry/sat.h"

namespace f2s {

namespace {

std::vector<const Opening*> SelectedOpenings(const Constraint& c, const std::string& key, const CheckContext& ctx,
                                             OpeningKind kind) {
  std::vector<const Opening*> out;
  if (c.HasSel(key)) {
    for (const auto& s : c.Sel(key))
      if (const Opening* o = ctx.room.FindOpening(s.name)) out.push_back(o);
    return out;
  }
  for (const auto& o : ctx.room.openings)
    if (o.kind == kind) out.push_back(&o);
  return out;
}


// Deepest penetration of any obstacle into `region`, collecting offenders;
// with `margin`, an obstacle closer than that to the region counts too
// (SAT depth + margin), and the result is never below 0.
double RegionIntrusion(const std::vector<Vec2>& region, const CheckContext& ctx, CheckResult* r,
                       double min_top = -1e9, double margin = 0.0) {
  double worst = 0;
  for (const auto& [id, poly] : ctx.Obstacles()) {
    if (id >= 0 && ctx.layout.items[id].top <= min_top) continue;
    double d = ConvexPenetration<double>(region, poly) + margin;
    if (d > kContactTolerance) AddOffender(r, id >= 0 ? ctx.Name(id) : std::string("radiator"));
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace

CheckResult CheckDoorSwingClear(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double worst = 0;
  Json doors = Json::array();
  for (const Opening* o : SelectedOpenings(c, "doors", ctx, OpeningKind::kDoor)) {
    auto sector = ctx.room.SwingSector(*o);
    if (sector.empty()) continue;
    // The margin applies per obstacle: added after the clamp at 0 it failed
    // every in-swinging door by exactly margin_m, even in an empty room.
    double d = RegionIntrusion(sector, ctx, &r, -1e9, c.Num("margin_m"));
    doors.push_back({{"door", o->name}, {"intrusion_m", d}});
    worst = std::max(worst, d);
  }
  r.data["doors"] = doors;
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "every door swing free" : "an item sits " + Fmt(worst) + " m inside a door swing";
  return r;
}

CheckResult CheckDoorApproachClear(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double worst = 0;
  for (const Opening* o : SelectedOpenings(c, "doors", ctx, OpeningKind::kDoor)) {
    double width = c.HasNum("width_m") ? c.Num("width_m") : o->width;
    Box b = ctx.room.OpeningFrontBox(*o, c.Num("depth_m"), width);
    worst = std::max(worst, RegionIntrusion(BoxPolygon(b), ctx, &r));
  }
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "door approaches free" : "an item sits " + Fmt(worst) + " m inside a door approach";
  return r;
}

CheckResult CheckThresholdClear(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double min_w = c.Num("min_width_m"), depth = c.Num("depth_m");
  double worst = 1e9;
  bool any = false;
  for (const Opening* o : SelectedOpenings(c, "openings", ctx, OpeningKind::kOpening)) {
    any = true;
    const WallInfo& w = ctx.room.walls[o->wall];
    // Blocked spans along the opening within the band in front of it.
    Box band = ctx.room.OpeningFrontBox(*o, depth, o->width);
    auto band_poly = BoxPolygon(band);
    std::vector<std::pair<double, double>> blocked;
    for (const auto& [id, poly] : ctx.Obstacles()) {
      if (ConvexPenetration<double>(band_poly, poly) <= kContactTolerance) continue;
      double u0 = 1e9, u1 = -1e9;
      for (const auto& p : poly) {
        double u = (p - ctx.room.OpeningCenter(*o)).dot(w.u_axis);
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
      }
      blocked.emplace_back(std::max(u0, -0.5 * o->width), std::min(u1, 0.5 * o->width));
      if (id >= 0) AddOffender(&r, ctx.Name(id));
    }
    std::sort(blocked.begin(), blocked.end());
    double cursor = -0.5 * o->width, best = 0;
    for (const auto& [a, b] : blocked) {
      if (a > cursor) best = std::max(best, a - cursor);
      cursor = std::max(cursor, b);
    }
    best = std::max(best, 0.5 * o->width - cursor);
    worst = std::min(worst, best);
  }
  if (!any) {
    r.detail = "no open thresholds";
    FinishAtLeast(&r, min_w, min_w);
    return r;
  }
  FinishAtLeast(&r, worst, min_w);
  if (r.pass()) r.offenders.clear();
  r.detail = "narrowest threshold passage " + Fmt(worst) + " m";
  return r;
}

CheckResult CheckWindowClear(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double worst = 0;
  for (const Opening* o : SelectedOpenings(c, "windows", ctx, OpeningKind::kWindow)) {
    Box b = ctx.room.OpeningFrontBox(*o, c.Num("depth_m"), o->width);
    auto region = BoxPolygon(b);
    // Items reaching above the sill, curtains and rugs exempt; wall items too.
    for (const auto& g : ctx.layout.items) {
      const Item& it = ctx.scene.furniture[g.index];
      if (it.category == "curtain" || it.category == "rug" || g.top <= o->sill() + 1e-6) continue;
      if (g.bottom >= o->top) continue;
      double d = ConvexPenetration<double>(region, ctx.Footprint(g.index));
      if (d > kContactTolerance) AddOffender(&r, it.name);
      worst = std::max(worst, d);
    }
  }
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? "windows unobstructed" : "an item blocks a window by " + Fmt(worst) + " m";
  return r;
}

}  // namespace f2s
