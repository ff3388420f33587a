#include "dsl/resolve.h"

#include <algorithm>

namespace f2s {

std::vector<int> ClusterItems(const Cluster& c, const Scene& scene) {
  std::vector<int> out;
  int a = scene.ItemIndex(c.anchor);
  if (a >= 0) out.push_back(a);
  for (const auto& m : c.members) {
    int i = scene.ItemIndex(m);
    if (i >= 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  return out;
}

std::vector<int> ResolveItems(const Selector& s, const Scene& scene, const ConstraintSet& set) {
  std::vector<int> out;
  switch (s.kind) {
    case SelectorKind::kItem: {
      int i = scene.ItemIndex(s.name);
      if (i >= 0) out.push_back(i);
      break;
    }
    case SelectorKind::kAll:
      for (size_t i = 0; i < scene.furniture.size(); ++i) out.push_back(int(i));
      break;
    case SelectorKind::kFloor:
    case SelectorKind::kWall: {
      PlacementKind k = s.kind == SelectorKind::kFloor ? PlacementKind::kFloor : PlacementKind::kWall;
      for (size_t i = 0; i < scene.furniture.size(); ++i)
        if (scene.furniture[i].placement.kind == k) out.push_back(int(i));
      break;
    }
    case SelectorKind::kCategory:
      for (size_t i = 0; i < scene.furniture.size(); ++i)
        if (scene.furniture[i].category == s.name) out.push_back(int(i));
      break;
    case SelectorKind::kCluster:
      if (const Cluster* c = set.FindCluster(s.name)) out = ClusterItems(*c, scene);
      break;
    case SelectorKind::kZone:
      if (const Zone* z = set.FindZone(s.name))
        if (const Cluster* c = set.FindCluster(z->cluster)) out = ClusterItems(*c, scene);
      break;
    default:
      break;
  }
  return out;
}

std::vector<int> ResolveItems(const std::vector<Selector>& sels, const Scene& scene, const ConstraintSet& set) {
  std::vector<int> out;
  for (const auto& s : sels)
    for (int i : ResolveItems(s, scene, set))
      if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  return out;
}

}  // namespace f2s
