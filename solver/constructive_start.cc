#include "solver/constructive_start.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/sat.h"
#include "solver/group_moves.h"
#include "solver/move_util.h"

namespace f2s {

namespace {

// Score weights, in metres of edge distance: what one metre farther from a
// related item costs against a wall's contact, an obstructed front, ...
constexpr double kWallContact = 0.6;   // per wall the footprint is flush with (two at most), full size
constexpr double kRelated = 1.0;       // per metre past a `near`'s max_m
constexpr double kAttraction = 0.3;    // per metre of edge distance to any related item
constexpr double kFacing = 0.8;        // times (1 - cos) of the front's angle off a `facing` target
constexpr double kFrontBlocked = 1.0;  // per access box of its own off the floor or on a placed item
constexpr double kReserved = 1.0;      // per access box of a placed item it stands in
constexpr double kWindow = 1.0;        // per window whose 0.3 m front it stands in, above the sill
constexpr double kEntryKeep = 0.5;     // per metre (per m2 of footprint) inside 1.2 m of the entry
constexpr double kStay = 0.05;         // per metre from the input position
constexpr double kNoise = 0.15;        // seeded, uniform in [0, kNoise)
constexpr double kMargin = 0.03;       // kept between footprints (the solve's T1 margin and more)

struct Relation {
  int other = -1;
  double max_m = -1;   // near: the upper bound; -1 when none
  bool face_other = false;  // this item's front turned to the other
};

// A box on one side of an item kept free for its use: a clearance_zone's,
// or 0.5 m before the front of an item with a front and none of its own.
struct AccessBox {
  Side side = Side::kFront;
  double depth = 0.5, width = 0;  // width 0: the side's length
  std::vector<int> allowed;       // items that may stand in it
};

Box Footprint(const Item& it, const Vec2& c, double facing) {
  return Box{PoseFromFacing(c.x(), c.y(), facing), 0.5 * it.dimensions.x(), 0.5 * it.dimensions.z()};
}

// Walls an edge of `box` lies flush with (within 3 cm, both ends of the edge).
int WallContacts(const Box& box, const RoomModel& room) {
  auto corners = BoxPolygon(box);
  int contacts = 0;
  for (const auto& w : room.walls) {
    int near = 0;
    for (const auto& p : corners) near += PointSegmentDistance(p, w.start, w.end) < 0.03;
    contacts += near >= 2;
  }
  return std::min(contacts, 2);
}

}  // namespace

Scene ConstructiveLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, std::mt19937* rng) {
  const int n = int(input.furniture.size());
  std::vector<int> movers;
  for (int i = 0; i < n; ++i)
    if (FloorMovable(input.furniture[i]) && input.furniture[i].category != "rug") movers.push_back(i);
  if (room.walls.empty() || movers.empty() || int(movers.size()) > kMaxConstructiveItems) return input;
  Scene scene = input;
  auto area = [&](int i) { return scene.furniture[i].dimensions.x() * scene.furniture[i].dimensions.z(); };
  double max_area = 0;
  for (int i : movers) max_area = std::max(max_area, area(i));

  // What each item relates to, and which walls it must stand against.
  std::vector<std::vector<Relation>> rel(n);
  std::map<int, std::set<std::string>> wall_only;  // item -> named walls (empty: any wall)
  for (const auto& c : set.constraints) {
    if (c.kind == "against_wall" && c.HasSel("targets")) {
      for (int i : ResolveItems(c.Sel("targets"), scene, set)) {
        auto& walls = wall_only[RootItem(scene, i)];
        if (!c.Str("wall").empty()) walls.insert(c.Str("wall"));
      }
    } else if ((c.kind == "near" || c.kind == "facing") && c.HasSel("a") && c.HasSel("b")) {
      for (int a : ResolveItems(c.Sel("a"), scene, set))
        for (int b : ResolveItems(c.Sel("b"), scene, set)) {
          a = RootItem(scene, a), b = RootItem(scene, b);
          if (a == b) continue;
          double max_m = c.kind == "near" && c.HasNum("max_m") ? c.Num("max_m") : -1;
          rel[a].push_back({b, max_m, c.kind == "facing"});
          rel[b].push_back({a, max_m, false});
        }
    }
  }
  // A group's members relate to its anchor (and it to them: its front
  // admits them) and are placed after it.
  std::vector<int> anchor_of(n, -1);
  for (const auto& g : MoveGroups(scene, set))
    for (size_t k = 1; k < g.size(); ++k) {
      anchor_of[g[k]] = g[0];
      rel[g[k]].push_back({g[0], -1, false});
      rel[g[0]].push_back({g[k], -1, false});
    }
  // Access boxes: the clearance zones, else the front; those of a default
  // front admit what the item relates to, a zone only what it allows (and
  // a no_overlap's tuck partners).
  std::vector<std::vector<AccessBox>> access(n);
  std::vector<std::vector<int>> tuck(n);
  for (const auto& c : set.constraints) {
    if (c.kind == "no_overlap")
      for (const auto& [a, b] : c.allow_pairs) {
        int ia = scene.ItemIndex(a), ib = scene.ItemIndex(b);
        if (ia >= 0 && ib >= 0) { tuck[ia].push_back(ib); tuck[ib].push_back(ia); }
      }
    if (c.kind != "clearance_zone" || !c.HasSel("targets") || !c.HasNum("depth_m")) continue;
    AccessBox box;
    box.side = SideNamed(c.Str("side", "front"));
    box.depth = c.Num("depth_m");
    box.width = c.HasNum("width_m") ? c.Num("width_m") : 0.0;
    if (c.HasSel("allow")) box.allowed = ResolveItems(c.Sel("allow"), scene, set);
    for (int t : ResolveItems(c.Sel("targets"), scene, set)) {
      AccessBox b = box;
      for (int j : tuck[RootItem(scene, t)]) b.allowed.push_back(j);
      access[RootItem(scene, t)].push_back(std::move(b));
    }
  }
  for (int i : movers) {
    if (!access[i].empty() || scene.furniture[i].orientation == Orientation::kSymmetric) continue;
    AccessBox front;
    for (const auto& r : rel[i]) front.allowed.push_back(r.other);
    for (int j : tuck[i]) front.allowed.push_back(j);
    access[i].push_back(std::move(front));
  }
  auto side_box = [](const Box& b, const AccessBox& a) { return SideBox(b, a.side, a.depth, a.width); };
  // A placed item's footprint, as a box and a polygon, and its access boxes'
  // polygons: fixed once it has its place, so taken once, not per candidate.
  std::vector<Box> placed_box(n);
  std::vector<std::vector<Vec2>> placed_poly(n);
  std::vector<std::vector<std::vector<Vec2>>> placed_access(n);
  auto settle = [&](int j) {
    const Item& o = scene.furniture[j];
    placed_box[j] = Footprint(o, Vec2(o.location.x(), o.location.z()), o.facing);
    placed_poly[j] = BoxPolygon(placed_box[j]);
    placed_access[j].clear();
    for (const auto& a : access[j]) placed_access[j].push_back(BoxPolygon(side_box(placed_box[j], a)));
  };
  // What a spot may not touch or stand in whatever is placed: radiators, the
  // windows' 0.3 m fronts (for items above the sill).
  std::vector<std::pair<const HeatSource*, std::vector<Vec2>>> radiators;
  for (const auto& h : room.heat_sources) radiators.emplace_back(&h, BoxPolygon(h.footprint));
  std::vector<std::pair<const Opening*, std::vector<Vec2>>> windows;
  for (const auto& o : room.openings)
    if (o.kind == OpeningKind::kWindow) windows.emplace_back(&o, BoxPolygon(room.OpeningFrontBox(o, 0.3, o.width)));
  // Low floor obstacles that have a place: what an access box must be free of.
  auto blocks = [&](int j, const std::vector<char>& placed) {
    const Item& o = scene.furniture[j];
    return placed[j] && o.placement.kind == PlacementKind::kFloor && o.category != "rug" && o.bottom() < 0.7;
  };

  std::vector<char> placed(n, 1);
  for (int i : movers) placed[i] = 0;
  for (int j = 0; j < n; ++j)
    if (placed[j]) settle(j);
  // Largest first; an item waits for its group's anchor.
  std::vector<int> order = movers;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area(a) > area(b); });
  const Opening* entry = room.Entry();
  const Vec2 entry_point = entry ? room.ApproachPoint(*entry, 0.6) : Vec2::Zero();
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);

  while (!order.empty()) {
    size_t pick = 0;
    while (pick < order.size() && anchor_of[order[pick]] >= 0 && !placed[anchor_of[order[pick]]]) ++pick;
    if (pick == order.size()) pick = 0;  // (a cycle cannot form: anchors are larger or declared)
    const int i = order[pick];
    order.erase(order.begin() + long(pick));
    const Item& it = scene.furniture[i];
    std::vector<int> unplaced;
    for (int j : movers)
      if (!placed[j] && j != i) unplaced.push_back(j);

    // Candidates: back to each wall at 10 cm steps (the ends included, so
    // corners are among them), and for items free of a wall, a seeded
    // sample of the floor at every quarter turn of the room's axes (the
    // solve turns them further where a `facing` asks).
    std::vector<std::pair<Vec2, double>> cands;
    auto wall_it = wall_only.find(i);
    for (const auto& w : room.walls) {
      if (wall_it != wall_only.end() && !wall_it->second.empty() && !wall_it->second.count(w.name)) continue;
      double half = 0.5 * it.dimensions.x();
      if (w.length < 2 * half + 0.02) continue;
      double u0 = -0.5 * w.length + half + 0.01, u1 = 0.5 * w.length - half - 0.01;
      int steps = std::min(60, std::max(1, int(std::ceil((u1 - u0) / 0.1))));
      for (int k = 0; k <= steps; ++k) {
        double u = u0 + (u1 - u0) * double(k) / steps;
        cands.emplace_back(w.inner_center + u * w.u_axis + (0.5 * it.dimensions.z() + 0.01) * w.normal, w.facing);
      }
    }
    if (wall_it == wall_only.end()) {
      const double axis = YawToFacing(NearestRoomAxis(room, FacingToYaw(it.facing)));
      for (int k = 0; k < 300; ++k) {
        Vec2 p(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
        if (!room.floor.Contains(p)) continue;
        for (int q = 0; q < 4; ++q) cands.emplace_back(p, NormalizeBearing(axis + 90.0 * q));
      }
    }

    double best_score = 1e18;
    Vec2 best_p;
    double best_f = 0;
    const Vec2 input_p(input.furniture[i].location.x(), input.furniture[i].location.z());
    for (const auto& [p, f] : cands) {
      if (!FitsIgnoring(scene, room, i, p, f, kMargin, unplaced)) continue;
      Box box = Footprint(it, p, f);
      auto poly = BoxPolygon(box);
      // A radiator under a window is in the way as much as any item.
      bool on_radiator = false;
      for (const auto& [h, hpoly] : radiators)
        on_radiator = on_radiator || (h->SolidAcross(it.bottom(), it.top()) && ConvexPenetration<double>(poly, hpoly) > -kMargin);
      if (on_radiator) continue;
      double score = -kWallContact * WallContacts(box, room) * (0.5 + area(i) / max_area);
      for (const auto& r : rel[i]) {
        if (!placed[r.other]) continue;
        const Item& o = scene.furniture[r.other];
        double d = ConvexConvexDistance(poly, placed_poly[r.other]);
        score += kAttraction * d;
        if (r.max_m >= 0) score += kRelated * std::max(0.0, d - r.max_m);
        if (r.face_other) {
          Vec2 to(o.location.x() - p.x(), o.location.z() - p.y());
          Vec2 front = box.pose.ToWorld(0.0, 1.0) - p;
          if (to.norm() > 1e-6) score += kFacing * (1.0 - front.dot(to) / to.norm());
        }
      }
      // Relations written the other way: a placed item whose front should turn to this one.
      for (int j = 0; j < n; ++j) {
        if (!placed[j] || j == i) continue;
        for (const auto& r : rel[j]) {
          if (r.other != i || !r.face_other) continue;
          const Vec2 oc = placed_box[j].pose.center(), to = p - oc, front = placed_box[j].pose.ToWorld(0.0, 1.0) - oc;
          if (to.norm() > 1e-6) score += kFacing * (1.0 - front.dot(to) / to.norm());
        }
      }
      for (const auto& a : access[i]) {
        Box zone = side_box(box, a);
        bool blocked = BoxOutsideBy(zone, room.floor, 0.02);
        auto zpoly = BoxPolygon(zone);
        for (int j = 0; j < n && !blocked; ++j)
          blocked = j != i && blocks(j, placed) && std::find(a.allowed.begin(), a.allowed.end(), j) == a.allowed.end() &&
                    ConvexPenetration<double>(zpoly, placed_poly[j]) > 0;
        if (blocked) score += kFrontBlocked;
      }
      for (int j = 0; j < n; ++j) {
        if (j == i || !placed[j] || access[j].empty()) continue;
        for (size_t k = 0; k < access[j].size(); ++k)
          if (std::find(access[j][k].allowed.begin(), access[j][k].allowed.end(), i) == access[j][k].allowed.end() &&
              ConvexPenetration<double>(poly, placed_access[j][k]) > 0)
            score += kReserved;
      }
      for (const auto& [o, wpoly] : windows)
        if (it.top() > o->sill() && it.bottom() < o->top && ConvexPenetration<double>(poly, wpoly) > 0) score += kWindow;
      if (entry) score += kEntryKeep * std::max(0.0, 1.2 - PointConvexDistance(entry_point, poly)) * std::max(1.0, area(i));
      score += kStay * (p - input_p).norm() + Uniform(rng, 0.0, kNoise);
      if (score < best_score) {
        best_score = score;
        best_p = p;
        best_f = f;
      }
    }
    if (best_score < 1e17) PlaceItem(&scene, i, best_p.x(), best_p.y(), best_f);
    placed[i] = 1;
    settle(i);
  }
  return scene;
}

}  // namespace f2s
