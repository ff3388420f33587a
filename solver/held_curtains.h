#pragma once
// Curtains hung at a window stay there. A curtain dresses its window: no
// constraint is served by moving it, and the search and hygiene moves that
// shuffle wall items sent curtains to other windows and one across a door
// (bench/data/outside_rooms_6 F3). The solver holds them as if `fixed`.
#include <vector>

#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

// Items of category "curtain" (not on: items) whose footprint overlaps a
// window's span along its wall and comes within 0.3 m of the wall's inner
// face there, in the scene's base layout. Fixed items are left out.
std::vector<int> CurtainsAtWindows(const Scene& scene, const RoomModel& room);

}  // namespace f2s
