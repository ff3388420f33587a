#pragma once
// Overlap terms by penetration depth (not area: area has no gradient when a
// small box sits inside a big one).
//
//   BoxPairOverlapCost:    r = max(0, depth(A(pa), B(pb)) + margin)
//   BoxPolygonOverlapCost: r = max(0, depth(A(pa), P) + margin), P fixed
//                          (a door sector, an approach box, a heat zone)
//   SideBoxOverlapCost:    r = max(0, depth(SideBox(A(pa)), B(pb)) + margin)
//                          (a clearance box on one side of A kept free of B)
// depth is the separating-axis penetration with smoothed |cos|, |sin|.
#include <ceres/ceres.h>

#include <vector>

#include "costs/box_shape.h"
#include "costs/inactive_hinge.h"
#include "geometry/sat.h"

namespace f2s {

constexpr double kSatSmoothing = 1e-3;

class BoxPairOverlapCost {
 public:
  BoxPairOverlapCost(BoxShape a, BoxShape b, double margin) : a_(a), b_(b), margin_(margin) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    if constexpr (kIsJet<T>) {
      double qa[3], qb[3];
      ScalarPose(pa, qa);
      ScalarPose(pb, qb);
      if (BoxBoxPenetration(MakeBox(qa, a_), MakeBox(qb, b_), kSatSmoothing) + margin_ < kInactiveBelow) {
        r[0] = T(0);
        return true;
      }
    }
    T d = BoxBoxPenetration(MakeBox(pa, a_), MakeBox(pb, b_), kSatSmoothing) + T(margin_);
    r[0] = Hinge(d);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, BoxShape b, double margin) {
    return new ceres::AutoDiffCostFunction<BoxPairOverlapCost, 1, 3, 3>(new BoxPairOverlapCost(a, b, margin));
  }

 private:
  const BoxShape a_, b_;
  const double margin_;
};

class BoxPolygonOverlapCost {
 public:
  BoxPolygonOverlapCost(BoxShape a, std::vector<Vec2> polygon, double margin)
      : a_(a), polygon_(std::move(polygon)), margin_(margin) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    // Scratch polygons reused across evaluations (one set per thread and
    // scalar type): no allocation in the solver's inner loop.
    if constexpr (kIsJet<T>) {
      double qa[3];
      ScalarPose(pa, qa);
      thread_local std::vector<Vec2> box_d;
      AssignCorners(MakeBox(qa, a_), &box_d);
      if (ConvexPenetration(box_d, polygon_) + margin_ < kInactiveBelow) {
        r[0] = T(0);
        return true;
      }
    }
    thread_local std::vector<Vec2T<T>> box, fixed;
    AssignCorners(MakeBox(pa, a_), &box);
    fixed.clear();
    for (const auto& p : polygon_) fixed.emplace_back(T(p.x()), T(p.y()));
    T d = ConvexPenetration(box, fixed) + T(margin_);
    r[0] = Hinge(d);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, std::vector<Vec2> polygon, double margin) {
    return new ceres::AutoDiffCostFunction<BoxPolygonOverlapCost, 1, 3>(
        new BoxPolygonOverlapCost(a, std::move(polygon), margin));
  }

 private:
  const BoxShape a_;
  const std::vector<Vec2> polygon_;
  const double margin_;
};

class SideBoxOverlapCost {
 public:
  SideBoxOverlapCost(BoxShape a, Side side, double depth, double width, BoxShape b, double margin)
      : a_(a), side_(side), depth_(depth), width_(width), b_(b), margin_(margin) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    if constexpr (kIsJet<T>) {
      double qa[3], qb[3];
      ScalarPose(pa, qa);
      ScalarPose(pb, qb);
      Box2<double> z = SideBox(MakeBox(qa, a_), side_, depth_, width_);
      if (BoxBoxPenetration(z, MakeBox(qb, b_), kSatSmoothing) + margin_ < kInactiveBelow) {
        r[0] = T(0);
        return true;
      }
    }
    Box2<T> zone = SideBox(MakeBox(pa, a_), side_, T(depth_), T(width_));
    T d = BoxBoxPenetration(zone, MakeBox(pb, b_), kSatSmoothing) + T(margin_);
    r[0] = Hinge(d);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Side side, double depth, double width, BoxShape b, double margin) {
    return new ceres::AutoDiffCostFunction<SideBoxOverlapCost, 1, 3, 3>(
        new SideBoxOverlapCost(a, side, depth, width, b, margin));
  }

 private:
  const BoxShape a_;
  const Side side_;
  const double depth_, width_;
  const BoxShape b_;
  const double margin_;
};

}  // namespace f2s
