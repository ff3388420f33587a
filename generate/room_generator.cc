#include "generate/room_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "dsl/input_error.h"
#include "dsl/scene_io.h"

namespace f2s {

namespace {

using OJson = nlohmann::ordered_json;

// ---------------------------------------------------------------------------
// Randomness: std::mt19937's raw 32-bit output only.

class Rng {
 public:
  explicit Rng(std::uint32_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 53 random bits.
  double Uniform() {
    std::uint64_t a = engine_() >> 5;  // 27 bits
    std::uint64_t b = engine_() >> 6;  // 26 bits
    return (double(a) * 67108864.0 + double(b)) / 9007199254740992.0;
  }
  double Range(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [0, n), by rejection (no modulo bias).
  int Int(int n) {
    if (n <= 1) return 0;
    const std::uint64_t span = 4294967296ull;
    const std::uint64_t limit = span - span % std::uint64_t(n);
    std::uint64_t r;
    do r = engine_(); while (r >= limit);
    return int(r % std::uint64_t(n));
  }
  bool Chance(double p) { return Uniform() < p; }

 private:
  std::mt19937 engine_;
};

// Rounds to 0.1 mm so files carry no float noise (and no "-0").
double R(double v) {
  double r = std::round(v * 1e4) / 1e4;
  return r == 0 ? 0.0 : r;
}
OJson Vec3(double x, double y, double z) { return OJson::array({R(x), R(y), R(z)}); }
std::string PointSelector(double x, double z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "point:[%.3f, %.3f]", R(x), R(z));
  return buf;
}

// ---------------------------------------------------------------------------
// Room geometry: the inner-face polygon, clockwise seen from above (north up),
// one wall per edge; each wall runs from its -u end to its +u end.

struct Wall {
  std::string name;
  double px = 0, pz = 0, qx = 0, qz = 0;  // inner-face ends
  double length = 0;                       // inner-face length
  double ux = 0, uz = 0, nx = 0, nz = 0;   // +u and the inward normal
  int facing = 0;
  double thickness = 0;
  std::vector<std::pair<double, double>> used;  // occupied u intervals
  OJson holes = OJson::array();

  double MidX() const { return 0.5 * (px + qx); }
  double MidZ() const { return 0.5 * (pz + qz); }
  // A point on the inner face at u (from the wall centre), `inset` into the room.
  double InnerX(double u, double inset) const { return MidX() + u * ux + inset * nx; }
  double InnerZ(double u, double inset) const { return MidZ() + u * uz + inset * nz; }
  // The wall's centre plane (where openings sit).
  double PlaneX(double u) const { return MidX() - 0.5 * thickness * nx + u * ux; }
  double PlaneZ(double u) const { return MidZ() - 0.5 * thickness * nz + u * uz; }
};

int BearingOf(double nx, double nz) {
  // Compass bearing of a direction in world (x, z): 0 north (-Z), 90 east (+X).
  double deg = std::atan2(nx, -nz) * 180.0 / 3.14159265358979323846;
  int b = int(std::lround(deg)) % 360;
  return b < 0 ? b + 360 : b;
}

std::vector<Wall> MakeWalls(const std::vector<std::pair<double, double>>& corners, double thickness) {
  static const std::map<int, std::string> kDir = {{180, "n"}, {270, "e"}, {0, "s"}, {90, "w"}};
  std::map<std::string, int> seen;
  std::vector<Wall> walls;
  for (size_t i = 0; i < corners.size(); ++i) {
    const auto& p = corners[i];
    const auto& q = corners[(i + 1) % corners.size()];
    Wall w;
    w.px = p.first, w.pz = p.second, w.qx = q.first, w.qz = q.second;
    w.length = std::hypot(q.first - p.first, q.second - p.second);
    w.ux = (q.first - p.first) / w.length;
    w.uz = (q.second - p.second) / w.length;
    w.nx = -w.uz;
    w.nz = w.ux;
    w.facing = BearingOf(w.nx, w.nz);
    w.thickness = thickness;
    std::string dir = kDir.count(w.facing) ? kDir.at(w.facing) : std::to_string(w.facing);
    int k = ++seen[dir];
    w.name = "wall_" + dir + (k > 1 ? "_" + std::to_string(k) : "");
    walls.push_back(w);
  }
  return walls;
}

double PolygonArea(const std::vector<std::pair<double, double>>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& s = p[i];
    const auto& t = p[(i + 1) % p.size()];
    a += s.first * t.second - t.first * s.second;
  }
  return std::fabs(0.5 * a);
}

// Picks a free span of `width` on some wall at least `margin` from its ends
// and from other openings; returns the wall index and u, or -1.
int PlaceOnWall(Rng& rng, std::vector<Wall>& walls, double width, double margin, double* u_out,
                int only_wall = -1) {
  for (int attempt = 0; attempt < 60; ++attempt) {
    int wi = only_wall >= 0 ? only_wall : rng.Int(int(walls.size()));
    Wall& w = walls[wi];
    double half = 0.5 * w.length - margin - 0.5 * width;
    if (half <= 0) continue;
    double u = rng.Range(-half, half);
    bool free = true;
    for (const auto& [a, b] : w.used)
      if (u + 0.5 * width + margin > a && u - 0.5 * width - margin < b) free = false;
    if (!free) continue;
    w.used.emplace_back(u - 0.5 * width, u + 0.5 * width);
    *u_out = u;
    return wi;
  }
  return -1;
}

// ---------------------------------------------------------------------------
// Furniture: templates and functional groups.

enum class Role { kSeat, kTable, kDesk, kStorage, kBed, kSmall, kRug, kWall, kScreen };

struct Template {
  const char* base;
  const char* category;
  const char* orientation;
  double w, h, d;
  Role role;
};

const Template kSofa{"sofa", "sofa", "directional", 2.0, 0.85, 0.9, Role::kSeat};
const Template kArmchair{"armchair", "chair", "directional", 0.8, 0.9, 0.8, Role::kSeat};
const Template kCoffeeTable{"coffee_table", "table", "axial", 1.1, 0.42, 0.6, Role::kTable};
const Template kSideTable{"side_table", "table", "symmetric", 0.45, 0.55, 0.45, Role::kSmall};
const Template kLoungeRug{"rug", "rug", "axial", 2.0, 0.01, 1.4, Role::kRug};
const Template kTv{"tv", "screen", "directional", 1.2, 0.7, 0.06, Role::kScreen};
const Template kDiningTable{"dining_table", "table", "axial", 1.6, 0.75, 0.9, Role::kTable};
const Template kDiningChair{"dining_chair", "chair", "directional", 0.45, 0.9, 0.5, Role::kSeat};
const Template kDesk{"desk", "desk", "directional", 1.2, 0.75, 0.6, Role::kDesk};
const Template kOfficeChair{"office_chair", "chair", "directional", 0.6, 1.0, 0.6, Role::kSeat};
const Template kBed{"bed", "bed", "directional", 1.4, 0.55, 2.0, Role::kBed};
const Template kNightstand{"nightstand", "storage", "directional", 0.45, 0.55, 0.4, Role::kSmall};
const Template kStorage[] = {
    {"bookshelf", "storage", "directional", 0.9, 1.8, 0.35, Role::kStorage},
    {"cabinet", "storage", "directional", 1.0, 0.9, 0.45, Role::kStorage},
    {"dresser", "storage", "directional", 1.2, 0.85, 0.5, Role::kStorage},
    {"wardrobe", "storage", "directional", 1.0, 1.8, 0.6, Role::kStorage},
    {"media_console", "storage", "directional", 1.6, 0.5, 0.4, Role::kStorage},
};
const Template kDecor[] = {
    {"plant", "plant", "symmetric", 0.45, 1.2, 0.45, Role::kSmall},
    {"floor_lamp", "lamp", "symmetric", 0.4, 1.6, 0.4, Role::kSmall},
    {"ottoman", "ottoman", "symmetric", 0.6, 0.45, 0.6, Role::kSmall},
    {"bench", "bench", "directional", 1.2, 0.45, 0.4, Role::kSmall},
};
const Template kWallPieces[] = {
    {"mirror", "mirror", "directional", 0.8, 1.0, 0.04, Role::kWall},
    {"wall_shelf", "storage", "directional", 1.0, 0.3, 0.25, Role::kWall},
};

enum class GroupKind { kLounge, kDining, kWork, kSleep, kStorage, kDecor, kWall };

struct Piece {
  const Template* t;
  int group;
};

struct Group {
  GroupKind kind;
  std::vector<int> items;  // indices into the item list; items[0] is the anchor
};

struct ItemOut {
  std::string name;
  const Template* t;
  int group;
  double x = 0, z = 0, bottom = 0;
  int facing = 0;
  bool wall = false;
};

bool IsFloor(const Template* t) { return t->role != Role::kWall && t->role != Role::kScreen; }

// Group compositions; the last group is cut short so the total is exactly N.
std::vector<const Template*> Compose(GroupKind kind, Rng& rng) {
  switch (kind) {
    case GroupKind::kLounge: {
      std::vector<const Template*> v{&kSofa, &kCoffeeTable, &kArmchair};
      if (rng.Chance(0.6)) v.push_back(&kSideTable);
      if (rng.Chance(0.5)) v.push_back(&kTv);
      if (rng.Chance(0.4)) v.push_back(&kLoungeRug);
      return v;
    }
    case GroupKind::kDining: {
      std::vector<const Template*> v{&kDiningTable};
      int chairs = 2 + rng.Int(3);
      for (int i = 0; i < chairs; ++i) v.push_back(&kDiningChair);
      return v;
    }
    case GroupKind::kWork: return {&kDesk, &kOfficeChair};
    case GroupKind::kSleep: {
      std::vector<const Template*> v{&kBed, &kNightstand};
      if (rng.Chance(0.5)) v.push_back(&kNightstand);
      return v;
    }
    case GroupKind::kStorage: return {&kStorage[rng.Int(5)]};
    case GroupKind::kDecor: return {&kDecor[rng.Int(4)]};
    case GroupKind::kWall: return {&kWallPieces[rng.Int(2)]};
  }
  return {};
}

GroupKind PickGroup(Rng& rng, int index) {
  // The first groups give every case something to constrain.
  static const GroupKind kFirst[] = {GroupKind::kLounge, GroupKind::kWork, GroupKind::kStorage, GroupKind::kDining};
  if (index < 4) return kFirst[index];
  static const std::pair<GroupKind, int> kWeights[] = {
      {GroupKind::kLounge, 2}, {GroupKind::kDining, 2}, {GroupKind::kWork, 2}, {GroupKind::kSleep, 1},
      {GroupKind::kStorage, 3}, {GroupKind::kDecor, 2}, {GroupKind::kWall, 1}};
  int total = 0;
  for (const auto& w : kWeights) total += w.second;
  int r = rng.Int(total);
  for (const auto& w : kWeights) {
    if (r < w.second) return w.first;
    r -= w.second;
  }
  return GroupKind::kDecor;
}

// ---------------------------------------------------------------------------
// Constraint helpers.

OJson Con(const std::string& id, const std::string& criterion, const std::string& kind, const std::string& rule,
          const std::string& if_fail, OJson params = OJson::object()) {
  OJson c = OJson::object();
  c["id"] = id;
  c["criterion"] = criterion;
  c["kind"] = kind;
  for (auto it = params.begin(); it != params.end(); ++it) c[it.key()] = it.value();
  c["rule"] = rule;
  c["if_fail"] = if_fail;
  return c;
}

OJson Names(const std::vector<int>& idx, const std::vector<ItemOut>& items) {
  OJson a = OJson::array();
  for (int i : idx) a.push_back(items[i].name);
  return a;
}

}  // namespace

GeneratedCase GenerateRoom(const GenerateOptions& o) {
  if (o.items < 1 || o.items > 5000) throw std::invalid_argument("items must be between 1 and 5000");
  if (o.shape != "rect" && o.shape != "L") throw std::invalid_argument("shape must be \"rect\" or \"L\"");
  Rng rng(o.seed);

  // 1. Items, in functional groups.
  std::vector<Group> groups;
  std::vector<ItemOut> items;
  std::map<std::string, int> base_count;
  for (int gi = 0; int(items.size()) < o.items; ++gi) {
    Group g;
    g.kind = PickGroup(rng, gi);
    for (const Template* t : Compose(g.kind, rng)) {
      if (int(items.size()) >= o.items) break;
      ItemOut it;
      it.t = t;
      it.group = int(groups.size());
      it.name = std::string(t->base) + "_" + std::to_string(++base_count[t->base]);
      it.wall = !IsFloor(t);
      g.items.push_back(int(items.size()));
      items.push_back(it);
    }
    groups.push_back(g);
  }

  // 2. A room of the right size: floor area 2.5-3x the footprint of the floor items (rugs aside).
  double footprint = 0, big = 0, big_min = 0;
  for (const auto& it : items) {
    if (!IsFloor(it.t)) continue;
    big = std::max(big, std::max(it.t->w, it.t->d));
    big_min = std::max(big_min, std::min(it.t->w, it.t->d));
    if (it.t->role != Role::kRug) footprint += it.t->w * it.t->d;
  }
  double factor = rng.Range(2.5, 3.0);
  double area = std::max(footprint * factor, 7.5);
  double aspect = rng.Range(1.0, 1.5);
  double min_side = std::max(big + 0.8, 2.4);
  const double thickness = R(rng.Range(0.1, 0.2));
  const double height = R(rng.Range(2.5, 2.8));
  std::vector<std::pair<double, double>> corners;
  if (o.shape == "rect") {
    double W = std::sqrt(area * aspect), D = area / W;
    if (D < min_side) { D = min_side; W = std::max(area / D, min_side); }
    W = R(W), D = R(D);
    corners = {{-W / 2, -D / 2}, {W / 2, -D / 2}, {W / 2, D / 2}, {-W / 2, D / 2}};
  } else {
    double fx = rng.Range(0.35, 0.5), fz = rng.Range(0.35, 0.5);
    int notch = rng.Int(4);  // 0 NE, 1 SE, 2 SW, 3 NW
    double bbox = area / (1.0 - fx * fz);
    double W = std::sqrt(bbox * aspect), D = bbox / W;
    // Both legs must take the largest item across.
    double leg = big_min + 0.8;
    if (W * (1 - fx) < std::max(leg, min_side * 0.5)) W = std::max(leg, min_side * 0.5) / (1 - fx);
    if (D * (1 - fz) < std::max(leg, min_side * 0.5)) D = std::max(leg, min_side * 0.5) / (1 - fz);
    if (std::max(W, D) < min_side) { if (W >= D) W = min_side; else D = min_side; }
    W = R(W), D = R(D);
    double nx = R(fx * W), nz = R(fz * D);
    double x0 = -W / 2, x1 = W / 2, z0 = -D / 2, z1 = D / 2;
    switch (notch) {
      case 0: corners = {{x0, z0}, {x1 - nx, z0}, {x1 - nx, z0 + nz}, {x1, z0 + nz}, {x1, z1}, {x0, z1}}; break;
      case 1: corners = {{x0, z0}, {x1, z0}, {x1, z1 - nz}, {x1 - nx, z1 - nz}, {x1 - nx, z1}, {x0, z1}}; break;
      case 2: corners = {{x0, z0}, {x1, z0}, {x1, z1}, {x0 + nx, z1}, {x0 + nx, z1 - nz}, {x0, z1 - nz}}; break;
      default: corners = {{x0, z0 + nz}, {x0 + nx, z0 + nz}, {x0 + nx, z0}, {x1, z0}, {x1, z1}, {x0, z1}}; break;
    }
  }
  for (auto& c : corners) c = {R(c.first), R(c.second)};
  std::vector<Wall> walls = MakeWalls(corners, thickness);
  double minx = 1e9, maxx = -1e9, minz = 1e9, maxz = -1e9;
  for (const auto& c : corners) {
    minx = std::min(minx, c.first), maxx = std::max(maxx, c.first);
    minz = std::min(minz, c.second), maxz = std::max(maxz, c.second);
  }
  const double floor_area = PolygonArea(corners);

  // 3. Doors, windows, an opening, heat sources.
  OJson extras = OJson::array();
  auto add_hole = [&](Wall& w, double u, double width, double bottom, double h) {
    w.holes.push_back({{"location", OJson::array({R(u), R(bottom + 0.5 * h - 0.5 * height)})},
                       {"dimensions", OJson::array({R(width), R(h)})}});
  };
  std::vector<std::string> door_names, opening_names, window_names;
  double u = 0;
  int wi = PlaceOnWall(rng, walls, 0.9, 0.3, &u);
  if (wi < 0) throw std::logic_error("generator: no wall takes the main door");
  {
    Wall& w = walls[wi];
    add_hole(w, u, 0.9, 0, 2.1);
    OJson d = {{"name", "door_main"}, {"type", "door"}, {"location", Vec3(w.PlaneX(u), 1.05, w.PlaneZ(u))},
               {"dimensions", Vec3(0.9, 2.1, 0.05)}, {"facing", w.facing}, {"swing", "in"},
               {"hinge", rng.Chance(0.5) ? "left" : "right"}, {"main", true}, {"color", "#8B6F4E"}};
    extras.push_back(d);
    door_names.push_back("door_main");
  }
  if (o.items >= 30) {
    wi = PlaceOnWall(rng, walls, 0.8, 0.3, &u);
    if (wi >= 0) {
      static const char* kSwings[] = {"in", "out", "sliding"};
      const char* swing = kSwings[rng.Int(3)];
      Wall& w = walls[wi];
      add_hole(w, u, 0.8, 0, 2.1);
      OJson d = {{"name", "door_2"}, {"type", "door"}, {"location", Vec3(w.PlaneX(u), 1.05, w.PlaneZ(u))},
                 {"dimensions", Vec3(0.8, 2.1, 0.05)}, {"facing", w.facing}, {"swing", swing},
                 {"hinge", rng.Chance(0.5) ? "left" : "right"}, {"color", "#8B6F4E"}};
      extras.push_back(d);
      door_names.push_back("door_2");
    }
  }
  if (o.items >= 40) {
    double width = R(rng.Range(1.2, 1.6));
    wi = PlaceOnWall(rng, walls, width, 0.3, &u);
    if (wi >= 0) {
      Wall& w = walls[wi];
      add_hole(w, u, width, 0, 2.1);
      extras.push_back({{"name", "opening_1"}, {"type", "opening"}, {"location", Vec3(w.PlaneX(u), 1.05, w.PlaneZ(u))},
                        {"dimensions", Vec3(width, 2.1, w.thickness)}, {"facing", w.facing}});
      opening_names.push_back("opening_1");
    }
  }
  int n_windows = std::min(1 + o.items / 20, 8);
  std::vector<std::pair<int, double>> window_at;
  std::vector<double> window_width;
  for (int k = 0; k < n_windows; ++k) {
    double width = R(rng.Range(1.0, 1.6)), h = R(rng.Range(1.1, 1.5)), sill = R(rng.Range(0.8, 1.0));
    wi = PlaceOnWall(rng, walls, width, 0.3, &u);
    if (wi < 0) continue;
    Wall& w = walls[wi];
    add_hole(w, u, width, sill, h);
    std::string name = "window_" + std::to_string(k + 1);
    extras.push_back({{"name", name}, {"type", "window"}, {"location", Vec3(w.PlaneX(u), sill + 0.5 * h, w.PlaneZ(u))},
                      {"dimensions", Vec3(width, h, 0.05)}, {"facing", w.facing}, {"color", "#A7C7E7"}});
    window_names.push_back(name);
    window_at.emplace_back(wi, u);
    window_width.push_back(width);
  }
  bool any_heat = false;
  for (size_t k = 0; k < window_at.size() && k < (o.items >= 20 ? 2u : 1u); ++k) {
    const Wall& w = walls[window_at[k].first];
    double uu = window_at[k].second, width = R(std::max(0.6, window_width[k] - 0.2));
    extras.push_back({{"name", "radiator_" + std::to_string(k + 1)}, {"type", "radiator"},
                      {"location", Vec3(w.InnerX(uu, 0.08), 0.45, w.InnerZ(uu, 0.08))},
                      {"dimensions", Vec3(width, 0.6, 0.1)}, {"facing", w.facing}, {"color", "#DDDDDD"}});
    any_heat = true;
  }
  if (o.items >= 15) {
    wi = PlaceOnWall(rng, walls, 0.4, 0.2, &u);
    if (wi >= 0) {
      const Wall& w = walls[wi];
      extras.push_back({{"name", "vent_1"}, {"type", "vent"}, {"location", Vec3(w.InnerX(u, 0.02), 0.125, w.InnerZ(u, 0.02))},
                        {"dimensions", Vec3(0.4, 0.15, 0.04)}, {"facing", w.facing}, {"color", "#CCCCCC"}});
      any_heat = true;
    }
  }

  // 4. The draft: groups dropped at random over the bounding box, members
  // scattered around their anchor, facings mostly square and sometimes wrong.
  // Overlaps, items in door swings or through walls are expected.
  static const int kSquare[] = {0, 90, 180, 270};
  for (const auto& g : groups) {
    double ax = rng.Range(minx + 0.3, maxx - 0.3), az = rng.Range(minz + 0.3, maxz - 0.3);
    for (size_t k = 0; k < g.items.size(); ++k) {
      ItemOut& it = items[g.items[k]];
      if (it.wall) {
        int w_index = rng.Int(int(walls.size()));
        const Wall& w = walls[w_index];
        double half = std::max(0.0, 0.5 * w.length - 0.5 * it.t->w);
        double wu = rng.Range(-half, half);
        it.x = w.InnerX(wu, 0.5 * it.t->d);
        it.z = w.InnerZ(wu, 0.5 * it.t->d);
        it.bottom = it.t->role == Role::kScreen ? 1.0 : R(rng.Range(1.1, 1.5));
        it.facing = w.facing;
        continue;
      }
      if (k == 0) {
        it.x = ax, it.z = az;
      } else {
        double dx = rng.Range(-1.3, 1.3), dz = rng.Range(-1.3, 1.3);
        it.x = std::clamp(ax + dx, minx + 0.2, maxx - 0.2);
        it.z = std::clamp(az + dz, minz + 0.2, maxz - 0.2);
      }
      if (it.t->role == Role::kSeat && k > 0) {
        // Toward the anchor along the dominant axis, one time in four not.
        double dx = ax - it.x, dz = az - it.z;
        int toward = std::fabs(dx) > std::fabs(dz) ? (dx > 0 ? 90 : 270) : (dz > 0 ? 180 : 0);
        it.facing = rng.Chance(0.75) ? toward : kSquare[rng.Int(4)];
      } else {
        it.facing = rng.Chance(0.85) ? kSquare[rng.Int(4)] : rng.Int(360);
      }
    }
  }

  // 5. The scene file.
  OJson rs = OJson::array();
  double cx = 0.5 * (minx + maxx), cz = 0.5 * (minz + maxz);
  rs.push_back({{"name", "floor"}, {"location", Vec3(cx, 0, cz)}, {"dimensions", Vec3(maxx - minx, 0, maxz - minz)}, {"color", "#B89B72"}});
  rs.push_back({{"name", "ceiling"}, {"location", Vec3(cx, height, cz)}, {"dimensions", Vec3(maxx - minx, 0, maxz - minz)}, {"color", "#FFFFFF"}});
  for (const auto& w : walls)
    rs.push_back({{"name", w.name},
                  {"location", Vec3(w.MidX() - 0.5 * w.thickness * w.nx, 0.5 * height, w.MidZ() - 0.5 * w.thickness * w.nz)},
                  {"dimensions", Vec3(w.length + w.thickness, height, w.thickness)}, {"facing", w.facing},
                  {"color", "#F2F0EB"}, {"holes", w.holes}});
  for (const auto& e : extras) rs.push_back(e);
  OJson furniture = OJson::array();
  for (const auto& it : items) {
    OJson f = {{"name", it.name}, {"orientation", it.t->orientation},
               {"location", Vec3(it.x, it.bottom + 0.5 * it.t->h, it.z)}, {"dimensions", Vec3(it.t->w, it.t->h, it.t->d)},
               {"facing", it.facing}, {"category", it.t->category}};
    if (it.wall) f["placement"] = "wall";
    furniture.push_back(f);
  }
  GeneratedCase out;
  out.floor_area = floor_area;
  out.footprint = footprint;
  out.scene = {{"_convention", "metres; +X east, +Y up, +Z south; facing is a compass bearing (0 = north = -Z); origin at the floor centre"},
               {"description", "Generated by f2s generate --items " + std::to_string(o.items) + " --seed " + std::to_string(o.seed) +
                                   " --shape " + o.shape + ": a random draft layout, not a solution."},
               {"room_structure", rs}, {"furniture", furniture}};

  // 6. The constraint file.
  auto of_role = [&](std::initializer_list<Role> roles) {
    std::vector<int> v;
    for (size_t i = 0; i < items.size(); ++i)
      if (std::find(roles.begin(), roles.end(), items[i].t->role) != roles.end()) v.push_back(int(i));
    return v;
  };
  std::vector<int> wall_items = of_role({Role::kWall, Role::kScreen});
  std::vector<int> storage = of_role({Role::kStorage});
  std::vector<int> seats = of_role({Role::kSeat});
  std::vector<int> beds = of_role({Role::kBed});
  std::vector<int> desks = of_role({Role::kDesk});
  std::vector<int> tables;  // work and dining surfaces (coffee tables are not sat at)
  for (int i : of_role({Role::kTable, Role::kDesk}))
    if (items[i].t != &kCoffeeTable) tables.push_back(i);

  OJson personas = OJson::array();
  personas.push_back({{"id", "owner"}, {"body", "adult"}, {"mobility", rng.Chance(0.2) ? "wheelchair" : "none"}});
  bool visitor = rng.Chance(0.5);
  if (visitor) personas.push_back({{"id", "visitor"}, {"body", "senior"}, {"mobility", "cane"}});

  OJson activities = OJson::array(), clusters = OJson::array(), zones = OJson::array();
  std::vector<std::string> zone_ids;
  std::vector<int> anchors;
  static const char* kGroupName[] = {"lounge", "dining", "work", "sleep", "storage", "decor", "wall"};
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    if (g.items.empty()) continue;
    int anchor = g.items[0];
    if (items[anchor].wall) continue;
    std::string id = std::string(kGroupName[int(g.kind)]) + "_" + std::to_string(gi + 1);
    anchors.push_back(anchor);
    OJson who = OJson::array({"owner"});
    if (visitor && (g.kind == GroupKind::kLounge || g.kind == GroupKind::kDining)) who.push_back("visitor");
    OJson seq = OJson::array({"door:door_main", items[anchor].name});
    for (size_t k = 1; k < g.items.size() && k < 3; ++k)
      if (!items[g.items[k]].wall) seq.push_back(items[g.items[k]].name);
    activities.push_back({{"id", id}, {"personas", who}, {"objects", Names(g.items, items)}, {"sequence", seq}});
    if (g.items.size() >= 2) {
      std::vector<int> members(g.items.begin() + 1, g.items.end());
      clusters.push_back({{"id", id}, {"anchor", items[anchor].name}, {"members", Names(members, items)}});
      if (zone_ids.size() < 6) {
        zones.push_back({{"id", id + "_area"}, {"cluster", id}, {"size_m", OJson::array({0.8, 0.8})}, {"max_distance_m", 1.5}});
        zone_ids.push_back(id + "_area");
      }
    }
  }

  OJson cs = OJson::array();
  auto add = [&](OJson c) { cs.push_back(std::move(c)); };
  OJson allow = OJson::array();
  for (const auto& g : groups)
    if (g.kind == GroupKind::kDining || g.kind == GroupKind::kWork)
      for (size_t k = 1; k < g.items.size(); ++k)
        if (items[g.items[k]].t->role == Role::kSeat) allow.push_back(OJson::array({items[g.items[k]].name, items[g.items[0]].name}));

  // T1: geometry, support, openings.
  add(Con("S1-floor-inside", "S1", "inside_room", "no floor-placed object extends beyond the outer room boundary",
          "translate the failing object inward along the axis of overlap until overlap_ratio = 0", {{"targets", "floor"}}));
  if (!wall_items.empty())
    add(Con("S1-wall-inside", "S1", "inside_room", "no wall-mounted object extends beyond the outer room boundary",
            "translate the failing object inward along the wall", {{"targets", "wall"}}));
  OJson ov = {{"targets", "all"}};
  if (!allow.empty()) ov["allow"] = allow;
  add(Con("S1-no-overlap", "S1", "no_overlap", "no two floor-placed objects overlap each other (a chair may tuck under its own table)",
          "translate the lower-priority object away along the axis of greatest overlap", ov));
  add(Con("S2-floor-contact", "S2", "supported", "every object rests on its support", "snap the failing object to the floor",
          {{"targets", "all"}}));
  if (!wall_items.empty()) {
    add(Con("S2-wall-flush", "S2", "against_wall", "every wall-mounted object is flush against its backing wall",
            "rotate and translate the object until it lies flat against the wall", {{"targets", "wall"}, {"gap_m", 0.05}, {"angle_deg", 5}}));
    add(Con("S2-wall-solid", "S2", "wall_mount_solid", "every wall-mounted object sits on solid wall, spanning no opening",
            "slide the object along the wall until it clears every opening"));
  }
  if (!storage.empty())
    add(Con("S2-storage-against-wall", "S2", "against_wall", "storage stands with its back against a wall",
            "move the unit back against the nearest wall", {{"targets", Names(storage, items)}, {"gap_m", 0.05}, {"angle_deg", 5}}));
  add(Con("S2-door-swing", "S2", "door_swing_clear", "the swing arc of every hinged door is clear of all objects",
          "move the blocking object out of the swing arc"));
  add(Con("S2-door-approach", "S2", "door_approach_clear", "the approach to every door is unobstructed for the most demanding user",
          "move the blocking object away from the door face", {{"depth_m", "persona:*.door_approach_m"}}));
  if (!opening_names.empty())
    add(Con("S2-threshold", "S2", "threshold_clear", "no object occupies the clear path of an open threshold",
            "move the encroaching object out of the threshold span", {{"min_width_m", "persona:*.passage_min_m"}}));
  add(Con("S2-window-clear", "S2", "window_clear", "no object blocks a window opening", "move the blocking object away from the window",
          {{"depth_m", 0.3}}));
  std::vector<int> use_face = seats;
  use_face.insert(use_face.end(), storage.begin(), storage.end());
  use_face.insert(use_face.end(), desks.begin(), desks.end());
  use_face.insert(use_face.end(), beds.begin(), beds.end());
  std::sort(use_face.begin(), use_face.end());
  if (!use_face.empty())
    add(Con("S2-use-face", "S2", "use_face_open", "every fixture with a use face opens onto free floor",
            "rotate the fixture until its use face points toward open floor", {{"targets", Names(use_face, items)}, {"angle_deg", 45}}));

  // E1 / A1: circulation from the main door, zones.
  for (size_t k = 0; k < anchors.size() && k < 4; ++k)
    add(Con("E1-door-" + items[anchors[k]].name, "E1", "path_clearance",
            "the path from the main door to " + items[anchors[k]].name + " is passable", "move the objects narrowing the path",
            {{"from", "door:door_main"}, {"to", items[anchors[k]].name}, {"min_width_m", "persona:*.circulation_width_m"}}));
  add(Con("E1-entry-sightline", "E1", "sightline", "the entry zone inside the main door has a clear sightline into the room",
          "move the obstructing object out of the entry sightline",
          {{"from", "door:door_main"}, {"to", PointSelector(cx, cz)},
           {"height_m", "persona:owner.eye_height_standing_m"}, {"clear", true}}));
  for (size_t k = 0; k < beds.size(); ++k)
    add(Con("E1-bed-side-" + items[beds[k]].name, "E1", "clearance_zone", "one long side of the bed is clear to get in and out",
            "move the furniture beside the bed", {{"targets", items[beds[k]].name}, {"side", "right"}, {"depth_m", "persona:*.bed_side_clearance_m"}}));
  for (size_t k = 0; k < zone_ids.size(); ++k)
    add(Con("A1-zone-" + zone_ids[k], "A1", "zone_free", "the zone " + zone_ids[k] + " has free floor for its activity",
            "move furniture at the perimeter of the zone outward", {{"targets", "zone:" + zone_ids[k]}}));
  if (!zone_ids.empty())
    add(Con("A1-zone-access", "A1", "path_clearance", "the first activity zone is reachable from the main door", "move the object blocking the zone",
            {{"from", "door:door_main"}, {"to", "zone:" + zone_ids[0]}, {"min_width_m", "persona:*.passage_min_m"}}));
  if (zone_ids.size() >= 2)
    add(Con("A1-zone-separation", "A1", "zone_separation", "the first two activity zones are separate places", "move one cluster away",
            {{"a", "zone:" + zone_ids[0]}, {"b", "zone:" + zone_ids[1]}, {"min_m", 0.3}}));
  add(Con("A2-door-view", "A2", "sightline", "the main door is in view from the first activity's anchor", "move the tall object in between",
          {{"from", items[anchors.empty() ? 0 : anchors[0]].name}, {"to", "door:door_main"}, {"height_m", "persona:*.eye_height_seated_m"}, {"clear", true}}));

  // S3: relations within groups.
  int rel = 0;
  for (const auto& g : groups) {
    if (g.items.size() < 2 || items[g.items[0]].wall) continue;
    const ItemOut& anchor = items[g.items[0]];
    std::vector<int> group_seats, smalls;
    for (size_t k = 1; k < g.items.size(); ++k) {
      Role r = items[g.items[k]].t->role;
      if (r == Role::kSeat) group_seats.push_back(g.items[k]);
      if (r == Role::kSmall || r == Role::kTable) smalls.push_back(g.items[k]);
    }
    std::string tag = anchor.name;
    if (g.kind == GroupKind::kLounge) {
      int table = -1, tv = -1;
      for (int i : g.items) {
        if (items[i].t == &kCoffeeTable) table = i;
        if (items[i].t == &kTv) tv = i;
      }
      if (tv >= 0)
        add(Con("S3-faces-" + items[tv].name, "S3", "facing", "the sofa faces the screen", "rotate the sofa toward the screen",
                {{"a", anchor.name}, {"b", items[tv].name}, {"angle_deg", 20}}));
      if (table >= 0) {
        add(Con("S3-near-" + items[table].name, "S3", "near", "the coffee table is within reach of the sofa", "move the table toward the sofa",
                {{"a", items[table].name}, {"b", anchor.name}, {"min_m", 0.35}, {"max_m", 0.6}}));
        add(Con("S3-aligned-" + items[table].name, "S3", "aligned", "the coffee table aligns with the sofa front", "rotate the table",
                {{"a", items[table].name}, {"b", anchor.name}, {"relation", "parallel"}, {"angle_deg", 5}}));
        if (!group_seats.empty())
          add(Con("S3-faces-table-" + tag, "S3", "facing", "the seats face the coffee table", "rotate the seat toward the table",
                  {{"a", Names(group_seats, items)}, {"b", items[table].name}, {"angle_deg", 40}}));
      }
      if (tv >= 0 && rel++ < 8)
        add(Con("E4-viewing-" + items[tv].name, "E4", "viewing", "the screen is at a comfortable distance and angle from the sofa",
                "move the sofa or the screen", {{"screen", items[tv].name}, {"viewer", anchor.name}, {"min_m", 1.8}, {"max_m", 4.5}, {"angle_deg", 30}}));
    } else if (!group_seats.empty()) {
      add(Con("S3-faces-" + tag, "S3", "facing", "the seats face " + anchor.name, "rotate the seat toward " + anchor.name,
              {{"a", Names(group_seats, items)}, {"b", anchor.name}, {"angle_deg", 20}}));
      add(Con("S3-near-" + tag, "S3", "near", "the seats are pulled up to " + anchor.name, "move the seat to " + anchor.name,
              {{"a", Names(group_seats, items)}, {"b", anchor.name}, {"max_m", 0.3}}));
      add(Con("E2-pullout-" + tag, "E2", "clearance_zone", "each seat at " + anchor.name + " can be pulled out",
              "move the object behind the seat", {{"targets", Names(group_seats, items)}, {"side", "back"}, {"depth_m", "persona:owner.chair_pullout_m"}}));
    }
    if (g.kind == GroupKind::kSleep && !smalls.empty())
      add(Con("S3-near-" + tag, "S3", "near", "the nightstands stand at the head of the bed", "move the nightstand to the bed",
              {{"a", Names(smalls, items)}, {"b", anchor.name}, {"max_m", 0.15}}));
    add(Con("S3-cluster-" + tag, "S3", "cluster_coherent", "the pieces of the " + std::string(kGroupName[int(g.kind)]) + " group stay together",
            "move the outlying piece toward its anchor",
            {{"cluster", std::string(kGroupName[int(g.kind)]) + "_" + std::to_string(&g - &groups[0] + 1)}, {"radius_m", 2.2}}));
  }

  // S4, S5.
  add(Con("S4-footprints", "S4", "size_ratio", "no single object dominates the room", "flag the object for replacement",
          {{"targets", "floor"}, {"max_percent", 15}}));
  add(Con("S4-size-llm", "S4", "llm_check", "every piece is proportionate to the room", "flag the piece for replacement", {{"tool", "size_check"}}));
  add(Con("S5-balance", "S5", "visual_balance", "the room reads as visually balanced from above", "move heavy elements to counterbalance",
          {{"max_offset_ratio", 0.35}}));
  add(Con("S5-balance-vlm", "S5", "vlm_check", "the room reads as balanced from above (VLM)", "move heavy elements",
          {{"tool", "visual_balance_check"}, {"question", "Is there an extreme visual weight imbalance between the room's quadrants?"}}));

  // E2-E4.
  if (!storage.empty())
    add(Con("E2-storage-fronts", "E2", "clearance_zone", "every storage unit has a clear sweep zone in front", "move the object in front of the unit",
            {{"targets", Names(storage, items)}, {"side", "front"}, {"depth_m", 0.5}}));
  std::vector<int> lounge_seats;
  for (int i : seats)
    if (items[i].t == &kSofa || items[i].t == &kArmchair) lounge_seats.push_back(i);
  if (!lounge_seats.empty())
    add(Con("E2-seat-fronts", "E2", "clearance_zone", "every lounge seat has room in front to sit and stand", "move the encroaching object",
            {{"targets", Names(lounge_seats, items)}, {"side", "front"}, {"depth_m", "persona:*.seat_front_clearance_m"}}));
  if (!storage.empty())
    add(Con("E3-storage-reach", "E3", "reach", "every storage unit is within the owner's reach", "flag the unit for a lower one",
            {{"targets", Names(storage, items)}, {"persona", "owner"}, {"range", "top"}}));
  std::vector<int> fit = seats;
  fit.insert(fit.end(), tables.begin(), tables.end());
  std::sort(fit.begin(), fit.end());
  if (!fit.empty())
    add(Con("E4-body-fit", "E4", "body_fit", "every seat and work surface suits the owner", "flag the object for replacement",
            {{"targets", Names(fit, items)}, {"persona", "owner"}}));

  // A3, A4.
  if (!activities.empty())
    add(Con("A3-workflow", "A3", "workflow", "the first activity's sequence is short and linear", "rearrange the objects of the sequence",
            {{"activity", activities[0]["id"]}, {"max_length_m", R(2.0 * ((maxx - minx) + (maxz - minz)))}}));
  add(Con("A4-multi-llm", "A4", "llm_check", "the activities of the room do not block each other", "move the cluster in the way",
          {{"tool", "multi_activity_check"}}));

  // N1-N4.
  if (!window_names.empty()) {
    std::vector<int> lit = desks.empty() ? std::vector<int>{anchors.empty() ? 0 : anchors[0]} : desks;
    add(Con("N1-daylight", "N1", "daylight", "work surfaces are within reach of daylight", "move the desk toward a window",
            {{"targets", Names(lit, items)}, {"max_m", 3.0}, {"max_ratio", 0.5}}));
    int viewer = -1;
    for (int i : seats)
      if (items[i].t == &kOfficeChair) { viewer = i; break; }
    if (viewer < 0 && !seats.empty()) viewer = seats[0];
    if (viewer >= 0)
      add(Con("N2-glare", "N2", "glare", "no window is in the forward view of " + items[viewer].name, "turn the seat so the window is beside it",
              {{"viewer", items[viewer].name}, {"angle_deg", 30}}));
  }
  if (anchors.size() >= 2)
    add(Con("N3-acoustic", "N3", "acoustic_separation", "the first two activity anchors are acoustically separated", "move one away or put a tall piece between",
            {{"a", items[anchors[0]].name}, {"b", items[anchors[1]].name}, {"min_m", 2.0}}));
  if (any_heat) {
    OJson p = {{"clearance_m", 0.3}, {"min_m", 0.4}};
    std::vector<int> keep = beds;
    for (int i : seats)
      if (items[i].t == &kSofa) keep.push_back(i);
    std::sort(keep.begin(), keep.end());
    if (!keep.empty()) p["targets"] = Names(keep, items);
    add(Con("N4-heat", "N4", "heat_clearance", "nothing stands against a radiator or vent; beds and sofas keep a distance",
            "move the object away from the heat source", p));
  }

  out.constraints = {{"format", "function2scene/constraints@1"}, {"scene", "scene.json"},
                     {"description", "Generated by f2s generate --items " + std::to_string(o.items) + " --seed " + std::to_string(o.seed) +
                                         " --shape " + o.shape + "."},
                     {"personas", personas}, {"activities", activities}, {"clusters", clusters}, {"zones", zones},
                     {"constraints", cs}};
  return out;
}

std::string SceneText(const GeneratedCase& c) { return c.scene.dump(1) + "\n"; }
std::string ConstraintsText(const GeneratedCase& c) { return c.constraints.dump(1) + "\n"; }

void WriteGeneratedCase(const GeneratedCase& c, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the output directory: " + ec.message());
  WriteFileAtomically((std::filesystem::path(dir) / "scene.json").string(), SceneText(c));
  WriteFileAtomically((std::filesystem::path(dir) / "constraints.json").string(), ConstraintsText(c));
}

}  // namespace f2s
