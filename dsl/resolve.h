#pragma once
// Selector resolution against a scene and its constraint file.
#include <vector>

#include "dsl/constraints.h"
#include "dsl/scene.h"

namespace f2s {

// Items a selector stands for (indices into scene.furniture). Zone selectors
// stand for their cluster's items; door, window and point selectors for none.
std::vector<int> ResolveItems(const Selector& s, const Scene& scene, const ConstraintSet& set);
std::vector<int> ResolveItems(const std::vector<Selector>& s, const Scene& scene, const ConstraintSet& set);
// Items of a cluster: anchor first, then members.
std::vector<int> ClusterItems(const Cluster& c, const Scene& scene);

}  // namespace f2s
