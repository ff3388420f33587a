#include "solver/term_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "checks/layout.h"
#include "costs/balance_cost.h"
#include "costs/containment_cost.h"
#include "costs/overlap_costs.h"
#include "costs/relation_costs.h"
#include "dsl/resolve.h"

namespace f2s {

namespace {

// Glare surrogate: the viewer's front must not point at a window (or, with a
// screen, away from it):  r = max(0, s * front . unit(w - c) - cos(cone)).
class GlareCost {
 public:
  GlareCost(BoxShape a, Vec2 w, double cone_deg, double sign) : a_(a), w_(w), cos_(std::cos(DegToRad(cone_deg))), s_(sign) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    Box2<T> b = MakeBox(pa, a_);
    Vec2T<T> d(T(w_.x()) - b.pose.x, T(w_.y()) - b.pose.z);
    T len = SafeNorm(d.x(), d.y());
    Vec2T<T> f = b.pose.front();
    r[0] = Hinge(T(s_) * (f.x() * d.x() + f.y() * d.y()) / len - T(cos_));
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Vec2 w, double cone, double sign) {
    return new ceres::AutoDiffCostFunction<GlareCost, 1, 3>(new GlareCost(a, w, cone, sign));
  }

 private:
  const BoxShape a_;
  const Vec2 w_;
  const double cos_, s_;
};

BoxShape SideShape(const BoxShape& s, Side side, double depth, double width) {
  BoxShape z = s;
  double c = std::cos(s.dyaw), sn = std::sin(s.dyaw);
  double lu = 0, lv = 0;  // offset in the item's own frame
  switch (side) {
    case Side::kFront: lv = s.hd + 0.5 * depth; z.hw = width > 0 ? 0.5 * width : s.hw; z.hd = 0.5 * depth; break;
    case Side::kBack: lv = -(s.hd + 0.5 * depth); z.hw = width > 0 ? 0.5 * width : s.hw; z.hd = 0.5 * depth; break;
    case Side::kRight: lu = s.hw + 0.5 * depth; z.hw = 0.5 * depth; z.hd = width > 0 ? 0.5 * width : s.hd; break;
    case Side::kLeft: lu = -(s.hw + 0.5 * depth); z.hw = 0.5 * depth; z.hd = width > 0 ? 0.5 * width : s.hd; break;
  }
  z.ox = s.ox + lu * c + lv * sn;
  z.oz = s.oz - lu * sn + lv * c;
  return z;
}

double Radius(const BoxShape& s) { return std::hypot(s.hw, s.hd) + std::hypot(s.ox, s.oz); }

struct Builder {
  const Scene& scene;
  const RoomModel& room;
  const ConstraintSet& set;
  PoseTable* poses;
  const TermOptions& opt;
  std::vector<Term> terms;

  const Mode* mode = nullptr;
  const Constraint* con = nullptr;
  const ModeLayout* layout = nullptr;
  const CheckContext* ctx = nullptr;

  bool Movable(int slot) const { return !poses->slots()[slot].fixed; }
  void Add(ceres::CostFunction* f, std::vector<int> slots, double weight = 1.0) {
    bool any = false;
    for (int s : slots) any = any || Movable(s);
    if (!any) { delete f; return; }
    if (slots.size() == 2 && slots[0] == slots[1]) { delete f; return; }
    Term t;
    t.constraint = con->id;
    t.mode = mode->id;
    t.tier = con->tier;
    t.weight = weight * con->weight;
    t.cost = f;
    t.slots = std::move(slots);
    terms.push_back(t);
  }
  int Slot(int i) const { return poses->SlotOf(i, *mode); }
  BoxShape Shape(int i) const { return poses->ShapeOf(i, *mode); }
  Vec2 Center(int i) const { return layout->items[i].box.pose.center(); }
  std::vector<int> Obstacles() const {
    std::vector<int> out;
    for (const auto& g : layout->items)
      if (g.obstacle) out.push_back(g.index);
    return out;
  }
  bool Near(const Vec2& p, double reach, int i) const { return (Center(i) - p).norm() < reach + Radius(Shape(i)) + 0.5; }

  void AvoidPolygon(const std::vector<Vec2>& poly, double margin, double min_top = -1e9, const std::set<int>& skip = {}) {
    Vec2 c = Vec2::Zero();
    double reach = 0;
    for (const auto& p : poly) c += p;
    c /= double(poly.size());
    for (const auto& p : poly) reach = std::max(reach, (p - c).norm());
    for (int i : Obstacles()) {
      if (skip.count(i) || layout->items[i].top <= min_top || !Near(c, reach, i)) continue;
      Add(BoxPolygonOverlapCost::Create(Shape(i), poly, margin), {Slot(i)});
    }
  }

  void InsideRoom() {
    for (int i : TargetItems(*con, "targets", *ctx)) {
      if (scene.furniture[i].placement.kind == PlacementKind::kCeiling) continue;
      if (poses->RootOf(i) != i) continue;
      Add(BoxInFloorCost::Create(Shape(i), room.floor, opt.hard_margin + con->Num("margin_m")), {Slot(i)});
    }
  }

  // The pairs the check counts (OverlapCounted); an on: item's terms move
  // its support root (its slot).
  void NoOverlap() {
    auto items = TargetItems(*con, "targets", *ctx);
    const bool on_items = con->Flag("on_items");
    for (size_t x = 0; x < items.size(); ++x)
      for (size_t y = x + 1; y < items.size(); ++y) {
        int i = items[x], j = items[y];
        const ItemGeom &a = layout->items[i], &b = layout->items[j];
        if (!OverlapCounted(i, j, on_items, *ctx)) continue;
        const Item &ia = scene.furniture[i], &ib = scene.furniture[j];
        if (ia.placement.kind == PlacementKind::kCeiling || ib.placement.kind == PlacementKind::kCeiling) continue;
        if (std::min(a.top, b.top) - std::max(a.bottom, b.bottom) <= 1e-4) continue;
        bool allowed = false;
        for (const auto& [p, q] : con->allow_pairs)
          allowed = allowed || (p == ia.name && q == ib.name) || (p == ib.name && q == ia.name);
        if ((Center(i) - Center(j)).norm() > Radius(Shape(i)) + Radius(Shape(j)) + 0.4) continue;  // broad phase
        if (allowed) {
          Tuck(i, j);
          continue;
        }
        Add(BoxPairOverlapCost::Create(Shape(i), Shape(j), opt.hard_margin + con->Num("margin_m")), {Slot(i), Slot(j)});
      }
    // Radiators as fixed boxes (the check's 3-D rule).
    for (int i : items) {
      const ItemGeom& a = layout->items[i];
      if (!OverlapCounted(i, -1, on_items, *ctx) || scene.furniture[i].placement.kind == PlacementKind::kCeiling) continue;
      for (const HeatSource& h : room.heat_sources) {
        if (!h.SolidAcross(a.bottom, a.top)) continue;
        if (!Near(h.footprint.pose.center(), std::hypot(h.footprint.half_w, h.footprint.half_d), i)) continue;
        auto c = h.footprint.Corners();
        Add(BoxPolygonOverlapCost::Create(Shape(i), {c[0], c[1], c[2], c[3]}, opt.hard_margin + con->Num("margin_m")),
            {Slot(i)});
      }
    }
  }

  // An allowed pair (TuckFaults in checks/checks.h): the smaller footprint
  // may go in to the cap (the same penetration cost, its margin lowered by
  // the cap) and not into what stands on the other.
  void Tuck(int i, int j) {
    const ItemGeom &a = layout->items[i], &b = layout->items[j];
    bool a_tucked = a.box.Area() <= b.box.Area();
    int tucked = a_tucked ? i : j, partner = a_tucked ? j : i;
    const ItemGeom& t = layout->items[tucked];
    double margin = opt.hard_margin + con->Num("margin_m");
    double ratio = con->Num("tuck_depth_ratio");
    if (ratio < 1.0)
      Add(BoxPairOverlapCost::Create(Shape(tucked), Shape(partner), margin - ratio * 2.0 * std::min(t.box.half_w, t.box.half_d)),
          {Slot(tucked), Slot(partner)});
    for (size_t k = 0; k < scene.furniture.size(); ++k) {
      const Item& it = scene.furniture[k];
      if (int(k) == tucked || it.placement.kind != PlacementKind::kOn || it.placement.parent != scene.furniture[partner].name)
        continue;
      const ItemGeom& g = layout->items[k];
      if (std::min(t.top, g.top) - std::max(t.bottom, g.bottom) <= 1e-4) continue;
      Add(BoxPairOverlapCost::Create(Shape(tucked), Shape(int(k)), margin), {Slot(tucked), Slot(int(k))});
    }
  }

  // The wall item i stands against: the one nearest its back (or either end).
  void AttachToWall(int i, double gap, double angle_weight, const std::string& wall_name) {
    if (poses->RootOf(i) != i) return;
    const ItemGeom& g = layout->items[i];
    const Item& it = scene.furniture[i];
    double best = 1e9, best_sign = -1;
    const WallInfo* bw = nullptr;
    for (double sign : {-1.0, 1.0}) {
      if (sign > 0 && it.orientation == Orientation::kDirectional) continue;
      Vec2 back = g.box.pose.ToWorld(0.0, sign * g.box.half_d);
      for (const auto& w : room.walls) {
        if (!wall_name.empty() && w.name != wall_name) continue;
        double d = PointSegmentDistance(back, w.start, w.end);
        double f = sign < 0 ? g.facing : g.facing + 180.0;
        d += 0.3 * AngleDiffDeg(f, w.facing) / 90.0;  // prefer walls it already faces away from
        if (d < best) { best = d; bw = &w; best_sign = sign; }
      }
    }
    if (!bw) return;
    // A radiator behind the back moves the wall out by its depth.
    gap += room.RadiatorSetback(*bw, g.box, best_sign, g.bottom, g.top);
    Add(WallAttachCost::Create(Shape(i), bw->start, bw->normal, FacingToYaw(bw->facing), gap, best_sign, angle_weight),
        {Slot(i)});
  }

  void Supported() {
    for (int i : TargetItems(*con, "targets", *ctx))
      if (scene.furniture[i].placement.kind == PlacementKind::kWall) AttachToWall(i, 0.005, 1.0, "");
  }
  void AgainstWall() {
    for (int i : TargetItems(*con, "targets", *ctx, "")) AttachToWall(i, 0.5 * con->Num("gap_m"), 1.0, con->Str("wall"));
  }

  void WallMountSolid() {
    for (int i : TargetItems(*con, "targets", *ctx, "wall")) {
      const Item& it = scene.furniture[i];
      if (it.placement.kind != PlacementKind::kWall || poses->RootOf(i) != i) continue;
      const ItemGeom& g = layout->items[i];
      for (const auto& o : room.openings) {
        if (it.category == "curtain" && o.kind == OpeningKind::kWindow) continue;  // as the check: over its window only
        if (std::min(g.top, o.top) - std::max(g.bottom, o.bottom) <= 0) continue;
        const WallInfo& w = room.walls[o.wall];
        Vec2 c = room.OpeningCenter(o) + 0.25 * w.normal;
        Box b{PoseFromFacing(c.x(), c.y(), w.facing), 0.5 * o.width, 0.25};
        Add(BoxPolygonOverlapCost::Create(Shape(i), BoxPolygon(b), opt.hard_margin), {Slot(i)});
      }
    }
  }

  std::vector<const Opening*> Openings(const std::string& key, OpeningKind kind) const {
    std::vector<const Opening*> out;
    if (con->HasSel(key)) {
      for (const auto& s : con->Sel(key))
        if (const Opening* o = room.FindOpening(s.name)) out.push_back(o);
    } else {
      for (const auto& o : room.openings)
        if (o.kind == kind) out.push_back(&o);
    }
    return out;
  }

  void DoorSwing() {
    for (const Opening* o : Openings("doors", OpeningKind::kDoor)) {
      auto sector = room.SwingSector(*o, 8);
      if (!sector.empty()) AvoidPolygon(sector, opt.hard_margin + con->Num("margin_m"));
    }
  }
  void DoorApproach() {
    for (const Opening* o : Openings("doors", OpeningKind::kDoor)) {
      double width = con->HasNum("width_m") ? con->Num("width_m") : o->width;
      AvoidPolygon(BoxPolygon(room.OpeningFrontBox(*o, con->Num("depth_m"), width)), opt.hard_margin);
    }
  }
  void Threshold() {
    for (const Opening* o : Openings("openings", OpeningKind::kOpening))
      AvoidPolygon(BoxPolygon(room.OpeningFrontBox(*o, con->Num("depth_m"), std::min(o->width, con->Num("min_width_m") + 0.05))),
                   opt.hard_margin);
  }
  void WindowClear() {
    for (const Opening* o : Openings("windows", OpeningKind::kWindow)) {
      auto poly = BoxPolygon(room.OpeningFrontBox(*o, con->Num("depth_m"), o->width));
      for (const auto& g : layout->items) {
        const Item& it = scene.furniture[g.index];
        if (it.category == "curtain" || it.category == "rug" || g.top <= o->sill() + 1e-6 || g.bottom >= o->top) continue;
        Add(BoxPolygonOverlapCost::Create(Shape(g.index), poly, opt.hard_margin), {Slot(g.index)});
      }
    }
  }

  void UseFace() {
    CheckResult r = CheckUseFaceOpen(*con, *ctx);
    if (!r.data.contains("items")) return;
    for (const auto& part : r.data["items"]) {
      int i = scene.ItemIndex(part["item"].get<std::string>());
      if (i < 0 || poses->RootOf(i) != i) continue;
      Vec2 q(part["open_centroid"][0].get<double>(), part["open_centroid"][1].get<double>());
      bool axial = scene.furniture[i].orientation == Orientation::kAxial;
      Add(FacingPointCost::Create(Shape(i), q, 0.7 * con->Num("angle_deg"), axial), {Slot(i)});
    }
  }

  void Path() {
    double w = con->Num("min_width_m");
    PathEnd s = CombinedEnd(con->Sel("from"), *ctx, w), t = CombinedEnd(con->Sel("to"), *ctx, w);
    if (s.segments.empty() || t.segments.empty()) return;
    PathTerms(s, t, w);
  }

  // The targets the exact check finds unreachable get a path's terms from
  // the origin to their use sides: the kMaxReachPaths nearest the origin
  // (the frontier; the way to those beyond runs past them). A path costs
  // its planning and a clearance search per waypoint: all 100 cut-off items
  // of a crowded 200-item room took 20 s to compile.
  static constexpr size_t kMaxReachPaths = 8;
  void Reachable() {
    CheckResult r = CheckReachable(*con, *ctx);
    if (!r.fail()) return;
    double w = con->Num("min_width_m");
    PathEnd s = ReachOrigin(*con, *ctx, w);
    if (s.segments.empty()) return;
    Vec2 origin = 0.5 * (s.segments[0].first + s.segments[0].second);
    double depth = std::max(0.3, 0.5 * w + 0.01);
    std::vector<std::pair<double, int>> cut_off;
    for (const auto& it : r.data["items"]) {
      if (it["reachable"].get<bool>()) continue;
      int i = scene.ItemIndex(it["item"].get<std::string>());
      if (i >= 0) cut_off.emplace_back((Center(i) - origin).norm(), i);
    }
    std::sort(cut_off.begin(), cut_off.end());
    if (cut_off.size() > kMaxReachPaths) cut_off.resize(kMaxReachPaths);
    for (const auto& [d, i] : cut_off) PathTerms(s, ItemUseSideEnd(i, *ctx, depth), w);
  }

  // The pockets the exact check finds get a path's terms from the origin to
  // their deepest point, the kMaxPocketPaths largest (a pocket may also be
  // closed instead: the targeted moves try that).
  static constexpr int kMaxPocketPaths = 3;
  void Navigable() {
    CheckResult r = CheckNavigable(*con, *ctx);
    if (!r.fail()) return;
    double w = con->Num("min_width_m");
    PathEnd s = ReachOrigin(*con, *ctx, w);
    if (s.segments.empty()) return;
    int n = 0;
    for (const auto& pk : r.data["pockets"]) {
      if (n++ == kMaxPocketPaths) break;
      PathTerms(s, PathEnd::Point(Vec2(pk["witness"][0].get<double>(), pk["witness"][1].get<double>())), w);
    }
  }

  void PathTerms(const PathEnd& s, const PathEnd& t, double w) {
    // The exact planner's path at the required width; while there is none,
    // the widest passage there is (or the straight line between the ends),
    // and items are pushed off it. Its terms hold movable items only: with
    // none (every obstacle of the mode held) it is not planned.
    std::vector<int> movers;
    for (int i : Obstacles())
      if (Movable(Slot(i))) movers.push_back(i);
    if (movers.empty()) return;
    const ClearanceSolver& cs = ctx->Clearance();
    std::vector<Vec2> path;
    if (cs.Connected(s, t, w)) {
      path = cs.ShortestPath(s, t, w);
    } else {
      double mw = cs.MaxWidth(s, t, w, 0.01);
      if (mw > 0.05) path = cs.ShortestPath(s, t, 0.9 * mw);
    }
    if (path.empty()) {
      Vec2 a = 0.5 * (s.segments[0].first + s.segments[0].second);
      Vec2 b = 0.5 * (t.segments[0].first + t.segments[0].second);
      double best = 1e18;
      for (const auto& sa : s.segments)
        for (const auto& tb : t.segments) {
          Vec2 pa = 0.5 * (sa.first + sa.second), pb = 0.5 * (tb.first + tb.second);
          if ((pa - pb).norm() < best) { best = (pa - pb).norm(); a = pa; b = pb; }
        }
      path = {a, b};
    }
    // Waypoints every 0.2 m, each kept w/2 (+5 mm) clear of every obstacle.
    std::vector<Vec2> pts;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      int n = std::max(1, int(std::ceil((path[k + 1] - path[k]).norm() / 0.2)));
      for (int m = 0; m < n; ++m) pts.push_back(path[k] + (path[k + 1] - path[k]) * (double(m) / n));
    }
    if (!path.empty()) pts.push_back(path.back());
    // A shortest path hugs one side of each passage. Slide every interior
    // waypoint across the path to where the clearance peaks (the passage's
    // middle), so that the residuals push both sides apart.
    // A waypoint that no mover can be Near after sliding (it moves at most
    // kSlide) gets no term: it is not slid (the clearance queries of the
    // slides were a tenth of a crowded room's solve, and a local solve frees
    // only the items around one move).
    constexpr double kSlide = 0.4;
    auto any_mover_near = [&](const Vec2& q) {
      for (int i : movers)
        if (Near(q, 0.5 * w + kSlide, i)) return true;
      return false;
    };
    // Each slide is across the path as planned (not as its neighbours were
    // slid), so a skipped waypoint changes no other.
    const std::vector<Vec2> planned = pts;
    for (size_t k = 1; k + 1 < pts.size(); ++k) {
      if (!any_mover_near(pts[k])) continue;
      Vec2 t = planned[k + 1] - planned[k - 1];
      if (t.norm() < 1e-9) continue;
      Vec2 n(-t.y() / t.norm(), t.x() / t.norm());
      // Golden-section search for the peak, to 0.1 mm: one clearance query
      // per step (a ternary search took two, for 30 steps).
      auto f = [&](double u) { return cs.Clearance(pts[k] + u * n); };
      constexpr double kInvPhi = 0.6180339887498949;
      double lo = -kSlide, hi = kSlide;
      double m1 = hi - kInvPhi * (hi - lo), m2 = lo + kInvPhi * (hi - lo);
      double f1 = f(m1), f2 = f(m2);
      while (hi - lo > 1e-4) {
        if (f1 < f2) {
          lo = m1, m1 = m2, f1 = f2;
          m2 = lo + kInvPhi * (hi - lo), f2 = f(m2);
        } else {
          hi = m2, m2 = m1, f2 = f1;
          m1 = hi - kInvPhi * (hi - lo), f1 = f(m1);
        }
      }
      double u = 0.5 * (lo + hi);
      if (f(u) > f(0.0)) pts[k] += u * n;
    }
    for (const auto& q : pts)
      for (int i : movers)
        // Weighted by the waypoint spacing, so a path's pull is an integral
        // along it and does not grow with the number of waypoints.
        if (Near(q, 0.5 * w, i)) Add(PointClearanceCost::Create(Shape(i), q, 0.5 * w + 0.005), {Slot(i)}, 0.2);
  }

  void ClearanceZone() {
    Side side = SideNamed(con->Str("side", "front"));
    std::vector<int> allowed = con->HasSel("allow") ? ResolveItems(con->Sel("allow"), scene, set) : std::vector<int>{};
    double width = con->HasNum("width_m") ? con->Num("width_m") : 0.0;
    for (int t : TargetItems(*con, "targets", *ctx, "")) {
      int root = poses->RootOf(t);
      BoxShape zone = SideShape(Shape(root), side, con->Num("depth_m"), width);
      Add(BoxInFloorCost::Create(zone, room.floor, 0.005), {Slot(root)});
      Vec2 zc = Center(root);
      for (int i : Obstacles()) {
        if (i == root || poses->RootOf(i) == root) continue;
        if (std::find(allowed.begin(), allowed.end(), i) != allowed.end()) continue;
        if (!Near(zc, Radius(zone), i)) continue;
        Add(BoxPairOverlapCost::Create(zone, Shape(i), 0.005), {Slot(root), Slot(i)});
      }
    }
  }

  void NearTerm() {
    auto as = TargetItems(*con, "a", *ctx, ""), bs = TargetItems(*con, "b", *ctx, "");
    for (int a : as) {
      int best = -1;
      double bd = 1e18;
      for (int b : bs)
        if (b != a && (Center(a) - Center(b)).norm() < bd) { bd = (Center(a) - Center(b)).norm(); best = b; }
      // Without max_m, at least min_m apart.
      if (best >= 0) WithinGap(a, best, con->Num("min_m"), con->NumOr("max_m", std::numeric_limits<double>::infinity()));
    }
  }
  void Facing() {
    auto as = TargetItems(*con, "a", *ctx, "");
    auto bs = TargetItems(*con, "b", *ctx, "");
    for (int a : as) {
      const Item& it = scene.furniture[a];
      if (it.orientation == Orientation::kSymmetric) continue;
      bool axial = it.orientation == Orientation::kAxial;
      double tol = 0.7 * con->Num("angle_deg");
      if (bs.size() == 1 && bs[0] != a) {
        Add(FacingItemCost::Create(Shape(a), Shape(bs[0]), tol, axial), {Slot(a), Slot(bs[0])});
      } else {
        Vec2 q;
        if (!con->Sel("b").empty() && SelectorPoint(con->Sel("b")[0], *ctx, &q))
          Add(FacingPointCost::Create(Shape(a), q, tol, axial), {Slot(a)});
      }
    }
  }
  void Aligned() {
    std::string rel = con->Str("relation", "parallel");
    auto r = rel == "parallel" ? RelativeYawCost::kParallel : rel == "perpendicular" ? RelativeYawCost::kPerpendicular : RelativeYawCost::kRightAngle;
    for (int a : TargetItems(*con, "a", *ctx, ""))
      for (int b : TargetItems(*con, "b", *ctx, ""))
        if (a != b) Add(RelativeYawCost::Create(Shape(a).dyaw, Shape(b).dyaw, r), {Slot(a), Slot(b)});
  }
  // Edge distance of a and b in [lo, hi]. The separating-axis gap is a lower
  // bound of the true gap (right for `lo`); for `hi` the bound is the centre
  // distance less both inscribed radii, an upper bound of the true gap. An
  // infinite `hi` has no term.
  void WithinGap(int a, int b, double lo, double hi) {
    BoxShape sa = Shape(a), sb = Shape(b);
    if (lo > 0) Add(GapRangeCost::Create(sa, sb, lo + 0.01, 1e9), {Slot(a), Slot(b)});
    if (!std::isfinite(hi)) return;
    double ri = std::min(sa.hw, sa.hd) + std::min(sb.hw, sb.hd);
    Add(CenterRangeCost::Create(sa, sb, 0.0, std::max(0.0, hi - 0.01) + ri), {Slot(a), Slot(b)});
  }

  void ClusterTerm() {
    for (const auto& id : con->ClusterIds()) {
      const f2s::Cluster* cl = set.FindCluster(id);
      const int anchor = cl ? scene.ItemIndex(cl->anchor) : -1;
      if (anchor < 0) continue;
      for (int i : ClusterItems(*cl, scene))
        if (i != anchor) WithinGap(i, anchor, 0.0, con->Num("radius_m"));
    }
  }
  void Viewing() {
    auto viewers = TargetItems(*con, "viewer", *ctx, "");
    if (viewers.empty()) return;
    int v = viewers[0];
    for (int s : TargetItems(*con, "screen", *ctx, "")) {
      Add(CenterRangeCost::Create(Shape(s), Shape(v), con->Num("min_m") + 0.02, std::max(con->Num("min_m") + 0.02, con->Num("max_m") - 0.02)), {Slot(s), Slot(v)});
      Add(FacingItemCost::Create(Shape(s), Shape(v), 0.7 * con->Num("angle_deg"), false), {Slot(s), Slot(v)});
    }
  }
  void ZoneFree() {
    const Zone* z = set.FindZone(con->Sel("targets")[0].name);
    int anchor = scene.ItemIndex(z->anchor);
    if (!z || anchor < 0) return;
    double w = z->width, d = z->depth;
    auto sz = con->sizes.find("size_m");
    if (sz != con->sizes.end()) { w = sz->second.first; d = sz->second.second; }
    double maxd = con->HasNum("max_distance_m") ? con->Num("max_distance_m") : z->max_distance;
    CheckResult r = CheckZoneFree(*con, *ctx);
    Vec2 c = layout->items[anchor].box.pose.ToWorld(0.0, layout->items[anchor].box.half_d + 0.5 * d + 0.05);
    double yaw = layout->items[anchor].box.pose.phi;
    if (r.data.contains("rectangle")) {
      c = Vec2(r.data["rectangle"]["center"][0].get<double>(), r.data["rectangle"]["center"][1].get<double>());
      yaw = -DegToRad(r.data["rectangle"]["angle_deg"].get<double>());
    }
    int slot = poses->ZoneSlot(z->id + "#" + con->id, mode->id, c, yaw, 0.5 * w, 0.5 * d);
    BoxShape rect = poses->slots()[slot].zone_shape;
    Add(BoxInFloorCost::Create(rect, room.floor, 0.005), {slot});
    for (int i : Obstacles())
      if (Near(Vec2(poses->slots()[slot].p[0], poses->slots()[slot].p[1]), Radius(rect), i))
        Add(BoxPairOverlapCost::Create(rect, Shape(i), 0.005), {slot, Slot(i)});
    Add(GapRangeCost::Create(rect, Shape(anchor), -1e9, maxd - 0.01), {slot, Slot(anchor)});
  }
  void ZoneSeparation() {
    const Zone* za = set.FindZone(con->Sel("a")[0].name);
    const Zone* zb = set.FindZone(con->Sel("b")[0].name);
    const f2s::Cluster* ca = za ? set.FindCluster(za->cluster) : nullptr;
    const f2s::Cluster* cb = zb ? set.FindCluster(zb->cluster) : nullptr;
    if (!ca || !cb) return;
    for (int i : ClusterItems(*ca, scene))
      for (int j : ClusterItems(*cb, scene))
        if (i != j) Add(GapRangeCost::Create(Shape(i), Shape(j), con->Num("min_m") + 0.01, 1e9), {Slot(i), Slot(j)});
  }
  void Workflow() {
    std::vector<int> items;
    for (const auto& s : con->Sel("sequence"))
      if (s.kind == SelectorKind::kItem && scene.ItemIndex(s.name) >= 0) items.push_back(scene.ItemIndex(s.name));
    for (size_t k = 1; k < items.size(); ++k)
      Add(CenterRangeCost::Create(Shape(items[k - 1]), Shape(items[k]), 0.0, 0.0), {Slot(items[k - 1]), Slot(items[k])}, 0.05);
  }
  void Daylight() {
    for (int i : TargetItems(*con, "targets", *ctx, "")) {
      const Opening* best = nullptr;
      double bd = 1e18;
      for (const auto& o : room.openings)
        if (o.kind == OpeningKind::kWindow && (room.OpeningCenter(o) - Center(i)).norm() < bd) {
          bd = (room.OpeningCenter(o) - Center(i)).norm();
          best = &o;
        }
      if (best) Add(PointRangeCost::Create(Shape(i), room.OpeningCenter(*best), 0.0, con->Num("max_m") + 0.5 * Shape(i).hd), {Slot(i)});
    }
  }
  void Glare() {
    bool with_screen = con->HasSel("screen");
    for (int v : TargetItems(*con, "viewer", *ctx, "")) {
      if (scene.furniture[v].orientation == Orientation::kSymmetric) continue;
      for (const auto& o : room.openings) {
        if (o.kind != OpeningKind::kWindow) continue;
        Add(GlareCost::Create(Shape(v), room.OpeningCenter(o), con->Num("angle_deg") + 5, 1.0), {Slot(v)});
        if (with_screen) Add(GlareCost::Create(Shape(v), room.OpeningCenter(o), con->Num("angle_deg") + 5, -1.0), {Slot(v)});
      }
    }
  }
  void Acoustic() {
    for (int a : TargetItems(*con, "a", *ctx, ""))
      for (int b : TargetItems(*con, "b", *ctx, ""))
        if (a != b) Add(GapRangeCost::Create(Shape(a), Shape(b), con->Num("min_m") + 0.01, 1e9), {Slot(a), Slot(b)});
  }
  void Heat() {
    for (const auto& h : room.heat_sources) {
      Box zone = h.footprint;
      zone.half_w += con->Num("clearance_m");
      zone.half_d += con->Num("clearance_m");
      AvoidPolygon(BoxPolygon(zone), 0.005, h.bottom);
      Box far = h.footprint;
      far.half_w += con->Num("min_m");
      far.half_d += con->Num("min_m");
      for (int i : TargetItems(*con, "targets", *ctx, ""))
        if (poses->RootOf(i) == i) Add(BoxPolygonOverlapCost::Create(Shape(i), BoxPolygon(far), 0.005), {Slot(i)});
    }
  }
  // One term over every target's block (the centroid is shared); items on
  // one block (an on: item and its parent) count separately, as in the
  // check. Past kDenseBalanceBlocks blocks, per-block pulls instead
  // (AxisPullCost): one residual over every block of a large room makes
  // Ceres's normal matrix dense.
  static constexpr size_t kDenseBalanceBlocks = 32;
  void VisualBalance() {
    std::vector<int> slots;
    std::vector<VisualBalanceCost::Part> parts;
    std::vector<double> share;  // per block: its share of the total area
    double area = 0;
    Vec2 m = Vec2::Zero();
    for (int i : TargetItems(*con, "targets", *ctx, "floor")) {
      const BoxShape sh = Shape(i);
      const double a = 4 * sh.hw * sh.hd;
      if (a <= 0) continue;
      int s = Slot(i);
      auto at = std::find(slots.begin(), slots.end(), s);
      parts.push_back({int(at - slots.begin()), sh});
      if (at == slots.end()) {
        slots.push_back(s);
        share.push_back(0);
      }
      share[size_t(parts.back().block)] += a;
      area += a;
      m += a * Center(i);
    }
    if (parts.empty()) return;
    Vec2 lo, hi;
    room.floor.BoundingBox(&lo, &hi);
    const Vec2 half = 0.5 * (hi - lo), g = room.floor.Centroid();
    // Aimed a tenth inside the limit: a hinge reaching 0 exactly on it
    // would leave the check failing by rounding.
    const double ratio = 0.9 * con->Num("max_offset_ratio");
    if (slots.size() <= kDenseBalanceBlocks) {
      Add(VisualBalanceCost::Create(parts, int(slots.size()), g, half, ratio), slots);
      return;
    }
    m /= area;
    double sum_w2 = 0;
    for (size_t b = 0; b < slots.size(); ++b) {
      share[b] /= area;
      if (Movable(slots[b])) sum_w2 += share[b] * share[b];
    }
    if (sum_w2 <= 0) return;
    for (int axis = 0; axis < 2; ++axis) {
      const double offset = axis == 0 ? m.x() - g.x() : m.y() - g.y(), h = axis == 0 ? half.x() : half.y();
      const double excess = std::fabs(offset) / h - ratio;
      if (excess <= 0) continue;
      const double shift = (offset > 0 ? -1.0 : 1.0) * excess * h;  // the centroid's move D
      for (size_t b = 0; b < slots.size(); ++b) {
        if (!Movable(slots[b])) continue;
        const double target = poses->slots()[slots[b]].p[axis] + shift * share[b] / sum_w2;
        // Scaled by 1/sqrt(sum w^2): the pulls together weigh what the one
        // dense residual would (N equal shares: each sqrt(N) times its own).
        Add(AxisPullCost::Create(axis, target, shift > 0 ? 1.0 : -1.0, share[b] / (h * std::sqrt(sum_w2))), {slots[b]});
      }
    }
  }
  void Sightline() {
    if (!con->Flag("clear")) return;
    Vec2 a, b;
    if (con->Sel("from").empty() || con->Sel("to").empty() || !SelectorPoint(con->Sel("from")[0], *ctx, &a) ||
        !SelectorPoint(con->Sel("to")[0], *ctx, &b))
      return;
    Vec2 d = b - a;
    if (d.norm() < 1e-6) return;
    Vec2 m = 0.5 * (a + b);
    Box seg{Pose2<double>{m.x(), m.y(), std::atan2(d.x(), d.y())}, 0.02, 0.5 * d.norm()};
    std::vector<int> ends = ResolveItems(con->Sel("from"), scene, set);
    for (int i : ResolveItems(con->Sel("to"), scene, set)) ends.push_back(i);
    for (int& i : ends) i = ctx->SupportRoot(i);
    for (const auto& g : layout->items)
      if (CanBlockSightline(*con, *ctx, g.index, a, b, ends))
        Add(BoxPolygonOverlapCost::Create(Shape(g.index), BoxPolygon(seg), 0.01), {Slot(g.index)});
  }

  void Dispatch() {
    const std::string& k = con->kind;
    if (k == "inside_room") InsideRoom();
    else if (k == "no_overlap") NoOverlap();
    else if (k == "supported") Supported();
    else if (k == "against_wall") AgainstWall();
    else if (k == "wall_mount_solid") WallMountSolid();
    else if (k == "door_swing_clear") DoorSwing();
    else if (k == "door_approach_clear") DoorApproach();
    else if (k == "threshold_clear") Threshold();
    else if (k == "window_clear") WindowClear();
    else if (k == "reachable") Reachable();
    else if (k == "navigable") Navigable();
    else if (k == "use_face_open") UseFace();
    else if (k == "path_clearance") Path();
    else if (k == "clearance_zone") ClearanceZone();
    else if (k == "near") NearTerm();
    else if (k == "facing") Facing();
    else if (k == "aligned") Aligned();
    else if (k == "cluster_coherent") ClusterTerm();
    else if (k == "viewing") Viewing();
    else if (k == "zone_free") ZoneFree();
    else if (k == "zone_separation") ZoneSeparation();
    else if (k == "workflow") Workflow();
    else if (k == "daylight") Daylight();
    else if (k == "glare") Glare();
    else if (k == "acoustic_separation") Acoustic();
    else if (k == "heat_clearance") Heat();
    else if (k == "sightline") Sightline();
    else if (k == "visual_balance") VisualBalance();
    // size_ratio, body_fit: checked, not optimized; reach: heights are not
    // variables, its moves are discrete (solver/targeted_moves).
  }
};

}  // namespace

std::vector<Term> BuildTerms(const Scene& scene, const RoomModel& room, const ConstraintSet& set, PoseTable* poses,
                             const TermOptions& options) {
  Builder b{scene, room, set, poses, options, {}};
  for (const auto& mode : set.modes) {
    ModeLayout layout = BuildModeLayout(scene, mode);
    CheckContext ctx(scene, room, set, mode, layout);
    b.mode = &mode;
    b.layout = &layout;
    b.ctx = &ctx;
    for (const auto& c : set.constraints) {
      if (c.tier > options.max_tier || !c.InMode(mode.id)) continue;
      b.con = &c;
      b.Dispatch();
    }
  }
  return std::move(b.terms);
}

}  // namespace f2s
