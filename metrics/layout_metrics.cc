#include "metrics/layout_metrics.h"

#include <algorithm>
#include <cmath>

#include "checks/check_context.h"
#include "checks/check_util.h"
#include "checks/layout.h"
#include "geometry/sat.h"
#include "metrics/occupancy_grid.h"

namespace f2s {

namespace {

std::vector<Vec2> Corners(const Box& b) {
  auto c = b.Corners();
  return {c.begin(), c.end()};
}

PathEnd DoorEnd(const CheckContext& ctx, const Opening& o, double width) {
  Selector s;
  s.kind = SelectorKind::kDoor;
  s.name = o.name;
  return SelectorPathEnd(s, ctx, width);
}

}  // namespace

LayoutMetrics ComputeLayoutMetrics(const Scene& scene, const RoomModel& room, const LayoutMetricsOptions& opt) {
  Mode base;
  base.id = "default";
  base.implicit = true;
  const Mode& mode = opt.mode ? *opt.mode : base;
  ConstraintSet none;
  none.modes = {mode};
  ModeLayout layout = BuildModeLayout(scene, mode);
  CheckContext ctx(scene, room, none, none.modes[0], layout);
  ctx.want_paths = false;
  LayoutMetrics m;
  m.items = int(scene.furniture.size());
  const double tol = opt.tolerance;

  // Collisions: 3-D boxes, so an on: item resting on its parent or a shelf
  // above a desk is contact, not overlap. Rugs lie under furniture by design.
  for (size_t i = 0; i < layout.items.size(); ++i) {
    const ItemGeom& a = layout.items[i];
    if (scene.furniture[i].category == "rug") continue;
    for (size_t j = i + 1; j < layout.items.size(); ++j) {
      const ItemGeom& b = layout.items[j];
      if (scene.furniture[j].category == "rug") continue;
      double vertical = std::min(a.top, b.top) - std::max(a.bottom, b.bottom);
      if (vertical <= tol) continue;
      double horizontal = ConvexPenetration(Corners(a.box), Corners(b.box));
      if (horizontal <= tol) continue;
      m.collisions.push_back({scene.furniture[i].name, scene.furniture[j].name, std::min(vertical, horizontal)});
    }
    // A radiator is as solid as a chest (vents are openings, not boxes).
    for (const HeatSource& h : room.heat_sources) {
      if (!h.SolidAcross(a.bottom, a.top, tol)) continue;
      double vertical = std::min(a.top, h.top) - std::max(a.bottom, h.bottom);
      double horizontal = ConvexPenetration(Corners(a.box), Corners(h.footprint));
      if (horizontal > tol) m.collisions.push_back({scene.furniture[i].name, h.name, std::min(vertical, horizontal)});
    }
  }
  for (size_t i = 0; i < layout.items.size(); ++i) {
    const ItemGeom& g = layout.items[i];
    double depth = std::max(BoxOutsideDepth(g.box, room.floor), g.top - room.ceiling_height);
    if (depth > tol) m.out_of_bounds.push_back({scene.furniture[i].name, depth});
    if (scene.furniture[i].placement.kind == PlacementKind::kFloor) m.floor_items++;
  }
  std::vector<std::vector<Vec2>> obstacles;
  for (const auto& g : layout.items)
    if (g.obstacle) obstacles.push_back(Corners(g.box));
  for (const auto& o : room.openings) {
    if (o.kind != OpeningKind::kDoor) continue;
    auto sector = room.SwingSector(o);
    if (sector.size() < 3) continue;
    for (const auto& g : layout.items) {
      if (!g.obstacle) continue;
      double d = ConvexPenetration(sector, Corners(g.box));
      if (d > tol) m.door_swings_blocked.push_back({o.name, scene.furniture[g.index].name, d});
    }
  }

  // Navigability on a raster: where the agent's centre fits, and which of
  // that it reaches from the entry door's approach.
  const double r = 0.5 * opt.agent_width;
  // At most 4 million cells: a hall of 40 x 40 m gets 2 cm, larger floors coarser ones.
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  m.cell_m = std::max(opt.cell, std::sqrt((hi.x() - lo.x() + 0.1) * (hi.y() - lo.y() + 0.1) / 4e6));
  OccupancyGrid grid(room.floor, obstacles, m.cell_m);
  int free_cells = 0;
  for (int k = 0; k < grid.nx() * grid.nz(); ++k) free_cells += grid.Free(k);
  m.free_area_m2 = free_cells * grid.cell_area();
  int standable = grid.StandableCount(r);
  m.standable_area_m2 = standable * grid.cell_area();
  const Opening* entry = room.Entry();
  std::vector<uint8_t> reached;
  if (entry) {
    m.entry = entry->name;
    reached = grid.Reach({room.ApproachPoint(*entry, r + 2 * m.cell_m)}, r, std::max(r, 0.5 * entry->width));
  } else {
    // No door: the largest region the agent can stand in.
    std::vector<uint8_t> seen(size_t(grid.nx()) * grid.nz(), 0);
    size_t best = 0;
    for (int k = 0; k < grid.nx() * grid.nz(); ++k) {
      if (seen[k] || grid.Clearance(k) < r) continue;
      auto comp = grid.Reach({grid.Center(k)}, r, 0.5 * grid.cell());
      size_t n = std::count(comp.begin(), comp.end(), 1);
      for (size_t q = 0; q < comp.size(); ++q) seen[q] |= comp[q];
      if (n > best) { best = n; reached = comp; }
    }
  }
  int reached_cells = int(std::count(reached.begin(), reached.end(), 1));
  m.reachable_area_m2 = reached_cells * grid.cell_area();
  m.navigability = standable > 0 ? double(reached_cells) / standable : 0.0;

  // Front accessibility (exact clearance): the side each floor item is used
  // from, reached from the entry by the agent's disc.
  PathEnd from;
  if (entry) from = DoorEnd(ctx, *entry, opt.agent_width);
  double depth = std::max(0.3, r + 0.01);
  m.min_access_width_m = opt.widths ? 1e9 : 0.0;
  for (const auto& g : layout.items) {
    const Item& it = scene.furniture[g.index];
    if (!g.obstacle || it.placement.kind != PlacementKind::kFloor || it.category == "curtain") continue;
    ItemAccess a;
    a.item = it.name;
    PathEnd end = ItemUseSideEnd(g.index, ctx, depth);
    if (entry) {
      a.reachable = ctx.Clearance().Connected(from, end, opt.agent_width);
      if (opt.widths) {
        // The end moves with the width tried: a disc of width w stands w/2 off the face.
        double lo = 0, hi = 2.0;
        for (int step = 0; step < 12; ++step) {
          double w = 0.5 * (lo + hi);
          PathEnd f = DoorEnd(ctx, *entry, w), e = ItemUseSideEnd(g.index, ctx, std::max(0.3, 0.5 * w + 0.01));
          (ctx.Clearance().Connected(f, e, w) ? lo : hi) = w;
        }
        a.widest_m = lo;
        m.min_access_width_m = std::min(m.min_access_width_m, lo);
      }
    } else {
      // No door: reachable from the largest region.
      for (const auto& [p, q] : end.segments)
        for (int s = 0; s <= 10 && !a.reachable; ++s) {
          int k = grid.CellOf(p + (q - p) * (s / 10.0));
          a.reachable = k >= 0 && !reached.empty() && reached[k];
        }
    }
    m.accessible += a.reachable;
    m.access.push_back(a);
  }
  if (m.access.empty() || !opt.widths) m.min_access_width_m = 0;
  if (entry)
    for (const auto& o : room.openings)
      if (o.kind != OpeningKind::kWindow && &o != entry && !ctx.Clearance().Connected(from, DoorEnd(ctx, o, opt.agent_width), opt.agent_width))
        m.doors_unreachable.push_back(o.name);
  return m;
}

Json ToJson(const LayoutMetrics& m, const LayoutMetricsOptions& opt) {
  Json collisions = Json::array(), oob = Json::array(), swings = Json::array(), access = Json::array();
  for (const auto& c : m.collisions) collisions.push_back({{"a", c.a}, {"b", c.b}, {"depth_m", c.depth_m}});
  for (const auto& o : m.out_of_bounds) oob.push_back({{"item", o.item}, {"depth_m", o.depth_m}});
  for (const auto& s : m.door_swings_blocked) swings.push_back({{"door", s.door}, {"item", s.item}, {"depth_m", s.depth_m}});
  for (const auto& a : m.access) {
    Json j = {{"item", a.item}, {"reachable", a.reachable}};
    if (opt.widths) j["widest_m"] = a.widest_m;
    access.push_back(j);
  }
  Json j = {{"agent_width_m", opt.agent_width},
            {"cell_m", m.cell_m},
            {"tolerance_m", opt.tolerance},
            {"items", m.items},
            {"floor_items", m.floor_items},
            {"collisions", collisions},
            {"out_of_bounds", oob},
            {"door_swings_blocked", swings},
            {"entry", m.entry},
            {"free_area_m2", m.free_area_m2},
            {"standable_area_m2", m.standable_area_m2},
            {"reachable_area_m2", m.reachable_area_m2},
            {"navigability", m.navigability},
            {"accessible", m.accessible},
            {"accessibility", m.accessibility()},
            {"access", access},
            {"doors_unreachable", m.doors_unreachable}};
  if (opt.widths) j["min_access_width_m"] = m.min_access_width_m;
  return j;
}

}  // namespace f2s
