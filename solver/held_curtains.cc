#include "solver/held_curtains.h"

#include <algorithm>
#include <limits>

#include "checks/layout.h"

namespace f2s {

std::vector<int> CurtainsAtWindows(const Scene& scene, const RoomModel& room) {
  std::vector<int> held;
  const ModeLayout layout = BuildModeLayout(scene, Mode{});
  for (size_t i = 0; i < scene.furniture.size(); ++i) {
    const Item& it = scene.furniture[i];
    if (it.category != "curtain" || it.fixed || it.placement.kind == PlacementKind::kOn) continue;
    const auto corners = layout.items[i].box.Corners();
    for (const auto& o : room.openings) {
      if (o.kind != OpeningKind::kWindow || o.wall < 0) continue;
      const WallInfo& w = room.walls[size_t(o.wall)];
      double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0;
      for (const auto& c : corners) {
        const Vec2 d = c - w.inner_center;
        u0 = std::min(u0, d.dot(w.u_axis));
        u1 = std::max(u1, d.dot(w.u_axis));
        v0 = std::min(v0, d.dot(w.normal));
      }
      const double overlap = std::min(u1, o.u + 0.5 * o.width) - std::max(u0, o.u - 0.5 * o.width);
      if (overlap > 0 && v0 < 0.3) {
        held.push_back(int(i));
        break;
      }
    }
  }
  return held;
}

}  // namespace f2s
