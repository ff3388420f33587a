#include "dsl/room.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "dsl/input_error.h"
#include "dsl/json_view.h"
#include "geometry/distance.h"

namespace f2s {

namespace {

std::string StructPtr(int i) { return "/room_structure/" + std::to_string(i); }
std::string ItemPtr(int i) { return "/furniture/" + std::to_string(i); }

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

WallInfo MakeWall(const StructureElement& e, int index) {
  WallInfo w;
  w.name = e.name;
  w.element = index;
  w.facing = *e.facing;
  Pose2<double> pose = PoseFromFacing(e.location.x(), e.location.z(), w.facing);
  w.normal = pose.front();
  w.u_axis = pose.right();
  w.thickness = e.dimensions.z();
  w.length = e.dimensions.x();
  Vec2 c(e.location.x(), e.location.z());
  w.inner_center = c + 0.5 * w.thickness * w.normal;
  w.start = w.inner_center - 0.5 * w.length * w.u_axis;
  w.end = w.inner_center + 0.5 * w.length * w.u_axis;
  w.bottom = e.location.y() - 0.5 * e.dimensions.y();
  w.top = e.location.y() + 0.5 * e.dimensions.y();
  return w;
}

// Corners of the inner-face chain: walls are chained end to start, each
// corner the intersection of consecutive inner-face lines, so walls drawn a
// little long or short give the same polygon.
std::vector<Vec2> ChainWalls(std::vector<WallInfo>* walls, const std::string& file) {
  size_t n = walls->size();
  std::vector<WallInfo> ordered;
  std::vector<bool> used(n, false);
  ordered.push_back((*walls)[0]);
  used[0] = true;
  for (size_t k = 1; k < n; ++k) {
    const Vec2& end = ordered.back().end;
    size_t best = n;
    double bd = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < n; ++j) {
      if (used[j]) continue;
      double d = ((*walls)[j].start - end).norm();
      if (d < bd) { bd = d; best = j; }
    }
    used[best] = true;
    ordered.push_back((*walls)[best]);
  }
  std::vector<Vec2> corners;
  for (size_t k = 0; k < n; ++k) {
    const WallInfo& a = ordered[k];
    const WallInfo& b = ordered[(k + 1) % n];
    Vec2 da = a.end - a.start, db = b.end - b.start;
    double den = Cross(da, db);
    if (std::fabs(den) < 1e-9 * da.norm() * db.norm()) {
      // Parallel: collinear continuation, or a jog drawn with both ends.
      if (std::fabs(Cross(da.normalized(), b.start - a.end)) < 1e-6) {
        corners.push_back(0.5 * (a.end + b.start));
      } else {
        corners.push_back(a.end);
        corners.push_back(b.start);
      }
      continue;
    }
    double t = Cross(b.start - a.start, db) / den;
    Vec2 p = a.start + t * da;
    // A corner far from both wall ends means the chain jumped across the room.
    double slack = std::max(1.0, 0.5 * std::max(a.length, b.length));
    if ((p - a.end).norm() > slack && (p - b.start).norm() > slack)
      throw InputError(file, StructPtr(b.element),
                       "walls \"" + a.name + "\" and \"" + b.name +
                           "\" do not meet (their inner faces cross far from both ends); check the walls' "
                           "locations, lengths and facings, or give floor.polygon");
    corners.push_back(p);
  }
  *walls = ordered;
  return corners;
}

}  // namespace

const Opening* RoomModel::FindOpening(const std::string& name) const {
  for (const auto& o : openings)
    if (o.name == name) return &o;
  return nullptr;
}

const Opening* RoomModel::Entry() const {
  auto passage = [](const Opening& o) { return o.kind == OpeningKind::kDoor || o.kind == OpeningKind::kOpening; };
  for (const auto& o : openings)
    if (passage(o) && o.main) return &o;
  for (const auto& o : openings)
    if (o.kind == OpeningKind::kDoor) return &o;
  for (const auto& o : openings)
    if (o.kind == OpeningKind::kOpening) return &o;
  return nullptr;
}

Vec2 RoomModel::OpeningCenter(const Opening& o) const {
  const WallInfo& w = walls[o.wall];
  return w.inner_center + o.u * w.u_axis;
}
Vec2 RoomModel::OpeningJamb(const Opening& o, bool plus_u) const {
  return OpeningCenter(o) + (plus_u ? 0.5 : -0.5) * o.width * walls[o.wall].u_axis;
}
Vec2 RoomModel::ApproachPoint(const Opening& o, double depth) const {
  return OpeningCenter(o) + depth * walls[o.wall].normal;
}
Box RoomModel::OpeningFrontBox(const Opening& o, double depth, double width) const {
  const WallInfo& w = walls[o.wall];
  Vec2 c = OpeningCenter(o) + 0.5 * depth * w.normal;
  return Box{PoseFromFacing(c.x(), c.y(), w.facing), 0.5 * width, 0.5 * depth};
}
Vec2 RoomModel::HingePoint(const Opening& o) const {
  // Hinge `left` is the left of a person inside facing the door: the -u jamb.
  return OpeningJamb(o, o.hinge == Hinge::kRight);
}

std::vector<Vec2> RoomModel::SwingSector(const Opening& o, int arc_segments) const {
  if (o.kind != OpeningKind::kDoor || o.swing != DoorSwing::kIn) return {};
  const WallInfo& w = walls[o.wall];
  Vec2 h = HingePoint(o);
  Vec2 closed = (o.hinge == Hinge::kLeft ? 1.0 : -1.0) * w.u_axis;  // leaf lies toward the far jamb
  Vec2 open = w.normal;
  std::vector<Vec2> poly{h};
  // Quarter disc from the closed leaf to the inward normal; the polygon
  // circumscribes the arc so the measured sector is never smaller than the true one.
  double r = o.width / std::cos(0.25 * kPi / arc_segments);
  poly.push_back(h + o.width * closed);
  for (int k = 0; k < arc_segments; ++k) {
    double t = (k + 0.5) / arc_segments * 0.5 * kPi;
    poly.push_back(h + r * (std::cos(t) * closed + std::sin(t) * open));
  }
  poly.push_back(h + o.width * open);
  return poly;
}

int RoomModel::NearestWall(const Vec2& p, double* distance) const {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < walls.size(); ++i) {
    double d = PointSegmentDistance(p, walls[i].start, walls[i].end);
    if (d < bd) { bd = d; best = int(i); }
  }
  if (distance) *distance = bd;
  return best;
}

RoomModel BuildRoom(const Scene& scene, const std::string& file) {
  RoomModel room;
  const StructureElement* floor = nullptr;
  int floor_index = -1;
  std::vector<WallInfo> walls;
  for (size_t i = 0; i < scene.structure.size(); ++i) {
    const auto& e = scene.structure[i];
    if (e.kind == StructureKind::kWall) walls.push_back(MakeWall(e, int(i)));
    if (e.kind == StructureKind::kFloor) { floor = &e; floor_index = int(i); }
    if (e.kind == StructureKind::kCeiling && e.location.y() > 0) room.ceiling_height = e.location.y();
  }
  bool has_ceiling = false;
  for (const auto& e : scene.structure) has_ceiling = has_ceiling || (e.kind == StructureKind::kCeiling && e.location.y() > 0);
  if (!has_ceiling && !walls.empty()) {
    double top = 0;
    for (const auto& w : walls) top = std::max(top, w.top);
    room.ceiling_height = top;
  }

  std::vector<Vec2> corners;
  if (floor && floor->polygon) {
    corners = *floor->polygon;
    room.walls = walls;
  } else if (walls.size() >= 3) {
    corners = ChainWalls(&walls, file);
    room.walls = walls;
  } else if (floor && floor->dimensions.x() > 0 && floor->dimensions.z() > 0) {
    double cx = floor->location.x(), cz = floor->location.z();
    double hw = 0.5 * floor->dimensions.x(), hd = 0.5 * floor->dimensions.z();
    corners = {{cx - hw, cz - hd}, {cx + hw, cz - hd}, {cx + hw, cz + hd}, {cx - hw, cz + hd}};
    room.walls = walls;
  } else {
    throw InputError(file, "/room_structure",
                     "cannot derive the floor: give at least 3 walls, floor.polygon, or floor dimensions");
  }
  room.floor = Polygon(corners);
  std::string problem = room.floor.SimplicityProblem();
  if (!problem.empty())
    throw InputError(file, floor && floor->polygon ? StructPtr(floor_index) + "/polygon" : "/room_structure",
                     problem);
  size_t reflex = room.floor.ReflexVertices().size();
  // Square corners or not: a trapezoid is a quadrilateral, not a rectangle.
  bool square = true;
  for (size_t k = 0; k < room.floor.size(); ++k) {
    const auto& v = room.floor.vertices();
    Vec2 a = v[(k + 1) % v.size()] - v[k], b = v[(k + 2) % v.size()] - v[(k + 1) % v.size()];
    square = square && std::fabs(a.normalized().dot(b.normalized())) < 1e-6;
  }
  room.shape = room.floor.size() == 4 && reflex == 0 ? (square ? "rectangle" : "quadrilateral")
               : room.floor.size() == 6 && reflex == 1 && square ? "L-shape"
                                                                 : "polygon";

  // Each wall's facing must point into the room.
  if (!(floor && floor->polygon)) {
    for (const auto& w : room.walls) {
      Vec2 probe = 0.5 * (w.start + w.end) + 0.05 * w.normal;
      if (!room.floor.Contains(probe))
        throw InputError(file, StructPtr(w.element) + "/facing",
                         "wall \"" + w.name + "\" faces out of the room (facing is the inward normal)");
    }
  }

  // Openings given as entries: each on the wall whose plane it sits on.
  auto assign_wall = [&](const StructureElement& e, int index) -> int {
    Vec2 p(e.location.x(), e.location.z());
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < room.walls.size(); ++i) {
      const auto& w = room.walls[i];
      const auto& we = scene.structure[w.element];
      Vec2 c(we.location.x(), we.location.z());
      double off = std::fabs((p - c).dot(w.normal));   // out of the wall plane
      double along = std::fabs((p - c).dot(w.u_axis)); // beyond the wall's ends
      double d = off + std::max(0.0, along - 0.5 * w.length);
      if (e.facing) {
        double diff = AngleDiffDeg(*e.facing, w.facing);
        if (diff > 45 && diff < 135) d += 10;  // facing across the wall: not this one
      }
      if (d < bd) { bd = d; best = int(i); }
    }
    if (best < 0 || bd > std::max(0.35, room.walls[best].thickness + 0.1))
      throw InputError(file, StructPtr(index) + "/location",
                       std::string(ToString(e.kind)) + " \"" + e.name + "\" does not sit on any wall's plane");
    return best;
  };
  for (size_t i = 0; i < scene.structure.size(); ++i) {
    const auto& e = scene.structure[i];
    if (e.kind != StructureKind::kDoor && e.kind != StructureKind::kWindow && e.kind != StructureKind::kOpening) continue;
    if (room.walls.empty())
      throw InputError(file, StructPtr(int(i)), "openings need walls to sit on");
    Opening o;
    o.name = e.name;
    o.kind = e.kind == StructureKind::kDoor ? OpeningKind::kDoor
             : e.kind == StructureKind::kWindow ? OpeningKind::kWindow
                                                : OpeningKind::kOpening;
    o.wall = assign_wall(e, int(i));
    const auto& w = room.walls[o.wall];
    const auto& we = scene.structure[w.element];
    o.u = (Vec2(e.location.x(), e.location.z()) - Vec2(we.location.x(), we.location.z())).dot(w.u_axis);
    o.width = e.dimensions.x();
    o.bottom = e.location.y() - 0.5 * e.dimensions.y();
    o.top = e.location.y() + 0.5 * e.dimensions.y();
    o.swing = o.kind == OpeningKind::kDoor ? e.EffectiveSwing() : DoorSwing::kNone;
    o.hinge = e.EffectiveHinge();
    o.main = e.main.value_or(false);
    if (std::fabs(o.u) > 0.5 * w.length + 0.01)
      throw InputError(file, StructPtr(int(i)) + "/location",
                       std::string(ToString(e.kind)) + " \"" + e.name + "\" lies beyond the ends of wall \"" + w.name + "\"");
    room.openings.push_back(o);
  }
  // Holes without an entry become openings of their own: reaching the floor,
  // a door (hinged, swinging in, as the paper assumes); otherwise a window.
  for (size_t wi = 0; wi < room.walls.size(); ++wi) {
    const auto& w = room.walls[wi];
    const auto& we = scene.structure[w.element];
    for (size_t h = 0; h < we.holes.size(); ++h) {
      const WallHole& hole = we.holes[h];
      std::string ptr = StructPtr(w.element) + "/holes/" + std::to_string(h);
      if (std::fabs(hole.u) + 0.5 * hole.width > 0.5 * w.length + 0.01)
        throw InputError(file, ptr, "hole extends beyond the ends of wall \"" + w.name + "\"");
      bool matched = false;
      for (const auto& o : room.openings)
        if (o.wall == int(wi) && std::fabs(o.u - hole.u) < 0.5 * std::max(o.width, hole.width)) matched = true;
      if (matched) continue;
      Opening o;
      o.name = w.name + "_hole" + std::to_string(h);
      o.wall = int(wi);
      o.u = hole.u;
      o.width = hole.width;
      double cy = we.location.y() + hole.v;
      o.bottom = cy - 0.5 * hole.height;
      o.top = cy + 0.5 * hole.height;
      o.kind = o.bottom <= w.bottom + 0.05 ? OpeningKind::kDoor : OpeningKind::kWindow;
      o.swing = o.kind == OpeningKind::kDoor ? DoorSwing::kIn : DoorSwing::kNone;
      o.from_hole_only = true;
      room.openings.push_back(o);
    }
  }
  // Without an explicit main door or open threshold (a window cannot be
  // one), the first door is the entry; with no door, the first threshold.
  for (auto& o : room.openings)
    if (o.kind == OpeningKind::kWindow) o.main = false;
  if (const Opening* entry = room.Entry()) room.openings[size_t(entry - room.openings.data())].main = true;

  for (size_t i = 0; i < scene.structure.size(); ++i) {
    const auto& e = scene.structure[i];
    if (e.kind != StructureKind::kVent && e.kind != StructureKind::kRadiator) continue;
    HeatSource hs;
    hs.name = e.name;
    hs.vent = e.kind == StructureKind::kVent;
    Vec2 p(e.location.x(), e.location.z());
    double facing = e.facing ? *e.facing : 180.0;
    if (!e.facing && !room.walls.empty()) facing = room.walls[room.NearestWall(p)].facing;
    hs.footprint = Box{PoseFromFacing(p.x(), p.y(), facing), 0.5 * e.dimensions.x(), 0.5 * e.dimensions.z()};
    hs.bottom = e.location.y() - 0.5 * e.dimensions.y();
    hs.top = e.location.y() + 0.5 * e.dimensions.y();
    room.heat_sources.push_back(hs);
  }
  return room;
}

void InferPlacements(Scene* scene, const RoomModel& room, const std::string& file) {
  for (size_t i = 0; i < scene->furniture.size(); ++i) {
    Item& it = scene->furniture[i];
    if (it.placement_given) {
      if (it.placement.kind == PlacementKind::kOn && scene->ItemIndex(it.placement.parent) < 0)
        throw InputError(file, ItemPtr(int(i)) + "/placement",
                         "placement names \"" + it.placement.parent + "\", which is not an item of this scene");
      if (it.placement.kind == PlacementKind::kOn && it.placement.parent == it.name)
        throw InputError(file, ItemPtr(int(i)) + "/placement", "an item cannot be placed on itself");
      continue;
    }
    const double tol = 0.02;
    if (std::fabs(it.bottom()) <= tol) { it.placement.kind = PlacementKind::kFloor; continue; }
    if (it.top() >= room.ceiling_height - tol && it.bottom() > tol) { it.placement.kind = PlacementKind::kCeiling; continue; }
    Vec2 c(it.location.x(), it.location.z());
    // Resting on another item's top, over its footprint: `on:` that item.
    bool on = false;
    for (const auto& other : scene->furniture) {
      if (&other == &it) continue;
      if (std::fabs(it.bottom() - other.top()) > tol) continue;
      Box ob{PoseFromFacing(other.location.x(), other.location.z(), other.facing), 0.5 * other.dimensions.x(),
             0.5 * other.dimensions.z()};
      if (PointBoxSignedDistance<double>(c, ob) <= 0) {
        it.placement.kind = PlacementKind::kOn;
        it.placement.parent = other.name;
        on = true;
        break;
      }
    }
    if (on) continue;
    Box b{PoseFromFacing(c.x(), c.y(), it.facing), 0.5 * it.dimensions.x(), 0.5 * it.dimensions.z()};
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& corner : b.Corners()) gap = std::min(gap, room.floor.BoundaryDistance(corner));
    it.placement.kind = gap <= 0.05 ? PlacementKind::kWall : PlacementKind::kFloor;
  }
  // Given `on:` placements must not loop (a on b on a); each item of a loop
  // finds itself within n steps (every parent exists by now). Parents are
  // looked up once: by name on every step, a 2,000-item stack took 11 s.
  const size_t n = scene->furniture.size();
  std::unordered_map<std::string, int> index;
  for (size_t i = 0; i < n; ++i) index.emplace(scene->furniture[i].name, int(i));
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    if (scene->furniture[i].placement.kind == PlacementKind::kOn) parent[i] = index.at(scene->furniture[i].placement.parent);
  // grounded[k]: the walk from k ends at an item that is on no other, so no
  // loop passes through k; every item of such a walk is marked, which keeps
  // the check linear whatever the order of the items.
  std::vector<bool> grounded(n, false);
  std::vector<int> path;
  for (size_t i = 0; i < n; ++i) {
    int cur = int(i);
    bool loops = false;
    path.assign(1, cur);
    for (size_t steps = 0; steps <= n && parent[cur] >= 0 && !grounded[cur]; ++steps) {
      cur = parent[cur];
      if (cur == int(i)) { loops = true; break; }
      path.push_back(cur);
    }
    if (!loops && (parent[cur] < 0 || grounded[cur]))
      for (int k : path) grounded[k] = true;
    if (loops) {
      std::string chain = scene->furniture[i].name;
      for (cur = parent[i];; cur = parent[cur]) {
        chain += " on " + scene->furniture[cur].name;
        if (cur == int(i)) break;
      }
      throw InputError(file, ItemPtr(int(i)) + "/placement", "placement cycle: " + chain);
    }
  }
}

void ValidateItemsAgainstRoom(const Scene& scene, const RoomModel& room, const std::string& file) {
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  double W = hi.x() - lo.x(), D = hi.y() - lo.y();
  double big = std::max(W, D), small = std::min(W, D);
  for (size_t i = 0; i < scene.furniture.size(); ++i) {
    const Item& it = scene.furniture[i];
    auto check_fit = [&](const Eigen::Vector3d& dims, const std::string& ptr, const std::string& what) {
      double a = std::max(dims.x(), dims.z()), b = std::min(dims.x(), dims.z());
      // Carver (1956): a p x q rectangle (p >= q) fits an A x B one (A >= B)
      // iff p <= A and q <= B, or p > A, q <= B and
      // ((A + B) / (p + q))^2 + ((A - B) / (p - q))^2 >= 2 (tilted).
      // The floor's bounding box is necessary room, the floor area too.
      bool fits_box = (a <= big + 1e-9 && b <= small + 1e-9) ||
                      (a > big && b <= small + 1e-9 && a - b > 1e-12 &&
                       std::pow((big + small) / (a + b), 2) + std::pow((big - small) / (a - b), 2) >= 2.0);
      if (a * b > room.floor.Area() + 1e-9 || !fits_box)
        throw InputError(file, ptr,
                         what + " footprint " + std::to_string(dims.x()).substr(0, 5) + " x " +
                             std::to_string(dims.z()).substr(0, 5) + " m cannot fit the room (floor " +
                             std::to_string(W).substr(0, 5) + " x " + std::to_string(D).substr(0, 5) + " m, " +
                             std::to_string(room.floor.Area()).substr(0, 6) + " m2)");
    };
    if (it.placement.kind != PlacementKind::kWall) check_fit(it.dimensions, ItemPtr(int(i)) + "/dimensions", "item \"" + it.name + "\":");
    for (const auto& [state, st] : it.states)
      if (st.dimensions && it.placement.kind != PlacementKind::kWall)
        check_fit(*st.dimensions, ItemPtr(int(i)) + "/states/" + EscapePointerToken(state) + "/dimensions",
                  "item \"" + it.name + "\" in state \"" + state + "\":");
  }
}

double RoomModel::RadiatorSetback(const WallInfo& w, const Box& box, double back_sign, double bottom, double top) const {
  // The item's back edge as an interval along the wall.
  Vec2 c0 = box.pose.ToWorld(-box.half_w, back_sign * box.half_d), c1 = box.pose.ToWorld(box.half_w, back_sign * box.half_d);
  double a0 = (c0 - w.start).dot(w.u_axis), a1 = (c1 - w.start).dot(w.u_axis);
  double lo = std::min(a0, a1), hi = std::max(a0, a1);
  double setback = 0;
  for (const HeatSource& h : heat_sources) {
    if (!h.SolidAcross(bottom, top)) continue;
    // On this wall: its box reaches the wall's face.
    double near = 1e9, far = -1e9, r0 = 1e9, r1 = -1e9;
    for (const Vec2& q : h.footprint.Corners()) {
      double off = (q - w.start).dot(w.normal), along = (q - w.start).dot(w.u_axis);
      near = std::min(near, off);
      far = std::max(far, off);
      r0 = std::min(r0, along);
      r1 = std::max(r1, along);
    }
    if (near > 0.02 || far <= 0 || std::min(hi, r1) - std::max(lo, r0) <= 0.01) continue;
    setback = std::max(setback, far);
  }
  return setback;
}

}  // namespace f2s
