// The `scripted` refinement policy: the IF FAIL actions of the paper's
// appendix as deterministic local moves, keyed by the constraint kind.
//
// Each action reads the failing check's measurement (offenders, penetration
// depths, the path's bottleneck, the clearance box, ...) and proposes one
// bounded step that would clear that measurement if nothing else were in the
// way; the loop re-checks and asks again until the check passes or the cap.
// When a step is undone (it made the violation worse) the next proposal takes
// the next variant: another push axis, the other item of a pair, the other
// side. Variants that would leave the floor come last.
//
//   inside_room          translate inward along the axis of overlap
//   no_overlap           push the lower-priority item of the deepest pair out
//                        along the pair's penetration axis
//   supported            snap to the floor / ceiling / parent's top; wall
//                        items rotated and translated flush to the nearest wall
//   against_wall         rotate to the wall's normal and snap flush
//   wall_mount_solid     slide along the wall until the span clears openings
//   door_swing_clear,    push the blocking item out of the swing sector /
//   door_approach_clear, approach box / window box along the region's
//   window_clear         separating axis
//   threshold_clear      move the encroaching item laterally out of the span
//   use_face_open        rotate the use face toward the open floor
//   path_clearance       move the bottleneck offender outward from the path
//   sightline            move the blocker off the sight segment (clear only)
//   clearance_zone       push the intruder out of the box (laterally first),
//                        or move the item itself away from a wall
//   near                 move `a` toward (or away from) `b`
//   facing, aligned      rotate to face / to align
//   cluster_coherent     move the outlier toward the anchor; push intruders
//                        off the anchor-member segment
//   visual_balance       move the heaviest movable group against the offset
//   reach                raise or lower wall-mounted storage
//   viewing              move the viewer in front of the screen
//   zone_free            move the nearest furniture outward from the anchor
//   zone_separation,     move one cluster away from the other
//   acoustic_separation
//   workflow             move the item with the largest detour toward the
//                        line through its neighbours in the sequence
//   daylight             move the target (with its cluster) toward the window;
//                        push blockers out of the window band
//   glare                turn the viewer (or the screen about the viewer) so
//                        the window leaves the view cone
//   heat_clearance       move away from the heat source
//   size_ratio, body_fit no local action: the paper flags the item for
//                        replacement and says not to resize in place
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"
#include "geometry/sat.h"
#include "solver/repair_policy.h"

namespace f2s {

namespace {

using Poly = std::vector<Vec2>;

// A candidate translation (and turn) of one item, before ordering.
struct Candidate {
  int item = -1;
  Vec2 d = Vec2::Zero();
  double rotate = 0, dy = 0;
  std::vector<std::string> group;
  std::string why;
  bool inside = true;  // the moved footprint stays on the floor
  bool clear = true;   // ... and overlaps no other item
};

double WrapSigned(double deg) {
  double r = NormalizeBearing(deg);
  return r > 180.0 ? r - 360.0 : r;
}

Vec2 Centroid(const Poly& p) {
  Vec2 c = Vec2::Zero();
  for (const auto& v : p) c += v;
  return p.empty() ? c : Vec2(c / double(p.size()));
}

// Every way to translate `poly` out of the convex `region` along one of the
// two shapes' edge normals, shortest first: (unit direction, distance).
std::vector<std::pair<Vec2, double>> PushesOutOf(const Poly& region, const Poly& poly) {
  std::vector<std::pair<Vec2, double>> out;
  auto axes = [&](const Poly& p) {
    for (size_t i = 0; i < p.size(); ++i) {
      Vec2 e = p[(i + 1) % p.size()] - p[i];
      if (e.norm() < 1e-9) continue;
      Vec2 n(-e.y() / e.norm(), e.x() / e.norm());
      double amin = 1e30, amax = -1e30, bmin = 1e30, bmax = -1e30;
      for (const auto& v : region) { amin = std::min(amin, v.dot(n)); amax = std::max(amax, v.dot(n)); }
      for (const auto& v : poly) { bmin = std::min(bmin, v.dot(n)); bmax = std::max(bmax, v.dot(n)); }
      if (amax - bmin > 0) out.push_back({n, amax - bmin});    // along +n
      if (bmax - amin > 0) out.push_back({-n, bmax - amin});   // along -n
    }
  };
  axes(region);
  axes(poly);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  // Drop near-duplicate directions (parallel edges give the same axis).
  std::vector<std::pair<Vec2, double>> uniq;
  for (const auto& p : out) {
    bool dup = false;
    for (const auto& q : uniq) dup = dup || (p.first.dot(q.first) > 0.9999 && std::fabs(p.second - q.second) < 1e-6);
    if (!dup) uniq.push_back(p);
  }
  return uniq;
}

class ScriptedPolicy : public RepairPolicy {
 public:
  explicit ScriptedPolicy(const ScriptedPolicyOptions& o) : opt_(o) {}
  std::string name() const override { return "scripted"; }

  std::optional<RepairMove> Propose(const RepairRequest& req, std::string* why) override {
    const std::string& k = req.constraint.kind;
    // What every candidate is judged against: the set's containment and
    // overlap margins; wall items slide along their wall except in the
    // actions that snap them onto one.
    inside_margin_ = overlap_margin_ = 0;
    for (const auto& c : req.ctx.set.constraints) {
      if (c.kind == "inside_room" && c.HasNum("margin_m")) inside_margin_ = std::max(inside_margin_, c.Num("margin_m"));
      if (c.kind == "no_overlap" && c.HasNum("margin_m")) overlap_margin_ = std::max(overlap_margin_, c.Num("margin_m"));
    }
    slide_wall_items_ = !(k == "supported" || k == "against_wall" || k == "inside_room");
    std::vector<Candidate> cands;
    std::string none;  // why there is no action
    const CheckContext& ctx = req.ctx;
    const Constraint& c = req.constraint;
    const CheckResult& r = req.result;
    if (k == "inside_room") InsideRoom(ctx, c, r, &cands);
    else if (k == "no_overlap") NoOverlap(ctx, c, r, &cands);
    else if (k == "supported") Supported(ctx, c, r, &cands);
    else if (k == "against_wall") AgainstWall(ctx, c, r, &cands);
    else if (k == "wall_mount_solid") WallMountSolid(ctx, r, &cands);
    else if (k == "door_swing_clear") DoorSwing(ctx, c, r, &cands);
    else if (k == "door_approach_clear") DoorApproach(ctx, c, r, &cands);
    else if (k == "threshold_clear") Threshold(ctx, c, r, &cands);
    else if (k == "window_clear") WindowBox(ctx, c, r, &cands);
    else if (k == "use_face_open") UseFace(ctx, c, r, &cands);
    else if (k == "path_clearance") PathClearance(ctx, c, r, &cands);
    else if (k == "sightline") Sightline(ctx, c, r, &cands, &none);
    else if (k == "reachable") Reachable(ctx, r, &cands);
    else if (k == "clearance_zone") ClearanceZone(ctx, c, r, &cands);
    else if (k == "near") Near(ctx, c, r, &cands);
    else if (k == "facing") Facing(ctx, c, r, &cands);
    else if (k == "aligned") Aligned(ctx, c, r, &cands);
    else if (k == "cluster_coherent") ClusterCoherent(ctx, c, r, &cands);
    else if (k == "visual_balance") Balance(ctx, c, r, &cands);
    else if (k == "reach") Reach(ctx, c, r, &cands, &none);
    else if (k == "viewing") Viewing(ctx, c, r, &cands);
    else if (k == "zone_free") ZoneFree(ctx, c, r, &cands);
    else if (k == "zone_separation") ZoneSeparation(ctx, c, r, &cands);
    else if (k == "acoustic_separation") Acoustic(ctx, c, r, &cands);
    else if (k == "workflow") Workflow(ctx, c, r, &cands);
    else if (k == "daylight") Daylight(ctx, c, r, &cands);
    else if (k == "glare") Glare(ctx, c, r, &cands);
    else if (k == "heat_clearance") Heat(ctx, c, r, &cands);
    else if (k == "size_ratio" || k == "body_fit")
      none = "no local action: the paper flags the item for replacement and does not resize in place";
    else
      none = "no scripted action for kind " + k;
    // Drop candidates on items that may not move, and null steps.
    std::vector<Candidate> ok;
    for (auto& cd : cands) {
      if (cd.item < 0 || ctx.scene.furniture[cd.item].fixed) continue;
      if (cd.d.norm() < 1e-6 && std::fabs(cd.rotate) < 1e-6 && std::fabs(cd.dy) < 1e-6) continue;
      ok.push_back(cd);
    }
    if (ok.empty()) {
      *why = none.empty() ? "no movable item to act on" : none;
      return std::nullopt;
    }
    // Variants that keep the item on the floor and clear of every other item
    // first, then those on the floor (stable: the kind's own order within).
    auto rank = [](const Candidate& a) { return a.inside && a.clear ? 0 : a.inside ? 1 : 2; };
    std::stable_sort(ok.begin(), ok.end(), [&](const Candidate& a, const Candidate& b) { return rank(a) < rank(b); });
    // Never step straight back: a capped step that was kept is continued,
    // not undone by the next proposal (that oscillates between two sides).
    for (auto it = req.history.rbegin(); it != req.history.rend(); ++it) {
      if (it->outcome != AttemptOutcome::kKept) continue;
      const RepairMove& last = it->move;
      Vec2 ld(last.dx, last.dz);
      auto reverses = [&](const Candidate& cd) {
        if (ctx.Name(cd.item) != last.item) return false;
        if (ld.norm() > 1e-6 && cd.d.norm() > 1e-6 && cd.d.normalized().dot(ld.normalized()) < -0.5) return true;
        return std::fabs(last.rotate_deg) > 1e-6 && cd.rotate * last.rotate_deg < 0 && cd.d.norm() < 1e-6;
      };
      std::stable_partition(ok.begin(), ok.end(), [&](const Candidate& cd) { return !reverses(cd); });
      break;
    }
    int variant = 0;
    for (const auto& a : req.history)
      if (a.outcome == AttemptOutcome::kWorse || a.outcome == AttemptOutcome::kRejected) ++variant;
    const Candidate& pick = ok[variant % ok.size()];
    RepairMove m;
    m.item = ctx.Name(pick.item);
    Vec2 d = pick.d;
    if (d.norm() > opt_.max_step_m) d *= opt_.max_step_m / d.norm();
    m.dx = d.x();
    m.dz = d.y();
    m.dy = std::clamp(pick.dy, -opt_.max_step_m, opt_.max_step_m);
    m.rotate_deg = pick.rotate;
    m.group = pick.group;
    m.mode = ctx.mode.id;
    m.description = pick.why;
    return m;
  }

 private:
  ScriptedPolicyOptions opt_;
  double inside_margin_ = 0, overlap_margin_ = 0;
  bool slide_wall_items_ = true;

  // --- shared pieces -------------------------------------------------------

  int Index(const CheckContext& ctx, const std::string& name) const { return ctx.scene.ItemIndex(name); }
  bool Movable(const CheckContext& ctx, int i) const { return i >= 0 && !ctx.scene.furniture[i].fixed; }
  // The item a move acts on: the support root of an on: item.
  int Root(const CheckContext& ctx, int i) const { return i < 0 ? i : ctx.SupportRoot(i); }

  std::vector<int> Offenders(const CheckContext& ctx, const CheckResult& r) const {
    std::vector<int> out;
    for (const auto& n : r.offenders) {
      int i = Root(ctx, Index(ctx, n));
      if (i >= 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    }
    return out;
  }

  // Lower priority in a pair: a fixed item never yields; the smaller
  // footprint yields to the larger; ties go to the later item.
  bool LowerPriority(const CheckContext& ctx, int a, int b) const {
    bool fa = ctx.scene.furniture[a].fixed, fb = ctx.scene.furniture[b].fixed;
    if (fa != fb) return fb;
    double aa = ctx.layout.items[a].box.Area(), ab = ctx.layout.items[b].box.Area();
    if (std::fabs(aa - ab) > 1e-9) return aa < ab;
    return a > b;
  }

  bool StaysInside(const CheckContext& ctx, int i, const Vec2& d, double rotate = 0) const {
    const ItemGeom& g = ctx.layout.items[i];
    if (ctx.scene.furniture[i].placement.kind == PlacementKind::kCeiling) return true;
    Box b = g.box;
    b.pose.x += d.x();
    b.pose.z += d.y();
    b.pose.phi -= DegToRad(rotate);
    b.half_w += inside_margin_;
    b.half_d += inside_margin_;
    return BoxOutsideDepth(b, ctx.room.floor) <= kContactTolerance;
  }

  // Would item i, moved by d and turned by `rotate`, overlap another item
  // (heights overlapping; rugs, on: items and pairs some no_overlap allows exempt)?
  bool StaysClear(const CheckContext& ctx, int i, const Vec2& d, double rotate) const {
    const ItemGeom& g = ctx.layout.items[i];
    if (g.overlap_exempt || ctx.scene.furniture[i].placement.kind == PlacementKind::kCeiling) return true;
    Box b = g.box;
    b.pose.x += d.x();
    b.pose.z += d.y();
    b.pose.phi -= DegToRad(rotate);
    const std::string& ni = ctx.Name(i);
    for (const auto& o : ctx.layout.items) {
      if (o.index == i || o.overlap_exempt || ctx.SupportRoot(o.index) == i) continue;
      if (ctx.scene.furniture[o.index].placement.kind == PlacementKind::kCeiling) continue;
      if (std::min(g.top, o.top) - std::max(g.bottom, o.bottom) <= 1e-4) continue;
      const std::string& no = ctx.Name(o.index);
      bool allowed = false;
      for (const auto& c : ctx.set.constraints)
        if (c.kind == "no_overlap")
          for (const auto& [p, q] : c.allow_pairs) allowed = allowed || (p == ni && q == no) || (p == no && q == ni);
      if (allowed) continue;
      if (BoxBoxPenetration(b, o.box) + overlap_margin_ > kContactTolerance) return false;
    }
    return true;
  }

  Candidate Make(const CheckContext& ctx, int i, const Vec2& d_in, const std::string& why, double rotate = 0) const {
    Candidate c;
    c.item = i;
    Vec2 d = d_in;
    // A wall-mounted item stays on its wall: only the component along it.
    if (slide_wall_items_ && i >= 0 && ctx.scene.furniture[i].placement.kind == PlacementKind::kWall) {
      const ItemGeom& g = ctx.layout.items[i];
      int wi = ctx.room.NearestWall(g.box.pose.ToWorld(0.0, -g.box.half_d));
      if (wi >= 0) d = d.dot(ctx.room.walls[wi].u_axis) * ctx.room.walls[wi].u_axis;
    }
    c.d = d;
    c.rotate = rotate;
    c.why = why;
    Vec2 capped = d.norm() > opt_.max_step_m ? Vec2(d * (opt_.max_step_m / d.norm())) : d;
    c.inside = i >= 0 && StaysInside(ctx, i, capped, rotate);
    c.clear = i >= 0 && StaysClear(ctx, i, capped, rotate);
    return c;
  }

  // Members of the cluster anchored by `i` that move with it (floor items).
  std::vector<std::string> ClusterGroup(const CheckContext& ctx, int i) const {
    std::vector<std::string> g;
    for (const auto& cl : ctx.set.clusters) {
      if (cl.anchor != ctx.Name(i)) continue;
      for (int j : ClusterItems(cl, ctx.scene)) {
        if (j == i || ctx.scene.furniture[j].fixed || ctx.scene.furniture[j].placement.kind == PlacementKind::kOn) continue;
        if (std::find(g.begin(), g.end(), ctx.Name(j)) == g.end()) g.push_back(ctx.Name(j));
      }
    }
    return g;
  }

  // Pushes of item i out of `region` by the separating axes, `extra` beyond contact.
  void PushOut(const CheckContext& ctx, int i, const Poly& region, double extra, const std::string& what,
               std::vector<Candidate>* out) const {
    if (!Movable(ctx, i)) return;
    for (const auto& [n, dist] : PushesOutOf(region, ctx.Footprint(i)))
      out->push_back(Make(ctx, i, n * (dist + extra + opt_.clearance_m), "move " + ctx.Name(i) + " out of " + what));
  }

  // Obstacles (item indices, roots) penetrating `region`.
  std::vector<int> Intruders(const CheckContext& ctx, const Poly& region, const std::set<int>& exclude = {},
                             double margin = 0) const {
    std::vector<std::pair<double, int>> hits;
    for (const auto& [id, poly] : ctx.Obstacles()) {
      if (id < 0 || exclude.count(id)) continue;
      double d = ConvexPenetration<double>(region, poly) + margin;
      if (d > kContactTolerance) hits.push_back({-d, Root(ctx, id)});
    }
    std::sort(hits.begin(), hits.end());
    std::vector<int> out;
    for (auto& [d, i] : hits)
      if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    return out;
  }

  // Moves i off the segment a-b, perpendicular to it: to its own side first.
  void OffSegment(const CheckContext& ctx, int i, const Vec2& a, const Vec2& b, const std::string& what,
                  std::vector<Candidate>* out) const {
    Vec2 ab = b - a;
    if (ab.norm() < 1e-9 || !Movable(ctx, i)) return;
    Vec2 n(-ab.y() / ab.norm(), ab.x() / ab.norm());
    double side = (ctx.layout.items[i].box.pose.center() - a).dot(n) >= 0 ? 1.0 : -1.0;
    for (double s : {side, -side}) {
      double need = 0;
      for (const auto& p : ctx.Footprint(i)) need = std::max(need, -s * (p - a).dot(n));
      out->push_back(Make(ctx, i, s * n * (need + opt_.clearance_m), "move " + ctx.Name(i) + " off " + what));
    }
  }

  // Rotation of item i to point its front (or an axial item's nearer end) at bearing b.
  double TurnToward(const CheckContext& ctx, int i, double bearing, double tolerance) const {
    const Item& it = ctx.scene.furniture[i];
    double f = ctx.layout.items[i].facing;
    double d = WrapSigned(bearing - f);
    if (it.orientation == Orientation::kAxial && std::fabs(d) > 90.0) d = WrapSigned(d + 180.0);
    // The smallest quarter turn that is within tolerance, when there is
    // one: rooms are rectilinear, and a square item stays square to the walls.
    double best = d;
    bool quarter = false;
    for (int q : {1, -1, 2, -2}) {
      double rq = 90.0 * q;
      double err = std::fabs(WrapSigned(f + rq - bearing));
      if (it.orientation == Orientation::kAxial) err = std::min(err, 180.0 - err);
      if (err <= tolerance - 1.0 && (!quarter || std::fabs(rq) < std::fabs(best))) {
        best = rq;
        quarter = true;
      }
    }
    return std::round(best);
  }

  // --- kinds ---------------------------------------------------------------

  void InsideRoom(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double margin = c.Num("margin_m");
    std::vector<std::pair<double, int>> items;
    if (r.data.contains("outside"))
      for (const auto& e : r.data["outside"]) items.push_back({-e.value("outside_m", 0.0), Index(ctx, e.value("item", ""))});
    std::sort(items.begin(), items.end());
    const auto& fv = ctx.room.floor.vertices();
    for (auto [neg, i] : items) {
      i = Root(ctx, i);
      if (!Movable(ctx, i)) continue;
      Box b = ctx.layout.items[i].box;
      b.half_w += margin + opt_.clearance_m;
      b.half_d += margin + opt_.clearance_m;
      Vec2 total = Vec2::Zero();
      for (int iter = 0; iter < 4; ++iter) {
        Box s = b;
        s.pose.x += total.x();
        s.pose.z += total.y();
        double pos_x = 0, neg_x = 0, pos_z = 0, neg_z = 0;
        for (const auto& corner : s.Corners()) {
          if (ctx.room.floor.Contains(corner)) continue;
          Vec2 best = corner;
          double bd = 1e30;
          for (size_t e = 0; e < fv.size(); ++e) {
            Vec2 q = ClosestPointOnSegment(corner, ctx.room.floor.EdgeStart(e), ctx.room.floor.EdgeEnd(e));
            if ((q - corner).norm() < bd) { bd = (q - corner).norm(); best = q; }
          }
          Vec2 need = best - corner;
          pos_x = std::max(pos_x, need.x()); neg_x = std::min(neg_x, need.x());
          pos_z = std::max(pos_z, need.y()); neg_z = std::min(neg_z, need.y());
        }
        // Reflex corners of the floor inside the box: out through the nearest side.
        for (size_t vi : ctx.room.floor.ReflexVertices()) {
          Vec2 v = fv[vi];
          if (PointBoxSignedDistance<double>(v, s) >= 0) continue;
          Vec2 l = s.pose.ToLocal(v);
          double ou = s.half_w - std::fabs(l.x()), ov = s.half_d - std::fabs(l.y());
          Vec2 w = ou < ov ? Vec2((l.x() >= 0 ? -1.0 : 1.0) * ou * s.pose.right())
                           : Vec2((l.y() >= 0 ? -1.0 : 1.0) * ov * s.pose.front());
          pos_x = std::max(pos_x, w.x()); neg_x = std::min(neg_x, w.x());
          pos_z = std::max(pos_z, w.y()); neg_z = std::min(neg_z, w.y());
        }
        Vec2 step(pos_x + neg_x, pos_z + neg_z);
        if (step.norm() < 1e-7) break;
        total += step;
      }
      out->push_back(Make(ctx, i, total, "translate " + ctx.Name(i) + " inward along the axis of overlap"));
    }
  }

  void NoOverlap(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("pairs")) return;
    std::vector<std::tuple<double, int, int>> pairs;
    for (const auto& p : r.data["pairs"])
      pairs.push_back({-p.value("depth_m", 0.0), Index(ctx, p.value("a", "")), Index(ctx, p.value("b", ""))});
    std::sort(pairs.begin(), pairs.end());
    double margin = c.Num("margin_m");
    for (const auto& [neg, a, b] : pairs) {
      if (a < 0 || b < 0) continue;
      int low = LowerPriority(ctx, a, b) ? a : b, high = low == a ? b : a;
      for (int mover : {low, high}) {
        int other = mover == low ? high : low;
        PushOut(ctx, mover, ctx.Footprint(other), margin, ctx.Name(other) + " along the axis of overlap", out);
      }
    }
  }

  // The wall whose inner face is nearest the item's back (or either face for axial items).
  void FlushTo(const CheckContext& ctx, int i, const WallInfo& w, const std::string& why, std::vector<Candidate>* out) const {
    const Item& it = ctx.scene.furniture[i];
    const ItemGeom& g = ctx.layout.items[i];
    std::vector<double> targets = {w.facing};
    if (it.orientation != Orientation::kDirectional) targets.push_back(w.facing + 180.0);
    if (it.orientation == Orientation::kSymmetric) { targets.push_back(w.facing + 90.0); targets.push_back(w.facing - 90.0); }
    double best_rot = 1e9;
    for (double t : targets) {
      double d = WrapSigned(t - g.facing);
      if (std::fabs(d) < std::fabs(best_rot)) best_rot = d;
    }
    Box b = g.box;
    b.pose.phi -= DegToRad(best_rot);
    // The face nearest the wall after the turn goes onto the wall's inner face.
    double nearest = 1e30;
    for (const auto& p : b.Corners()) nearest = std::min(nearest, (p - w.inner_center).dot(w.normal));
    Vec2 d = -nearest * w.normal;
    // Keep the item's span on the wall.
    double u0 = 1e30, u1 = -1e30;
    for (const auto& p : b.Corners()) {
      double u = (p + d - w.inner_center).dot(w.u_axis);
      u0 = std::min(u0, u);
      u1 = std::max(u1, u);
    }
    if (u1 > 0.5 * w.length) d += (0.5 * w.length - u1) * w.u_axis;
    else if (u0 < -0.5 * w.length) d += (-0.5 * w.length - u0) * w.u_axis;
    out->push_back(Make(ctx, i, d, why, std::round(best_rot * 10.0) / 10.0));
  }

  std::vector<const WallInfo*> WallsByDistance(const CheckContext& ctx, int i, const std::string& only = "") const {
    const Box& b = ctx.layout.items[i].box;
    std::vector<std::pair<double, const WallInfo*>> ws;
    for (const auto& w : ctx.room.walls) {
      if (!only.empty() && w.name != only) continue;
      double d = 1e30;
      for (const auto& p : b.Corners()) d = std::min(d, PointSegmentDistance(p, w.start, w.end));
      ws.push_back({d, &w});
    }
    std::stable_sort(ws.begin(), ws.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<const WallInfo*> out;
    for (auto& [d, w] : ws) out.push_back(w);
    return out;
  }

  void Supported(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("items")) return;
    for (const auto& e : r.data["items"]) {
      int i = Index(ctx, e.value("item", ""));
      if (!Movable(ctx, i)) continue;
      const Item& it = ctx.scene.furniture[i];
      const ItemGeom& g = ctx.layout.items[i];
      switch (it.placement.kind) {
        case PlacementKind::kFloor: {
          Candidate cd = Make(ctx, i, Vec2::Zero(), "snap " + it.name + " to the floor");
          cd.dy = -g.bottom;
          out->push_back(cd);
          break;
        }
        case PlacementKind::kCeiling: {
          Candidate cd = Make(ctx, i, Vec2::Zero(), "snap " + it.name + " to the ceiling");
          cd.dy = ctx.room.ceiling_height - g.top;
          out->push_back(cd);
          break;
        }
        case PlacementKind::kWall: {
          auto walls = WallsByDistance(ctx, i);
          if (walls.empty()) break;
          FlushTo(ctx, i, *walls[0], "rotate and translate " + it.name + " flat against " + walls[0]->name, out);
          double dy = 0;
          if (g.bottom < 0) dy = -g.bottom;
          if (g.top > ctx.room.ceiling_height) dy = ctx.room.ceiling_height - g.top;
          out->back().dy = dy;
          break;
        }
        case PlacementKind::kOn: {
          int p = Index(ctx, it.placement.parent);
          if (p < 0) break;
          const ItemGeom& pg = ctx.layout.items[p];
          // Every corner over the parent's top, in the parent's frame.
          double ex = 0, ez = 0;
          for (const auto& corner : g.box.Corners()) {
            Vec2 l = pg.box.pose.ToLocal(corner);
            double ox = std::fabs(l.x()) - pg.box.half_w, oz = std::fabs(l.y()) - pg.box.half_d;
            if (ox > std::fabs(ex)) ex = (l.x() > 0 ? -1 : 1) * ox;
            if (oz > std::fabs(ez)) ez = (l.y() > 0 ? -1 : 1) * oz;
          }
          Vec2 d = ex * pg.box.pose.right() + ez * pg.box.pose.front();
          Candidate cd = Make(ctx, i, d, "set " + it.name + " onto " + it.placement.parent);
          cd.inside = true;
          cd.dy = pg.top - g.bottom;
          out->push_back(cd);
          break;
        }
      }
    }
  }

  void AgainstWall(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("items")) return;
    double gap = c.Num("gap_m"), max_angle = c.Num("angle_deg");
    std::vector<std::pair<double, int>> items;
    for (const auto& e : r.data["items"]) {
      double score = std::max(e.value("gap_m", 0.0) / std::max(gap, 1e-6), e.value("angle_deg", 0.0) / std::max(max_angle, 1e-6));
      if (score > 1.0 + 1e-9) items.push_back({-score, Index(ctx, e.value("item", ""))});
    }
    std::sort(items.begin(), items.end());
    for (auto [neg, i] : items) {
      if (!Movable(ctx, i)) continue;
      for (const WallInfo* w : WallsByDistance(ctx, i, c.Str("wall")))
        FlushTo(ctx, i, *w, "rotate " + ctx.Name(i) + " square to " + w->name + " and snap it flush", out);
    }
  }

  void WallMountSolid(const CheckContext& ctx, const CheckResult& r, std::vector<Candidate>* out) const {
    for (int i : Offenders(ctx, r)) {
      const ItemGeom& g = ctx.layout.items[i];
      Vec2 back = g.box.pose.ToWorld(0.0, -g.box.half_d);
      int wi = ctx.room.NearestWall(back);
      if (wi < 0) continue;
      const WallInfo& w = ctx.room.walls[wi];
      double u0 = 1e9, u1 = -1e9;
      for (const auto& corner : g.box.Corners()) {
        double u = (corner - w.inner_center).dot(w.u_axis);
        u0 = std::min(u0, u);
        u1 = std::max(u1, u);
      }
      auto conflict = [&](double s) {
        double a = u0 + s, b = u1 + s;
        if (b > 0.5 * w.length + kContactTolerance || a < -0.5 * w.length - kContactTolerance) return true;
        for (const auto& o : ctx.room.openings) {
          if (o.wall != wi) continue;
          double du = std::min(b, o.u + 0.5 * o.width) - std::max(a, o.u - 0.5 * o.width);
          double dv = std::min(g.top, o.top) - std::max(g.bottom, o.bottom);
          if (du > kContactTolerance && dv > 0) return true;
        }
        return false;
      };
      std::vector<double> shifts;
      // With the usual clearance, then flush (a solid span exactly as wide as the item).
      for (double clr : {opt_.clearance_m, 0.0}) {
        for (const auto& o : ctx.room.openings) {
          if (o.wall != wi) continue;
          shifts.push_back(o.u - 0.5 * o.width - u1 - clr);
          shifts.push_back(o.u + 0.5 * o.width - u0 + clr);
        }
        if (u1 > 0.5 * w.length) shifts.push_back(0.5 * w.length - u1 - clr);
        if (u0 < -0.5 * w.length) shifts.push_back(-0.5 * w.length - u0 + clr);
      }
      std::sort(shifts.begin(), shifts.end(), [](double a, double b) { return std::fabs(a) < std::fabs(b); });
      std::vector<double> good, bad;
      for (double s : shifts) (conflict(s) ? bad : good).push_back(s);
      for (double s : good) out->push_back(Make(ctx, i, s * w.u_axis, "slide " + ctx.Name(i) + " along " + w.name + " clear of its openings"));
      for (double s : bad) {
        Candidate cd = Make(ctx, i, s * w.u_axis, "slide " + ctx.Name(i) + " along " + w.name);
        cd.inside = false;  // leaves some conflict: last
        out->push_back(cd);
      }
    }
  }

  std::vector<const Opening*> Openings(const CheckContext& ctx, const Constraint& c, const std::string& key,
                                       OpeningKind kind) const {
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

  Poly FrontBox(const CheckContext& ctx, const Opening& o, double depth, double width) const {
    return BoxPolygon(ctx.room.OpeningFrontBox(o, depth, width));
  }

  void DoorSwing(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double margin = c.Num("margin_m");
    for (const Opening* o : Openings(ctx, c, "doors", OpeningKind::kDoor)) {
      Poly sector = ctx.room.SwingSector(*o);
      if (sector.empty()) continue;
      for (int i : Intruders(ctx, sector, {}, margin))
        PushOut(ctx, i, sector, margin, "the swing of " + o->name, out);
    }
  }

  void DoorApproach(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    for (const Opening* o : Openings(ctx, c, "doors", OpeningKind::kDoor)) {
      double width = c.HasNum("width_m") ? c.Num("width_m") : o->width;
      Poly box = FrontBox(ctx, *o, c.Num("depth_m"), width);
      for (int i : Intruders(ctx, box)) PushOut(ctx, i, box, 0.0, "the approach of " + o->name, out);
    }
  }

  void WindowBox(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    for (const Opening* o : Openings(ctx, c, "windows", OpeningKind::kWindow)) {
      Poly box = FrontBox(ctx, *o, c.Num("depth_m"), o->width);
      for (const auto& g : ctx.layout.items) {
        const Item& it = ctx.scene.furniture[g.index];
        if (it.category == "curtain" || it.category == "rug" || g.top <= o->sill() + 1e-6 || g.bottom >= o->top) continue;
        if (ConvexPenetration<double>(box, ctx.Footprint(g.index)) <= kContactTolerance) continue;
        PushOut(ctx, Root(ctx, g.index), box, 0.0, "the front of " + o->name, out);
      }
    }
  }

  void Threshold(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double depth = c.Num("depth_m");
    for (const Opening* o : Openings(ctx, c, "openings", OpeningKind::kOpening)) {
      const WallInfo& w = ctx.room.walls[o->wall];
      Poly band = FrontBox(ctx, *o, depth, o->width);
      Vec2 oc = ctx.room.OpeningCenter(*o);
      for (int i : Intruders(ctx, band)) {
        double u0 = 1e9, u1 = -1e9;
        for (const auto& p : ctx.Footprint(i)) {
          double u = (p - oc).dot(w.u_axis);
          u0 = std::min(u0, u);
          u1 = std::max(u1, u);
        }
        double left = -0.5 * o->width - opt_.clearance_m - u1, right = 0.5 * o->width + opt_.clearance_m - u0;
        if (std::fabs(left) > std::fabs(right)) std::swap(left, right);
        out->push_back(Make(ctx, i, left * w.u_axis, "move " + ctx.Name(i) + " laterally out of the span of " + o->name));
        out->push_back(Make(ctx, i, right * w.u_axis, "move " + ctx.Name(i) + " laterally out of the span of " + o->name));
        PushOut(ctx, i, band, 0.0, "the passage of " + o->name, out);
      }
    }
  }

  void UseFace(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("items")) return;
    double tol = c.Num("angle_deg");
    std::vector<std::pair<double, const Json*>> items;
    for (const auto& e : r.data["items"])
      if (e.value("angle_deg", 0.0) > tol) items.push_back({-e.value("angle_deg", 0.0), &e});
    std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [neg, e] : items) {
      int i = Index(ctx, e->value("item", ""));
      if (!Movable(ctx, i) || !e->contains("open_centroid")) continue;
      Vec2 oc((*e)["open_centroid"][0].get<double>(), (*e)["open_centroid"][1].get<double>());
      Vec2 d = oc - ctx.layout.items[i].box.pose.center();
      if (d.norm() < 1e-6) continue;
      double rot = TurnToward(ctx, i, DirToBearing(d), tol);
      out->push_back(Make(ctx, i, Vec2::Zero(), "rotate " + ctx.Name(i) + " until its use face points to open floor", rot));
    }
  }

  void PathClearance(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double w = c.Num("min_width_m");
    double have = r.data.value("max_width_m", 0.0);
    double deficit = std::max(0.05, w - have + 0.02);
    Vec2 bn = Vec2::Zero();
    if (r.data.contains("bottleneck") && r.data["bottleneck"].is_array())
      bn = Vec2(r.data["bottleneck"][0].get<double>(), r.data["bottleneck"][1].get<double>());
    std::vector<int> items = Offenders(ctx, r);
    // The smaller item yields first.
    std::stable_sort(items.begin(), items.end(), [&](int a, int b) {
      return ctx.layout.items[a].box.Area() < ctx.layout.items[b].box.Area();
    });
    for (int i : items) {
      Vec2 closest;
      double dist = PointConvexDistance(bn, ctx.Footprint(i), &closest);
      Vec2 dir = dist > 1e-6 ? Vec2(closest - bn) : Vec2(ctx.layout.items[i].box.pose.center() - bn);
      if (dir.norm() < 1e-9) dir = ctx.layout.items[i].box.pose.center() - ctx.room.floor.Centroid();
      if (dir.norm() < 1e-9) continue;
      dir.normalize();
      out->push_back(Make(ctx, i, dir * deficit, "move " + ctx.Name(i) + " outward from the path at its bottleneck"));
    }
  }

  // An unreachable item steps 0.3 m toward the open middle of the room.
  void Reachable(const CheckContext& ctx, const CheckResult& r, std::vector<Candidate>* out) const {
    for (int i : Offenders(ctx, r)) {
      Vec2 dir = ctx.room.floor.Centroid() - ctx.layout.items[i].box.pose.center();
      if (dir.norm() < 1e-9) continue;
      out->push_back(Make(ctx, i, dir.normalized() * std::min(0.3, dir.norm()),
                          "move " + ctx.Name(i) + " toward the open floor so it can be reached"));
    }
  }

  void Sightline(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out,
                 std::string* none) const {
    if (!c.Flag("clear")) {
      *none = "no local action: a privacy sightline needs a screening item placed on it";
      return;
    }
    if (!r.data.contains("from") || !r.data.contains("to")) return;
    Vec2 a(r.data["from"][0].get<double>(), r.data["from"][1].get<double>());
    Vec2 b(r.data["to"][0].get<double>(), r.data["to"][1].get<double>());
    for (int i : Offenders(ctx, r)) OffSegment(ctx, i, a, b, "the sightline", out);
  }

  void ClearanceZone(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("zones")) return;
    std::vector<int> allowed = c.HasSel("allow") ? ResolveItems(c.Sel("allow"), ctx.scene, ctx.set) : std::vector<int>{};
    std::vector<Candidate> own;
    for (const auto& z : r.data["zones"]) {
      if (z.value("intrusion_m", 0.0) <= kContactTolerance) continue;
      int target = Root(ctx, Index(ctx, z.value("item", "")));
      if (target < 0) continue;
      Poly box;
      for (const auto& q : z["box"]) box.push_back(Vec2(q[0].get<double>(), q[1].get<double>()));
      std::set<int> exclude = {target};
      for (const auto& g : ctx.layout.items)
        if (Root(ctx, g.index) == target) exclude.insert(g.index);
      for (int a : allowed) exclude.insert(a);
      std::vector<int> intruders = Intruders(ctx, box, exclude);
      for (int i : intruders) {
        // Laterally first (the paper: along the wall rather than into the room).
        std::vector<Candidate> pushes;
        PushOut(ctx, i, box, 0.0, "the " + c.Str("side", "front") + " clearance of " + ctx.Name(target), &pushes);
        Vec2 depth_dir = Centroid(box) - ctx.layout.items[target].box.pose.center();
        if (depth_dir.norm() > 1e-9) depth_dir.normalize();
        std::stable_sort(pushes.begin(), pushes.end(), [&](const Candidate& p, const Candidate& q) {
          bool lp = std::fabs(p.d.normalized().dot(depth_dir)) < 0.5, lq = std::fabs(q.d.normalized().dot(depth_dir)) < 0.5;
          if (lp != lq) return lp;
          return p.d.norm() < q.d.norm();
        });
        for (auto& p : pushes) out->push_back(p);
      }
      // The item itself away from what intrudes (a wall, or an immovable intruder).
      Vec2 dir = ctx.layout.items[target].box.pose.center() - Centroid(box);
      if (dir.norm() > 1e-9 && Movable(ctx, target)) {
        dir.normalize();
        double need = z.value("intrusion_m", 0.0) + opt_.clearance_m;
        own.push_back(Make(ctx, target, dir * need, "move " + ctx.Name(target) + " away to open its clearance"));
      }
    }
    for (auto& o : own) out->push_back(o);
  }

  // Shapes of a selector list with the item index behind each (-1 otherwise).
  void Shapes(const CheckContext& ctx, const Constraint& c, const std::string& key, std::vector<Poly>* shapes,
              std::vector<int>* items, std::vector<std::string>* names) const {
    for (const auto& s : c.Sel(key)) {
      if (s.IsItemSet()) {
        for (int i : ResolveItems(s, ctx.scene, ctx.set)) {
          shapes->push_back(ctx.Footprint(i));
          items->push_back(i);
          names->push_back(ctx.Name(i));
        }
      } else {
        for (auto& sh : SelectorShapes(s, ctx)) {
          shapes->push_back(sh);
          items->push_back(-1);
          names->push_back(s.text);
        }
      }
    }
  }

  void Near(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    std::vector<Poly> as, bs;
    std::vector<int> ai, bi;
    std::vector<std::string> an, bn;
    Shapes(ctx, c, "a", &as, &ai, &an);
    Shapes(ctx, c, "b", &bs, &bi, &bn);
    double lo = c.Num("min_m"), hi = c.NumOr("max_m", std::numeric_limits<double>::infinity());
    double target_far = std::max(lo, hi - std::min(0.05, 0.25 * (hi - lo)));
    double target_near = std::min(hi, lo + std::min(0.05, 0.25 * (hi - lo)));
    std::vector<Candidate> second;
    for (size_t x = 0; x < as.size(); ++x) {
      double d = 1e9;
      size_t yb = 0;
      Vec2 pa, pb;
      for (size_t y = 0; y < bs.size(); ++y) {
        if (an[x] == bn[y]) continue;
        Vec2 qa, qb;
        double dd = bs[y].size() == 1 || as[x].size() == 1 ? ShapeDistance(as[x], bs[y]) : ConvexConvexDistance(as[x], bs[y], &qa, &qb);
        if (dd < d) { d = dd; yb = y; pa = qa; pb = qb; }
      }
      if (d == 1e9 || (d >= lo - kContactTolerance && d <= hi + kContactTolerance)) continue;
      Vec2 ca = Centroid(as[x]), cb = Centroid(bs[yb]);
      Vec2 dir;
      double amount;
      if (d > hi) {  // toward
        dir = (as[x].size() > 1 && bs[yb].size() > 1 && (pb - pa).norm() > 1e-9) ? Vec2(pb - pa) : Vec2(cb - ca);
        amount = d - target_far;
      } else {       // away
        dir = ca - cb;
        amount = target_near - d;
      }
      if (dir.norm() < 1e-9) continue;
      dir.normalize();
      std::string what = d > hi ? " toward " : " away from ";
      int ia = ai[x] >= 0 ? Root(ctx, ai[x]) : -1, ib = bi[yb] >= 0 ? Root(ctx, bi[yb]) : -1;
      if (ia >= 0 && Movable(ctx, ia)) out->push_back(Make(ctx, ia, dir * amount, "move " + an[x] + what + bn[yb]));
      if (ib >= 0 && Movable(ctx, ib) && ib != ia)
        second.push_back(Make(ctx, ib, -dir * amount, "move " + bn[yb] + what + an[x]));
    }
    for (auto& s : second) out->push_back(s);
  }

  void Facing(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    Vec2 target = Vec2::Zero();
    int n = 0;
    for (const auto& s : c.Sel("b")) {
      Vec2 p;
      if (SelectorPoint(s, ctx, &p)) { target += p; ++n; }
    }
    if (!n) return;
    target /= n;
    for (const auto& name : r.offenders) {
      int i = Index(ctx, name);
      if (!Movable(ctx, i)) continue;
      Vec2 d = target - ctx.layout.items[i].box.pose.center();
      if (d.norm() < 1e-9) continue;
      double rot = TurnToward(ctx, i, DirToBearing(d), c.Num("angle_deg"));
      out->push_back(Make(ctx, i, Vec2::Zero(), "rotate " + name + " to face " + c.Sel("b")[0].text, rot));
    }
  }

  void Aligned(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    auto as = TargetItems(c, "a", ctx, ""), bs = TargetItems(c, "b", ctx, "");
    std::string rel = c.Str("relation", "parallel");
    double tol = c.Num("angle_deg");
    std::vector<Candidate> second;
    for (int i : as)
      for (int j : bs) {
        if (i == j) continue;
        double fi = ctx.layout.items[i].facing, fj = ctx.layout.items[j].facing;
        double dd = AngleDiffDeg(fi, fj), p = std::min(dd, 180.0 - dd);
        double err = rel == "parallel" ? p : rel == "perpendicular" ? 90.0 - p : std::min(p, 90.0 - p);
        if (err <= tol) continue;
        std::vector<double> offsets = rel == "parallel" ? std::vector<double>{0, 180}
                                      : rel == "perpendicular" ? std::vector<double>{90, -90}
                                                               : std::vector<double>{0, 90, 180, -90};
        auto best_turn = [&](double from, double to) {
          double best = 1e9;
          for (double o : offsets) {
            double t = WrapSigned(to + o - from);
            if (std::fabs(t) < std::fabs(best)) best = t;
          }
          return std::round(best * 10.0) / 10.0;
        };
        if (Movable(ctx, i))
          out->push_back(Make(ctx, i, Vec2::Zero(), "rotate " + ctx.Name(i) + " into alignment with " + ctx.Name(j), best_turn(fi, fj)));
        if (Movable(ctx, j))
          second.push_back(Make(ctx, j, Vec2::Zero(), "rotate " + ctx.Name(j) + " into alignment with " + ctx.Name(i), best_turn(fj, fi)));
      }
    for (auto& s : second) out->push_back(s);
  }

  void ClusterCoherent(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    for (const auto& id : c.ClusterIds())
      if (const Cluster* cl = ctx.set.FindCluster(id)) ClusterCoherent(ctx, c, r, *cl, out);
  }
  void ClusterCoherent(const CheckContext& ctx, const Constraint& c, const CheckResult& r, const Cluster& cluster,
                       std::vector<Candidate>* out) const {
    const Cluster* cl = &cluster;
    auto items = ClusterItems(*cl, ctx.scene);
    int anchor = Index(ctx, cl->anchor);
    if (anchor < 0) return;
    double radius = c.Num("radius_m");
    Poly ap = ctx.Footprint(anchor);
    std::vector<std::pair<double, int>> far;
    for (int i : items) {
      if (i == anchor) continue;
      double d = ShapeDistance(ctx.Footprint(i), ap);
      if (d > radius + kContactTolerance) far.push_back({-d, i});
    }
    std::sort(far.begin(), far.end());
    for (auto [neg, i] : far) {
      int m = Root(ctx, i);
      if (!Movable(ctx, m) || m == anchor) continue;
      Vec2 pa, pb;
      double d = ConvexConvexDistance(ctx.Footprint(i), ap, &pa, &pb);
      Vec2 dir = (pb - pa).norm() > 1e-9 ? Vec2(pb - pa) : Vec2(ctx.layout.items[anchor].box.pose.center() - ctx.layout.items[i].box.pose.center());
      if (dir.norm() < 1e-9) continue;
      out->push_back(Make(ctx, m, dir.normalized() * (d - radius + opt_.clearance_m),
                          "move " + ctx.Name(i) + " toward its cluster anchor " + cl->anchor));
    }
    if (r.data.contains("intruders")) {
      Vec2 ac = ctx.layout.items[anchor].box.pose.center();
      for (const auto& e : r.data["intruders"]) {
        int member = Index(ctx, e.value("between", "")), intr = Root(ctx, Index(ctx, e.value("item", "")));
        if (member < 0 || intr < 0 || std::find(items.begin(), items.end(), member) == items.end()) continue;
        OffSegment(ctx, intr, ac, ctx.layout.items[member].box.pose.center(), "the " + cl->id + " cluster", out);
      }
    }
  }

  void Balance(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (!r.data.contains("centroid")) return;
    Vec2 m(r.data["centroid"][0].get<double>(), r.data["centroid"][1].get<double>());
    Vec2 lo, hi;
    ctx.room.floor.BoundingBox(&lo, &hi);
    Vec2 c0 = ctx.room.floor.Centroid();
    double hx = 0.5 * (hi.x() - lo.x()), hz = 0.5 * (hi.y() - lo.y());
    double ratio = c.Num("max_offset_ratio") * 0.95;
    Vec2 off = m - c0;
    Vec2 need(std::fabs(off.x()) > ratio * hx ? -(off.x() - std::copysign(ratio * hx, off.x())) : 0.0,
              std::fabs(off.y()) > ratio * hz ? -(off.y() - std::copysign(ratio * hz, off.y())) : 0.0);
    double total = 0;
    std::vector<std::pair<double, int>> items;
    for (int i : TargetItems(c, "targets", ctx, "floor")) {
      double a = ctx.layout.items[i].box.Area();
      total += a;
      if (Movable(ctx, i) && ctx.scene.furniture[i].placement.kind == PlacementKind::kFloor) items.push_back({-a, i});
    }
    std::sort(items.begin(), items.end());
    for (auto [neg, i] : items) {
      std::vector<std::string> group = ClusterGroup(ctx, i);
      double a = -neg;
      for (const auto& g : group) a += ctx.layout.items[Index(ctx, g)].box.Area();
      Candidate cd = Make(ctx, i, need * (total / std::max(a, 1e-9)), "move " + ctx.Name(i) + " to counterbalance the heavy side");
      cd.group = group;
      out->push_back(cd);
    }
  }

  void Reach(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out,
             std::string* none) const {
    double lo = r.data.value("reach_low_m", 0.0), hi = r.data.value("reach_high_m", 2.0);
    std::string range = c.Str("range", "top");
    for (const auto& name : r.offenders) {
      int i = Index(ctx, name);
      if (!Movable(ctx, i)) continue;
      if (ctx.scene.furniture[i].placement.kind != PlacementKind::kWall) {
        *none = "no local action: lowering a floor unit means replacing it (the paper flags it)";
        continue;
      }
      const ItemGeom& g = ctx.layout.items[i];
      double dy = 0;
      if ((range == "top" || range == "both") && g.top > hi) dy = hi - g.top - opt_.clearance_m;
      else if ((range == "bottom" || range == "both") && g.bottom < lo) dy = lo - g.bottom + opt_.clearance_m;
      Candidate cd = Make(ctx, i, Vec2::Zero(), dy < 0 ? "lower " + name + " into reach" : "raise " + name + " above knee level");
      cd.dy = dy;
      out->push_back(cd);
    }
  }

  void Viewing(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    if (c.Sel("viewer").empty()) return;
    Vec2 eye;
    if (!SelectorPoint(c.Sel("viewer")[0], ctx, &eye)) return;
    std::vector<int> viewers = ResolveItems(c.Sel("viewer"), ctx.scene, ctx.set);
    int viewer = viewers.empty() ? -1 : Root(ctx, viewers[0]);
    double lo = c.Num("min_m"), hi = c.Num("max_m"), max_angle = c.Num("angle_deg");
    std::vector<Candidate> second;
    for (const auto& name : r.offenders) {
      int s = Index(ctx, name);
      if (s < 0) continue;
      const ItemGeom& g = ctx.layout.items[s];
      Vec2 sc = g.box.pose.center();
      Vec2 rel = eye - sc;
      double dist = rel.norm();
      double want = std::clamp(dist, lo + 0.05, std::max(lo + 0.05, hi - 0.05));
      double cur = dist < 1e-9 ? g.facing : DirToBearing(rel);
      double off = WrapSigned(cur - g.facing);
      double lim = 0.8 * max_angle;
      double b = g.facing + std::clamp(off, -lim, lim);
      Vec2 target = sc + want * BearingDir(b);
      if (viewer >= 0 && Movable(ctx, viewer)) {
        Candidate cd = Make(ctx, viewer, target - eye, "move " + ctx.Name(viewer) + " to a comfortable viewing position for " + name);
        cd.group = ClusterGroup(ctx, viewer);
        out->push_back(cd);
      }
      int sr = Root(ctx, s);
      if (Movable(ctx, sr) && dist > 1e-9 && ctx.scene.furniture[sr].placement.kind != PlacementKind::kWall)
        second.push_back(Make(ctx, sr, Vec2::Zero(), "turn " + name + " toward the viewer", std::round(WrapSigned(DirToBearing(rel) - g.facing))));
    }
    for (auto& s : second) out->push_back(s);
  }

  void ZoneFree(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    const Zone* z = ctx.set.FindZone(c.Sel("targets")[0].name);
    if (!z) return;
    int anchor = Index(ctx, z->anchor);
    if (anchor < 0) return;
    double w = z->width, d = z->depth;
    auto sz = c.sizes.find("size_m");
    if (sz != c.sizes.end()) { w = sz->second.first; d = sz->second.second; }
    double maxd = c.HasNum("max_distance_m") ? c.Num("max_distance_m") : z->max_distance;
    Poly ap = ctx.Footprint(anchor);
    double reach = maxd + std::max(w, d);
    std::vector<std::pair<double, int>> near;
    for (const auto& g : ctx.layout.items) {
      if (!g.obstacle || g.index == anchor) continue;
      int i = Root(ctx, g.index);
      if (i == anchor || !Movable(ctx, i)) continue;
      double dist = ShapeDistance(ctx.Footprint(g.index), ap);
      if (dist <= reach) near.push_back({dist, i});
    }
    std::sort(near.begin(), near.end());
    double step = std::min(opt_.max_step_m, 0.25);
    std::vector<int> seen;
    for (auto [dist, i] : near) {
      if (std::find(seen.begin(), seen.end(), i) != seen.end()) continue;
      seen.push_back(i);
      Vec2 pa, pb;
      ConvexConvexDistance(ap, ctx.Footprint(i), &pa, &pb);
      Vec2 dir = (pb - pa).norm() > 1e-9 ? Vec2(pb - pa) : Vec2(ctx.layout.items[i].box.pose.center() - ctx.layout.items[anchor].box.pose.center());
      if (dir.norm() < 1e-9) continue;
      out->push_back(Make(ctx, i, dir.normalized() * step, "move " + ctx.Name(i) + " outward to expand the free floor of " + z->id));
    }
  }

  // Items of a selector list as one movable group (roots, floor or wall items).
  std::vector<int> GroupOf(const CheckContext& ctx, const std::vector<Selector>& sels) const {
    std::vector<int> out;
    for (int i : ResolveItems(sels, ctx.scene, ctx.set)) {
      int r = Root(ctx, i);
      if (Movable(ctx, r) && std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    }
    return out;
  }

  Vec2 ShapesCentroid(const CheckContext& ctx, const std::vector<Selector>& sels) const {
    Vec2 c = Vec2::Zero();
    int n = 0;
    for (const auto& s : sels)
      for (const auto& sh : SelectorShapes(s, ctx)) { c += Centroid(sh); ++n; }
    return n ? Vec2(c / double(n)) : c;
  }

  void MoveApart(const CheckContext& ctx, const std::vector<Selector>& a, const std::vector<Selector>& b, double amount,
                 const std::string& why, std::vector<Candidate>* out) const {
    Vec2 ca = ShapesCentroid(ctx, a), cb = ShapesCentroid(ctx, b);
    Vec2 dir = cb - ca;
    if (dir.norm() < 1e-9) return;
    dir.normalize();
    for (int side = 0; side < 2; ++side) {
      std::vector<int> g = GroupOf(ctx, side == 0 ? b : a);
      if (g.empty()) continue;
      Candidate cd = Make(ctx, g[0], (side == 0 ? 1.0 : -1.0) * dir * amount, why);
      for (size_t k = 1; k < g.size(); ++k) cd.group.push_back(ctx.Name(g[k]));
      out->push_back(cd);
    }
  }

  void ZoneSeparation(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double need = c.Num("min_m") - r.measured + 0.02;
    MoveApart(ctx, c.Sel("a"), c.Sel("b"), need, "move one zone's cluster away from the other", out);
  }

  void Acoustic(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double need = c.Num("min_m") - r.data.value("distance_m", r.measured) + 0.02;
    MoveApart(ctx, c.Sel("a"), c.Sel("b"), need, "increase the separation of the quiet zone from the noise source", out);
  }

  void Workflow(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    std::vector<Vec2> pts;
    std::vector<int> items;
    for (const auto& s : c.Sel("sequence")) {
      Vec2 p;
      int item = -1;
      if (s.kind == SelectorKind::kItem) {
        item = Index(ctx, s.name);
        if (item < 0) continue;
        p = ItemAccessPoint(item, ctx);
      } else if (!SelectorPoint(s, ctx, &p)) {
        continue;
      }
      pts.push_back(p);
      items.push_back(item >= 0 ? Root(ctx, item) : -1);
    }
    std::vector<std::tuple<double, int, Vec2>> moves;
    for (size_t k = 0; k < pts.size(); ++k) {
      if (items[k] < 0 || !Movable(ctx, items[k])) continue;
      Vec2 target;
      double excess;
      if (k > 0 && k + 1 < pts.size()) {
        Vec2 a = pts[k - 1], b = pts[k + 1];
        excess = (pts[k] - a).norm() + (b - pts[k]).norm() - (b - a).norm();
        target = ClosestPointOnSegment(pts[k], a, b);
      } else {
        Vec2 nb = k == 0 ? (pts.size() > 1 ? pts[1] : pts[0]) : pts[k - 1];
        excess = std::max(0.0, (pts[k] - nb).norm() - 1.0);
        target = nb;
      }
      Vec2 d = target - pts[k];
      if (d.norm() < 1e-6 || excess < 1e-6) continue;
      double step = std::min({opt_.max_step_m, 0.3, 0.5 * excess + 0.05, d.norm()});
      moves.push_back({-excess, items[k], d.normalized() * step});
    }
    std::sort(moves.begin(), moves.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    for (const auto& [neg, i, d] : moves) {
      Candidate cd = Make(ctx, i, d, "move " + ctx.Name(i) + " to cut the detour in the activity sequence");
      cd.group = ClusterGroup(ctx, i);
      out->push_back(cd);
    }
  }

  void Daylight(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    std::vector<const Opening*> windows = Openings(ctx, c, "windows", OpeningKind::kWindow);
    if (windows.empty()) return;
    double maxd = c.Num("max_m");
    std::vector<int> targets = TargetItems(c, "targets", ctx, "");
    for (int t : targets) {
      int i = Root(ctx, t);
      if (!Movable(ctx, i)) continue;
      Poly fp = ctx.Footprint(t);
      double best = 1e9;
      Vec2 from, to;
      for (const Opening* w : windows) {
        Vec2 a = ctx.room.OpeningJamb(*w, false), b = ctx.room.OpeningJamb(*w, true);
        for (size_t k = 0; k < fp.size(); ++k) {
          Vec2 p, q;
          double d = SegmentSegmentDistance(fp[k], fp[(k + 1) % fp.size()], a, b, &p, &q);
          if (d < best) { best = d; from = p; to = q; }
        }
      }
      if (best <= maxd + kContactTolerance || (to - from).norm() < 1e-9) continue;
      Candidate cd = Make(ctx, i, (to - from).normalized() * (best - maxd + 0.02), "move " + ctx.Name(t) + " toward the nearest window");
      cd.group = ClusterGroup(ctx, i);
      out->push_back(cd);
    }
    // Window obstruction: blockers out of the 0.5 m band in front of each window.
    if (r.data.value("obstruction_ratio", 0.0) > c.Num("max_ratio") + 1e-9)
      for (const Opening* o : windows) {
        Poly band = FrontBox(ctx, *o, 0.5, o->width);
        for (const auto& name : r.offenders) {
          int i = Index(ctx, name);
          if (i < 0 || std::find(targets.begin(), targets.end(), i) != targets.end()) continue;
          if (ConvexPenetration<double>(band, ctx.Footprint(i)) <= kContactTolerance) continue;
          PushOut(ctx, Root(ctx, i), band, 0.0, "the daylight band of " + o->name, out);
        }
      }
  }

  void Glare(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    auto screens = TargetItems(c, "screen", ctx, "");
    double cone = c.Num("angle_deg");
    std::vector<const Opening*> windows = Openings(ctx, c, "windows", OpeningKind::kWindow);
    for (const auto& name : r.offenders) {
      int v = Index(ctx, name);
      if (v < 0) continue;
      Vec2 eye = ctx.layout.items[v].box.pose.center();
      Vec2 forward = BearingDir(ctx.layout.items[v].facing);
      Vec2 sc = Vec2::Zero();
      if (!screens.empty()) {
        for (int s : screens) sc += ctx.layout.items[s].box.pose.center();
        sc /= double(screens.size());
        if ((sc - eye).norm() > 1e-6) forward = (sc - eye).normalized();
      }
      // The window nearest the view axis (or its mirror, with a screen).
      double worst = 1e9, sign = 1;
      for (const Opening* w : windows)
        for (const Vec2& jamb : {ctx.room.OpeningJamb(*w, false), ctx.room.OpeningJamb(*w, true), ctx.room.OpeningCenter(*w)})
          for (double dirsign : screens.empty() ? std::vector<double>{1.0} : std::vector<double>{1.0, -1.0}) {
            Vec2 ray = dirsign * forward, to = jamb - eye;
            if (to.norm() < 1e-9) continue;
            double s = WrapSigned(DirToBearing(to) - DirToBearing(ray));
            if (std::fabs(s) < worst) { worst = std::fabs(s); sign = s >= 0 ? 1.0 : -1.0; }
          }
      if (worst >= cone) continue;
      double turn = -sign * std::min(45.0, cone - worst + 2.0);  // bearing change away from the window
      if (screens.empty()) {
        int i = Root(ctx, v);
        if (Movable(ctx, i)) out->push_back(Make(ctx, i, Vec2::Zero(), "rotate " + name + " to move the window out of its forward arc", std::round(turn)));
        continue;
      }
      for (int s : screens) {
        int i = Root(ctx, s);
        if (!Movable(ctx, i)) continue;
        Vec2 rel = ctx.layout.items[s].box.pose.center() - eye;
        Vec2 to = eye + rel.norm() * BearingDir(DirToBearing(rel) + turn);
        out->push_back(Make(ctx, i, to - (eye + rel), "swing " + ctx.Name(s) + " about the viewer to move the window out of the view", std::round(turn)));
      }
      int i = Root(ctx, v);
      if (Movable(ctx, i)) out->push_back(Make(ctx, i, Vec2::Zero(), "rotate " + name + " away from the window", std::round(turn)));
    }
  }

  void Heat(const CheckContext& ctx, const Constraint& c, const CheckResult& r, std::vector<Candidate>* out) const {
    double clearance = c.Num("clearance_m"), min_m = c.Num("min_m");
    std::vector<std::pair<Poly, double>> sources;  // polygon, required distance for targets
    for (const auto& h : ctx.room.heat_sources) {
      auto cs = h.footprint.Corners();
      sources.push_back({{cs[0], cs[1], cs[2], cs[3]}, 0});
    }
    std::vector<int> heat_items;
    for (const auto& g : ctx.layout.items) {
      const std::string& cat = ctx.scene.furniture[g.index].category;
      if (cat == "stove" || cat == "oven" || cat == "fireplace" || cat == "heater") heat_items.push_back(g.index);
    }
    std::vector<int> targets = TargetItems(c, "targets", ctx, "");
    for (const auto& name : r.offenders) {
      int i = Index(ctx, name);
      if (i < 0) continue;
      bool is_target = std::find(targets.begin(), targets.end(), i) != targets.end();
      Poly fp = ctx.Footprint(i);
      double best_margin = 1e9;
      Vec2 from, to;
      auto consider = [&](const Poly& src, double need) {
        Vec2 pa, pb;
        double d = ConvexConvexDistance(fp, src, &pa, &pb);
        if (d - need < best_margin) { best_margin = d - need; from = pa; to = pb; }
      };
      for (const auto& [poly, unused] : sources) {
        consider(poly, is_target ? std::max(min_m, clearance) : clearance);
      }
      if (is_target)
        for (int h : heat_items)
          if (h != i) consider(ctx.Footprint(h), min_m);
      if (best_margin >= -kContactTolerance) continue;
      Vec2 dir = from - to;
      if (dir.norm() < 1e-9) dir = Centroid(fp) - to;
      if (dir.norm() < 1e-9) continue;
      int m = Root(ctx, i);
      out->push_back(Make(ctx, m, dir.normalized() * (-best_margin + opt_.clearance_m), "move " + name + " away from the heat source"));
    }
  }
};

}  // namespace

std::unique_ptr<RepairPolicy> MakeScriptedPolicy(const ScriptedPolicyOptions& options) {
  return std::make_unique<ScriptedPolicy>(options);
}

}  // namespace f2s
