#pragma once
// Relations between items (S3, E4, N-criteria surrogates).
//
//   WallAttachCost:   back corners on the wall line, facing = wall facing
//       r_k = max(0, n.(c_k - p0) - gap), k = 1, 2 (back corners)
//       r_3 = s (cos(yaw) - cos(yaw_w)),  r_4 = s (sin(yaw) - sin(yaw_w))
//   FacingPointCost:  r = max(0, cos(tol) - f(front . unit(q - c)))
//       f = identity, or |.| for axial items; q fixed (or a second block)
//   RelativeYawCost:  parallel sin(d), perpendicular cos(d), right angle sin(2d)
//   GapRangeCost:     g = -depth(A, B) (a lower bound on the gap)
//       r_1 = max(0, g - max), r_2 = max(0, min - g)
//   CenterRangeCost:  d = |c_A - c_B| (or to a fixed point):
//       r_1 = max(0, d - max), r_2 = max(0, min - d)
//   PointClearanceCost (path surrogate): r = max(0, radius - sd(q, A))
//   StayCost:         r = w (p - p0)
//   SnapYawCost:      r = w sin(2 (yaw - ref))
#include <ceres/ceres.h>

#include <cmath>

#include "costs/box_shape.h"
#include "costs/inactive_hinge.h"
#include "geometry/distance.h"
#include "geometry/sat.h"
#include "costs/overlap_costs.h"

namespace f2s {

class WallAttachCost {
 public:
  WallAttachCost(BoxShape a, Vec2 wall_point, Vec2 wall_normal, double wall_yaw, double gap, double back_sign,
                 double angle_weight)
      : a_(a), p0_(wall_point), n_(wall_normal), yaw_(wall_yaw), gap_(gap), back_(back_sign), w_(angle_weight) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    using std::cos; using std::sin;
    Box2<T> b = MakeBox(pa, a_);
    for (int k = 0; k < 2; ++k) {
      Vec2T<T> c = b.pose.ToWorld(T(k == 0 ? -1.0 : 1.0) * b.half_w, T(back_) * b.half_d);
      T d = (c.x() - T(p0_.x())) * T(n_.x()) + (c.y() - T(p0_.y())) * T(n_.y());
      r[k] = Hinge(d - T(gap_));
    }
    T yaw = b.pose.phi + T(back_ > 0 ? kPi : 0.0);
    r[2] = T(w_) * (cos(yaw) - T(std::cos(yaw_)));
    r[3] = T(w_) * (sin(yaw) - T(std::sin(yaw_)));
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Vec2 p0, Vec2 n, double wall_yaw, double gap, double back_sign,
                                     double angle_weight) {
    return new ceres::AutoDiffCostFunction<WallAttachCost, 4, 3>(
        new WallAttachCost(a, p0, n, wall_yaw, gap, back_sign, angle_weight));
  }

 private:
  const BoxShape a_;
  const Vec2 p0_, n_;
  const double yaw_, gap_, back_, w_;
};

template <typename T>
T FacingResidual(const Vec2T<T>& front, const Vec2T<T>& d, double cos_tol, bool axial) {
  T len = SafeNorm(d.x(), d.y());
  T c = (front.x() * d.x() + front.y() * d.y()) / len;
  if (axial) c = SmoothAbs(c, 1e-3);
  return Hinge(T(cos_tol) - c);
}

class FacingPointCost {
 public:
  FacingPointCost(BoxShape a, Vec2 q, double tol_deg, bool axial)
      : a_(a), q_(q), cos_(std::cos(DegToRad(tol_deg))), axial_(axial) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    Box2<T> b = MakeBox(pa, a_);
    Vec2T<T> d(T(q_.x()) - b.pose.x, T(q_.y()) - b.pose.z);
    r[0] = FacingResidual(b.pose.front(), d, cos_, axial_);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Vec2 q, double tol_deg, bool axial) {
    return new ceres::AutoDiffCostFunction<FacingPointCost, 1, 3>(new FacingPointCost(a, q, tol_deg, axial));
  }

 private:
  const BoxShape a_;
  const Vec2 q_;
  const double cos_;
  const bool axial_;
};

class FacingItemCost {
 public:
  FacingItemCost(BoxShape a, BoxShape b, double tol_deg, bool axial)
      : a_(a), b_(b), cos_(std::cos(DegToRad(tol_deg))), axial_(axial) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    Box2<T> a = MakeBox(pa, a_), b = MakeBox(pb, b_);
    Vec2T<T> d(b.pose.x - a.pose.x, b.pose.z - a.pose.z);
    r[0] = FacingResidual(a.pose.front(), d, cos_, axial_);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, BoxShape b, double tol_deg, bool axial) {
    return new ceres::AutoDiffCostFunction<FacingItemCost, 1, 3, 3>(new FacingItemCost(a, b, tol_deg, axial));
  }

 private:
  const BoxShape a_, b_;
  const double cos_;
  const bool axial_;
};

class RelativeYawCost {
 public:
  enum Relation { kParallel, kPerpendicular, kRightAngle };
  RelativeYawCost(double dyaw_a, double dyaw_b, Relation rel) : da_(dyaw_a), db_(dyaw_b), rel_(rel) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    using std::cos; using std::sin;
    T d = (pa[2] + T(da_)) - (pb[2] + T(db_));
    r[0] = rel_ == kParallel ? sin(d) : rel_ == kPerpendicular ? cos(d) : T(0.5) * sin(T(2) * d);
    return true;
  }
  static ceres::CostFunction* Create(double da, double db, Relation rel) {
    return new ceres::AutoDiffCostFunction<RelativeYawCost, 1, 3, 3>(new RelativeYawCost(da, db, rel));
  }

 private:
  const double da_, db_;
  const Relation rel_;
};

class GapRangeCost {
 public:
  GapRangeCost(BoxShape a, BoxShape b, double lo, double hi) : a_(a), b_(b), lo_(lo), hi_(hi) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    T g = -BoxBoxPenetration(MakeBox(pa, a_), MakeBox(pb, b_), kSatSmoothing);
    r[0] = Hinge(g - T(hi_));
    r[1] = Hinge(T(lo_) - g);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, BoxShape b, double lo, double hi) {
    return new ceres::AutoDiffCostFunction<GapRangeCost, 2, 3, 3>(new GapRangeCost(a, b, lo, hi));
  }

 private:
  const BoxShape a_, b_;
  const double lo_, hi_;
};

class CenterRangeCost {
 public:
  CenterRangeCost(BoxShape a, BoxShape b, double lo, double hi) : a_(a), b_(b), lo_(lo), hi_(hi) {}
  template <typename T>
  bool operator()(const T* pa, const T* pb, T* r) const {
    Box2<T> a = MakeBox(pa, a_), b = MakeBox(pb, b_);
    T d = SafeNorm(a.pose.x - b.pose.x, a.pose.z - b.pose.z);
    r[0] = Hinge(d - T(hi_));
    r[1] = Hinge(T(lo_) - d);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, BoxShape b, double lo, double hi) {
    return new ceres::AutoDiffCostFunction<CenterRangeCost, 2, 3, 3>(new CenterRangeCost(a, b, lo, hi));
  }

 private:
  const BoxShape a_, b_;
  const double lo_, hi_;
};

class PointRangeCost {
 public:
  PointRangeCost(BoxShape a, Vec2 q, double lo, double hi) : a_(a), q_(q), lo_(lo), hi_(hi) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    Box2<T> a = MakeBox(pa, a_);
    T d = SafeNorm(a.pose.x - T(q_.x()), a.pose.z - T(q_.y()));
    r[0] = Hinge(d - T(hi_));
    r[1] = Hinge(T(lo_) - d);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Vec2 q, double lo, double hi) {
    return new ceres::AutoDiffCostFunction<PointRangeCost, 2, 3>(new PointRangeCost(a, q, lo, hi));
  }

 private:
  const BoxShape a_;
  const Vec2 q_;
  const double lo_, hi_;
};

class PointClearanceCost {
 public:
  PointClearanceCost(BoxShape a, Vec2 q, double radius) : a_(a), q_(q), radius_(radius) {}
  template <typename T>
  bool operator()(const T* pa, T* r) const {
    if constexpr (kIsJet<T>) {
      double qa[3];
      ScalarPose(pa, qa);
      if (radius_ - PointBoxSignedDistance(q_, MakeBox(qa, a_)) < kInactiveBelow) {
        r[0] = T(0);
        return true;
      }
    }
    T sd = PointBoxSignedDistance(Vec2T<T>(T(q_.x()), T(q_.y())), MakeBox(pa, a_));
    r[0] = Hinge(T(radius_) - sd);
    return true;
  }
  static ceres::CostFunction* Create(BoxShape a, Vec2 q, double radius) {
    return new ceres::AutoDiffCostFunction<PointClearanceCost, 1, 3>(new PointClearanceCost(a, q, radius));
  }

 private:
  const BoxShape a_;
  const Vec2 q_;
  const double radius_;
};

class StayCost {
 public:
  StayCost(const double* p0, double w_pos, double w_yaw) : x_(p0[0]), z_(p0[1]), yaw_(p0[2]), wp_(w_pos), wy_(w_yaw) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    using std::sin;
    r[0] = T(wp_) * (p[0] - T(x_));
    r[1] = T(wp_) * (p[1] - T(z_));
    r[2] = T(wy_) * sin(T(0.5) * (p[2] - T(yaw_)));
    return true;
  }
  static ceres::CostFunction* Create(const double* p0, double w_pos, double w_yaw) {
    return new ceres::AutoDiffCostFunction<StayCost, 3, 3>(new StayCost(p0, w_pos, w_yaw));
  }

 private:
  const double x_, z_, yaw_, wp_, wy_;
};

class SnapYawCost {
 public:
  SnapYawCost(double ref, double w) : ref_(ref), w_(w) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    using std::sin;
    r[0] = T(w_) * sin(T(2) * (p[2] - T(ref_)));
    return true;
  }
  static ceres::CostFunction* Create(double ref, double w) {
    return new ceres::AutoDiffCostFunction<SnapYawCost, 1, 3>(new SnapYawCost(ref, w));
  }

 private:
  const double ref_, w_;
};

}  // namespace f2s
