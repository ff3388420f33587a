#pragma once
// Free floor: free area in a region and where a free rectangle of a given
// size fits, both by the slab sweep (geometry/free_area_sweep.h), with
// CGAL's exact Booleans as their reference. CGAL stays inside
// free_space.cc; this header speaks Eigen.
#include <vector>

#include "geometry/free_area_sweep.h"
#include "geometry/polygon.h"

namespace f2s {

// (floor ∩ region) minus the union of obstacles. `region` may be empty for
// the whole floor. By the slab sweep (geometry/free_area_sweep.h, double
// precision); FreeAreaCgal below is the same by CGAL's exact Booleans.
FreeRegion FreeArea(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles);

struct FreeRectangle {
  bool found = false;
  Vec2 center = Vec2::Zero();
  double angle = 0;          // yaw of the rectangle's width axis (radians)
  double feasible_area = 0;  // area of the set of feasible centres
};

// Is there a rectangle of half sizes (hw, hd), rotated by `angle`, inside
// the floor, disjoint from every obstacle, with its centre in
// `center_region` (convex)? The feasible centres are the floor minus the
// Minkowski sums of the boundary edges and obstacles with the rectangle (all
// convex), their area by the slab sweep; the centre returned is the sweep's
// trapezoid centroid farthest from every boundary of that set. Memoized by
// its exact inputs (a hit returns what the computation would).
FreeRectangle FindFreeRectangle(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                double hw, double hd, const ConvexPolygon& center_region);

// Empties the memo (benchmarks that repeat one input measure the computation).
void ClearFreeSpaceMemo();
// FindFreeRectangle without the memo (tests compare the two).
FreeRectangle FindFreeRectangleUncached(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                        double hw, double hd, const ConvexPolygon& center_region);
// Both by CGAL's exact Booleans instead of the slab sweep: the references
// tests hold the sweep to.
FreeRegion FreeAreaCgal(const Polygon& floor, const ConvexPolygon& region, const std::vector<ConvexPolygon>& obstacles);
FreeRectangle FindFreeRectangleCgal(const Polygon& floor, const std::vector<ConvexPolygon>& obstacles, double angle,
                                   double hw, double hd, const ConvexPolygon& center_region);

// Convex hull (CCW) of a point set.
ConvexPolygon ConvexHull(std::vector<Vec2> points);
// Minkowski sum of two convex polygons.
ConvexPolygon MinkowskiSum(const ConvexPolygon& a, const ConvexPolygon& b);
// Area of the intersection of two convex polygons.
double ConvexIntersectionArea(const ConvexPolygon& a, const ConvexPolygon& b);
// A convex polygon approximating a disc from outside (circumscribed).
ConvexPolygon DiscPolygon(const Vec2& c, double r, int sides = 32);

}  // namespace f2s
