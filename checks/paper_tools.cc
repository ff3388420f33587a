#include "checks/paper_tools.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "dsl/constraints_io.h"
#include "dsl/resolve.h"
#include "geometry/distance.h"
#include "geometry/free_space.h"
#include "geometry/sat.h"

namespace f2s {

// environment_checks.cc
double WindowObstructionRatio(const Opening& w, const CheckContext& ctx, double band, std::vector<std::string>* blockers);

namespace {

using Tool = std::function<Json(const JsonView&, const CheckContext&)>;

Selector Sel(const JsonView& args, const std::string& key) {
  Selector s;
  std::string err = ParseSelector(args.At(key).String(), &s);
  if (!err.empty()) args.At(key).Fail(err);
  return s;
}

int ItemArg(const JsonView& args, const std::string& key, const CheckContext& ctx) {
  std::string name = args.At(key).String();
  int i = ctx.scene.ItemIndex(name);
  if (i < 0) args.At(key).Fail("\"" + name + "\" is not an item of the scene");
  return i;
}

const Opening* OpeningArg(const JsonView& args, const std::string& key, const CheckContext& ctx) {
  std::string name = args.At(key).String();
  if (name.rfind("window:", 0) == 0 || name.rfind("door:", 0) == 0) name = name.substr(name.find(':') + 1);
  const Opening* o = ctx.room.FindOpening(name);
  if (!o) args.At(key).Fail("\"" + name + "\" is not a door, window or opening of the scene");
  return o;
}

Vec2 PointArg(const JsonView& args, const std::string& key, const CheckContext& ctx) {
  const Json& v = args.At(key).json();
  if (v.is_array()) {
    auto p = args.At(key).Numbers(2);
    return {p[0], p[1]};
  }
  Vec2 p;
  if (!SelectorPoint(Sel(args, key), ctx, &p)) args.At(key).Fail("resolves to no point");
  return p;
}

Json P(const Vec2& p) { return Json::array({p.x(), p.y()}); }

std::vector<std::vector<Vec2>> Shapes(const JsonView& args, const std::string& key, const CheckContext& ctx) {
  auto shapes = SelectorShapes(Sel(args, key), ctx);
  if (shapes.empty()) args.At(key).Fail("resolves to nothing");
  return shapes;
}

double PersonaParam(const CheckContext& ctx, const std::string& who, const std::string& param) {
  ParamValue v;
  ResolvePersonaRef(ctx.set, "persona:" + (who.empty() ? std::string("*") : who) + "." + param, "", &v);
  return v.value();
}

// Free distance from `from` along unit `dir` to the first obstacle (other
// than `skip`) or the floor's boundary.
double RayClearance(const Vec2& from, const Vec2& dir, const CheckContext& ctx, const std::set<int>& skip) {
  double best = 20.0;
  for (size_t i = 0; i < ctx.room.floor.size(); ++i) {
    Vec2 a = ctx.room.floor.EdgeStart(i), e = ctx.room.floor.Edge(i);
    double den = dir.x() * e.y() - dir.y() * e.x();
    if (std::fabs(den) < 1e-12) continue;
    Vec2 d = a - from;
    double t = (d.x() * e.y() - d.y() * e.x()) / den, u = (d.x() * dir.y() - d.y() * dir.x()) / den;
    if (t >= 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  for (const auto& [id, poly] : ctx.Obstacles(skip)) {
    double lo = 0, hi = best;
    if (SegmentLengthInConvex(from, from + best * dir, poly) <= 1e-9) continue;
    for (int it = 0; it < 40; ++it) {  // first entry along the ray
      double m = 0.5 * (lo + hi);
      (SegmentLengthInConvex(from, from + m * dir, poly) > 1e-9 ? hi : lo) = m;
    }
    best = std::min(best, hi);
  }
  return best;
}

const std::map<std::string, Tool>& Tools() {
  static const std::map<std::string, Tool> t = {
      {"boundary_check",
       [](const JsonView& a, const CheckContext& c) {
         return Json(BoxOutsideDepth(c.layout.items[ItemArg(a, "obj", c)].box, c.room.floor) <= kContactTolerance);
       }},
      {"bbox_collision",
       [](const JsonView& a, const CheckContext& c) {
         int i = ItemArg(a, "obj_a", c), j = ItemArg(a, "obj_b", c);
         const ItemGeom &gi = c.layout.items[i], &gj = c.layout.items[j];
         if (std::min(gi.top, gj.top) - std::max(gi.bottom, gj.bottom) <= 0) return Json(0.0);
         double inter = ConvexIntersectionArea(c.Footprint(i), c.Footprint(j));
         return Json(100.0 * inter / std::max(1e-12, std::min(gi.box.Area(), gj.box.Area())));
       }},
      {"contact_check",
       [](const JsonView& a, const CheckContext& c) {
         int i = ItemArg(a, "obj", c);
         Constraint k;
         k.id = "contact_check";
         k.kind = "supported";
         k.numbers["tolerance_m"] = 0.02;
         Selector s;
         ParseSelector(c.Name(i), &s);
         k.selectors["targets"] = {s};
         return Json(CheckSupported(k, c).pass());
       }},
      {"wall_angle_check",
       [](const JsonView& a, const CheckContext& c) {
         const ItemGeom& g = c.layout.items[ItemArg(a, "obj", c)];
         int w = c.room.NearestWall(g.box.pose.center());
         return Json(w < 0 ? 180.0 : AngleDiffDeg(g.facing, c.room.walls[w].facing));
       }},
      {"object_exist", [](const JsonView& a, const CheckContext& c) { return Json(c.scene.ItemIndex(a.At("name").String()) >= 0); }},
      {"object_info",
       [](const JsonView& a, const CheckContext& c) {
         int i = ItemArg(a, "name", c);
         const Item& it = c.scene.furniture[i];
         const ItemGeom& g = c.layout.items[i];
         Vec2 p = g.box.pose.center();
         return Json{{"dimensions", {2 * g.box.half_w, g.top - g.bottom, 2 * g.box.half_d}},
                     {"location", {p.x(), 0.5 * (g.top + g.bottom), p.y()}},
                     {"facing", g.facing},
                     {"category", it.category},
                     {"placement", it.placement.ToString()}};
       }},
      {"size_ratio",
       [](const JsonView& a, const CheckContext& c) {
         return Json(100.0 * c.layout.items[ItemArg(a, "obj", c)].box.Area() / c.room.floor.Area());
       }},
      {"pathfinding",
       [](const JsonView& a, const CheckContext& c) {
         double w = a.OptNumber("width").value_or(0.6);
         auto path = c.Clearance().ShortestPath(PathEnd::Point(PointArg(a, "start", c)), PathEnd::Point(PointArg(a, "end", c)), w);
         if (path.empty()) return Json(nullptr);
         Json out = Json::array();
         for (const auto& p : path) out.push_back(P(p));
         return out;
       }},
      {"path_width",
       [](const JsonView& a, const CheckContext& c) {
         auto pv = a.At("path");
         pv.ExpectArray();
         std::vector<Vec2> path;
         for (size_t k = 0; k < pv.Size(); ++k) {
           auto p = pv.At(k).Numbers(2);
           path.emplace_back(p[0], p[1]);
         }
         if (path.size() < 2) pv.Fail("expected at least two waypoints");
         // The path's own clearance: the nearest obstacle or wall to any of its segments.
         double best = 1e9;
         Vec2 where = path[0];
         std::vector<std::vector<Vec2>> sites;
         for (auto& [id, poly] : c.Obstacles()) sites.push_back(poly);
         for (size_t k = 0; k + 1 < path.size(); ++k) {
           for (const auto& poly : sites)
             for (size_t e = 0; e < poly.size(); ++e) {
               Vec2 p, q;
               double d = SegmentSegmentDistance(path[k], path[k + 1], poly[e], poly[(e + 1) % poly.size()], &p, &q);
               if (d < best) { best = d; where = p; }
             }
           for (size_t e = 0; e < c.room.floor.size(); ++e) {
             Vec2 p, q;
             double d = SegmentSegmentDistance(path[k], path[k + 1], c.room.floor.EdgeStart(e), c.room.floor.EdgeEnd(e), &p, &q);
             if (d < best) { best = d; where = p; }
           }
         }
         return Json{{"min_width", 2 * best}, {"bottleneck", P(where)}};
       }},
      {"articulation_zone",
       [](const JsonView& a, const CheckContext& c) {
         const Opening* o = OpeningArg(a, "obj", c);
         auto sector = c.room.SwingSector(*o);
         if (sector.empty()) return Json(nullptr);
         double best = 1e9;
         for (const auto& [id, poly] : c.Obstacles()) best = std::min(best, ConvexConvexDistance(sector, poly));
         return Json(best);
       }},
      {"chair_clearance",
       [](const JsonView& a, const CheckContext& c) {
         int i = ItemArg(a, "chair", c);
         std::set<int> skip{i};
         if (a.Has("table")) skip.insert(ItemArg(a, "table", c));
         const Box& b = c.layout.items[i].box;
         Vec2 f = b.pose.front();
         return Json{{"front_clearance", RayClearance(b.pose.ToWorld(0.0, b.half_d), f, c, skip)},
                     {"rear_clearance", RayClearance(b.pose.ToWorld(0.0, -b.half_d), -f, c, skip)}};
       }},
      {"free_floor_area",
       [](const JsonView& a, const CheckContext& c) {
         Selector s = Sel(a, "zone");
         const Zone* z = s.kind == SelectorKind::kZone ? c.set.FindZone(s.name) : nullptr;
         if (!z) a.At("zone").Fail("expected \"zone:<id>\" of the constraint file");
         auto hull = ZoneHull(*z, c);
         std::vector<ConvexPolygon> obs;
         for (auto& [id, poly] : c.Obstacles()) obs.push_back(poly);
         return Json(hull.size() >= 3 ? FreeArea(c.room.floor, hull, obs).area : 0.0);
       }},
      {"total_path_length",
       [](const JsonView& a, const CheckContext& c) {
         auto sv = a.At("sequence");
         sv.ExpectArray();
         std::vector<Vec2> pts;
         for (size_t k = 0; k < sv.Size(); ++k) {
           Selector s;
           std::string err = ParseSelector(sv.At(k).String(), &s);
           if (!err.empty()) sv.At(k).Fail(err);
           Vec2 p;
           if (s.kind == SelectorKind::kItem && c.scene.ItemIndex(s.name) >= 0) p = ItemAccessPoint(c.scene.ItemIndex(s.name), c);
           else if (!SelectorPoint(s, c, &p)) sv.At(k).Fail("resolves to no point");
           pts.push_back(p);
         }
         double len = 0;
         for (size_t k = 1; k < pts.size(); ++k) len += (pts[k] - pts[k - 1]).norm();
         return Json(len);
       }},
      {"window_obs_ratio",
       [](const JsonView& a, const CheckContext& c) {
         const Opening* w = OpeningArg(a, "window", c);
         double radius = a.OptNumber("radius").value_or(0.5);
         Json out = Json::array();
         for (const auto& g : c.layout.items) {
           // Each item's own share of the window it blocks.
           ModeLayout one{c.layout.mode, {}};
           for (const auto& h : c.layout.items) {
             ItemGeom copy = h;
             if (h.index != g.index) copy.top = -1e9;  // hide every other item
             one.items.push_back(copy);
           }
           CheckContext solo(c.scene, c.room, c.set, c.mode, one);
           double r = WindowObstructionRatio(*w, solo, radius, nullptr);
           if (r > 0) out.push_back({{"id", c.Name(g.index)}, {"blocking_ratio", r}});
         }
         std::sort(out.begin(), out.end(), [](const Json& x, const Json& y) { return x["blocking_ratio"] > y["blocking_ratio"]; });
         return out;
       }},
      {"screen_window_info",
       [](const JsonView& a, const CheckContext& c) {
         const ItemGeom& s = c.layout.items[ItemArg(a, "screen", c)];
         const Opening* w = OpeningArg(a, "window", c);
         Vec2 d = c.room.OpeningCenter(*w) - s.box.pose.center();
         return Json{{"angle", AngleDiffDeg(s.facing, DirToBearing(d))}, {"distance", d.norm()}};
       }},
      {"zone_distance",
       [](const JsonView& a, const CheckContext& c) {
         Vec2 pa = PointArg(a, "zone_a", c), pb = PointArg(a, "zone_b", c);
         return Json((pa - pb).norm());
       }},
      {"vent_obs_ratio",
       [](const JsonView& a, const CheckContext& c) {
         std::string name = a.At("vent").String();
         const HeatSource* h = nullptr;
         for (const auto& s : c.room.heat_sources)
           if (s.name == name) h = &s;
         if (!h) a.At("vent").Fail("\"" + name + "\" is not a vent or radiator of the scene");
         double radius = a.OptNumber("radius").value_or(0.3);
         Box zone = h->footprint;
         zone.half_w += radius;
         zone.half_d += radius;
         auto zp = BoxPolygon(zone);
         double zone_area = zone.Area() - h->footprint.Area();
         Json out = Json::array();
         for (const auto& g : c.layout.items) {
           if (!g.obstacle) continue;
           double inter = ConvexIntersectionArea(zp, c.Footprint(g.index)) -
                          ConvexIntersectionArea(BoxPolygon(h->footprint), c.Footprint(g.index));
           if (inter > 1e-9) out.push_back({{"id", c.Name(g.index)}, {"blocking_ratio", inter / zone_area}});
         }
         std::sort(out.begin(), out.end(), [](const Json& x, const Json& y) { return x["blocking_ratio"] > y["blocking_ratio"]; });
         return out;
       }},
      {"distance_check",
       [](const JsonView& a, const CheckContext& c) {
         auto sa = Shapes(a, "obj", c);
         std::string hs = a.At("heat_source").String();
         std::vector<std::vector<Vec2>> sb;
         for (const auto& h : c.room.heat_sources)
           if (h.name == hs) sb.push_back(BoxPolygon(h.footprint));
         if (sb.empty()) sb = Shapes(a, "heat_source", c);
         double d = 1e9;
         for (const auto& x : sa)
           for (const auto& y : sb) d = std::min(d, ShapeDistance(x, y));
         return Json(d >= a.OptNumber("min_distance").value_or(0.5));
       }},
      {"inbetween_check",
       [](const JsonView& a, const CheckContext& c) {
         Vec2 pa = PointArg(a, "point_a", c), pb = PointArg(a, "point_b", c);
         double h = a.OptNumber("height").value_or(PersonaParam(c, "", "eye_height_standing_m"));
         for (const auto& g : c.layout.items) {
           if (g.bottom > h || g.top < h || c.scene.furniture[g.index].category == "rug") continue;
           auto fp = c.Footprint(g.index);
           if (PointInConvex(pa, fp) || PointInConvex(pb, fp)) continue;  // an end's own item
           if (SegmentLengthInConvex(pa, pb, fp) > 1e-6) return Json{{"status", "blocked"}, {"blocker_id", c.Name(g.index)}};
         }
         return Json{{"status", "clear"}, {"blocker_id", nullptr}};
       }},
      {"reach_check",
       [](const JsonView& a, const CheckContext& c) {
         const ItemGeom& g = c.layout.items[ItemArg(a, "obj", c)];
         std::string who = a.OptString("persona").value_or("");
         if (!who.empty() && !c.set.FindPersona(who)) a.At("persona").Fail("unknown persona \"" + who + "\"");
         if (g.top > PersonaParam(c, who, "reach_high_m")) return Json("too_high");
         if (g.top < PersonaParam(c, who, "reach_low_m")) return Json("too_low");
         return Json("reachable");
       }},
  };
  return t;
}

}  // namespace

std::vector<std::string> PaperToolNames() {
  std::vector<std::string> out;
  for (const auto& [name, fn] : Tools()) out.push_back(name);
  return out;
}

Json RunPaperTool(const std::string& name, const Json& args, const CheckContext& ctx) {
  auto it = Tools().find(name);
  if (it == Tools().end()) throw InputError("tool", "", "unknown tool \"" + name + "\"; accepted tools: " + JoinQuoted(PaperToolNames()));
  JsonView view(args, "tool " + name);
  view.ExpectObject();
  return it->second(view, ctx);
}

}  // namespace f2s
