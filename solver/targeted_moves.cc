#include "solver/targeted_moves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "geometry/distance.h"
#include "geometry/pose.h"
#include "geometry/sat.h"
#include "solver/group_moves.h"
#include "solver/move_util.h"

namespace f2s {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bearing f turned square to the room when that stays within tol_deg of it:
// an askew sofa wastes the floor around it, and Ceres (which holds square
// items square) would not straighten it.
double SquareWithin(const RoomModel& room, double f, double tol_deg) {
  double axis = NormalizeBearing(YawToFacing(NearestRoomAxis(room, FacingToYaw(f))));
  return AngleDiffDeg(axis, f) <= tol_deg ? axis : f;
}

// The first item a selector list names (items only), or -1.
int FirstItem(const Scene& scene, const Constraint& c, const std::string& key) {
  if (!c.HasSel(key)) return -1;
  for (const auto& s : c.Sel(key))
    if (s.kind == SelectorKind::kItem) return scene.ItemIndex(s.name);
  return -1;
}

bool Names(const Constraint& c, const std::string& key, const std::string& name) {
  if (!c.HasSel(key)) return false;
  for (const auto& s : c.Sel(key))
    if (s.kind == SelectorKind::kItem && s.name == name) return true;
  return false;
}

// The gap a `near` constraint asks between a and b, if one does.
bool NearGap(const ConstraintSet& set, const std::string& a, const std::string& b, double* lo, double* hi) {
  for (const auto& c : set.constraints)
    if (c.kind == "near" && Names(c, "a", a) && Names(c, "b", b)) {
      *lo = c.HasNum("min_m") ? c.Num("min_m") : 0.0;
      *hi = c.HasNum("max_m") ? c.Num("max_m") : kInf;
      return true;
    }
  return false;
}
bool ShouldFace(const ConstraintSet& set, const std::string& a, const std::string& b) {
  for (const auto& c : set.constraints)
    if (c.kind == "facing" && Names(c, "a", a) && Names(c, "b", b)) return true;
  return false;
}

// Half the extent of item `it` at `facing` along the unit direction n.
double HalfExtent(const Item& it, double facing, const Vec2& n) {
  Pose2<double> p = PoseFromFacing(0, 0, facing);
  return std::fabs(n.dot(p.right())) * 0.5 * it.dimensions.x() + std::fabs(n.dot(p.front())) * 0.5 * it.dimensions.z();
}

// Puts a on one side of b (random side, random spot along it; the front of
// a directional b first when a is to face it) with an edge gap in [lo, hi],
// turned toward b when `face`; only where it fits.
bool PlaceBeside(Scene* scene, const RoomModel& room, int a, int b, double lo, double hi, bool face,
                 std::mt19937* rng) {
  const Item& B = scene->furniture[b];
  const Item& A = scene->furniture[a];
  Pose2<double> pb = PoseFromFacing(B.location.x(), B.location.z(), B.facing);
  double g_lo = lo + 0.02, g_hi = std::isfinite(hi) ? hi - 0.02 : lo + 0.5;
  if (g_hi < g_lo) g_lo = g_hi = std::isfinite(hi) ? 0.5 * (lo + hi) : lo;
  // A seat turned to a directional partner (a desk, a vanity) belongs at
  // its front, where it is used: tried there first.
  bool front_first = face && B.orientation == Orientation::kDirectional;
  for (int tries = 0; tries < 40; ++tries) {
    int side = front_first && tries < 20 ? 0 : UniformInt(rng, 4);  // front, back, right, left of b
    Vec2 n = side == 0 ? pb.front() : side == 1 ? Vec2(-pb.front()) : side == 2 ? pb.right() : Vec2(-pb.right());
    Vec2 t(-n.y(), n.x());
    double half_n = side < 2 ? 0.5 * B.dimensions.z() : 0.5 * B.dimensions.x();
    double half_t = side < 2 ? 0.5 * B.dimensions.x() : 0.5 * B.dimensions.z();
    double facing = face ? DirToBearing(-n) : A.facing;
    double g = Uniform(rng, g_lo, g_hi);
    double s = 0.8 * Uniform(rng, -half_t, half_t);
    Vec2 p = pb.center() + (half_n + std::max(0.0, g) + HalfExtent(A, facing, n)) * n + s * t;
    if (Fits(*scene, room, a, p, facing, 0.03, b)) {
      PlaceItem(scene, a, p.x(), p.y(), facing);
      return true;
    }
  }
  return false;
}

// A free spot within `radius` of the item's place (any quarter turn).
bool Nudge(Scene* scene, const RoomModel& room, int a, double radius, std::mt19937* rng) {
  const Item& A = scene->furniture[a];
  for (int tries = 0; tries < 40; ++tries) {
    double r = Uniform(rng, 0.2, radius), phi = Uniform(rng, 0, 2 * kPi);
    Vec2 p(A.location.x() + r * std::cos(phi), A.location.z() + r * std::sin(phi));
    double facing = A.orientation == Orientation::kSymmetric ? A.facing : A.facing + 90.0 * UniformInt(rng, 4);
    if (tries < 20) facing = A.facing;  // keep its turn first
    if (Fits(*scene, room, a, p, facing, 0.05)) {
      PlaceItem(scene, a, p.x(), p.y(), facing);
      return true;
    }
  }
  return false;
}

std::vector<Vec2> Footprint(const Item& it) {
  return BoxPolygon(Box{PoseFromFacing(it.location.x(), it.location.z(), it.facing), 0.5 * it.dimensions.x(),
                        0.5 * it.dimensions.z()});
}
Vec2 Centroid(const std::vector<Vec2>& p) {
  Vec2 c = Vec2::Zero();
  for (const auto& q : p) c += q;
  return c / double(std::max<size_t>(1, p.size()));
}

// Sets item a in front of b, turned to face it: on b's front axis, or slid
// across it as far as the facing bound allows (0.7 of it) when a does not
// fit on the axis; at the middle of a `viewing` range between them, else at
// its present distance (at least clear of b, at most 4 m), drawn in 0.25 m
// at a time until a stands on the floor. The members of the cluster a
// anchors that stand beside it (within 0.6 m: its coffee table, its rug)
// come along rigidly where they land on the floor; b and what stands by b
// (a screen's console) never. Overlaps are the next solve's; false when a
// fits nowhere.
bool SetInFrontOf(Scene* scene, const RoomModel& room, const ConstraintSet& set, const Constraint& facing_c, int a,
                  int b, int b_item) {
  const Item& A = scene->furniture[a];
  const Item& B = scene->furniture[b];
  if (A.fixed || A.placement.kind != PlacementKind::kFloor) return false;
  std::vector<int> group = {a};
  const std::vector<Vec2> fa = Footprint(A), fb = Footprint(B);
  for (const auto& g : MoveGroups(*scene, set))
    if (g[0] == a) {
      for (int i : g) {
        std::vector<Vec2> fi = Footprint(scene->furniture[i]);
        if (i != a && i != b && ConvexConvexDistance(fi, fa) <= 0.6 && ConvexConvexDistance(fi, fb) > 0.5)
          group.push_back(i);
      }
      break;
    }
  auto on_floor = [&](const Item& it) {
    for (const auto& q : Footprint(it))
      if (!room.floor.Contains(q)) return false;
    return true;
  };
  Pose2<double> pb = PoseFromFacing(B.location.x(), B.location.z(), B.facing);
  const double clear = 0.5 * B.dimensions.z() + 0.5 * A.dimensions.z() + 0.3;
  double d = (Vec2(A.location.x(), A.location.z()) - pb.center()).norm();
  for (const auto& c : set.constraints)
    if (c.kind == "viewing" && Names(c, "viewer", A.name) &&
        (Names(c, "screen", scene->furniture[b_item].name) || Names(c, "screen", B.name)))
      d = 0.5 * (c.Num("min_m") + c.Num("max_m"));
  d = std::clamp(d, clear, std::max(clear, 4.0));
  const double slide = std::tan(DegToRad(0.7 * facing_c.Num("angle_deg")));
  for (; d >= clear - 1e-9; d -= 0.25)
    for (double s : {0.0, 0.25, -0.25, 0.5, -0.5, 0.75, -0.75, 1.0, -1.0}) {
      if (std::fabs(s) > slide * d + 1e-9) continue;
      Vec2 p = pb.center() + d * pb.front() + s * pb.right();
      double f = SquareWithin(room, DirToBearing(pb.center() - p), 0.7 * facing_c.Num("angle_deg"));
      Scene trial = *scene;
      PlaceGroup(&trial, group, p.x(), p.y(), f);
      if (!on_floor(trial.furniture[a])) continue;
      // Members that would land off the floor stay where they were.
      for (size_t k = 1; k < group.size(); ++k)
        if (!on_floor(trial.furniture[group[k]])) {
          const Item& was = scene->furniture[group[k]];
          PlaceItem(&trial, group[k], was.location.x(), was.location.z(), was.facing);
        }
      *scene = std::move(trial);
      return true;
    }
  return false;
}

// Where on wall `wi` wall item i can hang clear of every opening at its
// heights, of the wall's ends and of the other wall items at its heights
// (2 cm kept): the centre position u along the wall nearest `prefer`.
bool SolidStretch(const Scene& scene, const RoomModel& room, int i, int wi, double prefer, double* u_out) {
  const Item& it = scene.furniture[i];
  const WallInfo& w = room.walls[wi];
  double half = 0.5 * it.dimensions.x() + 0.02;
  double lo = -0.5 * w.length + half, hi = 0.5 * w.length - half;
  if (lo > hi) return false;
  auto heights_meet = [&](double bottom, double top) { return std::min(it.top(), top) - std::max(it.bottom(), bottom) > 0; };
  std::vector<std::pair<double, double>> blocked;  // centre positions that do not fit
  for (const auto& o : room.openings)
    if (o.wall == wi && heights_meet(o.bottom, o.top))
      blocked.push_back({o.u - 0.5 * o.width - half, o.u + 0.5 * o.width + half});
  for (size_t j = 0; j < scene.furniture.size(); ++j) {
    const Item& o = scene.furniture[j];
    if (int(j) == i || o.placement.kind != PlacementKind::kWall || !heights_meet(o.bottom(), o.top())) continue;
    if (room.NearestWall(Vec2(o.location.x(), o.location.z())) != wi) continue;
    double c = (Vec2(o.location.x(), o.location.z()) - w.inner_center).dot(w.u_axis);
    blocked.push_back({c - 0.5 * o.dimensions.x() - half, c + 0.5 * o.dimensions.x() + half});
  }
  std::sort(blocked.begin(), blocked.end());
  bool found = false;
  double best = 0;
  auto consider = [&](double a, double b) {
    if (a > b) return;
    double u = std::clamp(prefer, a, b);
    if (!found || std::fabs(u - prefer) < std::fabs(best - prefer)) best = u;
    found = true;
  };
  double start = lo;
  for (const auto& [a, b] : blocked) {
    consider(start, std::min(a, hi));
    start = std::max(start, b);
  }
  consider(start, hi);
  *u_out = best;
  return found;
}

// The items of a failing result that the move may touch (roots of on: chains).
std::vector<int> OffenderItems(const Scene& scene, const CheckResult& r) {
  std::vector<int> out;
  for (const auto& name : r.offenders) {
    int i = scene.ItemIndex(name);
    if (i < 0) continue;
    i = RootItem(scene, i);
    if (FloorMovable(scene.furniture[i]) && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  return out;
}

// The movable floor items covering a path's `point:` end: footprint within
// half the path's width (+1 cm) of the point. No path reaches a point under
// a bed, and a nudge rarely takes the bed off it.
struct CoveredEnd {
  int item;
  Vec2 point;
};
std::vector<CoveredEnd> CoveredPointEnds(const Scene& scene, const Constraint& c) {
  std::vector<CoveredEnd> out;
  const double r = 0.5 * c.Num("min_width_m") + 0.01;
  for (const char* key : {"from", "to"}) {
    if (!c.HasSel(key)) continue;
    for (const auto& s : c.Sel(key)) {
      if (s.kind != SelectorKind::kPoint) continue;
      for (int i = 0; i < int(scene.furniture.size()); ++i) {
        const Item& it = scene.furniture[i];
        if (!FloorMovable(it) || it.category == "rug") continue;
        const Box footprint{PoseFromFacing(it.location.x(), it.location.z(), it.facing), 0.5 * it.dimensions.x(),
                            0.5 * it.dimensions.z()};
        if (PointBoxSignedDistance(s.point, footprint) < r) out.push_back({i, s.point});
      }
    }
  }
  return out;
}

}  // namespace

std::vector<Move> ProposeTargetedMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                                       const Evaluation& eval, int tier, std::mt19937* rng, int max_moves) {
  std::vector<const CheckResult*> failing;
  for (const auto& r : eval.results)
    if (r.tier == tier && r.fail()) failing.push_back(&r);
  std::vector<Move> moves;
  for (int attempt = 0; attempt < 4 * max_moves && int(moves.size()) < max_moves && !failing.empty(); ++attempt) {
    const CheckResult& r = *failing[UniformInt(rng, int(failing.size()))];
    const Constraint* c = nullptr;
    for (const auto& k : set.constraints)
      if (k.id == r.id) c = &k;
    if (!c) continue;
    Move m{"", scene};
    std::vector<int> who = OffenderItems(scene, r);
    const std::vector<CoveredEnd> covered =
        c->kind == "path_clearance" ? CoveredPointEnds(scene, *c) : std::vector<CoveredEnd>{};
    bool done = false;
    if (c->kind == "near" || c->kind == "facing" || c->kind == "cluster_coherent") {
      int b = -1;
      if (c->kind == "cluster_coherent") {
        // The cluster of the first offender that is one of its members.
        const Cluster* cl = nullptr;
        for (const auto& id : c->ClusterIds()) {
          const Cluster* k = set.FindCluster(id);
          if (!k || cl) continue;
          for (int i : who)
            if (std::find(k->members.begin(), k->members.end(), scene.furniture[i].name) != k->members.end()) cl = k;
        }
        if (cl) {
          b = scene.ItemIndex(cl->anchor);
          // Only the cluster's own members are brought in; foreign items between them are the nudge's.
          who.erase(std::remove_if(who.begin(), who.end(),
                                   [&](int i) {
                                     const auto& ms = cl->members;
                                     return std::find(ms.begin(), ms.end(), scene.furniture[i].name) == ms.end();
                                   }),
                    who.end());
        }
      } else {
        b = FirstItem(scene, *c, "b");
      }
      if (b < 0) continue;
      const int b_item = b;
      b = RootItem(scene, b);
      who.erase(std::remove(who.begin(), who.end(), b), who.end());
      if (who.empty()) continue;
      const std::string& bn = scene.furniture[b].name;
      const bool b_has_front = scene.furniture[b].orientation == Orientation::kDirectional;
      if (c->kind == "facing" && b_has_front && UniformInt(rng, 3) == 0) {
        // Set one offender in front of b, turned to it, with the members of
        // its cluster beside it (a sofa with its coffee table): a sofa
        // turned where it stands faces the screen from beside it, and its
        // table and its walkways are left behind.
        int a = who[UniformInt(rng, int(who.size()))];
        if (!SetInFrontOf(&m.scene, room, set, *c, a, b, b_item)) continue;
        m.description = "set " + scene.furniture[a].name + " in front of " + bn + " (" + r.id + ")";
        done = true;
      } else if (c->kind == "facing" && UniformInt(rng, 2) == 0) {
        // Turn one offender to face b where it stands.
        int a = who[UniformInt(rng, int(who.size()))];
        const Item& A = m.scene.furniture[a];
        const Item& B = m.scene.furniture[b];
        // Square to the room when that still faces b well inside the bound.
        double f = SquareWithin(room, DirToBearing(Vec2(B.location.x() - A.location.x(), B.location.z() - A.location.z())),
                                0.7 * c->Num("angle_deg"));
        PlaceItem(&m.scene, a, A.location.x(), A.location.z(), f);
        m.description = "turn " + scene.furniture[a].name + " to face " + bn;
        done = true;
      } else {
        // Bring one offender, or all of them, beside b.
        if (UniformInt(rng, 2) == 0) who = {who[UniformInt(rng, int(who.size()))]};
        int placed = 0;
        for (int a : who) {
          const std::string& an = scene.furniture[a].name;
          double lo = 0.05, hi = 0.6;
          if (!NearGap(set, an, bn, &lo, &hi) && c->kind == "near") {
            lo = c->HasNum("min_m") ? c->Num("min_m") : 0.0;
            hi = c->HasNum("max_m") ? c->Num("max_m") : kInf;
          }
          bool face = ShouldFace(set, an, bn);
          placed += PlaceBeside(&m.scene, room, a, b, lo, hi, face, rng);
        }
        if (!placed) continue;
        m.description = (who.size() == 1 ? "bring " + scene.furniture[who[0]].name : "gather " + std::to_string(placed) + " items") +
                        " beside " + bn + " (" + r.id + ")";
        done = true;
      }
    } else if (c->kind == "aligned") {
      int a = FirstItem(scene, *c, "a"), b = FirstItem(scene, *c, "b");
      if (a < 0 || b < 0) continue;
      a = RootItem(scene, a);
      if (!FloorMovable(scene.furniture[a])) continue;
      const std::string rel = c->Str("relation", "parallel");
      const Item& A = scene.furniture[a];
      double best = A.facing, err = 1e9;
      for (int k = 0; k < 4; ++k) {
        if ((rel == "parallel" && k % 2) || (rel == "perpendicular" && k % 2 == 0)) continue;
        double f = NormalizeBearing(scene.furniture[b].facing + 90.0 * k);
        if (AngleDiffDeg(f, A.facing) < err) { err = AngleDiffDeg(f, A.facing); best = f; }
      }
      PlaceItem(&m.scene, a, A.location.x(), A.location.z(), best);
      m.description = "align " + A.name + " with " + scene.furniture[b].name;
      done = true;
    } else if (c->kind == "clearance_zone" && r.data.contains("zones") && UniformInt(rng, 3) != 0) {
      // Clear one intruded zone: push an intruder straight out of it, or
      // (a wall in the way, or nothing movable) move the zone's item away.
      std::vector<const Json*> hit;
      for (const auto& z : r.data["zones"])
        if (z.value("intrusion_m", 0.0) > 1e-4) hit.push_back(&z);
      if (hit.empty()) continue;
      const Json& z = *hit[UniformInt(rng, int(hit.size()))];
      std::vector<Vec2> zone;
      for (const auto& q : z["box"]) zone.emplace_back(q[0].get<double>(), q[1].get<double>());
      int t = scene.ItemIndex(z["item"].get<std::string>());
      if (t < 0 || zone.size() < 3) continue;
      t = RootItem(scene, t);
      std::vector<int> intruders;
      for (int i : who)
        if (i != t && ConvexPenetration(zone, Footprint(scene.furniture[i])) > 1e-4) intruders.push_back(i);
      int a;
      Vec2 shift;
      if (!intruders.empty() && UniformInt(rng, 4) != 0) {
        a = intruders[UniformInt(rng, int(intruders.size()))];
        Vec2 out = ConvexSeparation(zone, Footprint(scene.furniture[a]));
        shift = out + 0.03 * out.normalized();  // 3 cm beyond contact
      } else {
        a = t;
        if (!FloorMovable(scene.furniture[a])) continue;
        Vec2 d = Centroid(Footprint(scene.furniture[t])) - Centroid(zone);
        if (d.norm() < 1e-9) continue;
        shift = d.normalized() * (z["intrusion_m"].get<double>() + 0.03);
      }
      const Item& A = scene.furniture[a];
      Vec2 p(A.location.x() + shift.x(), A.location.z() + shift.y());
      if (!Fits(m.scene, room, a, p, A.facing, 0.02)) continue;
      PlaceItem(&m.scene, a, p.x(), p.y(), A.facing);
      m.description = "clear " + r.id + " of " + (a == t ? "its wall: move " : "") + A.name;
      done = true;
    } else if (c->kind == "no_overlap" && r.data.contains("pairs") && UniformInt(rng, 3) != 0) {
      // Part one overlapping pair: the smaller movable item slides straight
      // out along the least-travel axis (a chair pulled out from under its table).
      const Json& pairs = r.data["pairs"];
      if (pairs.empty()) continue;
      const Json& pr = pairs[UniformInt(rng, int(pairs.size()))];
      int i = scene.ItemIndex(pr["a"].get<std::string>()), j = scene.ItemIndex(pr["b"].get<std::string>());
      if (i < 0 || j < 0) continue;
      i = RootItem(scene, i);
      j = RootItem(scene, j);
      const Item &I = scene.furniture[i], &J = scene.furniture[j];
      double ai = I.dimensions.x() * I.dimensions.z(), aj = J.dimensions.x() * J.dimensions.z();
      int a = (FloorMovable(I) && (ai <= aj || !FloorMovable(J))) ? i : j, b = a == i ? j : i;
      if (!FloorMovable(scene.furniture[a]) || a == b) continue;
      const Item& A = scene.furniture[a];
      std::vector<Vec2> fb = Footprint(scene.furniture[b]);
      Vec2 out = ConvexSeparation(fb, Footprint(A));
      if (out.norm() < 1e-9) continue;
      Vec2 shift = out + 0.02 * out.normalized();
      // A seat facing what it overlaps is pulled straight back instead, so
      // that it still faces it (the shortest way out is often sideways).
      Vec2 front = PoseFromFacing(0, 0, A.facing).front();
      Vec2 to_b(scene.furniture[b].location.x() - A.location.x(), scene.furniture[b].location.z() - A.location.z());
      if (A.orientation == Orientation::kDirectional && front.dot(to_b) > 0 && UniformInt(rng, 4) != 0) {
        auto apart = [&](double t) {
          Item moved = A;
          moved.location.x() -= t * front.x();
          moved.location.z() -= t * front.y();
          return ConvexPenetration(fb, Footprint(moved)) <= 0;
        };
        double lo = 0, hi = A.dimensions.z() + scene.furniture[b].dimensions.z() + scene.furniture[b].dimensions.x();
        if (!apart(hi)) continue;
        for (int step = 0; step < 30; ++step) (apart(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
        shift = -(hi + 0.02) * front;
      }
      Vec2 p(A.location.x() + shift.x(), A.location.z() + shift.y());
      if (!Fits(m.scene, room, a, p, A.facing, 0.01)) continue;
      PlaceItem(&m.scene, a, p.x(), p.y(), A.facing);
      m.description = "part " + A.name + " from " + scene.furniture[b].name + " (" + r.id + ")";
      done = true;
    } else if (!covered.empty() && UniformInt(rng, 2) == 0) {
      // Take the item off a path's point end (one time in two; the other
      // moves for the path's offenders the rest): the shortest of the four
      // shifts along its own axes that leave the point half the path's
      // width clear of it (one of the two shortest, at random).
      const CoveredEnd& e = covered[UniformInt(rng, int(covered.size()))];
      const Item& A = scene.furniture[e.item];
      const Pose2<double> pose = PoseFromFacing(A.location.x(), A.location.z(), A.facing);
      const Vec2 local = pose.ToLocal(e.point);
      const double clear = 0.5 * c->Num("min_width_m") + 0.01;
      const double hw = 0.5 * A.dimensions.x() + clear, hd = 0.5 * A.dimensions.z() + clear;
      std::vector<Vec2> shifts = {{local.x() - hw, 0}, {local.x() + hw, 0}, {0, local.y() - hd}, {0, local.y() + hd}};
      std::sort(shifts.begin(), shifts.end(), [](const Vec2& a, const Vec2& b) { return a.norm() < b.norm(); });
      if (UniformInt(rng, 2) == 1) std::swap(shifts[0], shifts[1]);
      for (const Vec2& d : shifts) {
        Vec2 p = pose.ToWorld(d.x(), d.y());
        if (!Fits(m.scene, room, e.item, p, A.facing, 0.01)) continue;
        PlaceItem(&m.scene, e.item, p.x(), p.y(), A.facing);
        m.description = "take " + A.name + " off the end of " + r.id;
        done = true;
        break;
      }
    } else if (c->kind == "navigable" && r.data.contains("pockets") && r.data["pockets"].size() > 0 &&
               UniformInt(rng, 2) == 0) {
      // Close a pocket instead of opening it: an item it borders slid into
      // it, 5 cm at a time, as far as it fits (a sofa pushed back to the
      // wall leaves no strip behind it).
      const Json& pockets = r.data["pockets"];
      const Json& pk = pockets[UniformInt(rng, 2) == 0 ? 0 : UniformInt(rng, int(pockets.size()))];
      const Json& items = pk["items"];
      if (items.empty()) continue;
      int a = scene.ItemIndex(items[UniformInt(rng, int(items.size()))].get<std::string>());
      if (a < 0) continue;
      a = RootItem(scene, a);
      if (!FloorMovable(scene.furniture[a])) continue;
      const Item& A = scene.furniture[a];
      Vec2 at(A.location.x(), A.location.z());
      Vec2 to = Vec2(pk["witness"][0].get<double>(), pk["witness"][1].get<double>()) - at;
      if (to.norm() < 1e-9) continue;
      Vec2 p = at;
      for (double t = 0.05; t <= to.norm() + 1e-9; t += 0.05) {
        Vec2 q = at + t * to.normalized();
        if (!Fits(m.scene, room, a, q, A.facing, 0.01)) break;
        p = q;
      }
      if ((p - at).norm() < 0.04) continue;
      PlaceItem(&m.scene, a, p.x(), p.y(), A.facing);
      m.description = "close the pocket behind " + A.name + " (" + r.id + ")";
      done = true;
    } else if ((c->kind == "reachable" || c->kind == "navigable") && r.data.contains("bottleneck") &&
               r.data["blockers"].size() > 0 && UniformInt(rng, 3) != 0) {
      // Widen the way to the cut-off items (or pocket) where it narrows: a blocker at the
      // bottleneck pushed straight away from it, 10 to 40 cm.
      const Json& bl = r.data["blockers"];
      int a = scene.ItemIndex(bl[UniformInt(rng, int(bl.size()))].get<std::string>());
      if (a < 0) continue;
      a = RootItem(scene, a);
      if (!FloorMovable(scene.furniture[a])) continue;
      const Item& A = scene.furniture[a];
      Vec2 neck(r.data["bottleneck"][0].get<double>(), r.data["bottleneck"][1].get<double>());
      Vec2 away = Centroid(Footprint(A)) - neck;
      if (away.norm() < 1e-9) continue;
      double step = Uniform(rng, 0.1, 0.4);
      Vec2 p = Vec2(A.location.x(), A.location.z()) + step * away.normalized();
      if (!Fits(m.scene, room, a, p, A.facing, 0.01)) continue;
      PlaceItem(&m.scene, a, p.x(), p.y(), A.facing);
      m.description = "widen the way past " + A.name + " (" + r.id + ")";
      done = true;
    } else if (c->kind == "wall_mount_solid") {
      // A wall item over an opening slid along its wall to the nearest solid
      // stretch, or (one time in three, or when its own wall has none) to a
      // solid stretch of another wall.
      std::vector<int> hung;
      for (const auto& name : r.offenders) {
        int i = scene.ItemIndex(name);
        if (i >= 0 && !scene.furniture[i].fixed && scene.furniture[i].placement.kind == PlacementKind::kWall) hung.push_back(i);
      }
      if (hung.empty() || room.walls.empty()) continue;
      // One of them, or all at once (the check fails while any is left).
      if (hung.size() > 1 && UniformInt(rng, 2) == 0) hung = {hung[UniformInt(rng, int(hung.size()))]};
      std::string names;
      for (int a : hung) {
        const Item& A = m.scene.furniture[a];
        Vec2 p(A.location.x(), A.location.z());
        int own = room.NearestWall(p);
        // Its own wall near where it hangs, else a random spot of a random wall.
        auto try_wall = [&](int wi, double* u) {
          const WallInfo& w = room.walls[wi];
          double prefer = wi == own ? (p - w.inner_center).dot(w.u_axis) : Uniform(rng, -0.5 * w.length, 0.5 * w.length);
          return SolidStretch(m.scene, room, a, wi, prefer, u);
        };
        int wi = own < 0 || UniformInt(rng, 3) == 0 ? UniformInt(rng, int(room.walls.size())) : own;
        double u;
        if (!try_wall(wi, &u) && !try_wall(wi = UniformInt(rng, int(room.walls.size())), &u)) continue;
        const WallInfo* w = &room.walls[wi];
        Vec2 q = w->inner_center + u * w->u_axis + (0.5 * A.dimensions.z() + 0.005) * w->normal;
        names += (names.empty() ? "" : ", ") + A.name + " on " + w->name;
        PlaceItem(&m.scene, a, q.x(), q.y(), w->facing);
      }
      if (names.empty()) continue;
      m.description = "hang " + names + " (solid wall, " + r.id + ")";
      done = true;
    } else if (c->kind == "reach" && r.data.contains("items")) {
      // Heights are not solver variables: hang every wall item out of reach
      // (or carrying an on: item out of reach) back within it, as far as
      // its height allows, kept between the floor and the ceiling.
      const double low = r.data["reach_low_m"].get<double>(), high = r.data["reach_high_m"].get<double>();
      const std::string range = c->Str("range", "top");
      std::string names;
      std::set<int> lifted;
      for (const auto& part : r.data["items"]) {
        int i = scene.ItemIndex(part["item"].get<std::string>());
        if (i < 0) continue;
        const int root = RootItem(m.scene, i);
        const Item& R = m.scene.furniture[root];
        if (R.fixed || R.placement.kind != PlacementKind::kWall || lifted.count(root)) continue;
        double bottom = part["bottom_m"].get<double>(), top = part["top_m"].get<double>();
        double dy = 0;
        if ((range == "top" || range == "both") && top > high) dy = high - 0.01 - top;
        if ((range == "bottom" || range == "both") && bottom + dy < low) dy = low + 0.01 - bottom;
        // Never through the floor or the ceiling (the root's own extent).
        const double down = -R.bottom(), up = room.ceiling_height - R.top();
        if (down > up) continue;
        dy = std::clamp(dy, down, up);
        if (std::fabs(dy) < 1e-4) continue;
        LiftItem(&m.scene, root, dy);
        lifted.insert(root);
        names += (names.empty() ? "" : ", ") + R.name + (dy > 0 ? " up " : " down ") + std::to_string(int(std::lround(std::fabs(dy) * 100))) + " cm";
      }
      if (names.empty()) continue;
      m.description = "hang " + names + " (" + r.id + ")";
      done = true;
    } else if (c->kind == "door_approach_clear" && !who.empty() && UniformInt(rng, 3) != 0) {
      // Push an intruder straight out of the approach box it sits in.
      int a = who[UniformInt(rng, int(who.size()))];
      const Item& A = scene.furniture[a];
      std::vector<Vec2> fp = Footprint(A);
      Vec2 shift = Vec2::Zero();
      for (const auto& o : room.openings) {
        if (o.kind != OpeningKind::kDoor) continue;
        if (c->HasSel("doors") && std::none_of(c->Sel("doors").begin(), c->Sel("doors").end(),
                                               [&](const Selector& d) { return d.name == o.name; }))
          continue;
        double width = c->HasNum("width_m") ? c->Num("width_m") : o.width;
        std::vector<Vec2> box = BoxPolygon(room.OpeningFrontBox(o, c->Num("depth_m"), width));
        if (ConvexPenetration(box, fp) <= 1e-4) continue;
        Vec2 out = ConvexSeparation(box, fp);
        shift = out + 0.03 * out.normalized();
        break;
      }
      if (shift.norm() < 1e-9) continue;
      Vec2 p(A.location.x() + shift.x(), A.location.z() + shift.y());
      if (!Fits(m.scene, room, a, p, A.facing, 0.01)) continue;
      PlaceItem(&m.scene, a, p.x(), p.y(), A.facing);
      m.description = "clear the way in from the door of " + A.name + " (" + r.id + ")";
      done = true;
    } else if (!who.empty()) {
      // A path's bottleneck, a clearance zone, a door or window: move one
      // offender out of the way to a free spot nearby.
      int a = who[UniformInt(rng, int(who.size()))];
      if (!Nudge(&m.scene, room, a, 2.0, rng)) continue;
      m.description = "nudge " + scene.furniture[a].name + " (" + r.id + ")";
      done = true;
    }
    if (done) moves.push_back(std::move(m));
  }
  return moves;
}

}  // namespace f2s
