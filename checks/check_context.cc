#include "checks/check_context.h"

namespace f2s {

std::vector<Vec2> CheckContext::Footprint(int item) const {
  auto c = layout.items[item].box.Corners();
  return {c[0], c[1], c[2], c[3]};
}

std::vector<std::pair<int, std::vector<Vec2>>> CheckContext::Obstacles(const std::set<int>& exclude) const {
  std::vector<std::pair<int, std::vector<Vec2>>> out;
  for (const auto& g : layout.items)
    if (g.obstacle && !exclude.count(g.index)) out.emplace_back(g.index, Footprint(g.index));
  // Low radiators block walking too.
  for (const auto& h : room.heat_sources)
    if (!h.vent && h.bottom < 1.0) {
      auto c = h.footprint.Corners();
      out.emplace_back(-2, std::vector<Vec2>{c[0], c[1], c[2], c[3]});
    }
  return out;
}

int CheckContext::SupportRoot(int item) const {
  int cur = item;
  for (int guard = 0; guard < 16; ++guard) {
    const Item& it = scene.furniture[cur];
    if (it.placement.kind != PlacementKind::kOn) return cur;
    int p = scene.ItemIndex(it.placement.parent);
    if (p < 0) return cur;
    cur = p;
  }
  return cur;
}

const ClearanceSolver& CheckContext::Clearance() const {
  if (!clearance_) {
    std::vector<ClearanceObstacle> obs;
    for (auto& [id, poly] : Obstacles()) obs.push_back({poly, id});
    clearance_ = std::make_shared<ClearanceSolver>(room.floor, std::move(obs));
  }
  return *clearance_;
}

}  // namespace f2s
