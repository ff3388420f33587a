#pragma once
// Area and centroid of free floor, (floor ∩ region) minus the union of
// convex obstacles, by a vertical-slab sweep: the slabs are cut at every
// vertex and at every crossing of two boundaries, so inside a slab no edges
// cross and the free part is a stack of trapezoids, found by counting which
// boundaries lie below. Double precision, no CGAL: use_face_open asks this
// for every target on every check and every compile of its terms, and
// zone_free's free rectangles (geometry/free_space.h) for every failing
// zone; CGAL's exact Booleans (FreeAreaCgal) took a sixth of a whole solve
// and stay as the tests' reference.
#include <vector>

#include "geometry/polygon.h"

namespace f2s {

using ConvexPolygon = std::vector<Vec2>;

struct FreeRegion {
  double area = 0;
  Vec2 centroid = Vec2::Zero();  // zero when the area is
};

// `region` (convex) may be empty for the whole floor. Obstacles and region
// are taken as the convex hulls of their points.
// `pieces`, when given, receives the centroid of every trapezoid of the
// free part (points strictly inside it, for choosing a witness).
FreeRegion FreeAreaBySweep(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles,
                           std::vector<Vec2>* pieces = nullptr);

}  // namespace f2s
