#pragma once
// Where `on:` items sit on their parent's top. They have no variables of
// their own (they ride on their support root's block), so what the input
// gives is what the solved scene keeps: a monitor overlapping the laptop
// beside it, or a lamp hanging half over the desk's edge, would stay so
// whatever the solver did. ArrangeOnTops mends that once, before solving:
// each item's footprint is brought inside its parent's top where it fits
// (centred on an axis where it does not), and items sharing one top are
// pushed apart along their separating axis, each moving as little as the
// overlap asks. Items on those items follow them.
#include <vector>

#include "costs/box_shape.h"
#include "dsl/scene.h"

namespace f2s {

// `relatives[i]` is item i's footprint relative to its support root's block
// (ox, oz, dyaw; hw, hd its half sizes), as SupportRelatives computes it;
// `root[i]` its support root (i itself for items not on another).
void ArrangeOnTops(const Scene& scene, const std::vector<int>& root, std::vector<BoxShape>* relatives);

}  // namespace f2s
