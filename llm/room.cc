#include "llm/room.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "llm/parse.h"

namespace f2s::llm {

namespace fs = std::filesystem;

namespace {

constexpr const char* kConvention =
    "metres; +X east, +Y up, +Z south; facing is a compass bearing (0 = north = -Z); origin at the floor centre";
constexpr const char* kWallColor = "#F2F0EB";

std::string F(double v, int prec = 2) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
}

std::string Lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

double R(double v) { return RoundForOutput(v); }

// Bearings are written as integers when they are whole, as the paper does.
Json Bearing(double f) {
  double r = std::round(f);
  return std::fabs(f - r) < 1e-9 ? Json(int(r) % 360) : Json(R(f));
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Bearing of an inward normal (x, z): 0 north (-Z), 90 east (+X).
double FacingOf(const Vec2& n) {
  double deg = std::atan2(n.x(), -n.y()) * 180.0 / M_PI;
  deg = std::round(deg) + 0.0;
  if (deg == 0) deg = 0;  // not -0
  if (deg < 0) deg += 360;
  if (deg >= 360) deg -= 360;
  return deg;
}

char SideOf(double facing) {
  int f = int(std::lround(facing)) % 360;
  if (f == 180) return 'n';
  if (f == 270) return 'e';
  if (f == 0) return 's';
  if (f == 90) return 'w';
  return '?';
}

const char* SideName(char s) {
  switch (s) {
    case 'n': return "north";
    case 'e': return "east";
    case 's': return "south";
    case 'w': return "west";
  }
  return "slanted";
}

// The part of a wall's inner face that bounds the floor, as u (from the wall
// element's centre, along its +u) from lo to hi.
void WallSpan(const RoomModel& room, const WallInfo& w, const Scene& scene, double* lo, double* hi) {
  const auto& e = scene.structure[w.element];
  Vec2 c(e.location.x(), e.location.z());
  const auto& v = room.floor.vertices();
  double best = -1;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % v.size()];
    if (std::fabs((p - w.inner_center).dot(w.normal)) > 0.02 || std::fabs((q - w.inner_center).dot(w.normal)) > 0.02)
      continue;
    double a = (p - c).dot(w.u_axis), b = (q - c).dot(w.u_axis);
    if (std::fabs(b - a) > best) {
      best = std::fabs(b - a);
      *lo = std::min(a, b);
      *hi = std::max(a, b);
    }
  }
  if (best < 0) {
    *lo = -0.5 * w.length + w.thickness;
    *hi = 0.5 * w.length - w.thickness;
  }
}

// Phrase at a word boundary (a trailing plural "s" allowed).
bool HasPhrase(const std::string& text, const std::string& phrase, bool plural) {
  for (size_t p = text.find(phrase); p != std::string::npos; p = text.find(phrase, p + 1)) {
    bool start_ok = p == 0 || !std::isalnum(static_cast<unsigned char>(text[p - 1]));
    size_t end = p + phrase.size();
    if (plural && end < text.size() && text[end] == 's') ++end;
    bool end_ok = end >= text.size() || !std::isalnum(static_cast<unsigned char>(text[end]));
    if (start_ok && end_ok) return true;
  }
  return false;
}

// The spare room's openings (examples/spare_room/scene.json), the one-shot
// answer of the openings step; room_test checks that placing them reproduces
// that scene's structure.
const char* kExampleOpenings = R"({"openings": [
  {"name": "door_main", "type": "door", "wall": "wall_s", "along": 1.8, "preset": "single", "swing": "in", "hinge": "right", "main": true},
  {"name": "window_n", "type": "window", "wall": "wall_n", "along": -0.8, "width_m": 1.6, "height_m": 1.2, "sill_m": 0.9},
  {"name": "window_w", "type": "window", "wall": "wall_w", "along": 0.5, "width_m": 1.0, "height_m": 1.2, "sill_m": 0.95}
 ],
 "fixtures": [
  {"name": "radiator_n", "type": "radiator", "wall": "wall_n", "along": -0.8, "width_m": 1.0, "height_m": 0.6, "bottom_m": 0.1}
 ]})";

const char* kLExampleDescription =
    "An L-shaped studio flat with a 2.6 m ceiling: the main room is 6.0 m east to west and 5.0 m north to south, "
    "except that a 2.5 m by 2.0 m bathroom block takes the north-east corner, leaving a sleeping nook beside it.";
const char* kLExampleShell =
    R"({"width_m": 6.0, "depth_m": 5.0, "height_m": 2.6, "cut_corner": "ne", "cut_width_m": 2.5, "cut_depth_m": 2.0})";

std::string ExampleBrief(const std::string& example_dir) {
  std::string dir = example_dir.empty() ? DefaultExampleDir() : example_dir;
  return ReadText((fs::path(dir) / "brief.md").string());
}

std::string Stem(const std::string& output) {
  std::string s = output;
  if (s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0) s.resize(s.size() - 5);
  return s;
}

std::string FirstErrors(const std::vector<std::string>& errors) {
  std::string m = errors.front();
  if (errors.size() > 1) m += " (and " + std::to_string(errors.size() - 1) + " more: " + Join({errors.begin() + 1, errors.end()}, "; ") + ")";
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------
// Shape.

const char* ToString(RoomShape s) { return s == RoomShape::kLShape ? "L-shape" : "rectangle"; }

ShapeCue ClassifyRoomShape(const std::string& description) {
  const std::string t = Lower(description);
  struct Cue { const char* phrase; bool plural; };
  static const Cue kCues[] = {{"l-shaped", false},      {"l shaped", false},      {"l-shape", false},
                              {"l shape", false},       {"alcove", true},         {"nook", true},
                              {"missing corner", false}, {"at right angles", false}, {"at a right angle", false},
                              {"right-angled", false}};
  for (const auto& c : kCues)
    if (HasPhrase(t, c.phrase, c.plural)) return {RoomShape::kLShape, c.phrase};
  return {RoomShape::kRectangle, ""};
}

// ---------------------------------------------------------------------------
// Shell.

std::vector<std::string> ValidateShellParams(const ShellParams& p) {
  std::vector<std::string> e;
  auto range = [&](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) e.push_back(std::string(name) + " must be between " + F(lo, 1) + " and " + F(hi, 1) + " m, got " + F(v, 3));
  };
  range("width_m", p.width_m, 1.5, 40);
  range("depth_m", p.depth_m, 1.5, 40);
  range("height_m", p.height_m, 2.0, 6.0);
  range("wall_thickness_m", p.wall_thickness_m, 0.02, 0.6);
  if (p.shape == RoomShape::kLShape) {
    static const std::vector<std::string> corners = {"ne", "nw", "se", "sw"};
    if (std::find(corners.begin(), corners.end(), p.cut_corner) == corners.end())
      e.push_back("cut_corner must be one of ne, nw, se, sw, got \"" + p.cut_corner + "\"");
    // Both legs of the L at least 1 m wide, the cut at least 0.5 m.
    if (!(p.cut_width_m >= 0.5 && p.cut_width_m <= p.width_m - 1.0))
      e.push_back("cut_width_m must be at least 0.5 m and leave 1 m of the " + F(p.width_m) + " m width, got " + F(p.cut_width_m, 3));
    if (!(p.cut_depth_m >= 0.5 && p.cut_depth_m <= p.depth_m - 1.0))
      e.push_back("cut_depth_m must be at least 0.5 m and leave 1 m of the " + F(p.depth_m) + " m depth, got " + F(p.cut_depth_m, 3));
  }
  return e;
}

Json BuildShell(const ShellParams& p) {
  auto errors = ValidateShellParams(p);
  if (!errors.empty()) throw InputError("shell", "", FirstErrors(errors));
  const double hw = 0.5 * p.width_m, hd = 0.5 * p.depth_m, t = p.wall_thickness_m, H = p.height_m;
  const double cw = p.cut_width_m, cd = p.cut_depth_m;
  // The outline, NW -> NE -> SE -> SW, with the missing corner notched in.
  std::vector<Vec2> v;
  const Vec2 nw(-hw, -hd), ne(hw, -hd), se(hw, hd), sw(-hw, hd);
  const std::string corner = p.shape == RoomShape::kLShape ? p.cut_corner : "";
  if (corner == "nw") v = {{-hw, -hd + cd}, {-hw + cw, -hd + cd}, {-hw + cw, -hd}, ne, se, sw};
  else if (corner == "ne") v = {nw, {hw - cw, -hd}, {hw - cw, -hd + cd}, {hw, -hd + cd}, se, sw};
  else if (corner == "se") v = {nw, ne, {hw, hd - cd}, {hw - cw, hd - cd}, {hw - cw, hd}, sw};
  else if (corner == "sw") v = {nw, ne, se, {-hw + cw, hd}, {-hw + cw, hd - cd}, {-hw, hd - cd}};
  else v = {nw, ne, se, sw};
  const size_t n = v.size();
  double area2 = 0;
  for (size_t i = 0; i < n; ++i) area2 += v[i].x() * v[(i + 1) % n].y() - v[(i + 1) % n].x() * v[i].y();
  const bool ccw = area2 > 0;
  auto reflex = [&](size_t i) {
    const Vec2 a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
    double cross = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    return ccw ? cross < 0 : cross > 0;
  };

  struct W { Json j; char side; bool outer; };
  std::vector<W> walls;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % n];
    const Vec2 d = (b - a).normalized();
    const Vec2 normal = ccw ? Vec2(-d.y(), d.x()) : Vec2(d.y(), -d.x());
    // Convex corners: run on by the thickness so the outer corner is closed;
    // reflex corners: stop at the corner, or the slab would poke into the room.
    const double ea = reflex(i) ? 0 : t, eb = reflex((i + 1) % n) ? 0 : t;
    const Vec2 a2 = a - ea * d, b2 = b + eb * d;
    const Vec2 c = 0.5 * (a2 + b2) - 0.5 * t * normal;
    const double facing = FacingOf(normal);
    const char side = SideOf(facing);
    const bool outer = (side == 'n' && std::fabs(a.y() + hd) < 1e-9) || (side == 's' && std::fabs(a.y() - hd) < 1e-9) ||
                       (side == 'e' && std::fabs(a.x() - hw) < 1e-9) || (side == 'w' && std::fabs(a.x() + hw) < 1e-9);
    Json j = {{"location", {R(c.x()), R(0.5 * H), R(c.y())}},
              {"dimensions", {R((b2 - a2).norm()), R(H), R(t)}},
              {"facing", Bearing(facing)},
              {"color", kWallColor},
              {"holes", Json::array()}};
    walls.push_back({j, side, outer});
  }
  Json rs = Json::array();
  rs.push_back({{"name", "floor"}, {"location", {0, 0, 0}}, {"dimensions", {R(p.width_m), 0.0, R(p.depth_m)}}, {"color", "#B89B72"}});
  rs.push_back({{"name", "ceiling"}, {"location", {0, R(H), 0}}, {"dimensions", {R(p.width_m), 0.0, R(p.depth_m)}}, {"color", "#FFFFFF"}});
  for (auto& w : walls) {
    Json e = {{"name", std::string("wall_") + w.side + (w.outer ? "" : "2")}};
    for (auto it = w.j.begin(); it != w.j.end(); ++it) e[it.key()] = it.value();
    rs.push_back(e);
  }
  Json shell = {{"_convention", kConvention}, {"room_structure", rs}, {"furniture", Json::array()}};
  // Built, so it must load: a failure here is a bug, reported as input.
  Scene s = SceneFromJson(shell, "shell");
  RoomModel room = BuildRoom(s, "shell");
  if (room.shape != ToString(p.shape)) throw InputError("shell", "", std::string("built a ") + room.shape + ", expected " + ToString(p.shape));
  return shell;
}

// ---------------------------------------------------------------------------
// Openings.

const std::vector<OpeningPreset>& OpeningPresets() {
  static const std::vector<OpeningPreset> p = {
      {"single", "door", 0.9, 2.1},      {"double", "door", 1.5, 2.1},
      {"standard", "window", 1.2, 1.2},  {"large", "window", 1.6, 1.4},
      {"wide", "window", 2.0, 1.5},      {"panoramic", "window", 3.0, 1.8},
  };
  return p;
}

const OpeningPreset* FindPreset(const std::string& kind, const std::string& name) {
  for (const auto& p : OpeningPresets())
    if (p.kind == kind && p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> ParseOpeningSpecs(const Json& j, std::vector<OpeningSpec>* openings, std::vector<FixtureSpec>* fixtures) {
  openings->clear();
  fixtures->clear();
  try {
    JsonView root(j, "openings answer");
    root.ExpectKeys({"openings", "fixtures"});
    auto ov = root.At("openings");
    ov.ExpectArray();
    for (size_t i = 0; i < ov.Size(); ++i) {
      auto e = ov.At(i);
      e.ExpectKeys({"name", "type", "wall", "along", "preset", "width_m", "height_m", "sill_m", "swing", "hinge", "main"});
      OpeningSpec s;
      s.name = e.At("name").String();
      s.type = e.At("type").Enum({"door", "window", "opening"});
      s.wall = e.At("wall").String();
      s.along = e.At("along").Number();
      if (auto p = e.OptString("preset")) s.preset = *p;
      if (e.Has("width_m")) s.width_m = e.At("width_m").PositiveNumber();
      if (e.Has("height_m")) s.height_m = e.At("height_m").PositiveNumber();
      if (e.Has("sill_m")) s.sill_m = e.At("sill_m").NonNegativeNumber();
      if (e.Has("swing")) s.swing = e.At("swing").Enum({"in", "out", "sliding", "none"});
      if (e.Has("hinge")) s.hinge = e.At("hinge").Enum({"left", "right"});
      s.main = e.OptBool("main").value_or(false);
      openings->push_back(s);
    }
    if (root.Has("fixtures")) {
      auto fv = root.At("fixtures");
      fv.ExpectArray();
      for (size_t i = 0; i < fv.Size(); ++i) {
        auto e = fv.At(i);
        e.ExpectKeys({"name", "type", "wall", "along", "width_m", "height_m", "bottom_m"});
        FixtureSpec f;
        f.name = e.At("name").String();
        f.type = e.At("type").Enum({"radiator", "vent"});
        f.wall = e.At("wall").String();
        f.along = e.At("along").Number();
        if (f.type == "vent") { f.width_m = 0.3; f.height_m = 0.15; }
        if (e.Has("width_m")) f.width_m = e.At("width_m").PositiveNumber();
        if (e.Has("height_m")) f.height_m = e.At("height_m").PositiveNumber();
        if (e.Has("bottom_m")) f.bottom_m = e.At("bottom_m").NonNegativeNumber();
        fixtures->push_back(f);
      }
    }
  } catch (const InputError& e) {
    return {e.what()};
  }
  return {};
}

std::vector<std::string> PlaceOpenings(const Json& shell, const std::vector<OpeningSpec>& openings,
                                       const std::vector<FixtureSpec>& fixtures, Json* structure) {
  std::vector<std::string> errors;
  Scene s;
  RoomModel room;
  try {
    s = SceneFromJson(shell, "shell");
    room = BuildRoom(s, "shell");
  } catch (const InputError& e) {
    return {e.what()};
  }
  Json out = shell;
  Json& rs = out["room_structure"];
  auto wall_names = [&] {
    std::vector<std::string> n;
    for (const auto& w : room.walls) n.push_back(w.name);
    return JoinQuoted(n);
  };
  auto find_wall = [&](const std::string& name) -> const WallInfo* {
    for (const auto& w : room.walls)
      if (w.name == name) return &w;
    return nullptr;
  };
  auto element_json = [&](const std::string& name) -> Json* {
    for (auto& e : rs)
      if (e.value("name", "") == name) return &e;
    return nullptr;
  };
  // u of a world coordinate along the wall: X on walls running east-west.
  auto u_of = [&](const WallInfo& w, double along) {
    const auto& e = s.structure[w.element];
    bool runs_x = std::fabs(w.u_axis.x()) >= std::fabs(w.u_axis.y());
    return runs_x ? (along - e.location.x()) / w.u_axis.x() : (along - e.location.z()) / w.u_axis.y();
  };
  int mains = 0;
  for (const auto& o : openings) {
    const std::string what = o.type + " \"" + o.name + "\"";
    const WallInfo* w = find_wall(o.wall);
    if (!w) {
      errors.push_back(what + ": unknown wall \"" + o.wall + "\"; walls: " + wall_names());
      continue;
    }
    const std::string preset_kind = o.type == "window" ? "window" : "door";
    double width = o.width_m, height = o.height_m;
    if (width <= 0 || height <= 0) {
      std::string name = !o.preset.empty() ? o.preset : o.type == "window" ? "large" : "single";
      const OpeningPreset* p = FindPreset(preset_kind, name);
      if (!p) {
        std::vector<std::string> names;
        for (const auto& q : OpeningPresets())
          if (q.kind == preset_kind) names.push_back(q.name);
        errors.push_back(what + ": unknown " + preset_kind + " preset \"" + name + "\"; presets: " + JoinQuoted(names));
        continue;
      }
      if (width <= 0) width = p->width_m;
      if (height <= 0) height = p->height_m;
    }
    const auto& we = s.structure[w->element];
    const double u = u_of(*w, o.along);
    double lo, hi;
    WallSpan(room, *w, s, &lo, &hi);
    if (u - 0.5 * width < lo - 1e-3 || u + 0.5 * width > hi + 1e-3) {
      // Said in the model's terms: the world coordinate along the wall.
      const bool runs_x = std::fabs(w->u_axis.x()) >= std::fabs(w->u_axis.y());
      const double c0 = runs_x ? we.location.x() : we.location.z(), ue = runs_x ? w->u_axis.x() : w->u_axis.y();
      const double a1 = c0 + lo * ue, a2 = c0 + hi * ue;
      const std::string axis = runs_x ? "x" : "z";
      errors.push_back(what + " (" + F(width) + " m wide, centred at " + axis + " = " + F(o.along) + ") does not fit wall \"" +
                       w->name + "\", whose inner face runs along " + axis + " from " + F(std::min(a1, a2)) + " to " +
                       F(std::max(a1, a2)) + "; move it along the wall or make it narrower");
      continue;
    }
    double bottom = w->bottom;
    if (o.type == "window") {
      // The default sill, lowered when the window would eat the header.
      bottom = o.sill_m ? *o.sill_m : std::min(kDefaultSillM, w->top - kHeaderClearanceM - height);
      if (!o.sill_m) bottom = std::max(bottom, w->bottom);
    }
    const Vec2 c = Vec2(we.location.x(), we.location.z()) + u * w->u_axis;
    Json entry = {{"name", o.name},
                  {"type", o.type},
                  {"location", {R(c.x()), R(bottom + 0.5 * height), R(c.y())}},
                  {"dimensions", {R(width), R(height), 0.05}},
                  {"facing", Bearing(w->facing)},
                  {"color", o.type == "window" ? "#A7C7E7" : "#8B6F4E"}};
    if (o.type == "door") {
      entry["swing"] = o.swing.empty() ? "in" : o.swing;
      entry["hinge"] = o.hinge.empty() ? "left" : o.hinge;
      if (o.main) { entry["main"] = true; ++mains; }
    }
    rs.push_back(entry);
    Json* wj = element_json(w->name);
    (*wj)["holes"].push_back({{"location", {R(u), R(bottom + 0.5 * height - we.location.y())}}, {"dimensions", {R(width), R(height)}}});
  }
  if (mains > 1) errors.push_back(std::to_string(mains) + " doors are marked \"main\"; mark only the entry door");
  for (const auto& f : fixtures) {
    const std::string what = f.type + " \"" + f.name + "\"";
    const WallInfo* w = find_wall(f.wall);
    if (!w) {
      errors.push_back(what + ": unknown wall \"" + f.wall + "\"; walls: " + wall_names());
      continue;
    }
    const double u = u_of(*w, f.along);
    double lo, hi;
    WallSpan(room, *w, s, &lo, &hi);
    if (u - 0.5 * f.width_m < lo - 1e-3 || u + 0.5 * f.width_m > hi + 1e-3)
      errors.push_back(what + " (" + F(f.width_m) + " m wide at u = " + F(u) + ") does not fit wall \"" + w->name +
                       "\", whose inner face spans u from " + F(lo) + " to " + F(hi) + " m");
    if (f.bottom_m + f.height_m > w->top)
      errors.push_back(what + " reaches " + F(f.bottom_m + f.height_m) + " m, above the top of wall \"" + w->name + "\"");
    const double depth = f.type == "vent" ? 0.02 : 0.1;
    const auto& we = s.structure[w->element];
    const Vec2 c = Vec2(we.location.x(), we.location.z()) + 0.5 * w->thickness * w->normal + u * w->u_axis + 0.5 * depth * w->normal;
    rs.push_back({{"name", f.name},
                  {"type", f.type},
                  {"location", {R(c.x()), R(f.bottom_m + 0.5 * f.height_m), R(c.y())}},
                  {"dimensions", {R(f.width_m), R(f.height_m), depth}},
                  {"facing", Bearing(w->facing)},
                  {"color", "#DDDDDD"}});
  }
  if (!errors.empty()) return errors;
  try {
    Scene placed = SceneFromJson(out, "structure");
    errors = ValidateOpeningGeometry(placed, "structure");
  } catch (const InputError& e) {
    errors.push_back(e.what());
  }
  if (errors.empty()) *structure = std::move(out);
  return errors;
}

std::vector<std::string> ValidateOpeningGeometry(const Scene& scene, const std::string& label) {
  std::vector<std::string> errors;
  RoomModel room;
  try {
    room = BuildRoom(scene, label);
  } catch (const InputError& e) {
    return {e.what()};
  }
  const std::string at = (label.empty() ? std::string("<input>") : label) + ": ";
  auto kind_name = [](const Opening& o) {
    return std::string(o.kind == OpeningKind::kDoor ? "door" : o.kind == OpeningKind::kWindow ? "window" : "opening") + " \"" + o.name + "\"";
  };
  bool has_door = false;
  for (const auto& o : room.openings) {
    const WallInfo& w = room.walls[o.wall];
    const std::string what = kind_name(o);
    if (o.kind != OpeningKind::kWindow) has_door = true;
    double lo, hi;
    WallSpan(room, w, scene, &lo, &hi);
    if (o.u - 0.5 * o.width < lo - 1e-3 || o.u + 0.5 * o.width > hi + 1e-3)
      errors.push_back(at + what + " (" + F(o.width) + " m wide, centre at u = " + F(o.u) + " m) does not fit wall \"" +
                       w.name + "\": its inner face spans u from " + F(lo) + " to " + F(hi) + " m; move it along the wall or make it narrower");
    if (o.top > w.top - kHeaderClearanceM + 1e-3)
      errors.push_back(at + what + " reaches " + F(o.top) + " m, leaving " + F(w.top - o.top) + " m below the top of wall \"" +
                       w.name + "\" (" + F(w.top) + " m); at least " + F(kHeaderClearanceM, 1) + " m of header is required");
    if (o.kind != OpeningKind::kWindow && std::fabs(o.bottom - w.bottom) > 0.05)
      errors.push_back(at + what + " must start at the floor, but its bottom is at " + F(o.bottom) + " m");
    if (o.kind == OpeningKind::kWindow && o.bottom < w.bottom - 1e-3)
      errors.push_back(at + what + " starts below the floor (sill " + F(o.bottom) + " m)");
    if (o.from_hole_only) continue;
    // The entry's matching hole, in the wall's surface frame.
    const auto& we = scene.structure[w.element];
    const double v = 0.5 * (o.bottom + o.top) - we.location.y(), h = o.top - o.bottom;
    bool found = false;
    for (const auto& hole : we.holes)
      found = found || (std::fabs(hole.u - o.u) < 0.011 && std::fabs(hole.v - v) < 0.011 && std::fabs(hole.width - o.width) < 0.011 &&
                        std::fabs(hole.height - h) < 0.011);
    if (!found)
      errors.push_back(at + what + " has no matching hole in wall \"" + w.name + "\": add {\"location\": [" + F(o.u, 3) + ", " +
                       F(v, 3) + "], \"dimensions\": [" + F(o.width, 3) + ", " + F(h, 3) + "]} to its \"holes\"");
  }
  for (size_t i = 0; i < room.openings.size(); ++i)
    for (size_t k = i + 1; k < room.openings.size(); ++k) {
      const Opening &a = room.openings[i], &b = room.openings[k];
      if (a.wall != b.wall) continue;
      double du = std::min(a.u + 0.5 * a.width, b.u + 0.5 * b.width) - std::max(a.u - 0.5 * a.width, b.u - 0.5 * b.width);
      double dv = std::min(a.top, b.top) - std::max(a.bottom, b.bottom);
      if (du > 1e-3 && dv > 1e-3)
        errors.push_back(at + kind_name(a) + " and " + kind_name(b) + " overlap on wall \"" + room.walls[a.wall].name + "\" (by " +
                         F(du) + " m along the wall); move one of them");
    }
  if (!has_door) errors.push_back(at + "the room has no door");
  int mains = 0;
  for (const auto& e : scene.structure) mains += e.main.value_or(false) ? 1 : 0;
  if (mains > 1) errors.push_back(at + std::to_string(mains) + " doors are marked \"main\"; mark only the entry door");
  return errors;
}

Json SpareRoomOpeningsExample() { return Json::parse(kExampleOpenings); }

std::string WallTable(const Scene& shell) {
  RoomModel room = BuildRoom(shell, "shell");
  std::ostringstream o;
  for (const auto& w : room.walls) {
    double lo, hi;
    WallSpan(room, w, shell, &lo, &hi);
    const auto& e = shell.structure[w.element];
    Vec2 c(e.location.x(), e.location.z());
    Vec2 p = c + lo * w.u_axis + 0.5 * w.thickness * w.normal, q = c + hi * w.u_axis + 0.5 * w.thickness * w.normal;
    bool runs_x = std::fabs(w.u_axis.x()) >= std::fabs(w.u_axis.y());
    char side = SideOf(w.facing);
    o << "- " << w.name << ": bounds the " << SideName(side) << " side of the room" << (w.name.back() == '2' ? " (the recess)" : "")
      << ", facing " << F(w.facing, 0) << "; its inner face runs along "
      << (runs_x ? "x from " + F(std::min(p.x(), q.x())) + " to " + F(std::max(p.x(), q.x())) + " at z = " + F(p.y())
                 : "z from " + F(std::min(p.y(), q.y())) + " to " + F(std::max(p.y(), q.y())) + " at x = " + F(p.x()))
      << "; \"along\" is the " << (runs_x ? "x" : "z") << " of the centre; height " << F(w.top - w.bottom) << " m\n";
  }
  return o.str();
}

// ---------------------------------------------------------------------------
// LLM steps.

ShellParams GenerateShellParams(LlmClient& client, const std::string& description, RoomShape shape,
                                const std::string& raw_answer_path, int repair_rounds) {
  const bool l = shape == RoomShape::kLShape;
  std::ostringstream sys;
  sys << "You read a room description and give the dimensions of the room's shell (walls, floor, ceiling), nothing else: "
         "no doors, no windows, no furniture.\n";
  sys << (l ? "The room is L-shaped: a bounding rectangle with one rectangular corner missing.\n"
            : "The room is a rectangle.\n");
  sys << "Conventions: metres; +X east, +Z south, so north is -Z. width_m is the inside east-west extent, depth_m the inside "
         "north-south extent"
      << (l ? " (of the bounding rectangle)" : "")
      << ", height_m the ceiling height (2.5 m when the description gives none). When only an area is given, choose "
         "plausible proportions.\n";
  if (l)
    sys << "cut_corner is the missing corner of the bounding rectangle (ne, nw, se or sw); cut_width_m and cut_depth_m are the "
           "east-west and north-south sizes of the missing rectangle.\n";
  sys << "Answer with one JSON object: {\"width_m\", \"depth_m\", \"height_m\""
      << (l ? ", \"cut_corner\", \"cut_width_m\", \"cut_depth_m\"" : "") << "}.";
  Json props = {{"width_m", {{"type", "number"}}}, {"depth_m", {{"type", "number"}}}, {"height_m", {{"type", "number"}}}};
  std::vector<std::string> req = {"width_m", "depth_m", "height_m"};
  if (l) {
    props["cut_corner"] = {{"type", "string"}, {"enum", {"ne", "nw", "se", "sw"}}};
    props["cut_width_m"] = {{"type", "number"}};
    props["cut_depth_m"] = {{"type", "number"}};
    req.insert(req.end(), {"cut_corner", "cut_width_m", "cut_depth_m"});
  }
  std::vector<ChatMessage> m = {ChatMessage::Text("system", sys.str())};
  if (l) {
    m.push_back(ChatMessage::Text("user", std::string("Room description:\n") + kLExampleDescription));
    m.push_back(ChatMessage::Text("assistant", kLExampleShell));
  } else {
    m.push_back(ChatMessage::Text("user", "Room description:\nA 20 m2 spare room (5.0 x 4.0 m) in a city flat, with one door in "
                                          "the south wall and a wide window in the north wall."));
    m.push_back(ChatMessage::Text("assistant", R"({"width_m": 5.0, "depth_m": 4.0, "height_m": 2.5})"));
  }
  m.push_back(ChatMessage::Text("user", "Room description:\n" + description));
  ChatRequest r;
  r.purpose = "room shell";
  r.json_schema = Json{{"type", "object"}, {"properties", props}, {"required", req}, {"additionalProperties", false}};
  r.schema_name = "room_shell";
  r.strict_schema = true;
  ShellParams out;
  auto validate = [&](Json* j) -> std::vector<std::string> {
    ShellParams p;
    p.shape = shape;
    try {
      JsonView v(*j, "shell answer");
      v.ExpectKeys({"width_m", "depth_m", "height_m", "cut_corner", "cut_width_m", "cut_depth_m"});
      p.width_m = v.At("width_m").Number();
      p.depth_m = v.At("depth_m").Number();
      if (v.Has("height_m")) p.height_m = v.At("height_m").Number();
      if (l) {
        p.cut_corner = Lower(v.At("cut_corner").String());
        p.cut_width_m = v.At("cut_width_m").Number();
        p.cut_depth_m = v.At("cut_depth_m").Number();
      }
    } catch (const InputError& e) {
      return {e.what()};
    }
    auto errors = ValidateShellParams(p);
    if (errors.empty()) out = p;
    return errors;
  };
  AskOptions ask;
  ask.what = "room shell";
  ask.label = "shell answer";
  ask.repair_rounds = repair_rounds;
  ask.raw_answer_path = raw_answer_path;
  AskJson(client, m, r, validate, ask);
  return out;
}

namespace {

std::string OpeningsSystemPrompt() {
  std::ostringstream o;
  o << "You place the doors and windows of a room on the walls of its shell, and the radiators or vents the description "
       "mentions. Add what the description states or clearly implies; every room needs at least one door. You do not "
       "compute coordinates: for each opening name its wall, the world coordinate of its centre along that wall (\"along\"), "
       "and a size.\n\n";
  o << "Size presets (width x height in m):";
  for (const auto& p : OpeningPresets()) o << " " << p.kind << " " << p.name << " " << F(p.width_m) << " x " << F(p.height_m) << ";";
  o << " or give width_m and height_m. Without a preset or size a door is \"single\" and a window \"large\": prefer larger "
       "windows, a room should not feel cramped.\n\n";
  o << "Rules:\n"
       "- An opening must fit within its wall's inner face: |along - centre of the face| + width/2 must stay inside the "
       "face's extent; keep at least 0.1 m from the corners.\n"
       "- Openings on the same wall must not overlap.\n"
       "- Every window's top (sill_m + height) must stay at least "
    << F(kHeaderClearanceM, 1)
    << " m below the top of its wall; the default sill is 0.9 m.\n"
       "- Doors start at the floor. \"swing\": in (default), out, sliding, none; \"hinge\": left or right as seen from "
       "inside the room facing the door; \"main\": true for the entry door only.\n"
       "- type \"opening\" is a doorway without a leaf.\n"
       "- Fixtures: radiators (default 1.0 x 0.6 m, 0.1 m above the floor) and vents (0.3 x 0.15 m), on a wall.\n\n";
  o << "Answer with one JSON object: {\"openings\": [{\"name\", \"type\", \"wall\", \"along\", optional \"preset\", "
       "\"width_m\", \"height_m\", \"sill_m\", \"swing\", \"hinge\", \"main\"}], \"fixtures\": [{\"name\", \"type\", \"wall\", "
       "\"along\", optional \"width_m\", \"height_m\", \"bottom_m\"}]}. Names are lower_snake_case (door_main, window_n).";
  return o.str();
}

Json OpeningsSchema() {
  Json num = {{"type", "number"}}, str = {{"type", "string"}};
  Json opening = {{"type", "object"},
                  {"properties",
                   {{"name", str},
                    {"type", {{"type", "string"}, {"enum", {"door", "window", "opening"}}}},
                    {"wall", str},
                    {"along", num},
                    {"preset", str},
                    {"width_m", num},
                    {"height_m", num},
                    {"sill_m", num},
                    {"swing", {{"type", "string"}, {"enum", {"in", "out", "sliding", "none"}}}},
                    {"hinge", {{"type", "string"}, {"enum", {"left", "right"}}}},
                    {"main", {{"type", "boolean"}}}}},
                  {"required", {"name", "type", "wall", "along"}}};
  Json fixture = {{"type", "object"},
                  {"properties",
                   {{"name", str},
                    {"type", {{"type", "string"}, {"enum", {"radiator", "vent"}}}},
                    {"wall", str},
                    {"along", num},
                    {"width_m", num},
                    {"height_m", num},
                    {"bottom_m", num}}},
                  {"required", {"name", "type", "wall", "along"}}};
  return {{"type", "object"},
          {"properties", {{"openings", {{"type", "array"}, {"items", opening}}}, {"fixtures", {{"type", "array"}, {"items", fixture}}}}},
          {"required", {"openings"}},
          {"additionalProperties", false}};
}

}  // namespace

Json GenerateStructure(LlmClient& client, const std::string& description, const Json& shell, const std::string& raw_answer_path,
                       int repair_rounds, const std::string& example_dir) {
  Scene shell_scene = SceneFromJson(shell, "shell");
  std::vector<ChatMessage> m = {ChatMessage::Text("system", OpeningsSystemPrompt())};
  // One shot: the spare room on its own shell.
  ShellParams ex;
  ex.width_m = 5.0;
  ex.depth_m = 4.0;
  ex.height_m = 2.5;
  Scene ex_shell = SceneFromJson(BuildShell(ex), "example shell");
  std::string ex_brief;
  try {
    ex_brief = ExampleBrief(example_dir);
  } catch (const InputError&) {
    ex_brief = "The room has one door in the south wall near the south-east corner, a wide window in the north wall with "
               "a radiator under it, and a second window in the west wall.";
  }
  m.push_back(ChatMessage::Text("user", "Room description:\n" + ex_brief + "\nWalls:\n" + WallTable(ex_shell)));
  m.push_back(ChatMessage::Text("assistant", kExampleOpenings));
  m.push_back(ChatMessage::Text("user", "Room description:\n" + description + "\nWalls:\n" + WallTable(shell_scene)));
  ChatRequest r;
  r.purpose = "doors and windows";
  r.json_schema = OpeningsSchema();
  r.schema_name = "room_openings";
  Json structure;
  auto validate = [&](Json* j) {
    std::vector<OpeningSpec> openings;
    std::vector<FixtureSpec> fixtures;
    auto errors = ParseOpeningSpecs(*j, &openings, &fixtures);
    if (!errors.empty()) return errors;
    return PlaceOpenings(shell, openings, fixtures, &structure);
  };
  AskOptions ask;
  ask.what = "list of openings";
  ask.label = "openings answer";
  ask.repair_rounds = repair_rounds;
  ask.raw_answer_path = raw_answer_path;
  AskJson(client, m, r, validate, ask);
  return structure;
}

namespace {

// Items a constraint file refers to, in first-mention order, and the states
// its modes need.
void ReferencedItems(const ConstraintSet& set, std::vector<std::string>* names, std::map<std::string, std::set<std::string>>* states) {
  std::set<std::string> seen;
  auto add = [&](const std::string& n) {
    if (!n.empty() && seen.insert(n).second) names->push_back(n);
  };
  for (const auto& a : set.activities)
    for (const auto& o : a.objects) add(o);
  for (const auto& c : set.clusters) {
    add(c.anchor);
    for (const auto& m : c.members) add(m);
  }
  for (const auto& m : set.modes) {
    for (const auto& [item, state] : m.states) {
      add(item);
      (*states)[item].insert(state);
    }
    for (const auto& mv : m.moves) add(mv);
  }
  for (const auto& c : set.constraints) {
    if (c.optional) continue;
    for (const auto& [key, sels] : c.selectors)
      for (const auto& s : sels)
        if (s.kind == SelectorKind::kItem) add(s.name);
    for (const auto& [a, b] : c.allow_pairs) {
      add(a);
      add(b);
    }
  }
}

const char* kFurnitureTask = R"(You furnish a room. You are given its verified structure (walls, floor, ceiling, doors, windows, fixtures) in the layout DSL and its description, and you write the "furniture" array: every object the room needs, each with a centre position, bounding-box dimensions, a facing direction and an orientation class.

Each entry: {"name": lower_snake_case, unique, not a structure name; "orientation": "directional" (has a front), "axial" (symmetric about one axis, e.g. a rug or a table) or "symmetric" (any rotation, e.g. a round lamp); "location": [x, y, z] of the centroid; "dimensions": [width, height, depth] in the object's own frame (depth is front to back); "facing": the compass bearing its front points to (0 north = -Z, 90 east = +X, 180 south = +Z, 270 west = -X); "color": "#RRGGBB"; optional "category" (bed, sofa, chair, desk, table, storage, screen, rug, lamp, plant, curtain, ...), optional "placement" ("floor", "wall", "ceiling" or "on:<item>"), optional "states": {"<state>": {"dimensions": [w, h, d], "offset": [x, y, z] in the item's frame}} for items that transform (a sofa bed "deployed")}.

Rules:
- Do not change the room structure: your answer has only the "furniture" key; furniture is strictly additive.
- Floor items stand on the floor (y = height / 2); items on another item use "placement": "on:<item>" and rest on its top; wall items (shelves on brackets, a wall TV, a curtain rail) use "placement": "wall", back flush to the wall, facing into the room.
- Keep every item inside the floor, use realistic sizes, avoid overlaps, and keep door swings and the space in front of windows clear. This is a first draft: a solver will refine positions, so prefer a sensible arrangement over precision.
- Zone checklists: for every zone the description implies, include its essentials even when the description names only the zone. Sleeping: bed, nightstand, lamp, wardrobe or dresser. Living: sofa, armchair, coffee table, media console and TV, rug, floor lamp. Kitchen: counter run, sink, cooktop, fridge. Bathroom: toilet, washbasin, shower or bath. Work: desk, office chair, task lamp, storage. Dining: table, chairs, sideboard.

Answer with one JSON object: {"furniture": [...]}.)";

}  // namespace

Json DraftFurniture(LlmClient& client, const std::string& description, const Json& structure, const ConstraintSet* constraints,
                    const std::string& example_dir, const std::string& raw_answer_path, int repair_rounds) {
  (void)SceneFromJson(structure, "structure");
  std::vector<ChatMessage> m = {ChatMessage::Text("system", kFurnitureTask)};
  // One shot: the spare room's structure and furniture.
  try {
    OneShotExample ex = LoadOneShotExample(example_dir.empty() ? DefaultExampleDir() : example_dir);
    if (ex.scene) {
      Json ex_structure = *ex.scene;
      Json ex_furniture = ex_structure.value("furniture", Json::array());
      ex_structure["furniture"] = Json::array();
      m.push_back(ChatMessage::Text("user", "Room description:\n" + ex.brief + "\nRoom structure:\n" + ex_structure.dump()));
      m.push_back(ChatMessage::Text("assistant", PromptJson(Json{{"furniture", ex_furniture}})));
    }
  } catch (const InputError&) {
    // No example on this machine: the task description stands alone.
  }
  std::string user = "Room description:\n" + description + "\n";
  if (constraints) {
    if (constraints->raw.contains("description") && constraints->raw["description"].is_string())
      user += "\nParsed scene description:\n" + constraints->raw["description"].get<std::string>() + "\n";
    std::vector<std::string> names;
    std::map<std::string, std::set<std::string>> states;
    ReferencedItems(*constraints, &names, &states);
    if (!names.empty()) user += "\nThe constraint file refers to these items; create each with exactly this name: " + Join(names, ", ") + ".\n";
    for (const auto& [item, st] : states)
      user += "Item \"" + item + "\" must declare the states: " + Join({st.begin(), st.end()}, ", ") + ".\n";
  }
  user += "\nRoom structure:\n" + structure.dump();
  m.push_back(ChatMessage::Text("user", user));

  Json item = {{"type", "object"},
               {"properties",
                {{"name", {{"type", "string"}}},
                 {"orientation", {{"type", "string"}, {"enum", {"directional", "axial", "symmetric"}}}},
                 {"location", {{"type", "array"}, {"items", {{"type", "number"}}}}},
                 {"dimensions", {{"type", "array"}, {"items", {{"type", "number"}}}}},
                 {"facing", {{"type", "number"}}},
                 {"color", {{"type", "string"}}},
                 {"category", {{"type", "string"}}},
                 {"placement", {{"type", "string"}}},
                 {"states", {{"type", "object"}}}}},
               {"required", {"name", "orientation", "location", "dimensions", "facing"}}};
  ChatRequest r;
  r.purpose = "furniture draft";
  r.json_schema = Json{{"type", "object"},
                       {"properties", {{"furniture", {{"type", "array"}, {"items", item}}}}},
                       {"required", {"furniture"}},
                       {"additionalProperties", false}};
  r.schema_name = "furniture";
  Json scene;
  auto validate = [&](Json* j) -> std::vector<std::string> {
    if (!j->contains("furniture") || !(*j)["furniture"].is_array()) return {"the answer has no \"furniture\" array"};
    Json s = structure;  // the structure is not the model's to change
    Json all = s.value("furniture", Json::array());
    for (const auto& it : (*j)["furniture"]) all.push_back(it);
    s["furniture"] = all;
    try {
      Scene parsed = SceneFromJson(s, "furniture draft");
      if (constraints) {
        ConstraintSet bound = *constraints;
        BindToScene(&bound, parsed);
      }
    } catch (const InputError& e) {
      return {e.what()};
    }
    scene = std::move(s);
    return {};
  };
  AskOptions ask;
  ask.what = "furniture array";
  ask.label = "furniture answer";
  ask.repair_rounds = repair_rounds;
  ask.raw_answer_path = raw_answer_path;
  AskJson(client, m, r, validate, ask);
  return scene;
}

// ---------------------------------------------------------------------------
// The pipeline.

RoomResult RunRoomPipeline(LlmClient& client, const std::string& description, const RoomOptions& o) {
  if (o.output_path.empty()) throw InputError("", "", "no output path for the scene");
  if (description.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError("", "", "the room description is empty");
  RoomResult res;
  const std::string stem = Stem(o.output_path);
  std::optional<ConstraintSet> constraints;
  if (!o.constraints_path.empty()) constraints = LoadConstraints(o.constraints_path);
  std::string full_description = description;
  if (constraints && constraints->raw.contains("description") && constraints->raw["description"].is_string())
    full_description += "\n\nParsed scene description:\n" + constraints->raw["description"].get<std::string>();

  Json structure;
  if (o.resume_from.empty()) {
    res.shape = o.shape ? ShapeCue{*o.shape, "given"} : ClassifyRoomShape(description);
    res.shell = GenerateShellParams(client, full_description, res.shape.shape, stem + ".shell.raw.txt", o.repair_rounds);
    Json shell = BuildShell(res.shell);
    res.shell_path = stem + ".shell.json";
    WriteFileAtomically(res.shell_path, PromptJson(shell) + "\n");
    structure = GenerateStructure(client, full_description, shell, stem + ".structure.raw.txt", o.repair_rounds, o.example_dir);
    res.structure_path = stem + ".structure.json";
    WriteFileAtomically(res.structure_path, PromptJson(structure) + "\n");
    if (o.pause) {
      res.paused = true;
      res.scene = structure;
      return res;
    }
  } else {
    // The reviewed structure: whatever the reviewer changed must still hold.
    structure = ReadJsonFile(o.resume_from);
    if (structure.is_object() && !structure.contains("furniture")) structure["furniture"] = Json::array();
    Scene s = SceneFromJson(structure, o.resume_from);
    auto errors = ValidateOpeningGeometry(s, o.resume_from);
    if (!errors.empty()) throw InputError(o.resume_from, "", "the reviewed structure is invalid: " + FirstErrors(errors));
    res.structure_path = o.resume_from;
    RoomModel room = BuildRoom(s, o.resume_from);
    res.shape = {room.shape == "L-shape" ? RoomShape::kLShape : RoomShape::kRectangle, "from the structure file"};
  }
  res.scene = DraftFurniture(client, full_description, structure, constraints ? &*constraints : nullptr, o.example_dir,
                             stem + ".furniture.raw.txt", o.repair_rounds);
  res.furniture_items = int(res.scene["furniture"].size());
  res.scene_path = o.output_path;
  WriteFileAtomically(o.output_path, PromptJson(res.scene) + "\n");
  return res;
}

}  // namespace f2s::llm
