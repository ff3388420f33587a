// E3, E4: reach heights, body fit, screen viewing geometry.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/constraints_io.h"
#include "dsl/resolve.h"

namespace f2s {

namespace {
ParamValue PersonaParam(const Constraint& c, const CheckContext& ctx, const std::string& param) {
  std::string who = c.Str("persona");
  ParamValue v;
  ResolvePersonaRef(ctx.set, "persona:" + (who.empty() ? std::string("*") : who) + "." + param, c.activity, &v);
  return v;
}
bool IsSeat(const std::string& category) { return category == "chair" || category == "sofa"; }
bool IsWorkSurface(const std::string& category) { return category == "desk" || category == "table" || category == "counter"; }

// A seat's height from its box when nothing declares it: a stool, bench or
// ottoman is sat on at its top; a seat with a back at half its height, at
// most a standard 0.47 m (a 0.55 m child's chair 0.28, an office chair 0.47),
// and a bar or counter chair at 0.72 of it.
double EstimatedSeatHeight(const std::string& name, double height) {
  auto has = [&](const char* w) { return name.find(w) != std::string::npos; };
  if (has("stool") || has("bench") || has("ottoman") || has("pouf") || has("pouffe")) return height;
  if (has("bar_") || has("counter_")) return 0.72 * height;
  return std::min(0.5 * height, 0.47);
}
}  // namespace

CheckResult CheckReach(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double high = PersonaParam(c, ctx, "reach_high_m").value(), low = PersonaParam(c, ctx, "reach_low_m").value();
  std::string range = c.Str("range", "top");
  double worst_margin = 1e9;
  double measured = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx, "")) {
    const ItemGeom& g = ctx.layout.items[i];
    double m = 1e9;
    if (range == "top" || range == "both") m = std::min(m, high - g.top);
    if (range == "bottom" || range == "both") m = std::min(m, g.bottom - low);
    parts.push_back({{"item", ctx.Name(i)}, {"bottom_m", g.bottom}, {"top_m", g.top}});
    if (m < -kContactTolerance) AddOffender(&r, ctx.Name(i));
    if (m < worst_margin) { worst_margin = m; measured = range == "bottom" ? g.bottom : g.top; }
  }
  r.data = {{"items", parts}, {"reach_low_m", low}, {"reach_high_m", high}};
  if (range == "bottom") FinishAtLeast(&r, measured, low);
  else FinishAtMost(&r, measured, high);
  r.margin = worst_margin;
  r.status = worst_margin >= -kContactTolerance ? CheckStatus::kPass : CheckStatus::kFail;
  r.detail = "reach range [" + Fmt(low, 2) + ", " + Fmt(high, 2) + "] m; worst margin " + Fmt(worst_margin) + " m";
  return r;
}

CheckResult CheckBodyFit(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  ParamValue seat = PersonaParam(c, ctx, "seat_height_m"), surface = PersonaParam(c, ctx, "work_surface_height_m");
  double worst_margin = 1e9, measured = 0, lo = 0, hi = 0;
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx, "")) {
    const Item& it = ctx.scene.furniture[i];
    const ItemGeom& g = ctx.layout.items[i];
    double h;
    ParamValue want;
    std::string source;
    if (IsSeat(it.category)) {
      // The item's own seat height when it declares one (extension), else
      // the constraint's, else estimated from its box (reported as such).
      if (it.extra.contains("seat_height_m") && it.extra["seat_height_m"].is_number()) {
        h = it.extra["seat_height_m"].get<double>();
        source = "declared";
      } else if (c.HasNum("seat_height_m")) {
        h = c.Num("seat_height_m");
        source = "constraint";
      } else {
        h = EstimatedSeatHeight(it.name, g.top - g.bottom);
        source = "estimated";
      }
      want = seat;
    } else if (IsWorkSurface(it.category)) {
      h = c.HasNum("surface_height_m") ? c.Num("surface_height_m") : g.top;
      source = c.HasNum("surface_height_m") ? "constraint" : "top";
      want = surface;
    } else {
      continue;
    }
    double m = std::min(h - want.lo, want.hi - h);
    parts.push_back({{"item", it.name}, {"height_m", h}, {"range", {want.lo, want.hi}}, {"source", source}});
    if (m < -0.01) AddOffender(&r, it.name);
    if (m < worst_margin) { worst_margin = m; measured = h; lo = want.lo; hi = want.hi; }
  }
  r.data["items"] = parts;
  if (parts.empty()) {
    r.status = CheckStatus::kSkipped;
    r.detail = "no seats or work surfaces among the targets";
    return r;
  }
  FinishWithin(&r, measured, lo, hi, 0.01);
  r.detail = "worst height " + Fmt(measured, 3) + " m for [" + Fmt(lo, 3) + ", " + Fmt(hi, 3) + "]";
  return r;
}

CheckResult CheckViewing(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  Vec2 eye;
  if (c.Sel("viewer").empty() || !SelectorPoint(c.Sel("viewer")[0], ctx, &eye)) {
    r.status = CheckStatus::kSkipped;
    return r;
  }
  double lo = c.Num("min_m"), hi = c.Num("max_m"), max_angle = c.Num("angle_deg");
  double worst_margin = 1e9, worst_dist = 0, worst_angle = 0;
  for (int i : TargetItems(c, "screen", ctx, "")) {
    const ItemGeom& g = ctx.layout.items[i];
    Vec2 d = eye - g.box.pose.center();
    double dist = d.norm();
    double off = dist < 1e-9 ? 0 : AngleDiffDeg(g.facing, DirToBearing(d));
    double m = std::min({dist - lo, hi - dist, DegToRad(max_angle - off)});
    if (m < -kContactTolerance) AddOffender(&r, ctx.Name(i));
    if (m < worst_margin) { worst_margin = m; worst_dist = dist; worst_angle = off; }
  }
  FinishWithin(&r, worst_dist, lo, hi);
  if (worst_angle > max_angle + 1e-6) {
    // The distance fine and the angle not: the angle is what is reported
    // against its bound (a table row "2.81 in [2.0, 3.6]" that fails reads
    // as a mistake).
    if (r.pass()) {
      FinishAtMost(&r, worst_angle, max_angle, 1e-6);
      r.unit = "deg";
    }
    r.status = CheckStatus::kFail;
  }
  r.margin = worst_margin;
  r.data = {{"distance_m", worst_dist}, {"off_axis_deg", worst_angle}};
  r.detail = "viewing distance " + Fmt(worst_dist, 2) + " m, off-axis " + Fmt(worst_angle, 1) + " deg";
  return r;
}

}  // namespace f2s
