#include "render/plan.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "checks/check_context.h"
#include "checks/check_util.h"
#include "checks/layout.h"
#include "dsl/scene_io.h"
#include "geometry/distance.h"
#include "geometry/sat.h"
#include "render/cairo_canvas.h"
#include "render/svg_canvas.h"

namespace f2s::render {

namespace {

// Colours: structure in greys and browns, information in colour-blind-safe
// hues (Okabe-Ito-like), the warning colour reserved for failures.
const Rgba kInk = Rgba::Hex("#222222");
const Rgba kMuted = Rgba::Hex("#666666");
const Rgba kWhite{1, 1, 1, 1};
const Rgba kHalo{1, 1, 1, 0.85};
const Rgba kWallFill = Rgba::Hex("#3b3b3b");
const Rgba kFloorFill = Rgba::Hex("#fbf8f2");
const Rgba kDoor = Rgba::Hex("#7a5230");
const Rgba kWindowFill = Rgba::Hex("#cfe3f5");
const Rgba kWindowLine = Rgba::Hex("#2f6da8");
const Rgba kRadFill = Rgba::Hex("#f6c6a0");
const Rgba kRadLine = Rgba::Hex("#c0581c");
const Rgba kVentFill = Rgba::Hex("#dbe6f0");
const Rgba kVentLine = Rgba::Hex("#4f6f9f");
const Rgba kZone = Rgba::Hex("#1b8a4b");
const Rgba kClear = Rgba::Hex("#0072b2");
const Rgba kWarn = Rgba::Hex("#d7191c");
const Rgba kItemDefault = Rgba::Hex("#b8ad9c");
const std::array<Rgba, 6> kPathColors = {Rgba::Hex("#009e73"), Rgba::Hex("#7a4fb3"), Rgba::Hex("#e69f00"),
                                         Rgba::Hex("#56b4e9"), Rgba::Hex("#cc79a7"), Rgba::Hex("#8c6d1f")};

std::string Num(double v, int precision = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  std::string s = buf;
  if (s == "-0.00" || s == "-0.0" || s == "-0") s = s.substr(1);
  return s;
}

// World (x, z) to pixels: north (-Z) up, east (+X) right.
struct Frame {
  double x0 = 0, z0 = 0, s = 100;
  Px origin = Px::Zero();
  Px P(const Vec2& w) const { return origin + s * Px(w.x() - x0, w.y() - z0); }
  std::vector<Px> P(const std::vector<Vec2>& ws) const {
    std::vector<Px> out;
    out.reserve(ws.size());
    for (const auto& w : ws) out.push_back(P(w));
    return out;
  }
};

double ScreenAngle(const Vec2& d) { return std::atan2(d.y(), d.x()); }

struct PxRect {
  double x0, y0, x1, y1;
  bool Overlaps(const PxRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

enum class Key {
  kWall, kDoor, kWindow, kOpening, kRadiator, kVent, kItem, kMounted, kZoneHull, kZoneRect,
  kClearOk, kClearBad, kPath, kPathFail, kBottleneck, kPocket, kOffender
};

struct LegendEntry {
  Key key;
  std::string text;
  Rgba color;
};

struct PathInfo {
  std::string id;
  bool pass = true;
  std::vector<Vec2> points;
  bool has_bottleneck = false;
  Vec2 bottleneck = Vec2::Zero();
  double max_width = 0, min_width = 0;
  Rgba color;
};

// A pocket a failing `navigable` check found: floor a disc fits in that it
// cannot walk to, marked at its deepest spot.
struct PocketMark {
  std::string id;
  Vec2 witness = Vec2::Zero();
  double area = 0, width = 0;
};

struct ClearBox {
  std::string id, item;
  std::vector<Vec2> corners;
  bool violated = false;
  double intrusion = 0;
};

struct ZoneShape {
  std::string id;
  std::vector<Vec2> points;
  bool rectangle = false;  // a free rectangle (solver or check), else the cluster hull
  std::string source;      // "solver", "check", "hull"
};

struct WallQuad {
  std::array<Vec2, 4> corners;  // inner start, inner end, outer end, outer start
};

std::vector<Vec2> ParsePoints(const Json& j) {
  std::vector<Vec2> out;
  if (!j.is_array()) return out;
  for (const auto& p : j)
    if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number())
      out.emplace_back(p[0].get<double>(), p[1].get<double>());
  return out;
}

bool ParsePoint(const Json& j, Vec2* out) {
  if (!j.is_array() || j.size() < 2 || !j[0].is_number() || !j[1].is_number()) return false;
  *out = Vec2(j[0].get<double>(), j[1].get<double>());
  return true;
}

double JsonNum(const Json& j, const char* key, double def) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return def;
  return j.at(key).get<double>();
}

std::vector<Vec2> RectCorners(const Vec2& c, double angle, double hw, double hd) {
  Vec2 ax(std::cos(angle), std::sin(angle)), az(-std::sin(angle), std::cos(angle));
  return {c + hw * ax + hd * az, c - hw * ax + hd * az, c - hw * ax - hd * az, c + hw * ax - hd * az};
}

Vec2 Centroid(const std::vector<Vec2>& pts) {
  Vec2 c = Vec2::Zero();
  for (const auto& p : pts) c += p;
  return pts.empty() ? c : Vec2(c / double(pts.size()));
}

// Walls as mitred quads along the floor polygon's edges: each edge takes
// the thickness of the wall on its line, and each outer corner is where the
// neighbouring outer faces meet, so corners close even when the file's
// walls are drawn a little long or short. Walls on no edge are drawn as
// their own rectangles.
std::vector<WallQuad> WallQuads(const RoomModel& room) {
  std::vector<WallQuad> quads;
  const auto& v = room.floor.vertices();
  size_t n = v.size();
  if (n < 3) return quads;
  std::vector<double> t(n, 0.0);
  std::vector<bool> used(room.walls.size(), false);
  std::vector<Vec2> out_n(n);
  for (size_t i = 0; i < n; ++i) {
    out_n[i] = EdgeOutwardNormal(room.floor, i);
    Vec2 mid = 0.5 * (v[i] + v[(i + 1) % n]);
    double best = 0.06;
    for (size_t w = 0; w < room.walls.size(); ++w) {
      const WallInfo& wi = room.walls[w];
      if (wi.normal.dot(-out_n[i]) < 0.95) continue;
      double d = std::fabs((mid - wi.inner_center).dot(wi.normal)) +
                 std::max(0.0, std::fabs((mid - wi.inner_center).dot(wi.u_axis)) - 0.5 * wi.length);
      if (d < best) {
        best = d;
        t[i] = wi.thickness;
        used[w] = true;
      }
    }
  }
  std::vector<Vec2> outer(n);
  for (size_t j = 0; j < n; ++j) {
    size_t i = (j + n - 1) % n;
    Vec2 pa = v[i] + t[i] * out_n[i], da = v[j] - v[i];
    Vec2 pb = v[j] + t[j] * out_n[j], db = v[(j + 1) % n] - v[j];
    double den = da.x() * db.y() - da.y() * db.x();
    if (std::fabs(den) < 1e-9 * da.norm() * db.norm()) {
      outer[j] = v[j] + std::max(t[i], t[j]) * out_n[j];
    } else {
      Vec2 w = pb - pa;
      double s = (w.x() * db.y() - w.y() * db.x()) / den;
      outer[j] = pa + s * da;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (t[i] <= 0) continue;
    size_t k = (i + 1) % n;
    quads.push_back({{v[i], v[k], outer[k], outer[i]}});
  }
  for (size_t w = 0; w < room.walls.size(); ++w) {
    if (used[w]) continue;
    const WallInfo& wi = room.walls[w];
    quads.push_back({{wi.start, wi.end, wi.end - wi.thickness * wi.normal, wi.start - wi.thickness * wi.normal}});
  }
  return quads;
}

Mode ResolveMode(const ConstraintSet* set, const std::string& mode) {
  if (!set) {
    if (!mode.empty() && mode != "default")
      throw std::invalid_argument("no mode \"" + mode + "\" (a scene without a constraint file has one mode, \"default\")");
    Mode m;
    m.id = "default";
    m.implicit = true;
    return m;
  }
  if (mode.empty()) return set->modes.front();
  const Mode* m = set->FindMode(mode);
  if (!m) {
    std::string known;
    for (const auto& x : set->modes) known += (known.empty() ? "" : ", ") + x.id;
    throw std::invalid_argument("no mode \"" + mode + "\" in the constraint file (modes: " + known + ")");
  }
  return *m;
}

// Item colours by category, for items the scene gives no colour.
Rgba CategoryColor(const std::string& category) {
  static const std::map<std::string, const char*> table = {
      {"bed", "#8fa8c8"},   {"sofa", "#7d9cc4"},  {"chair", "#7a7a7a"}, {"desk", "#c49a6c"},
      {"table", "#b5835a"}, {"storage", "#9c7b5b"}, {"screen", "#3a3a3a"}, {"rug", "#d8c8b0"},
      {"lamp", "#e8d9a8"},  {"plant", "#6a9f5b"}, {"curtain", "#c8c8c8"}, {"stove", "#b0b0b0"},
      {"oven", "#b0b0b0"},  {"fireplace", "#a0523d"}, {"heater", "#d9a07a"}};
  auto it = table.find(category);
  return it == table.end() ? kItemDefault : Rgba::Hex(it->second);
}

std::string TierLabel(int tier) { return "T" + std::to_string(tier); }

std::string ItemKindClass(const Item& it) {
  if (it.category == "rug") return "rug";
  switch (it.placement.kind) {
    case PlacementKind::kFloor: return "floor";
    case PlacementKind::kWall: return "wall-mounted";
    case PlacementKind::kCeiling: return "ceiling";
    case PlacementKind::kOn: return "on-top";
  }
  return "floor";
}

}  // namespace

struct PlanView::Data {
  const Scene* scene = nullptr;
  const RoomModel* room = nullptr;
  const ConstraintSet* set = nullptr;
  PlanOptions opt;
  Mode mode;
  ModeLayout layout;
  std::vector<CheckResult> results;  // this mode's
  std::vector<size_t> failures;      // indices into results, by tier
  std::vector<PathInfo> paths;
  std::vector<PocketMark> pockets;
  std::vector<ClearBox> clears;
  std::vector<ZoneShape> zones;
  std::set<std::string> offenders;
  bool heat_offender = false;
  std::vector<WallQuad> walls;
  std::vector<LegendEntry> legend;
  std::string title, subtitle;

  Frame frame;
  int width = 0, height = 0;
  double font = 11, margin = 16, label_pad = 20;
  double plan_top = 0, plan_bottom = 0, scale_y = 0, legend_y = 0, failures_y = 0;
  double legend_col_w = 200, legend_row_h = 20;
  int legend_cols = 1;
  std::vector<std::string> failure_lines;

  void Collect(const PlanInput& in);
  void Layout();
  void DrawTitle(Canvas* c) const;
  void DrawFloor(Canvas* c) const;
  void DrawZones(Canvas* c) const;
  void DrawSwings(Canvas* c) const;
  void DrawHeat(Canvas* c) const;
  void DrawItems(Canvas* c) const;
  void DrawClearances(Canvas* c) const;
  void DrawWalls(Canvas* c) const;
  void DrawPaths(Canvas* c, std::vector<PxRect>* taken) const;
  void DrawPockets(Canvas* c, std::vector<PxRect>* taken) const;
  void DrawOffenders(Canvas* c) const;
  void DrawItemLabels(Canvas* c, std::vector<PxRect>* taken) const;
  void DrawOpeningLabels(Canvas* c) const;
  void DrawZoneLabels(Canvas* c, std::vector<PxRect>* taken) const;
  void DrawScaleBar(Canvas* c) const;
  void DrawLegend(Canvas* c) const;
  void DrawSwatch(Canvas* c, const LegendEntry& e, double x, double y) const;
  bool IsOffender(const std::string& name) const { return offenders.count(name) > 0; }
};

void PlanView::Data::Collect(const PlanInput& in) {
  const Scene& sc = *scene;
  layout = BuildModeLayout(sc, mode);
  if (set) {
    if (in.evaluation) {
      for (const auto& r : in.evaluation->results)
        if (r.mode == mode.id) results.push_back(r);
    } else {
      EvaluateOptions eo;
      eo.only_mode = mode.id;
      Evaluation e = Evaluate(sc, *room, *set, eo);
      for (auto& r : e.results)
        if (r.mode == mode.id) results.push_back(std::move(r));
    }
  }
  for (size_t i = 0; i < results.size(); ++i)
    if (results[i].fail()) failures.push_back(i);
  std::stable_sort(failures.begin(), failures.end(),
                   [&](size_t a, size_t b) { return results[a].tier < results[b].tier; });

  // Paths, clearance boxes and offenders from the check records.
  int path_index = 0;
  for (const auto& r : results) {
    if (r.fail())
      for (const auto& o : r.offenders) {
        if (o == "radiator") heat_offender = true;
        else if (o != "wall") offenders.insert(o);
      }
    if (r.status == CheckStatus::kSkipped) continue;
    if (r.kind == "path_clearance" && r.data.is_object()) {
      PathInfo p;
      p.id = r.id;
      p.pass = r.pass();
      p.points = ParsePoints(r.data.value("path", Json::array()));
      p.has_bottleneck = r.data.contains("bottleneck") && ParsePoint(r.data.at("bottleneck"), &p.bottleneck);
      p.max_width = JsonNum(r.data, "max_width_m", 0);
      p.min_width = r.threshold;
      p.color = p.pass ? kPathColors[path_index++ % kPathColors.size()] : kWarn;
      paths.push_back(p);
    }
    if (r.kind == "navigable" && r.fail() && r.data.is_object() && r.data.contains("pockets") &&
        r.data.at("pockets").is_array()) {
      for (const auto& pk : r.data.at("pockets")) {
        PocketMark m;
        m.id = r.id;
        m.area = JsonNum(pk, "area_m2", 0);
        m.width = JsonNum(r.data, "min_width_m", 0.5);
        if (pk.contains("witness") && ParsePoint(pk.at("witness"), &m.witness)) pockets.push_back(m);
      }
    }
    if (r.kind == "clearance_zone" && r.data.is_object() && r.data.contains("zones") && r.data.at("zones").is_array()) {
      for (const auto& z : r.data.at("zones")) {
        ClearBox b;
        b.id = r.id;
        b.item = z.value("item", "");
        b.corners = ParsePoints(z.value("box", Json::array()));
        b.intrusion = JsonNum(z, "intrusion_m", 0);
        b.violated = b.intrusion > kContactTolerance;
        if (b.corners.size() >= 3) clears.push_back(b);
      }
    }
  }

  // Zones: the hulls of their clusters in this mode, and the free rectangles
  // the solver recorded in the scene (else the one the zone_free check found).
  if (set) {
    CheckContext ctx(sc, *room, *set, mode, layout);
    std::set<std::string> rect_done;
    if (sc.zones.is_array())
      for (const auto& z : sc.zones) {
        if (!z.is_object() || z.value("mode", mode.id) != mode.id) continue;
        Vec2 c;
        if (!z.contains("center") || !ParsePoint(z.at("center"), &c)) continue;
        Vec2 size(1, 1);
        if (z.contains("size_m")) ParsePoint(z.at("size_m"), &size);
        double facing = JsonNum(z, "facing", 180);
        Box b{PoseFromFacing(c.x(), c.y(), facing), 0.5 * size.x(), 0.5 * size.y()};
        ZoneShape s;
        s.id = z.value("id", "zone");
        s.points = BoxPolygon(b);
        s.rectangle = true;
        s.source = "solver";
        zones.push_back(s);
        rect_done.insert(s.id);
      }
    for (const auto& r : results) {
      if (r.kind != "zone_free" || !r.pass() || !r.data.is_object() || !r.data.contains("rectangle")) continue;
      std::string id = r.data.value("zone", "");
      if (id.empty() || rect_done.count(id)) continue;
      const Json& rect = r.data.at("rectangle");
      Vec2 c, size(1, 1);
      if (!rect.contains("center") || !ParsePoint(rect.at("center"), &c)) continue;
      if (r.data.contains("size_m")) ParsePoint(r.data.at("size_m"), &size);
      ZoneShape s;
      s.id = id;
      s.points = RectCorners(c, DegToRad(JsonNum(rect, "angle_deg", 0)), 0.5 * size.x(), 0.5 * size.y());
      s.rectangle = true;
      s.source = "check";
      zones.push_back(s);
      rect_done.insert(id);
    }
    for (const auto& z : set->zones) {
      if (!z.modes.empty() && std::find(z.modes.begin(), z.modes.end(), mode.id) == z.modes.end()) continue;
      auto hull = ZoneHull(z, ctx);
      if (hull.size() < 3) continue;
      ZoneShape s;
      s.id = z.id;
      s.points = hull;
      s.source = "hull";
      zones.insert(zones.begin(), s);  // hulls under rectangles
    }
  }

  walls = WallQuads(*room);

  // The legend names only what the plan shows.
  auto add = [&](Key k, const std::string& text, Rgba color = {}) { legend.push_back({k, text, color}); };
  if (!walls.empty()) add(Key::kWall, "wall");
  bool door = false, window = false, opening = false;
  for (const auto& o : room->openings) {
    door = door || o.kind == OpeningKind::kDoor;
    window = window || o.kind == OpeningKind::kWindow;
    opening = opening || o.kind == OpeningKind::kOpening;
  }
  if (door) add(Key::kDoor, "door, swing");
  if (window) add(Key::kWindow, "window");
  if (opening) add(Key::kOpening, "open threshold");
  bool radiator = false, vent = false;
  for (const auto& h : room->heat_sources) (h.vent ? vent : radiator) = true;
  if (radiator) add(Key::kRadiator, "radiator");
  if (vent) add(Key::kVent, "vent");
  if (!sc.furniture.empty()) add(Key::kItem, "item, front \xE2\x96\xB2");
  bool mounted = false;
  for (const auto& it : sc.furniture)
    mounted = mounted || it.placement.kind != PlacementKind::kFloor || it.category == "rug";
  if (mounted) add(Key::kMounted, "on / wall / ceiling item, rug");
  bool hull = false, rect = false;
  for (const auto& z : zones) (z.rectangle ? rect : hull) = true;
  if (hull) add(Key::kZoneHull, "zone (cluster hull)");
  if (rect) add(Key::kZoneRect, "free zone area");
  bool cok = false, cbad = false;
  for (const auto& b : clears) (b.violated ? cbad : cok) = true;
  if (cok) add(Key::kClearOk, "clearance box, free");
  if (cbad) add(Key::kClearBad, "clearance box, intruded");
  for (const auto& p : paths) {
    std::string t = p.id + ": " + (p.pass ? "clear " + Num(p.max_width) + " m" : "no path") + " (needs " +
                    Num(p.min_width) + ")";
    add(p.pass ? Key::kPath : Key::kPathFail, t, p.color);
  }
  bool bottleneck = false;
  for (const auto& p : paths) bottleneck = bottleneck || p.has_bottleneck;
  if (bottleneck) add(Key::kBottleneck, "bottleneck, clear width");
  if (!pockets.empty()) add(Key::kPocket, "pocket: floor the agent fits in but cannot reach");
  if (!offenders.empty() || heat_offender) add(Key::kOffender, "offender of a failing constraint");

  // Title and summary.
  if (title.empty()) title = mode.implicit ? "Plan" : "Plan \xE2\x80\x94 mode " + mode.id;
  int passed = 0, failed = 0, skipped = 0, t1_failed = 0;
  for (const auto& r : results) {
    if (r.status == CheckStatus::kSkipped) ++skipped;
    else if (r.pass()) ++passed;
    else ++failed;
    if (r.fail() && r.tier == 1) ++t1_failed;
  }
  if (!set) {
    subtitle = std::to_string(sc.furniture.size()) + " items; no constraint file";
  } else {
    subtitle = std::to_string(passed) + "/" + std::to_string(passed + failed) + " checks pass";
    if (skipped) subtitle += ", " + std::to_string(skipped) + " judged (skipped)";
    subtitle += t1_failed ? "; " + std::to_string(t1_failed) + " T1 failing" : "; T1 holds";
  }
  for (size_t i : failures) {
    const CheckResult& r = results[i];
    std::string line = TierLabel(r.tier) + "  " + r.id + " (" + r.kind + ")";
    if (!r.offenders.empty()) {
      line += ": ";
      for (size_t k = 0; k < r.offenders.size(); ++k) line += (k ? ", " : "") + r.offenders[k];
    }
    if (!r.detail.empty()) line += " \xE2\x80\x94 " + r.detail;
    failure_lines.push_back(line);
  }
}

void PlanView::Data::Layout() {
  width = std::max(240, opt.width_px);
  font = std::clamp(width * 0.0115, 10.0, 13.0);
  margin = std::max(8.0, font * 1.3);
  label_pad = font * 1.6 + 6;

  // World extent: the floor, the walls' outer faces, items, heat sources,
  // out-swinging doors, paths and zones.
  Vec2 lo(1e18, 1e18), hi(-1e18, -1e18);
  auto grow = [&](const Vec2& p) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& p : room->floor.vertices()) grow(p);
  for (const auto& q : walls)
    for (const auto& p : q.corners) grow(p);
  for (const auto& g : layout.items)
    for (const auto& p : BoxPolygon(g.box)) grow(p);
  for (const auto& h : room->heat_sources)
    for (const auto& p : BoxPolygon(h.footprint)) grow(p);
  for (const auto& o : room->openings)
    if (o.kind == OpeningKind::kDoor && o.swing == DoorSwing::kOut) {
      const WallInfo& w = room->walls[o.wall];
      grow(room->HingePoint(o) - (w.thickness + o.width) * w.normal);
    }
  for (const auto& p : paths)
    for (const auto& q : p.points) grow(q);
  for (const auto& z : zones)
    for (const auto& q : z.points) grow(q);
  if (lo.x() > hi.x()) { lo = Vec2(-1, -1); hi = Vec2(1, 1); }
  Vec2 pad(0.05, 0.05);
  lo -= pad;
  hi += pad;
  double bw = std::max(0.5, hi.x() - lo.x()), bh = std::max(0.5, hi.y() - lo.y());
  double avail = width - 2 * margin - 2 * label_pad;
  double s = avail / bw;
  if (bh * s > 1.4 * width) s = 1.4 * width / bh;
  double pw = bw * s, ph = bh * s;

  double y = margin;
  double title_h = font * 1.45 + font * 1.6;
  plan_top = y + title_h + label_pad;
  frame.s = s;
  frame.x0 = lo.x();
  frame.z0 = lo.y();
  frame.origin = Px(0.5 * (width - pw), plan_top);
  plan_bottom = plan_top + ph + label_pad;
  y = plan_bottom;
  if (opt.legend) {
    scale_y = y + font * 0.5;
    y = scale_y + font * 2.6;
    legend_y = y;
    Font f;
    f.size = font;
    double colw = 0;
    for (const auto& e : legend) colw = std::max(colw, 34 + EstimateTextWidth(e.text, f) + 18);
    double usable = width - 2 * margin;
    legend_col_w = std::min(colw, usable);
    legend_cols = std::max(1, int(usable / std::max(1.0, legend_col_w)));
    legend_row_h = font * 1.75;
    int rows = int((legend.size() + legend_cols - 1) / legend_cols);
    y += rows * legend_row_h + font * 0.6;
    failures_y = y;
    if (!failure_lines.empty()) {
      size_t shown = std::min(failure_lines.size(), size_t(std::max(0, opt.max_failures_listed)));
      bool more = shown < failure_lines.size();
      y += font * 1.6 + (shown + (more ? 1 : 0)) * font * 1.45;
    }
  }
  height = int(std::ceil(y + margin));
}

void PlanView::Data::DrawTitle(Canvas* c) const {
  Font t;
  t.size = font * 1.45;
  t.bold = true;
  c->Text(Px(margin, margin + t.size), FitText(title, t, width - 2 * margin), t);
  Font s;
  s.size = font;
  s.color = kMuted;
  c->Text(Px(margin, margin + t.size + font * 1.5), FitText(subtitle, s, width - 2 * margin), s);
}

void PlanView::Data::DrawFloor(Canvas* c) const {
  c->BeginGroup("floor");
  c->Poly(frame.P(room->floor.vertices()), Paint::FillLine(kFloorFill, kWallFill, 1));
  c->EndGroup();
}

void PlanView::Data::DrawZones(Canvas* c) const {
  if (zones.empty()) return;
  c->BeginGroup("zones");
  for (const auto& z : zones) {
    std::string tip = "zone " + z.id +
                      (z.source == "hull" ? " (hull of its cluster)"
                                          : z.source == "solver" ? " (free area placed by the solver)" : " (free area found by the check)");
    c->BeginGroup(z.rectangle ? "zone-rect" : "zone-hull", tip);
    if (z.rectangle)
      c->Poly(frame.P(z.points), Paint::FillLine(kZone.WithAlpha(0.16), kZone, 1.2, {5, 3}));
    else
      c->Poly(frame.P(z.points), Paint::FillLine(kZone.WithAlpha(0.06), kZone.WithAlpha(0.8), 1.4, {2, 3}));
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawSwings(Canvas* c) const {
  c->BeginGroup("door-swings");
  for (const auto& o : room->openings) {
    if (o.kind != OpeningKind::kDoor || o.swing != DoorSwing::kIn) continue;
    auto sector = room->SwingSector(o);
    if (sector.size() >= 3) c->Poly(frame.P(sector), Paint::Fill(kDoor.WithAlpha(0.07)));
  }
  c->EndGroup();
}

void PlanView::Data::DrawHeat(Canvas* c) const {
  if (room->heat_sources.empty()) return;
  c->BeginGroup("heat-sources");
  for (const auto& h : room->heat_sources) {
    auto poly = frame.P(BoxPolygon(h.footprint));
    c->BeginGroup(h.vent ? "vent" : "radiator", std::string(h.vent ? "vent " : "radiator ") + h.name);
    c->Poly(poly, Paint::FillLine(h.vent ? kVentFill : kRadFill, h.vent ? kVentLine : kRadLine, 1.2));
    // Fins along the long side of a radiator; a cross on a vent.
    if (h.vent) {
      c->Line(poly[0], poly[2], Stroke{kVentLine, 0.8, {}});
      c->Line(poly[1], poly[3], Stroke{kVentLine, 0.8, {}});
    } else {
      // Corners: (+w,-d) (+w,+d) (-w,+d) (-w,-d); fins across the longer side.
      Px along = poly[0] - poly[3], across = poly[2] - poly[3];
      if (along.norm() < across.norm()) std::swap(along, across);
      int fins = std::max(2, int(along.norm() / 6));
      for (int k = 1; k < fins; ++k) {
        Px p = poly[3] + along * (double(k) / fins);
        c->Line(p + 0.2 * across, p + 0.8 * across, Stroke{kRadLine, 0.7, {}});
      }
    }
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawItems(Canvas* c) const {
  const Scene& sc = *scene;
  // Rugs first, then floor items, wall items, items on others, ceiling items.
  auto rank = [&](int i) {
    const Item& it = sc.furniture[i];
    if (it.category == "rug") return 0;
    switch (it.placement.kind) {
      case PlacementKind::kFloor: return 1;
      case PlacementKind::kWall: return 2;
      case PlacementKind::kOn: return 3;
      case PlacementKind::kCeiling: return 4;
    }
    return 1;
  };
  std::vector<int> order(sc.furniture.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rank(a) < rank(b); });
  c->BeginGroup("items");
  for (int i : order) {
    const Item& it = sc.furniture[i];
    const ItemGeom& g = layout.items[i];
    Rgba base = it.color ? Rgba::Hex(*it.color, CategoryColor(it.category)) : CategoryColor(it.category);
    std::string cls = "item " + ItemKindClass(it) + (IsOffender(it.name) ? " offender" : "");
    std::string tip = it.name + " (" + it.category + ", " + it.placement.ToString() + "): " +
                      Num(2 * g.box.half_w) + " \xC3\x97 " + Num(2 * g.box.half_d) + " m, facing " +
                      Num(NormalizeBearing(g.facing), 0) + "\xC2\xB0, height " + Num(g.bottom) + "\xE2\x80\x93" +
                      Num(g.top) + " m" + (it.fixed ? ", fixed" : "");
    c->BeginGroup(cls, tip);
    auto poly = frame.P(BoxPolygon(g.box));
    int r = rank(i);
    Rgba fill = base.Mix(kWhite, 0.18);
    if (r == 0) c->Poly(poly, Paint::FillLine(base.WithAlpha(0.35), base.Mix(kInk, 0.4), 0.8, {4, 3}));
    else if (r == 1) c->Poly(poly, Paint::FillLine(fill, kInk, 1));
    else if (r == 2) c->Poly(poly, Paint::FillLine(fill.WithAlpha(g.obstacle ? 0.7 : 0.35), kInk, 1, {4, 2}));
    else if (r == 3) c->Poly(poly, Paint::FillLine(fill.WithAlpha(0.92), kInk, 0.8));
    else c->Poly(poly, Paint::Line(kInk, 1, {1.5, 2.5}));
    // Front mark: a triangle inside the front edge, pointing out.
    Rgba mark = (r == 4 ? kInk : (fill.Luminance() < 0.3 ? kWhite : kInk));
    if (it.orientation != Orientation::kSymmetric) {
      double hw = g.box.half_w * frame.s, hd = g.box.half_d * frame.s;
      double len = std::min({9.0, 0.6 * hd, 0.9 * hw}), half = std::min({6.0, 0.45 * hw, 0.8 * hd});
      if (len >= 2 && half >= 1.5) {
        Px f = frame.P(g.box.pose.ToWorld(0, g.box.half_d));
        Vec2 fw = g.box.pose.front(), rw = g.box.pose.right();
        Px fd(fw.x(), fw.y()), rd(rw.x(), rw.y());
        Px apex = f - 1.0 * fd;
        std::vector<Px> tri = {apex, apex - len * fd + half * rd, apex - len * fd - half * rd};
        c->NextClass("front-mark");
        c->Poly(tri, Paint::Fill(mark.WithAlpha(0.85)));
        if (it.orientation == Orientation::kAxial) {
          Px bk = frame.P(g.box.pose.ToWorld(0, -g.box.half_d)) + 1.0 * fd;
          std::vector<Px> tri2 = {bk, bk + len * fd + half * rd, bk + len * fd - half * rd};
          c->Poly(tri2, Paint::Fill(mark.WithAlpha(0.5)));
        }
      }
    }
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawClearances(Canvas* c) const {
  if (clears.empty()) return;
  c->BeginGroup("clearance-boxes");
  for (const auto& b : clears) {
    std::string tip = b.id + ": " + (b.item.empty() ? "" : b.item + " ") +
                      (b.violated ? "clearance intruded by " + Num(b.intrusion, 3) + " m" : "clearance free");
    c->BeginGroup(b.violated ? "clearance-box violated" : "clearance-box", tip);
    Rgba col = b.violated ? kWarn : kClear;
    c->Poly(frame.P(b.corners), Paint::FillLine(col.WithAlpha(b.violated ? 0.16 : 0.10), col, 1.1, {4, 3}));
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawWalls(Canvas* c) const {
  c->BeginGroup("walls");
  for (const auto& q : walls) {
    std::vector<Vec2> pts(q.corners.begin(), q.corners.end());
    c->NextClass("wall");
    c->Poly(frame.P(pts), Paint::FillLine(kWallFill, kWallFill, 0.5));
  }
  c->EndGroup();

  // Openings cut into the walls.
  c->BeginGroup("openings");
  double eps = 0.8 / frame.s;
  for (const auto& o : room->openings) {
    if (o.wall < 0 || o.wall >= int(room->walls.size())) continue;
    const WallInfo& w = room->walls[o.wall];
    Vec2 ctr = room->OpeningCenter(o), u = w.u_axis, n = w.normal;
    double hw = 0.5 * o.width, t = std::max(w.thickness, 0.02);
    std::vector<Vec2> gap = {ctr - hw * u + eps * n, ctr + hw * u + eps * n, ctr + hw * u - (t + eps) * n,
                             ctr - hw * u - (t + eps) * n};
    std::string kind = o.kind == OpeningKind::kDoor ? "door" : o.kind == OpeningKind::kWindow ? "window" : "opening";
    std::string tip = kind + " " + o.name + ": " + Num(o.width) + " m wide" +
                      (o.kind == OpeningKind::kWindow ? ", sill " + Num(o.sill()) + " m"
                                                      : o.kind == OpeningKind::kDoor ? std::string(", swings ") + ToString(o.swing) +
                                                                                           ", hinge " + ToString(o.hinge)
                                                                                     : std::string()) +
                      (o.main ? ", main entry" : "");
    c->BeginGroup(kind, tip);
    if (o.kind == OpeningKind::kWindow) {
      c->Poly(frame.P(gap), Paint::FillLine(kWindowFill, kWindowLine, 0.8));
      for (double f : {0.35, 0.65}) {
        Vec2 off = -(f * t) * n;
        c->Line(frame.P(ctr - hw * u + off), frame.P(ctr + hw * u + off), Stroke{kWindowLine, 0.8, {}});
      }
    } else {
      c->Poly(frame.P(gap), Paint::Fill(kFloorFill));
      // Jambs.
      for (double sgn : {-1.0, 1.0}) {
        Vec2 j = ctr + sgn * hw * u;
        c->Line(frame.P(j), frame.P(j - t * n), Stroke{kWallFill, 1.2, {}});
      }
      if (o.kind == OpeningKind::kOpening || o.swing == DoorSwing::kNone) {
        c->Line(frame.P(ctr - hw * u - 0.5 * t * n), frame.P(ctr + hw * u - 0.5 * t * n), Stroke{kDoor, 1, {2, 3}});
      } else if (o.swing == DoorSwing::kSliding) {
        // Two leaves in the wall's thickness, one drawn slid aside.
        c->Line(frame.P(ctr - hw * u - 0.3 * t * n), frame.P(ctr + 0.1 * hw * u - 0.3 * t * n), Stroke{kDoor, 2.2, {}});
        c->Line(frame.P(ctr - 0.1 * hw * u - 0.7 * t * n), frame.P(ctr + hw * u - 0.7 * t * n), Stroke{kDoor, 2.2, {}});
      } else {
        bool in = o.swing == DoorSwing::kIn;
        Vec2 hinge = room->HingePoint(o) - (in ? 0.0 : t) * n;
        Vec2 closed = (o.hinge == Hinge::kLeft ? 1.0 : -1.0) * u;
        Vec2 open = in ? n : Vec2(-n);
        double a0 = ScreenAngle(closed), a1 = ScreenAngle(open);
        while (a1 - a0 > kPi) a1 -= 2 * kPi;
        while (a1 - a0 < -kPi) a1 += 2 * kPi;
        c->NextClass(in ? "door-arc" : "door-arc out");
        c->Arc(frame.P(hinge), o.width * frame.s, a0, a1, Stroke{kDoor, 1, {3, 2}});
        c->NextClass("door-leaf");
        c->Line(frame.P(hinge), frame.P(hinge + o.width * open), Stroke{kDoor, 2.2, {}});
      }
    }
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawPaths(Canvas* c, std::vector<PxRect>* taken) const {
  if (paths.empty()) return;
  c->BeginGroup("circulation");
  // Markers: several constraints often share one bottleneck (every path
  // from the door squeezes past the same item); each is drawn once.
  struct Marker {
    Px at;
    double r = 0;
    bool blocked = false, pass = true;
    Rgba color;
    std::string text, ids;
  };
  std::vector<Marker> markers;
  for (const auto& p : paths) {
    std::string tip = p.id + ": " + (p.pass ? "path clear at " + Num(p.max_width) + " m" : "no path at " + Num(p.min_width) + " m") +
                      ", needs " + Num(p.min_width) + " m";
    c->BeginGroup(p.pass ? "circulation-path pass" : "circulation-path fail", tip);
    if (p.points.size() >= 2) {
      auto pts = frame.P(p.points);
      c->NextClass("path-line");
      c->Poly(pts, Paint::Line(p.color.WithAlpha(0.9), 2.4, p.pass ? std::vector<double>{} : std::vector<double>{6, 4}),
              false);
      c->Circle(pts.front(), 3.2, Paint::FillLine(kWhite, p.color, 1.6));
      c->Circle(pts.back(), 3.2, Paint::Fill(p.color));
    }
    c->EndGroup();
    if (!p.has_bottleneck) continue;
    Marker m;
    m.at = frame.P(p.bottleneck);
    m.r = 0.5 * p.max_width * frame.s;
    m.blocked = !(p.max_width > 1e-3 && m.r < 0.6 * width);
    m.pass = p.pass;
    m.color = p.color;
    m.text = p.pass ? Num(p.max_width) + " m clear"
                    : p.max_width > 1e-3 ? Num(p.max_width) + " m < " + Num(p.min_width)
                                         : "blocked (needs " + Num(p.min_width) + " m)";
    m.ids = p.id;
    bool merged = false;
    for (auto& o : markers)
      if ((o.at - m.at).norm() < 2 && std::fabs(o.r - m.r) < 1 && o.text == m.text) {
        o.ids += ", " + m.ids;
        merged = true;
      }
    if (!merged) markers.push_back(m);
  }
  for (const auto& m : markers) {
    c->BeginGroup(m.pass ? "bottleneck-marker" : "bottleneck-marker fail", "bottleneck of " + m.ids + ": " + m.text);
    if (!m.blocked) {
      c->NextClass("bottleneck");
      c->Circle(m.at, m.r, Paint::FillLine(m.color.WithAlpha(0.08), m.color, 1.2, {2, 2}));
    } else {
      c->NextClass("bottleneck blocked");
      double k = 5;
      c->Line(m.at + Px(-k, -k), m.at + Px(k, k), Stroke{kWarn, 2.2, {}});
      c->Line(m.at + Px(-k, k), m.at + Px(k, -k), Stroke{kWarn, 2.2, {}});
    }
    Font f;
    f.size = font * 0.9;
    f.bold = true;
    f.color = m.pass ? m.color.Mix(kInk, 0.35) : kWarn;
    f.halo = kHalo;
    double tw = EstimateTextWidth(m.text, f), r = m.blocked ? 5 : m.r;
    // The first free spot around the marker.
    std::vector<Px> cands = {m.at + Px(r + 6, -4), m.at + Px(-r - 6 - tw, -4), m.at + Px(-0.5 * tw, -r - 6),
                             m.at + Px(-0.5 * tw, r + 6 + f.size), m.at + Px(r + 6, f.size + 6),
                             m.at + Px(-r - 6 - tw, f.size + 6)};
    Px at = cands[0];
    for (const auto& q : cands) {
      PxRect rr{q.x(), q.y() - f.size, q.x() + tw, q.y() + 0.25 * f.size};
      bool hit = false;
      for (const auto& t : *taken) hit = hit || rr.Overlaps(t);
      if (!hit) { at = q; break; }
    }
    taken->push_back({at.x(), at.y() - f.size, at.x() + tw, at.y() + 0.25 * f.size});
    c->NextClass("bottleneck-label");
    c->Text(at, m.text, f);
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawPockets(Canvas* c, std::vector<PxRect>* taken) const {
  if (pockets.empty()) return;
  c->BeginGroup("pockets");
  Font f;
  f.size = font * 0.9;
  f.bold = true;
  f.color = kWarn;
  f.halo = kHalo;
  for (const auto& m : pockets) {
    std::string text = "pocket " + Num(m.area) + " m2";
    c->BeginGroup("pocket fail", m.id + ": " + Num(m.area) + " m2 a " + Num(m.width) + " m disc fits in but cannot reach");
    Px at = frame.P(m.witness);
    double r = std::max(4.0, 0.5 * m.width * frame.s);
    c->NextClass("pocket-marker");
    c->Circle(at, r, Paint::FillLine(kWarn.WithAlpha(0.15), kWarn, 1.4, {3, 2}));
    double tw = EstimateTextWidth(text, f);
    Px q = at + Px(-0.5 * tw, 0.35 * f.size);
    taken->push_back({q.x(), q.y() - f.size, q.x() + tw, q.y() + 0.25 * f.size});
    c->NextClass("pocket-label");
    c->Text(q, text, f);
    c->EndGroup();
  }
  c->EndGroup();
}

void PlanView::Data::DrawOffenders(Canvas* c) const {
  if (offenders.empty() && !heat_offender) return;
  c->BeginGroup("offenders");
  for (size_t i = 0; i < scene->furniture.size(); ++i) {
    const Item& it = scene->furniture[i];
    if (!IsOffender(it.name)) continue;
    std::string why;
    for (size_t k : failures)
      if (std::find(results[k].offenders.begin(), results[k].offenders.end(), it.name) != results[k].offenders.end())
        why += (why.empty() ? "" : ", ") + results[k].id;
    c->BeginGroup("offender", it.name + " breaks " + why);
    c->Poly(frame.P(BoxPolygon(layout.items[i].box)), Paint::Line(kWarn, 2.6));
    c->EndGroup();
  }
  if (heat_offender)
    for (const auto& h : room->heat_sources) {
      c->BeginGroup("offender", h.name);
      c->Poly(frame.P(BoxPolygon(h.footprint)), Paint::Line(kWarn, 2.6));
      c->EndGroup();
    }
  c->EndGroup();
}

void PlanView::Data::DrawItemLabels(Canvas* c, std::vector<PxRect>* taken) const {
  const Scene& sc = *scene;
  // Larger items first: they have the most room; small ones move aside.
  std::vector<int> order(sc.furniture.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  auto on_top = [&](int i) { return sc.furniture[i].placement.kind == PlacementKind::kOn; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (on_top(a) != on_top(b)) return !on_top(a);
    return layout.items[a].box.Area() > layout.items[b].box.Area();
  });
  c->BeginGroup("labels");
  std::vector<PxRect> placed;
  for (int i : order) {
    const Item& it = sc.furniture[i];
    const ItemGeom& g = layout.items[i];
    auto poly = frame.P(BoxPolygon(g.box));
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const auto& p : poly) {
      x0 = std::min(x0, p.x()); x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()); y1 = std::max(y1, p.y());
    }
    Font f;
    f.size = font * (on_top(i) ? 0.82 : 0.92);
    f.color = IsOffender(it.name) ? kWarn.Mix(kInk, 0.3) : kInk;
    f.bold = IsOffender(it.name);
    f.halo = kHalo;
    f.anchor = Anchor::kMiddle;
    double tw = EstimateTextWidth(it.name, f), th = f.size;
    double bw = x1 - x0, bh = y1 - y0;
    bool vertical = tw > 0.95 * bw && bh > 1.3 * bw && tw < 1.1 * bh;
    Px ctr = frame.P(g.box.pose.center());
    double ex = vertical ? th : tw, ey = vertical ? tw : th;
    // Centre, then above and below, then further out.
    std::vector<Px> cands = {ctr, ctr + Px(0, -1.2 * ey), ctr + Px(0, 1.2 * ey), ctr + Px(0, -2.4 * ey),
                             ctr + Px(0, 2.4 * ey), ctr + Px(0.6 * ex + 0.5 * bw, 0), ctr - Px(0.6 * ex + 0.5 * bw, 0)};
    Px at = ctr;
    for (const auto& q : cands) {
      PxRect r{q.x() - 0.5 * ex, q.y() - 0.5 * ey, q.x() + 0.5 * ex, q.y() + 0.5 * ey};
      bool hit = false;
      for (const auto& t : placed) hit = hit || r.Overlaps(t);
      for (const auto& t : *taken) hit = hit || r.Overlaps(t);
      if (!hit) { at = q; break; }
    }
    placed.push_back({at.x() - 0.5 * ex, at.y() - 0.5 * ey, at.x() + 0.5 * ex, at.y() + 0.5 * ey});
    c->NextClass("item-label");
    if (vertical) c->Text(at + Px(0.35 * th, 0), it.name, f, -90);
    else c->Text(at + Px(0, 0.35 * th), it.name, f);
  }
  c->EndGroup();
}

void PlanView::Data::DrawZoneLabels(Canvas* c, std::vector<PxRect>* taken) const {
  if (zones.empty()) return;
  Font f;
  f.size = font * 0.85;
  f.italic = true;
  f.color = kZone.Mix(kInk, 0.25);
  f.halo = kHalo;
  f.anchor = Anchor::kMiddle;
  c->BeginGroup("zone-labels");
  std::set<std::string> done;
  // One label per zone, inside the top of its hull (or rectangle).
  for (const auto& z : zones) {
    if (done.count(z.id)) continue;
    done.insert(z.id);
    auto pts = frame.P(z.points);
    double top = 1e18;
    for (const auto& p : pts) top = std::min(top, p.y());
    Px at(frame.P(Centroid(z.points)).x(), top + 1.2 * f.size);
    double tw = EstimateTextWidth(z.id, f);
    taken->push_back({at.x() - 0.5 * tw, at.y() - f.size, at.x() + 0.5 * tw, at.y() + 0.25 * f.size});
    c->NextClass("zone-label");
    c->Text(at, z.id, f);
  }
  c->EndGroup();
}

void PlanView::Data::DrawOpeningLabels(Canvas* c) const {
  Font f;
  f.size = font * 0.8;
  f.color = kMuted;
  f.italic = true;
  f.anchor = Anchor::kMiddle;
  c->BeginGroup("opening-labels");
  for (const auto& o : room->openings) {
    if (o.wall < 0 || o.wall >= int(room->walls.size())) continue;
    const WallInfo& w = room->walls[o.wall];
    std::string text = o.name + (o.main && o.kind != OpeningKind::kWindow ? " (entry)" : "");
    Px u(w.u_axis.x(), w.u_axis.y()), out(-w.normal.x(), -w.normal.y());
    double deg = RadToDeg(std::atan2(u.y(), u.x()));
    while (deg > 90) deg -= 180;
    while (deg <= -90) deg += 180;
    double th = DegToRad(deg);
    Px up(std::sin(th), -std::cos(th));  // the text's "up" on screen
    Px face = frame.P(room->OpeningCenter(o) - w.thickness * w.normal);
    double gap = 3;
    Px at = up.dot(out) > 0 ? face + (gap)*out : face + (gap + 0.78 * f.size) * out;
    c->Text(at, text, f, deg);
  }
  c->EndGroup();
}

void PlanView::Data::DrawScaleBar(Canvas* c) const {
  const double nice[] = {0.1, 0.2, 0.25, 0.5, 1, 2, 2.5, 5, 10, 20, 50};
  double len = nice[0];
  for (double n : nice)
    if (n * frame.s <= std::max(80.0, 0.28 * width)) len = n;
  double x = margin, y = scale_y + font * 0.9;
  c->BeginGroup("scale-bar", "scale bar: " + Num(len, 2) + " m");
  int segs = 4;
  double seg = len * frame.s / segs;
  for (int k = 0; k < segs; ++k)
    c->Rect(x + k * seg, y, seg, 6, Paint::FillLine(k % 2 ? kWhite : kInk, kInk, 0.8));
  Font f;
  f.size = font * 0.85;
  f.anchor = Anchor::kMiddle;
  c->Text(Px(x, y + 6 + f.size * 1.3), "0", f);
  auto lab = [](double v) {
    std::string s = Num(v, 2);
    while (s.find('.') != std::string::npos && (s.back() == '0' || s.back() == '.')) {
      bool dot = s.back() == '.';
      s.pop_back();
      if (dot) break;
    }
    return s;
  };
  c->Text(Px(x + 2 * seg, y + 6 + f.size * 1.3), lab(len / 2), f);
  c->Text(Px(x + 4 * seg, y + 6 + f.size * 1.3), lab(len) + " m", f);
  c->EndGroup();
  // North arrow.
  double nx = width - margin - font, ny = scale_y + font * 0.2;
  c->BeginGroup("north-arrow", "north (-Z) is up");
  c->Poly({Px(nx, ny), Px(nx + 0.55 * font, ny + 1.5 * font), Px(nx, ny + 1.15 * font), Px(nx - 0.55 * font, ny + 1.5 * font)},
          Paint::Fill(kInk));
  Font nf;
  nf.size = font * 0.9;
  nf.bold = true;
  nf.anchor = Anchor::kEnd;
  c->Text(Px(nx - 0.8 * font, ny + 1.4 * font), "N", nf);
  c->EndGroup();
}

void PlanView::Data::DrawSwatch(Canvas* c, const LegendEntry& e, double x, double y) const {
  // A 26 x 14 icon with its top-left at (x, y).
  double w = 26, h = 14;
  Px a(x, y), b(x + w, y + h);
  std::vector<Px> box = {a, Px(b.x(), a.y()), b, Px(a.x(), b.y())};
  switch (e.key) {
    case Key::kWall: c->Rect(x, y + 4, w, 6, Paint::Fill(kWallFill)); break;
    case Key::kDoor:
      c->Rect(x, y + h - 3, 6, 3, Paint::Fill(kWallFill));
      c->Line(Px(x + 6, y + h - 1.5), Px(x + 6, y), Stroke{kDoor, 2, {}});
      c->Arc(Px(x + 6, y + h - 1.5), h - 1.5, -kPi / 2, 0, Stroke{kDoor, 1, {3, 2}});
      break;
    case Key::kWindow:
      c->Rect(x, y + 4, w, 6, Paint::FillLine(kWindowFill, kWindowLine, 0.8));
      c->Line(Px(x, y + 7), Px(x + w, y + 7), Stroke{kWindowLine, 0.8, {}});
      break;
    case Key::kOpening:
      c->Rect(x, y + 4, 6, 6, Paint::Fill(kWallFill));
      c->Rect(x + w - 6, y + 4, 6, 6, Paint::Fill(kWallFill));
      c->Line(Px(x + 6, y + 7), Px(x + w - 6, y + 7), Stroke{kDoor, 1, {2, 3}});
      break;
    case Key::kRadiator: c->Rect(x, y + 3, w, 8, Paint::FillLine(kRadFill, kRadLine, 1.2)); break;
    case Key::kVent:
      c->Rect(x, y + 3, w, 8, Paint::FillLine(kVentFill, kVentLine, 1.2));
      c->Line(Px(x, y + 3), Px(x + w, y + 11), Stroke{kVentLine, 0.8, {}});
      break;
    case Key::kItem:
      c->Poly(box, Paint::FillLine(kItemDefault, kInk, 1));
      c->Poly({Px(x + w / 2, y + 1), Px(x + w / 2 + 4, y + 7), Px(x + w / 2 - 4, y + 7)}, Paint::Fill(kInk));
      break;
    case Key::kMounted: c->Poly(box, Paint::FillLine(kItemDefault.WithAlpha(0.6), kInk, 1, {4, 2})); break;
    case Key::kZoneHull: c->Poly(box, Paint::FillLine(kZone.WithAlpha(0.06), kZone, 1.4, {2, 3})); break;
    case Key::kZoneRect: c->Poly(box, Paint::FillLine(kZone.WithAlpha(0.16), kZone, 1.2, {5, 3})); break;
    case Key::kClearOk: c->Poly(box, Paint::FillLine(kClear.WithAlpha(0.1), kClear, 1.1, {4, 3})); break;
    case Key::kClearBad: c->Poly(box, Paint::FillLine(kWarn.WithAlpha(0.16), kWarn, 1.1, {4, 3})); break;
    case Key::kPath:
    case Key::kPathFail:
      c->Poly({Px(x, y + h - 2), Px(x + 10, y + 4), Px(x + w, y + 6)},
              Paint::Line(e.color, 2.4, e.key == Key::kPathFail ? std::vector<double>{6, 4} : std::vector<double>{}), false);
      break;
    case Key::kBottleneck: c->Circle(Px(x + w / 2, y + h / 2), 6, Paint::FillLine(kInk.WithAlpha(0.06), kInk, 1.2, {2, 2})); break;
    case Key::kPocket: c->Circle(Px(x + w / 2, y + h / 2), 6, Paint::FillLine(kWarn.WithAlpha(0.15), kWarn, 1.4, {3, 2})); break;
    case Key::kOffender: c->Poly(box, Paint::FillLine(kItemDefault, kWarn, 2.6)); break;
  }
}

void PlanView::Data::DrawLegend(Canvas* c) const {
  c->BeginGroup("legend");
  Font f;
  f.size = font;
  for (size_t k = 0; k < legend.size(); ++k) {
    int col = int(k) % legend_cols, row = int(k) / legend_cols;
    double x = margin + col * legend_col_w, y = legend_y + row * legend_row_h;
    c->BeginGroup("legend-entry");
    DrawSwatch(c, legend[k], x, y);
    c->Text(Px(x + 34, y + 11), FitText(legend[k].text, f, legend_col_w - 40), f);
    c->EndGroup();
  }
  c->EndGroup();
  if (failure_lines.empty()) return;
  c->BeginGroup("failures");
  Font h;
  h.size = font;
  h.bold = true;
  h.color = kWarn;
  double y = failures_y + font * 1.1;
  c->Text(Px(margin, y), std::to_string(failure_lines.size()) + " failing in this mode", h);
  Font lf;
  lf.size = font * 0.9;
  size_t shown = std::min(failure_lines.size(), size_t(std::max(0, opt.max_failures_listed)));
  for (size_t k = 0; k < shown; ++k) {
    y += font * 1.45;
    c->NextClass("failure");
    c->Text(Px(margin, y), FitText(failure_lines[k], lf, width - 2 * margin), lf);
  }
  if (shown < failure_lines.size()) {
    y += font * 1.45;
    lf.color = kMuted;
    c->Text(Px(margin, y), "\xE2\x80\xA6 and " + std::to_string(failure_lines.size() - shown) + " more", lf);
  }
  c->EndGroup();
}

PlanView::PlanView(const PlanInput& in, const std::string& mode, const PlanOptions& options)
    : d_(std::make_unique<Data>()) {
  if (!in.scene || !in.room) throw std::invalid_argument("PlanView: scene and room are required");
  d_->scene = in.scene;
  d_->room = in.room;
  d_->set = in.constraints;
  d_->opt = options;
  d_->title = options.title;
  d_->mode = ResolveMode(in.constraints, mode);
  d_->Collect(in);
  d_->Layout();
}

PlanView::~PlanView() = default;
PlanView::PlanView(PlanView&&) noexcept = default;
PlanView& PlanView::operator=(PlanView&&) noexcept = default;

int PlanView::width() const { return d_->width; }
int PlanView::height() const { return d_->height; }
const std::string& PlanView::mode() const { return d_->mode.id; }

void PlanView::Draw(Canvas* c) const {
  const Data& d = *d_;
  c->BeginGroup("plan mode-" + d.mode.id);
  c->Rect(0, 0, d.width, d.height, Paint::Fill(kWhite));
  d.DrawTitle(c);
  d.DrawFloor(c);
  d.DrawZones(c);
  d.DrawSwings(c);
  d.DrawHeat(c);
  d.DrawItems(c);
  d.DrawClearances(c);
  d.DrawWalls(c);
  d.DrawOffenders(c);
  std::vector<PxRect> taken;
  d.DrawPaths(c, &taken);
  d.DrawPockets(c, &taken);
  d.DrawZoneLabels(c, &taken);
  d.DrawItemLabels(c, &taken);
  d.DrawOpeningLabels(c);
  if (d.opt.legend) {
    d.DrawScaleBar(c);
    d.DrawLegend(c);
  }
  c->EndGroup();
}

std::vector<std::string> PlanModes(const ConstraintSet* set, const std::string& mode) {
  if (!mode.empty()) return {ResolveMode(set, mode).id};
  if (!set) return {"default"};
  std::vector<std::string> out;
  for (const auto& m : set->modes) out.push_back(m.id);
  return out;
}

namespace {

// Every requested mode's plan, evaluated once.
std::vector<PlanView> BuildViews(const PlanInput& input, const std::string& mode, const PlanOptions& options) {
  PlanInput in = input;
  Evaluation e;
  if (in.constraints && !in.evaluation) {
    EvaluateOptions eo;
    eo.only_mode = mode;
    if (!mode.empty()) ResolveMode(in.constraints, mode);  // a clear error before the checks run
    e = Evaluate(*in.scene, *in.room, *in.constraints, eo);
    in.evaluation = &e;
  }
  std::vector<PlanView> views;
  for (const auto& m : PlanModes(in.constraints, mode)) views.emplace_back(in, m, options);
  return views;
}

void DrawStack(const std::vector<PlanView>& views, Canvas* c) {
  double y = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    c->BeginGroup("", "", 0, y);
    views[k].Draw(c);
    c->EndGroup();
    y += views[k].height();
    if (k + 1 < views.size()) {
      c->Line(Px(0, y), Px(c->width(), y), Stroke{Rgba::Hex("#bbbbbb"), 1, {}});
    }
  }
}

void StackSize(const std::vector<PlanView>& views, int* w, int* h) {
  *w = 0;
  *h = 0;
  for (const auto& v : views) {
    *w = std::max(*w, v.width());
    *h += v.height();
  }
}

}  // namespace

std::string RenderPlanSvg(const PlanInput& input, const std::string& mode, const PlanOptions& options, bool standalone) {
  auto views = BuildViews(input, mode, options);
  int w, h;
  StackSize(views, &w, &h);
  std::string title = views.size() == 1 ? "Plan, mode " + views[0].mode() : "Plans, one per mode";
  SvgCanvas c(w, h, "f2s-plan", title);
  DrawStack(views, &c);
  return c.Finish(standalone);
}

std::string RenderPlanPng(const PlanInput& input, const std::string& mode, const PlanOptions& options) {
  auto views = BuildViews(input, mode, options);
  int w, h;
  StackSize(views, &w, &h);
  CairoCanvas c(w, h);
  DrawStack(views, &c);
  return c.EncodePng();
}

std::string RenderPlanPng(const Scene& scene, const RoomModel& room, const ConstraintSet* constraints,
                          const std::string& mode, int width_px) {
  PlanOptions o;
  o.width_px = width_px;
  return RenderPlanPng(PlanInput{&scene, &room, constraints, nullptr}, mode, o);
}

std::string RenderPlanSvg(const Scene& scene, const RoomModel& room, const ConstraintSet* constraints,
                          const std::string& mode, int width_px) {
  PlanOptions o;
  o.width_px = width_px;
  return RenderPlanSvg(PlanInput{&scene, &room, constraints, nullptr}, mode, o);
}

void WritePlanFile(const std::string& path, const PlanInput& input, const std::string& mode, const PlanOptions& options) {
  std::string ext;
  size_t dot = path.find_last_of('.');
  size_t slash = path.find_last_of('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ext = path.substr(dot + 1);
  for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == "svg") WriteFileAtomically(path, RenderPlanSvg(input, mode, options));
  else if (ext == "png") WriteFileAtomically(path, RenderPlanPng(input, mode, options));
  else throw std::invalid_argument("cannot tell the format of \"" + path + "\": the output must end in .svg or .png");
}

}  // namespace f2s::render
