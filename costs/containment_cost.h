#pragma once
// Containment in a (possibly non-convex) floor polygon:
//   corners:  r_k = max(0, sd_floor(corner_k) + margin)      k = 1..4
//   notches:  r_j = max(0, margin - sd_box(reflex_j))        each reflex corner
// sd_floor is the signed distance to the floor boundary (negative inside);
// its sign comes from an exact inside test, its value from the nearest edge.
#include <ceres/ceres.h>

#include <vector>

#include "costs/box_shape.h"
#include "geometry/distance.h"
#include "geometry/polygon.h"

namespace f2s {

class BoxInFloorCost {
 public:
  BoxInFloorCost(BoxShape a, const Polygon& floor, double margin)
      : a_(a), floor_(floor), reflex_(floor.ReflexVertices()), margin_(margin) {}
  int num_residuals() const { return 4 + int(reflex_.size()); }

  template <typename T>
  bool operator()(const T* pa, T* r) const {
    Box2<T> b = MakeBox(pa, a_);
    auto corners = b.Corners();
    for (int k = 0; k < 4; ++k) r[k] = Hinge(T(SignedDistance(corners[k])) + T(margin_));
    for (size_t j = 0; j < reflex_.size(); ++j) {
      const Vec2& v = floor_.vertices()[reflex_[j]];
      r[4 + j] = Hinge(T(margin_) - PointBoxSignedDistance(Vec2T<T>(T(v.x()), T(v.y())), b));
    }
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, const Polygon& floor, double margin) {
    auto* f = new BoxInFloorCost(a, floor, margin);
    return new ceres::AutoDiffCostFunction<BoxInFloorCost, ceres::DYNAMIC, 3>(f, f->num_residuals());
  }

 private:
  template <typename T>
  T SignedDistance(const Vec2T<T>& p) const {
    // Value from the nearest edge (differentiable), sign from the exact test.
    // The nearest edge is found on the values alone (the same arithmetic,
    // so the same edge), and only its distance carries derivatives.
    Vec2 pv(Scalar(p.x()), Scalar(p.y()));
    size_t nearest = 0;
    double best = 1e9;
    for (size_t i = 0; i < floor_.size(); ++i) {
      double d = EdgeDistance(pv.x(), pv.y(), i);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    T d = best < 1e9 ? EdgeDistance(p.x(), p.y(), nearest) : T(1e9);
    return floor_.Contains(pv) ? -d : d;
  }
  template <typename T>
  T EdgeDistance(const T& px, const T& pz, size_t i) const {
    Vec2 a = floor_.EdgeStart(i), e = floor_.Edge(i);
    double l2 = e.squaredNorm();
    T t = ((px - T(a.x())) * T(e.x()) + (pz - T(a.y())) * T(e.y())) / T(l2);
    if (t < T(0)) t = T(0);
    if (t > T(1)) t = T(1);
    T dx = px - (T(a.x()) + t * T(e.x())), dz = pz - (T(a.y()) + t * T(e.y()));
    return SafeNorm(dx, dz);
  }
  static double Scalar(double v) { return v; }
  template <typename J>
  static double Scalar(const J& j) { return j.a; }

  const BoxShape a_;
  const Polygon floor_;
  const std::vector<size_t> reflex_;
  const double margin_;
};

}  // namespace f2s
