#pragma once
// Penetration depth by separating axes, templated on the scalar type so the
// same code is the exact measure (double, eps = 0) and the Ceres residual
// (Jets, smoothed radii).
//
//   depth(A, B) = min over axes n of  r_A(n) + r_B(n) - |(c_B - c_A) . n|
//
// positive when the shapes overlap (the translation needed to separate them
// along the best axis), negative when separated (then -depth is a lower bound
// on the gap along that axis).
#include <algorithm>
#include <vector>

#include "geometry/box.h"
#include "geometry/smooth.h"

namespace f2s {

// The half extent along n of a box with half sizes hw, hd and unit axes
// ax (right), az (front).
template <typename T>
T RadiusAlongAxes(const T& hw, const T& hd, const Vec2T<T>& ax, const Vec2T<T>& az, const Vec2T<T>& n, double eps) {
  if (eps > 0) return hw * SmoothAbs(T(ax.dot(n)), eps) + hd * SmoothAbs(T(az.dot(n)), eps);
  using std::abs;
  return hw * abs(ax.dot(n)) + hd * abs(az.dot(n));
}

template <typename T>
T BoxRadiusAlong(const Box2<T>& b, const Vec2T<T>& n, double eps) {
  return RadiusAlongAxes(b.half_w, b.half_d, b.pose.right(), b.pose.front(), n, eps);
}

template <typename T>
T BoxBoxPenetration(const Box2<T>& a, const Box2<T>& b, double eps = 0.0) {
  using std::abs;
  // Each box's axes once (a sine and a cosine each), not per tested axis.
  const Vec2T<T> axes[4] = {a.pose.right(), a.pose.front(), b.pose.right(), b.pose.front()};
  Vec2T<T> d = b.pose.center() - a.pose.center();
  T best = T(0);
  for (int i = 0; i < 4; ++i) {
    T proj = d.dot(axes[i]);
    T dist = eps > 0 ? SmoothAbs(proj, eps) : T(abs(proj));
    T overlap = RadiusAlongAxes(a.half_w, a.half_d, axes[0], axes[1], axes[i], eps) +
                RadiusAlongAxes(b.half_w, b.half_d, axes[2], axes[3], axes[i], eps) - dist;
    if (i == 0 || overlap < best) best = overlap;
  }
  return best;
}

// General convex polygons (vertices in either winding).
template <typename T>
T ConvexPenetration(const std::vector<Vec2T<T>>& a, const std::vector<Vec2T<T>>& b) {
  using std::sqrt;
  T best = T(1e30);
  auto test_axes = [&](const std::vector<Vec2T<T>>& p) {
    for (size_t i = 0; i < p.size(); ++i) {
      Vec2T<T> e = p[(i + 1) % p.size()] - p[i];
      T len = sqrt(e.squaredNorm() + T(1e-18));
      Vec2T<T> n(-e.y() / len, e.x() / len);
      T amin = a[0].dot(n), amax = amin, bmin = b[0].dot(n), bmax = bmin;
      for (const auto& v : a) { T s = v.dot(n); if (s < amin) amin = s; if (s > amax) amax = s; }
      for (const auto& v : b) { T s = v.dot(n); if (s < bmin) bmin = s; if (s > bmax) bmax = s; }
      T hi = amax < bmax ? amax : bmax;
      T lo = amin > bmin ? amin : bmin;
      T overlap = hi - lo;
      if (overlap < best) best = overlap;
    }
  };
  test_axes(a);
  test_axes(b);
  return best;
}

// The shortest translation that moves convex `b` out of convex `a`: along
// the separating-axis candidate (edge normals of both) that needs the least
// travel, pointing away from a. Zero-length when they are already apart.
inline Vec2 ConvexSeparation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = 1e300;
  Vec2 axis = Vec2::UnitX();
  for (const auto* p : {&a, &b})
    for (size_t i = 0; i < p->size(); ++i) {
      Vec2 e = (*p)[(i + 1) % p->size()] - (*p)[i];
      if (e.norm() < 1e-12) continue;
      Vec2 n(-e.y() / e.norm(), e.x() / e.norm());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& v : a) { amin = std::min(amin, v.dot(n)); amax = std::max(amax, v.dot(n)); }
      for (const auto& v : b) { bmin = std::min(bmin, v.dot(n)); bmax = std::max(bmax, v.dot(n)); }
      // b moves along +n by amax - bmin, or along -n by bmax - amin.
      if (amax - bmin < best) { best = amax - bmin; axis = n; }
      if (bmax - amin < best) { best = bmax - amin; axis = -n; }
    }
  return axis * std::max(0.0, best);
}

template <typename T>
std::vector<Vec2T<T>> BoxPolygon(const Box2<T>& b) {
  auto c = b.Corners();
  return {c[0], c[1], c[2], c[3]};
}

// The same corners into an existing vector (keeps its capacity).
template <typename T>
void AssignCorners(const Box2<T>& b, std::vector<Vec2T<T>>* out) {
  auto c = b.Corners();
  out->assign(c.begin(), c.end());
}

}  // namespace f2s
