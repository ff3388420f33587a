#pragma once
// Distances on the floor plane. The point-to-box signed distance is
// templated for Ceres; the rest are exact double-precision measures.
#include <algorithm>
#include <vector>

#include "geometry/box.h"
#include "geometry/smooth.h"

namespace f2s {

// Signed distance from p to the box: negative inside.
template <typename T>
T PointBoxSignedDistance(const Vec2T<T>& p, const Box2<T>& b) {
  using std::abs;
  Vec2T<T> q = b.pose.ToLocal(p);
  T dx = abs(q.x()) - b.half_w, dz = abs(q.y()) - b.half_d;
  T ox = dx > T(0) ? dx : T(0), oz = dz > T(0) ? dz : T(0);
  T outside = (ox > T(0) || oz > T(0)) ? SafeNorm(ox, oz) : T(0);
  T m = dx > dz ? dx : dz;
  T inside = m < T(0) ? m : T(0);
  return outside + inside;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);
Vec2 ClosestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b);
bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
// Closest points of two segments; returns the distance.
double SegmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
                              Vec2* pa = nullptr, Vec2* pc = nullptr);

// Convex polygons as vertex lists (either winding).
bool PointInConvex(const Vec2& p, const std::vector<Vec2>& poly);
// Distance between convex polygons (0 when they intersect) with closest points.
double ConvexConvexDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b,
                            Vec2* pa = nullptr, Vec2* pb = nullptr);
double PointConvexDistance(const Vec2& p, const std::vector<Vec2>& poly, Vec2* closest = nullptr);
// Does segment ab meet the convex polygon (boundary or interior)?
bool SegmentHitsConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly);
// Length of the part of segment ab inside the convex polygon.
double SegmentLengthInConvex(const Vec2& a, const Vec2& b, const std::vector<Vec2>& poly);

}  // namespace f2s
