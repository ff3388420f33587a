#include "checks/check_util.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"

namespace f2s {

const char* ToString(CheckStatus s) {
  switch (s) {
    case CheckStatus::kPass: return "pass";
    case CheckStatus::kFail: return "fail";
    case CheckStatus::kSkipped: return "skipped";
  }
  return "?";
}

Json ToJson(const CheckResult& r) {
  Json j = {{"id", r.id},           {"kind", r.kind},         {"criterion", r.criterion},
            {"tier", r.tier},       {"mode", r.mode},         {"status", ToString(r.status)},
            {"measured", r.measured}, {"threshold", r.threshold}, {"relation", r.relation},
            {"unit", r.unit},       {"margin", r.margin},     {"offenders", r.offenders},
            {"detail", r.detail}};
  if (r.relation == "in") j["threshold_hi"] = r.threshold_hi;
  if (!r.data.empty()) j["data"] = r.data;
  return j;
}

std::string Fmt(double v, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

CheckResult BeginResult(const Constraint& c, const CheckContext& ctx) {
  CheckResult r;
  r.id = c.id;
  r.kind = c.kind;
  r.criterion = c.criterion;
  r.tier = c.tier;
  r.weight = c.weight;
  r.mode = ctx.mode.id;
  return r;
}

void FinishAtMost(CheckResult* r, double measured, double threshold, double tol) {
  r->measured = measured;
  r->threshold = threshold;
  r->relation = "<=";
  r->margin = threshold - measured;
  r->status = measured <= threshold + tol ? CheckStatus::kPass : CheckStatus::kFail;
}
void FinishAtLeast(CheckResult* r, double measured, double threshold, double tol) {
  r->measured = measured;
  r->threshold = threshold;
  r->relation = ">=";
  r->margin = measured - threshold;
  r->status = measured >= threshold - tol ? CheckStatus::kPass : CheckStatus::kFail;
}
void FinishWithin(CheckResult* r, double measured, double lo, double hi, double tol) {
  r->measured = measured;
  r->threshold = lo;
  r->threshold_hi = hi;
  r->relation = "in";
  r->margin = std::min(measured - lo, hi - measured);
  r->status = measured >= lo - tol && measured <= hi + tol ? CheckStatus::kPass : CheckStatus::kFail;
}
void AddOffender(CheckResult* r, const std::string& name) {
  if (std::find(r->offenders.begin(), r->offenders.end(), name) == r->offenders.end()) r->offenders.push_back(name);
}

std::vector<int> TargetItems(const Constraint& c, const std::string& key, const CheckContext& ctx,
                             const std::string& default_selector) {
  if (c.HasSel(key)) return ResolveItems(c.Sel(key), ctx.scene, ctx.set);
  if (default_selector.empty()) return {};
  Selector s;
  ParseSelector(default_selector, &s);
  return ResolveItems(s, ctx.scene, ctx.set);
}

Vec2 ItemAccessPoint(int item, const CheckContext& ctx) {
  int root = ctx.SupportRoot(item);
  const Box& b = ctx.layout.items[root].box;
  return b.pose.ToWorld(0.0, b.half_d);
}

std::vector<Vec2> ZoneHull(const Zone& z, const CheckContext& ctx) {
  std::vector<Vec2> pts;
  if (const Cluster* c = ctx.set.FindCluster(z.cluster))
    for (int i : ClusterItems(*c, ctx.scene))
      for (const auto& p : ctx.Footprint(i)) pts.push_back(p);
  return ConvexHull(pts);
}

bool CanBlockSightline(const Constraint& c, const CheckContext& ctx, int i, const Vec2& a, const Vec2& b,
                       const std::vector<int>& end_roots) {
  const ItemGeom& g = ctx.layout.items[i];
  const double h = c.Num("height_m");
  const std::string& category = ctx.scene.furniture[i].category;
  if (std::find(end_roots.begin(), end_roots.end(), ctx.SupportRoot(i)) != end_roots.end()) return false;
  if (g.bottom > h || g.top < h || category == "rug") return false;
  if (category == "curtain")
    for (auto [key, at] : {std::make_pair("from", &a), std::make_pair("to", &b)})
      if (c.Sel(key)[0].kind == SelectorKind::kWindow && PointConvexDistance(*at, ctx.Footprint(i)) < 0.3) return false;
  return true;
}

bool OverlapCounted(int i, int j, bool on_items, const CheckContext& ctx) {
  const auto& f = ctx.scene.furniture;
  const bool exempt = ctx.layout.items[i].overlap_exempt || (j >= 0 && ctx.layout.items[j].overlap_exempt);
  if (!exempt) return true;
  if (!on_items || f[i].category == "rug" || (j >= 0 && f[j].category == "rug")) return false;
  return j < 0 || ctx.SupportRoot(i) != ctx.SupportRoot(j);
}

bool SelectorPoint(const Selector& s, const CheckContext& ctx, Vec2* out) {
  switch (s.kind) {
    case SelectorKind::kPoint: *out = s.point; return true;
    case SelectorKind::kDoor:
    case SelectorKind::kWindow: {
      const Opening* o = ctx.room.FindOpening(s.name);
      if (!o) return false;
      *out = o->kind == OpeningKind::kWindow ? ctx.room.OpeningCenter(*o) : ctx.room.ApproachPoint(*o, 0.5);
      return true;
    }
    case SelectorKind::kZone: {
      const Zone* z = ctx.set.FindZone(s.name);
      if (!z) return false;
      auto hull = ZoneHull(*z, ctx);
      if (hull.empty()) return false;
      Vec2 c = Vec2::Zero();
      for (const auto& p : hull) c += p;
      *out = c / double(hull.size());
      return true;
    }
    default: {
      auto items = ResolveItems(s, ctx.scene, ctx.set);
      if (items.empty()) return false;
      Vec2 c = Vec2::Zero();
      for (int i : items) c += ctx.layout.items[i].box.pose.center();
      *out = c / double(items.size());
      return true;
    }
  }
}

namespace {
// Segments along the chosen sides of a box at `depth` from their faces.
PathEnd SideSegments(const Box& b, double depth, bool front, bool back, bool sides) {
  PathEnd e;
  auto along_v = [&](double sv) {
    double v = sv * (b.half_d + depth);
    e.segments.emplace_back(b.pose.ToWorld(-b.half_w, v), b.pose.ToWorld(b.half_w, v));
  };
  auto along_u = [&](double su) {
    double u = su * (b.half_w + depth);
    e.segments.emplace_back(b.pose.ToWorld(u, -b.half_d), b.pose.ToWorld(u, b.half_d));
  };
  if (front) along_v(1);
  if (back) along_v(-1);
  if (sides) { along_u(1); along_u(-1); }
  return e;
}
}  // namespace

PathEnd ItemAccessEnd(int item, const CheckContext& ctx, double depth) {
  int root = ctx.SupportRoot(item);
  const Orientation o = ctx.scene.furniture[root].orientation;
  return SideSegments(ctx.layout.items[root].box, depth, true, o != Orientation::kDirectional,
                      o == Orientation::kSymmetric);
}

PathEnd ItemUseSideEnd(int item, const CheckContext& ctx, double depth) {
  int root = ctx.SupportRoot(item);
  const Item& it = ctx.scene.furniture[root];
  static const std::set<std::string> kFrontUse = {"sofa",  "storage", "desk",       "counter", "appliance", "stove",
                                                  "sink",  "oven",    "instrument", "easel",   "fireplace", "screen"};
  bool front_only = it.orientation == Orientation::kDirectional && kFrontUse.count(it.category);
  return SideSegments(ctx.layout.items[root].box, depth, true, !front_only, !front_only);
}

PathEnd CombinedEnd(const std::vector<Selector>& sels, const CheckContext& ctx, double width) {
  PathEnd e;
  for (const auto& s : sels) {
    PathEnd one = SelectorPathEnd(s, ctx, width);
    e.segments.insert(e.segments.end(), one.segments.begin(), one.segments.end());
  }
  return e;
}

PathEnd ReachOrigin(const Constraint& c, const CheckContext& ctx, double width) {
  if (c.HasSel("from")) return CombinedEnd(c.Sel("from"), ctx, width);
  const Opening* door = ctx.room.Entry();
  if (!door) return {};
  Selector s;
  s.kind = SelectorKind::kDoor;
  s.name = door->name;
  return SelectorPathEnd(s, ctx, width);
}

PathEnd SelectorPathEnd(const Selector& s, const CheckContext& ctx, double width) {
  double item_depth = std::max(0.3, 0.5 * width + 0.01);
  switch (s.kind) {
    case SelectorKind::kPoint: return PathEnd::Point(s.point);
    case SelectorKind::kDoor:
    case SelectorKind::kWindow: {
      const Opening* o = ctx.room.FindOpening(s.name);
      if (!o) return {};
      const WallInfo& w = ctx.room.walls[o->wall];
      Vec2 off = (0.5 * width + 0.01) * w.normal;
      return PathEnd{{{ctx.room.OpeningJamb(*o, false) + off, ctx.room.OpeningJamb(*o, true) + off}}};
    }
    case SelectorKind::kZone: {
      const Zone* z = ctx.set.FindZone(s.name);
      if (!z) return {};
      auto hull = ZoneHull(*z, ctx);
      if (hull.size() < 3) return {};
      // The ring 0.3 m outside the hull: reaching the zone crosses it.
      PathEnd e;
      auto ring = MinkowskiSum(hull, DiscPolygon(Vec2::Zero(), 0.3, 16));
      for (size_t i = 0; i < ring.size(); ++i) e.segments.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
      return e;
    }
    default: {
      PathEnd e;
      for (int i : ResolveItems(s, ctx.scene, ctx.set)) {
        PathEnd one = ItemAccessEnd(i, ctx, item_depth);
        e.segments.insert(e.segments.end(), one.segments.begin(), one.segments.end());
      }
      return e;
    }
  }
}

std::vector<std::vector<Vec2>> SelectorShapes(const Selector& s, const CheckContext& ctx) {
  std::vector<std::vector<Vec2>> out;
  if (s.kind == SelectorKind::kZone) {
    if (const Zone* z = ctx.set.FindZone(s.name)) out.push_back(ZoneHull(*z, ctx));
    return out;
  }
  if (s.kind == SelectorKind::kPoint || s.kind == SelectorKind::kDoor || s.kind == SelectorKind::kWindow) {
    Vec2 p;
    if (SelectorPoint(s, ctx, &p)) out.push_back({p});
    return out;
  }
  for (int i : ResolveItems(s, ctx.scene, ctx.set)) out.push_back(ctx.Footprint(i));
  return out;
}

}  // namespace f2s
