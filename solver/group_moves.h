#pragma once
// Rigid moves of a whole cluster for solver/search: its anchor and floor
// members (and their on: children) relocated, turned by a quarter, put
// against another wall, or swapped with another cluster, keeping every
// member's place relative to the anchor. One item at a time cannot carry a
// desk away from a door with its chair and lamp: the desk alone leaves
// them behind and the near/facing terms pull it back.
#include <random>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "solver/moves.h"

namespace f2s {

// The item indices of `cluster` that move with it: its anchor and members
// on the floor, movable, on: items left to ride along with their supports.
// Empty when the anchor is fixed or missing.
std::vector<int> ClusterGroup(const Scene& scene, const Cluster& cluster);

// Every group that moves as one: the file's clusters, then groups the file
// implies without naming them: among the items no cluster holds, each one a
// `near` constraint ties within 1 m of a larger one rides with it (a coffee
// table with its sofa, a nightstand with its bed, its lamp with the
// nightstand), the largest of each chain the anchor. A file need not
// declare a cluster for a sofa to turn to its screen with its table.
std::vector<std::vector<int>> MoveGroups(const Scene& scene, const ConstraintSet& set);

// Places the group (group[0] the anchor) so that the anchor stands at
// (x, z, facing) and every other member keeps its pose relative to it.
void PlaceGroup(Scene* scene, const std::vector<int>& group, double x, double z, double facing);

// Up to max_moves rigid moves of the clusters that hold one of `items`.
std::vector<Move> ProposeGroupMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                                    const std::vector<int>& items, std::mt19937* rng, int max_moves);

}  // namespace f2s
