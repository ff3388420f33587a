// E1, E2, A2: paths, sightlines, clearance boxes and use faces.
#include <algorithm>
#include <cmath>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"
#include "geometry/sat.h"

namespace f2s {

namespace {
Json PointJson(const Vec2& p) { return Json::array({p.x(), p.y()}); }
}  // namespace

CheckResult CheckPathClearance(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double w = c.Num("min_width_m");
  PathEnd s = CombinedEnd(c.Sel("from"), ctx, w), t = CombinedEnd(c.Sel("to"), ctx, w);
  if (s.segments.empty() || t.segments.empty()) {
    r.status = CheckStatus::kSkipped;
    r.detail = "a path end resolves to nothing";
    return r;
  }
  if (!ctx.measure_passes && ctx.Clearance().Connected(s, t, w)) {
    FinishAtLeast(&r, w, w, 0.0);
    r.data = {{"widest_passage_measured", false}};
    r.detail = "a " + Fmt(w) + " m disc passes (widest passage not measured)";
    return r;
  }
  ClearanceReport rep = ctx.Clearance().Analyze(s, t, w, ctx.want_paths);
  // Door and item ends sit at the depth made for w (w/2 + 1 cm): no disc
  // wider than about w + 2 cm stands on them, so the widest passage measured
  // from them stopped there and named the end's wall as the bottleneck of
  // every passing path. When those ends are the limit (a disc 2 mm wider
  // connects ends made for its own width), measure again with the ends made
  // for each trial width.
  auto connected_at = [&](double m) {
    return ctx.Clearance().Connected(CombinedEnd(c.Sel("from"), ctx, m), CombinedEnd(c.Sel("to"), ctx, m), m);
  };
  const double kMaxWidth = 6.0, kTol = 1e-3;  // Analyze's bounds
  if (rep.connected && rep.max_width < kMaxWidth - kTol && connected_at(rep.max_width + 2 * kTol)) {
    // Gallop up from the cap, then bisect to 1 mm.
    double lo = rep.max_width + 2 * kTol, hi = kMaxWidth;
    for (double step = 0.05; lo + step < kMaxWidth; step *= 2) {
      if (!connected_at(lo + step)) { hi = lo + step; break; }
      lo += step;
    }
    if (hi == kMaxWidth && connected_at(kMaxWidth)) lo = kMaxWidth;
    while (hi - lo > kTol) {
      double m = 0.5 * (lo + hi);
      (connected_at(m) ? lo : hi) = m;
    }
    rep.max_width = lo;
    // The bottleneck from ends made for the found width (they admit 2 cm
    // more); only named as offenders within 5 cm of the threshold.
    ClearanceReport wide = ctx.Clearance().Analyze(CombinedEnd(c.Sel("from"), ctx, lo), CombinedEnd(c.Sel("to"), ctx, lo), lo, false);
    rep.bottleneck = wide.bottleneck;
    rep.bottleneck_ids = wide.bottleneck_ids;
  }
  double measured = rep.connected ? std::max(rep.max_width, w) : std::min(rep.max_width, w - 1e-3);
  FinishAtLeast(&r, measured, w, 0.0);
  r.status = rep.connected ? CheckStatus::kPass : CheckStatus::kFail;
  for (int id : rep.bottleneck_ids)
    if (!rep.connected || rep.max_width < w + 0.05) AddOffender(&r, id >= 0 ? ctx.Name(id) : id == -1 ? "wall" : "radiator");
  Json path = Json::array();
  for (const auto& p : rep.path) path.push_back(PointJson(p));
  r.data = {{"max_width_m", rep.max_width}, {"bottleneck", PointJson(rep.bottleneck)}, {"path", path},
            {"path_length_m", rep.path_length}};
  r.detail = rep.connected ? "clear width " + Fmt(rep.max_width) + " m, path " + Fmt(rep.path_length, 2) + " m"
                           : "no path at " + Fmt(w) + " m; widest passage " + Fmt(rep.max_width) + " m, bottleneck at (" +
                                 Fmt(rep.bottleneck.x(), 2) + ", " + Fmt(rep.bottleneck.y(), 2) + ")";
  return r;
}

// Every target's use side reachable from the origin by a disc of the width:
// measured is the number of targets that are not (threshold 0).
CheckResult CheckReachable(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double w = c.Num("min_width_m");
  PathEnd from = ReachOrigin(c, ctx, w);
  if (from.segments.empty()) {
    r.status = CheckStatus::kSkipped;
    r.detail = "no door to reach the items from";
    return r;
  }
  double depth = std::max(0.3, 0.5 * w + 0.01);
  Json items = Json::array();
  int unreachable = 0;
  PathEnd cut_off;  // the use sides of every unreachable target
  for (int i : TargetItems(c, "targets", ctx, "floor")) {
    const Item& it = ctx.scene.furniture[i];
    if (it.placement.kind != PlacementKind::kFloor || it.category == "rug" || it.category == "curtain") continue;
    PathEnd end = ItemUseSideEnd(i, ctx, depth);
    bool ok = ctx.Clearance().Connected(from, end, w);
    items.push_back({{"item", it.name}, {"reachable", ok}});
    if (!ok) {
      ++unreachable;
      AddOffender(&r, it.name);
      cut_off.segments.insert(cut_off.segments.end(), end.segments.begin(), end.segments.end());
    }
  }
  // What cuts them off: the items at the bottleneck of the widest way to
  // any of them (one bisection for all), offenders too, so that moving
  // them is tried as well as moving the targets.
  Json blockers = Json::array();
  Json bottleneck = nullptr;
  if (unreachable > 0) {
    ClearanceReport rep = ctx.Clearance().Analyze(from, cut_off, w, false);
    for (int id : rep.bottleneck_ids)
      if (id >= 0) {
        AddOffender(&r, ctx.Name(id));
        blockers.push_back(ctx.Name(id));
      }
    bottleneck = {rep.bottleneck.x(), rep.bottleneck.y()};
  }
  if (items.empty()) {
    r.status = CheckStatus::kSkipped;
    r.detail = "no floor item to reach";
    return r;
  }
  FinishAtMost(&r, unreachable, 0.0, 0.0);
  r.failure_units = std::max(1, unreachable);
  r.unit = "items";
  r.data = {{"items", items}, {"min_width_m", w}, {"blockers", blockers}};
  if (unreachable > 0) {
    // Where the widest way to the cut-off items narrows.
    r.data["bottleneck"] = bottleneck;
  }
  r.detail = unreachable == 0 ? "all " + std::to_string(items.size()) + " items reachable at " + Fmt(w) + " m"
                              : std::to_string(unreachable) + " of " + std::to_string(items.size()) +
                                    " items unreachable at " + Fmt(w) + " m";
  return r;
}

// Every spot of the floor where a disc of the width fits is reachable from
// the origin: on a lattice of `cell_m` squares, the standable centres are
// labelled by free-space component (exact, ClearanceSolver::LatticeComponents),
// and each component is tested once, exactly, against the origin. Measured
// is the lattice area of the components the disc cannot reach (pockets
// behind furniture, a room half cut off); the lattice only estimates areas.
CheckResult CheckNavigable(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  const double w = c.Num("min_width_m");
  const ClearanceSolver& cs = ctx.Clearance();
  Vec2 lo = ctx.room.floor.vertices()[0], hi = lo;
  for (const auto& v : ctx.room.floor.vertices()) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
  // At most about 40 000 lattice points, whatever the room.
  double h = std::max(c.Num("cell_m"), std::sqrt((hi - lo).x() * (hi - lo).y() / 4e4));
  const int nx = std::max(1, int(std::ceil((hi - lo).x() / h))), nz = std::max(1, int(std::ceil((hi - lo).y() / h)));
  std::vector<int> labels = cs.LatticeComponents(lo, h, nx, nz, w);
  std::vector<Vec2> points(labels.size());
  for (size_t k = 0; k < points.size(); ++k) points[k] = ClearanceSolver::LatticePoint(lo, h, nz, k);
  struct Part { int count = 0; int first = -1; bool reached = false; };
  std::vector<Part> parts;
  for (size_t k = 0; k < points.size(); ++k) {
    if (labels[k] < 0) continue;
    if (labels[k] >= int(parts.size())) parts.resize(labels[k] + 1);
    Part& p = parts[labels[k]];
    if (p.first < 0) p.first = int(k);
    ++p.count;
  }
  const double cell_area = h * h;
  int standable = 0;
  for (const auto& p : parts) standable += p.count;
  PathEnd from = ReachOrigin(c, ctx, w);
  if (!from.segments.empty()) {
    for (auto& p : parts) p.reached = cs.Connected(from, PathEnd::Point(points[p.first]), w);
  } else if (!parts.empty()) {
    // No door: the largest region is the one walked in (as the metric does).
    std::max_element(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.count < b.count; })->reached = true;
  }
  // Each pocket: its area, its deepest lattice point (the witness a path is
  // planned to) and the items it borders (nearest to one of its points).
  struct Pocket { double area; Vec2 witness; double depth = -1; std::vector<std::string> items; };
  std::vector<Pocket> pockets;
  std::vector<int> pocket_of(parts.size(), -1);
  for (size_t l = 0; l < parts.size(); ++l)
    if (!parts[l].reached && parts[l].count > 0) {
      pocket_of[l] = int(pockets.size());
      pockets.push_back({parts[l].count * cell_area, points[parts[l].first], -1, {}});
    }
  for (size_t k = 0; k < points.size(); ++k) {
    if (labels[k] < 0 || pocket_of[labels[k]] < 0) continue;
    Pocket& pk = pockets[pocket_of[labels[k]]];
    int nearest = -1;
    double d = cs.Clearance(points[k], &nearest);
    if (d > pk.depth) { pk.depth = d; pk.witness = points[k]; }
    if (nearest >= 0 && std::find(pk.items.begin(), pk.items.end(), ctx.Name(nearest)) == pk.items.end())
      pk.items.push_back(ctx.Name(nearest));
  }
  std::sort(pockets.begin(), pockets.end(), [](const Pocket& a, const Pocket& b) { return a.area > b.area; });
  int reached = 0;
  for (const auto& p : parts) reached += p.reached ? p.count : 0;
  double cut_off = 0;
  Json pj = Json::array();
  for (const auto& pk : pockets) {
    cut_off += pk.area;
    for (const auto& name : pk.items) AddOffender(&r, name);
    pj.push_back({{"witness", PointJson(pk.witness)}, {"area_m2", pk.area}, {"items", pk.items}});
  }
  FinishAtMost(&r, cut_off, c.Num("min_area_m2"), 1e-9);
  r.unit = "m2";
  r.data = {{"pockets", pj}, {"min_width_m", w}, {"cell_m", h}, {"standable_area_m2", standable * cell_area},
            {"reachable_area_m2", reached * cell_area}, {"blockers", Json::array()}};
  // What closes off the largest pocket: the items at the bottleneck of the
  // widest way to it (moved apart by the solver's targeted moves).
  if (!pockets.empty() && !from.segments.empty()) {
    ClearanceReport rep = cs.Analyze(from, PathEnd::Point(pockets[0].witness), w, false);
    for (int id : rep.bottleneck_ids)
      if (id >= 0) {
        AddOffender(&r, ctx.Name(id));
        r.data["blockers"].push_back(ctx.Name(id));
      }
    r.data["bottleneck"] = PointJson(rep.bottleneck);
  }
  r.detail = pockets.empty() ? "every spot a " + Fmt(w) + " m disc fits in is reachable (" + Fmt(standable * cell_area, 2) + " m2)"
                             : Fmt(cut_off, 2) + " of " + Fmt(standable * cell_area, 2) + " m2 where a " + Fmt(w) +
                                   " m disc fits cut off, in " + std::to_string(pockets.size()) + " pocket(s)";
  return r;
}

CheckResult CheckSightline(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  Vec2 a, b;
  bool ok = !c.Sel("from").empty() && !c.Sel("to").empty() && SelectorPoint(c.Sel("from")[0], ctx, &a) &&
            SelectorPoint(c.Sel("to")[0], ctx, &b);
  if (!ok) {
    r.status = CheckStatus::kSkipped;
    r.detail = "an end resolves to nothing";
    return r;
  }
  std::vector<int> ends = ResolveItems(c.Sel("from"), ctx.scene, ctx.set);
  for (int i : ResolveItems(c.Sel("to"), ctx.scene, ctx.set)) ends.push_back(i);
  for (int& i : ends) i = ctx.SupportRoot(i);
  double h = c.Num("height_m");
  double blocked = 0;
  for (const auto& g : ctx.layout.items) {
    if (!CanBlockSightline(c, ctx, g.index, a, b, ends)) continue;
    double len = SegmentLengthInConvex(a, b, ctx.Footprint(g.index));
    if (len > 1e-6) {
      blocked += len;
      AddOffender(&r, ctx.Name(g.index));
    }
  }
  // Walls screen a view as items do: the stretch outside the floor (across
  // a U-shaped room's core, say) is blocked at any height.
  const double through_walls = SegmentLengthOutside(a, b, ctx.room.floor);
  if (through_walls > 1e-6) {
    blocked += through_walls;
    AddOffender(&r, "wall");
  }
  r.data = {{"from", PointJson(a)}, {"to", PointJson(b)}, {"blocked_length_m", blocked},
            {"through_walls_m", through_walls}};
  if (c.Flag("clear")) {
    FinishAtMost(&r, blocked, 0.0);
    r.detail = r.pass() ? "sightline clear at " + Fmt(h, 2) + " m" : "sightline blocked over " + Fmt(blocked) + " m";
  } else {
    FinishAtLeast(&r, blocked, 0.05, 0.0);
    r.detail = r.pass() ? "view screened over " + Fmt(blocked) + " m" : "nothing screens the view";
  }
  return r;
}

CheckResult CheckClearanceZone(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  std::string side_name = c.Str("side", "front");
  Side side = SideNamed(side_name);
  std::vector<int> allowed = c.HasSel("allow") ? ResolveItems(c.Sel("allow"), ctx.scene, ctx.set) : std::vector<int>{};
  double width = c.HasNum("width_m") ? c.Num("width_m") : 0.0;
  double worst = 0;
  Json zones = Json::array();
  for (int i : TargetItems(c, "targets", ctx, "")) {
    int root = ctx.SupportRoot(i);
    Box zone = SideBox(ctx.layout.items[root].box, side, c.Num("depth_m"), width);
    auto poly = BoxPolygon(zone);
    double d = BoxOutsideDepth(zone, ctx.room.floor);
    if (d > kContactTolerance) AddOffender(&r, "wall");
    for (const auto& [id, fp] : ctx.Obstacles()) {
      if (id == root || (id >= 0 && ctx.SupportRoot(id) == root)) continue;
      if (id >= 0 && std::find(allowed.begin(), allowed.end(), id) != allowed.end()) continue;
      double p = ConvexPenetration<double>(poly, fp);
      if (p > kContactTolerance) AddOffender(&r, id >= 0 ? ctx.Name(id) : "radiator");
      d = std::max(d, p);
    }
    Json corners = Json::array();
    for (const auto& q : poly) corners.push_back({q.x(), q.y()});
    zones.push_back({{"item", ctx.Name(i)}, {"intrusion_m", d}, {"box", corners}});
    worst = std::max(worst, d);
  }
  r.data["zones"] = zones;
  FinishAtMost(&r, worst, 0.0);
  r.detail = r.pass() ? side_name + " clearance free" : "clearance box intruded by " + Fmt(worst) + " m";
  return r;
}

CheckResult CheckUseFaceOpen(const Constraint& c, const CheckContext& ctx) {
  CheckResult r = BeginResult(c, ctx);
  double worst = 0;
  std::vector<ConvexPolygon> obstacles;
  for (auto& [id, poly] : ctx.Obstacles()) obstacles.push_back(poly);
  Json parts = Json::array();
  for (int i : TargetItems(c, "targets", ctx, "")) {
    const Item& it = ctx.scene.furniture[i];
    const ItemGeom& g = ctx.layout.items[i];
    if (it.orientation == Orientation::kSymmetric) continue;
    // Centroid of the open floor around the item (footprints removed).
    double radius = c.Num("radius_m") + std::max(g.box.half_w, g.box.half_d);
    // Only obstacles that reach the disc change the free region.
    std::vector<ConvexPolygon> obs{ctx.Footprint(i)};
    for (const auto& o : obstacles) {
      double reach = 0;
      Vec2 oc = Vec2::Zero();
      for (const auto& p : o) oc += p;
      oc /= double(o.size());
      for (const auto& p : o) reach = std::max(reach, (p - oc).norm());
      if ((oc - g.box.pose.center()).norm() <= radius + reach) obs.push_back(o);
    }
    FreeRegion free = FreeArea(ctx.room.floor, DiscPolygon(g.box.pose.center(), radius, 24), obs);
    double err = 180;
    if (free.area > 1e-6) {
      Vec2 d = free.centroid - g.box.pose.center();
      err = d.norm() < 1e-9 ? 0 : AngleDiffDeg(g.facing, DirToBearing(d));
      if (it.orientation == Orientation::kAxial) err = std::min(err, 180.0 - err);
    }
    parts.push_back({{"item", it.name}, {"angle_deg", err}, {"open_centroid", {free.centroid.x(), free.centroid.y()}}});
    if (err > c.Num("angle_deg")) AddOffender(&r, it.name);
    worst = std::max(worst, err);
  }
  r.data["items"] = parts;
  FinishAtMost(&r, worst, c.Num("angle_deg"), 1e-6);
  r.unit = "deg";
  r.margin = DegToRad(r.margin);
  r.detail = "largest angle between a use face and the open floor " + Fmt(worst, 1) + " deg";
  return r;
}

}  // namespace f2s
