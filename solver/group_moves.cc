#include "solver/group_moves.h"

#include <algorithm>

#include "dsl/resolve.h"
#include "geometry/pose.h"
#include "solver/move_util.h"

namespace f2s {

namespace {

// Where each member of `group` would stand with the anchor at (x, z, facing).
struct GroupPose {
  std::vector<Vec2> at;
  std::vector<double> facing;
};

GroupPose PoseOf(const Scene& scene, const std::vector<int>& group, double x, double z, double facing) {
  const Item& a = scene.furniture[group[0]];
  Pose2<double> before = PoseFromFacing(a.location.x(), a.location.z(), a.facing);
  Pose2<double> after = PoseFromFacing(x, z, facing);
  GroupPose g;
  for (int k : group) {
    const Item& it = scene.furniture[k];
    Vec2 local = before.ToLocal(Vec2(it.location.x(), it.location.z()));
    g.at.push_back(after.ToWorld(local.x(), local.y()));
    g.facing.push_back(NormalizeBearing(it.facing + facing - a.facing));
  }
  return g;
}

bool GroupFits(const Scene& scene, const RoomModel& room, const std::vector<int>& group, const GroupPose& g,
               const std::vector<int>& ignore) {
  for (size_t k = 0; k < group.size(); ++k)
    if (!FitsIgnoring(scene, room, group[k], g.at[k], g.facing[k], 0.02, ignore)) return false;
  return true;
}

std::string Label(const Scene& scene, const std::vector<int>& group) {
  return scene.furniture[group[0]].name + " with " + std::to_string(group.size() - 1) +
         (group.size() == 2 ? " member" : " members");
}

}  // namespace

std::vector<int> ClusterGroup(const Scene& scene, const Cluster& cluster) {
  std::vector<int> group;
  int a = scene.ItemIndex(cluster.anchor);
  if (a < 0) return group;
  a = RootItem(scene, a);
  if (!FloorMovable(scene.furniture[a])) return group;
  group.push_back(a);
  for (const auto& name : cluster.members) {
    int i = scene.ItemIndex(name);
    if (i < 0) continue;
    i = RootItem(scene, i);
    if (FloorMovable(scene.furniture[i]) && std::find(group.begin(), group.end(), i) == group.end()) group.push_back(i);
  }
  if (group.size() < 2) group.clear();  // one item: the single-item moves cover it
  return group;
}

std::vector<std::vector<int>> MoveGroups(const Scene& scene, const ConstraintSet& set) {
  std::vector<std::vector<int>> groups;
  const int n = int(scene.furniture.size());
  std::vector<char> clustered(n, 0);
  for (const auto& c : set.clusters) {
    std::vector<int> g = ClusterGroup(scene, c);
    if (g.empty()) continue;
    for (int i : g) clustered[i] = 1;
    groups.push_back(std::move(g));
  }
  auto area = [&](int i) { return scene.furniture[i].dimensions.x() * scene.furniture[i].dimensions.z(); };
  // Larger by area, ties to the lower index: the ties below never loop.
  auto larger = [&](int i, int j) { return area(i) > area(j) || (area(i) == area(j) && i < j); };
  std::vector<int> carrier(n, -1);  // the larger item each one rides with
  for (const auto& c : set.constraints) {
    if (c.kind != "near" || !c.HasNum("max_m") || c.Num("max_m") > 1.0 || !c.HasSel("a") || !c.HasSel("b")) continue;
    for (int a : ResolveItems(c.Sel("a"), scene, set))
      for (int b : ResolveItems(c.Sel("b"), scene, set)) {
        a = RootItem(scene, a), b = RootItem(scene, b);
        if (a == b || clustered[a] || clustered[b] || !FloorMovable(scene.furniture[a]) ||
            !FloorMovable(scene.furniture[b]))
          continue;
        int small = larger(a, b) ? b : a, big = small == a ? b : a;
        if (carrier[small] < 0 || larger(big, carrier[small])) carrier[small] = big;
      }
  }
  std::vector<std::vector<int>> implied(n);
  for (int i = 0; i < n; ++i) {
    if (carrier[i] < 0) continue;
    int top = i;
    for (int guard = 0; carrier[top] >= 0 && guard < n; ++guard) top = carrier[top];
    if (implied[top].empty()) implied[top].push_back(top);
    implied[top].push_back(i);
  }
  for (auto& g : implied)
    if (g.size() >= 2) groups.push_back(std::move(g));
  return groups;
}

void PlaceGroup(Scene* scene, const std::vector<int>& group, double x, double z, double facing) {
  GroupPose g = PoseOf(*scene, group, x, z, facing);
  for (size_t k = 0; k < group.size(); ++k) PlaceItem(scene, group[k], g.at[k].x(), g.at[k].y(), g.facing[k]);
}

std::vector<Move> ProposeGroupMoves(const Scene& scene, const RoomModel& room, const ConstraintSet& set,
                                    const std::vector<int>& items, std::mt19937* rng, int max_moves) {
  std::vector<std::vector<int>> all = MoveGroups(scene, set), hit;
  for (const auto& g : all) {
    if (std::any_of(g.begin(), g.end(), [&](int i) { return std::find(items.begin(), items.end(), i) != items.end(); }))
      hit.push_back(g);
  }
  std::vector<Move> moves;
  if (hit.empty()) return moves;
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  for (int attempt = 0; attempt < 4 * max_moves && int(moves.size()) < max_moves; ++attempt) {
    const std::vector<int>& g = hit[UniformInt(rng, int(hit.size()))];
    const Item& a = scene.furniture[g[0]];
    Move m{"", scene};
    int kind = UniformInt(rng, 4);
    if (kind == 0) {
      // A free spot for the whole group, any quarter turn.
      bool ok = false;
      for (int tries = 0; tries < 60 && !ok; ++tries) {
        Vec2 p(Uniform(rng, lo.x(), hi.x()), Uniform(rng, lo.y(), hi.y()));
        double f = NormalizeBearing(a.facing + 90.0 * UniformInt(rng, 4));
        if (!room.floor.Contains(p) || !GroupFits(scene, room, g, PoseOf(scene, g, p.x(), p.y(), f), g)) continue;
        PlaceGroup(&m.scene, g, p.x(), p.y(), f);
        ok = true;
      }
      if (!ok) continue;
      m.description = "relocate " + Label(scene, g);
    } else if (kind == 1 && !room.walls.empty()) {
      // The anchor's back against a wall, the members where they were around it.
      const WallInfo& w = room.walls[UniformInt(rng, int(room.walls.size()))];
      bool ok = false;
      Vec2 c;
      for (int tries = 0; tries < 24 && !ok; ++tries) {
        if (!SpotAgainstWall(w, a, rng, &c)) break;
        if (!GroupFits(scene, room, g, PoseOf(scene, g, c.x(), c.y(), w.facing), g)) continue;
        PlaceGroup(&m.scene, g, c.x(), c.y(), w.facing);
        ok = true;
      }
      if (!ok) continue;
      m.description = "move " + Label(scene, g) + " to wall " + w.name;
    } else if (kind == 2) {
      // A quarter turn about the anchor, where it stands (the solve settles the rest).
      int q = 1 + UniformInt(rng, 3);
      PlaceGroup(&m.scene, g, a.location.x(), a.location.z(), a.facing + 90.0 * q);
      m.description = "turn " + Label(scene, g) + " by " + std::to_string(90 * q) + " deg";
    } else {
      // Trade places with another cluster, each anchor taking the other's pose.
      std::vector<const std::vector<int>*> others;
      for (const auto& o : all) {
        bool shared = std::any_of(o.begin(), o.end(), [&](int i) { return std::find(g.begin(), g.end(), i) != g.end(); });
        if (!shared) others.push_back(&o);
      }
      if (others.empty()) continue;
      const std::vector<int>& o = *others[UniformInt(rng, int(others.size()))];
      const Item& b = scene.furniture[o[0]];
      GroupPose ga = PoseOf(scene, g, b.location.x(), b.location.z(), b.facing);
      GroupPose gb = PoseOf(scene, o, a.location.x(), a.location.z(), a.facing);
      for (size_t k = 0; k < g.size(); ++k) PlaceItem(&m.scene, g[k], ga.at[k].x(), ga.at[k].y(), ga.facing[k]);
      for (size_t k = 0; k < o.size(); ++k) PlaceItem(&m.scene, o[k], gb.at[k].x(), gb.at[k].y(), gb.facing[k]);
      m.description = "swap " + Label(scene, g) + " and " + Label(scene, o);
    }
    moves.push_back(std::move(m));
  }
  return moves;
}

}  // namespace f2s
