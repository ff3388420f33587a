#pragma once
// A layout built afresh, for a start of its own (SolveOptions::starts).
// The solve is local: from an input where a bed stands in the middle of a
// packed studio, every start ends with the desk walled in behind it, since
// no single move (nor any short solve) gets past the state where the bed
// and the desk stand on each other. A layout built the way people furnish
// a room starts in another basin: the movable floor items taken one by
// one, largest first (each group's anchor before its members), each put at
// the best free spot it has, scored by
//   - its back against a wall, and a second wall beside it (a corner),
//     more so the larger the item (the middle of the floor stays open);
//     items an `against_wall` names go against a wall (that wall, when
//     named) or nowhere new;
//   - its edge distance to what it relates to already placed (`near`,
//     `facing`, its cluster's anchor) and its front turned to a `facing`
//     target;
//   - its access boxes (its clearance zones, else 0.5 m before its front)
//     on the floor and free of what stands, and it out of the access boxes
//     of what stands (unless a zone allows it, or it relates to the owner
//     of a plain front box: a chair before its desk);
//   - out of a window's 0.3 m front where it rises above the sill;
//   - the floor before the main entry kept open;
//   - a little for staying near where the input had it, and a little seeded
//     noise, so that two seeds build two layouts.
// Spots that leave the floor, touch a placed or held item, a radiator or a
// door's swing or approach (solver/move_util's Fits) are not taken; an item with
// no free spot keeps its input pose, and the solve deals with it. Wall,
// ceiling and on: items stay (on: items ride along with their supports),
// as do fixed items and rugs.
#include <random>

#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s {

// Rooms with more movable floor items than this are not built: the
// placement is quadratic in the items and such rooms are not packed by hand.
constexpr int kMaxConstructiveItems = 60;

// The built layout; `input` itself when nothing can be built (no walls, no
// movable floor items, or more than kMaxConstructiveItems of them).
Scene ConstructiveLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, std::mt19937* rng);

}  // namespace f2s
