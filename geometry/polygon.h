#pragma once
// Simple polygons on the floor plane (the room's floor, possibly
// non-convex), in double precision. Vertices are kept counter-clockwise in
// the (x, z) coordinate plane.
#include <string>
#include <vector>

#include "geometry/box.h"

namespace f2s {

class Polygon {
 public:
  Polygon() = default;
  explicit Polygon(std::vector<Vec2> vertices);  // reorders to CCW

  const std::vector<Vec2>& vertices() const { return v_; }
  size_t size() const { return v_.size(); }
  Vec2 Edge(size_t i) const { return v_[(i + 1) % v_.size()] - v_[i]; }
  Vec2 EdgeStart(size_t i) const { return v_[i]; }
  Vec2 EdgeEnd(size_t i) const { return v_[(i + 1) % v_.size()]; }

  double Area() const;
  Vec2 Centroid() const;
  bool Contains(const Vec2& p) const;           // boundary counts as inside
  double BoundaryDistance(const Vec2& p) const;  // unsigned
  double SignedDistance(const Vec2& p) const;   // negative inside
  bool IsConvex() const;
  bool IsReflex(size_t i) const;                 // interior angle > 180 deg
  std::vector<size_t> ReflexVertices() const;
  void BoundingBox(Vec2* lo, Vec2* hi) const;
  // Non-empty with the reason when the polygon is not simple.
  std::string SimplicityProblem() const;

 private:
  std::vector<Vec2> v_;
};

// How far the box sticks out of the polygon: the largest distance of a
// corner outside, or the depth of a reflex corner inside the box. 0 when the
// box lies inside.
double BoxOutsideDepth(const Box& box, const Polygon& floor);
// BoxOutsideDepth(box, floor) > tolerance (>= 0), stopping at the first part found
// out by more: the lattice scans of zone witnesses and move targets ask it
// of hundreds of boxes, most of them out at a corner.
bool BoxOutsideBy(const Box& box, const Polygon& floor, double tolerance);

// Length of segment ab outside the polygon (its boundary counts as inside):
// how much of a line of sight runs through walls.
double SegmentLengthOutside(const Vec2& a, const Vec2& b, const Polygon& floor);

// Outward normal of edge i (CCW polygon).
Vec2 EdgeOutwardNormal(const Polygon& p, size_t i);

}  // namespace f2s
