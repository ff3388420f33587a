#include "solver/moves.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "solver/group_moves.h"
#include "solver/move_util.h"
#include "solver/targeted_moves.h"

namespace f2s {

namespace {

// Moves for the failures of one tier: about half the batch aimed at one
// failing constraint each, the rest random moves of the items to blame.
std::vector<Move> MovesForTier(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                               const Evaluation& eval, int tier, std::mt19937* rng, int max_moves) {
  std::vector<Move> moves = ProposeTargetedMoves(scene, room, set, eval, tier, rng, (max_moves + 1) / 2);
  std::vector<std::string> offenders;
  std::set<std::string> against_wall;
  for (const auto& r : eval.results) {
    if (r.tier != tier || !r.fail()) continue;
    for (const auto& o : r.offenders)
      if (std::find(offenders.begin(), offenders.end(), o) == offenders.end()) offenders.push_back(o);
  }
  for (const auto& c : set.constraints)
    if (c.kind == "against_wall")
      for (const auto& s : c.Sel("targets")) against_wall.insert(s.name);
  std::vector<int> items;
  for (const auto& name : offenders) {
    int i = scene.ItemIndex(name);
    if (i < 0) continue;
    i = RootItem(scene, i);
    const Item& it = scene.furniture[i];
    if (it.fixed || it.placement.kind == PlacementKind::kCeiling) continue;
    if (std::find(items.begin(), items.end(), i) == items.end()) items.push_back(i);
  }
  if (items.empty()) return moves;
  // A cluster moved as one, about one batch in two (solver/group_moves.h).
  if (int(moves.size()) < max_moves && UniformInt(rng, 2) == 0)
    for (auto& m : ProposeGroupMoves(scene, room, set, items, rng, 1)) moves.push_back(std::move(m));
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  for (int attempt = 0; attempt < 4 * max_moves && int(moves.size()) < max_moves; ++attempt) {
    int i = items[UniformInt(rng, int(items.size()))];
    const Item& it = scene.furniture[i];
    Move m{"", scene};
    int kind = UniformInt(rng, 5);
    // Square up: an item askew to its nearest wall turned to the nearest
    // quarter of it (Ceres keeps an angle the terms hold it at, and a
    // diagonal bed closes a room).
    if (kind == 4 && !room.walls.empty() && it.orientation != Orientation::kSymmetric &&
        it.placement.kind == PlacementKind::kFloor) {
      int w = room.NearestWall(Vec2(it.location.x(), it.location.z()));
      double ref = room.walls[std::max(0, w)].facing, best = it.facing, err = 1e9;
      for (int q = 0; q < 4; ++q) {
        double f = NormalizeBearing(ref + 90.0 * q);
        if (AngleDiffDeg(f, it.facing) < err) { err = AngleDiffDeg(f, it.facing); best = f; }
      }
      if (err > 1.0) {
        PlaceItem(&m.scene, i, it.location.x(), it.location.z(), best);
        m.description = "square up " + it.name;
        moves.push_back(std::move(m));
        continue;
      }
      kind = 3;
    }
    bool wall_item = it.placement.kind == PlacementKind::kWall || against_wall.count(it.name) ||
                     it.category == "storage" || it.category == "bed" || it.category == "desk" || it.category == "sofa";
    if (kind == 0 && wall_item && !room.walls.empty()) {
      // Back against another wall, at a random place along it.
      const WallInfo& w = room.walls[UniformInt(rng, int(room.walls.size()))];
      // A free stretch of that wall if there is one.
      Vec2 c;
      if (!SpotAgainstWall(w, it, rng, &c)) continue;
      for (int tries = 1; tries < 24 && !Fits(scene, room, i, c, w.facing); ++tries) SpotAgainstWall(w, it, rng, &c);
      PlaceItem(&m.scene, i, c.x(), c.y(), w.facing);
      m.description = "move " + it.name + " to wall " + w.name;
    } else if (kind == 1 && it.orientation != Orientation::kSymmetric) {
      int q = 1 + UniformInt(rng, 3);
      PlaceItem(&m.scene, i, it.location.x(), it.location.z(), it.facing + 90.0 * q);
      m.description = "turn " + it.name + " by " + std::to_string(90 * q) + " deg";
    } else if (kind == 2) {
      // Swap with an item of similar footprint on the same support.
      double area = it.dimensions.x() * it.dimensions.z();
      std::vector<int> partners;
      for (size_t j = 0; j < scene.furniture.size(); ++j) {
        const Item& o = scene.furniture[j];
        double a = o.dimensions.x() * o.dimensions.z();
        if (int(j) != i && !o.fixed && o.placement.kind == it.placement.kind && a > 0.6 * area && a < 1.6 * area)
          partners.push_back(int(j));
      }
      if (partners.empty()) continue;
      int j = partners[UniformInt(rng, int(partners.size()))];
      const Item& o = scene.furniture[j];
      PlaceItem(&m.scene, i, o.location.x(), o.location.z(), o.facing);
      PlaceItem(&m.scene, j, it.location.x(), it.location.z(), it.facing);
      m.description = "swap " + it.name + " and " + scene.furniture[j].name;
    } else {
      // A free spot (any quarter turn) if one turns up, else any spot inside.
      Vec2 p, any;
      bool ok = false, inside = false;
      double facing = it.facing;
      for (int tries = 0; tries < 80 && !ok; ++tries) {
        p = Vec2(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
        if (!room.floor.Contains(p)) continue;
        if (!inside) { any = p; inside = true; }
        double f = NormalizeBearing(it.facing + 90.0 * UniformInt(rng, 4));
        if (it.orientation == Orientation::kSymmetric) f = it.facing;
        if (Fits(scene, room, i, p, f)) { ok = true; facing = f; }
      }
      if (!ok && !inside) continue;
      if (!ok) p = any;
      PlaceItem(&m.scene, i, p.x(), p.y(), facing);
      m.description = "relocate " + it.name;
    }
    moves.push_back(std::move(m));
  }
  return moves;
}

}  // namespace

std::vector<Move> ProposeMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                               const Evaluation& eval, std::mt19937* rng, int max_moves, int from_tier,
                               int* aimed_at) {
  // The lowest tier from `from_tier` on that still fails and has a move to
  // offer: one whose failures no move can touch (a fixed item out of place)
  // must not end the search for the tiers below it.
  if (aimed_at) *aimed_at = 0;
  for (int tier = std::max(1, from_tier); tier <= 6; ++tier) {
    if (eval.tiers[tier].failed == 0) continue;
    std::vector<Move> moves = MovesForTier(scene, room, set, eval, tier, rng, max_moves);
    if (moves.empty()) continue;
    if (aimed_at) *aimed_at = tier;
    return moves;
  }
  return {};
}

}  // namespace f2s
