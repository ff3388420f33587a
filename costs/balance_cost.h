#pragma once
// S5 visual balance: the area-weighted centroid of the targets' footprints
// within max_offset_ratio of the floor's centroid, per axis as the check
// measures it (docs/format.md):
//   m = sum_i A_i c_i / sum_i A_i,   r_x = max(0, |m_x - g_x| / (W/2) - ratio)
//                                    r_z = max(0, |m_z - g_z| / (D/2) - ratio)
// c_i the footprint centre hanging off its pose block (MakeBox), A_i its
// area (constant), g the floor polygon's centroid, W x D its bounding box.
// One term over every target's block: the centroid is shared.
#include <ceres/autodiff_cost_function.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <vector>

#include "costs/box_shape.h"
#include "geometry/smooth.h"

namespace f2s {

class VisualBalanceCost {
 public:
  struct Part {
    int block;       // index into the term's parameter blocks
    BoxShape shape;  // footprint on that block
  };
  VisualBalanceCost(std::vector<Part> parts, Vec2 centre, Vec2 half_extent, double max_ratio)
      : parts_(std::move(parts)), centre_(centre), half_(half_extent), ratio_(max_ratio) {
    for (const auto& p : parts_) total_ += 4 * p.shape.hw * p.shape.hd;
  }

  template <typename T>
  bool operator()(T const* const* blocks, T* r) const {
    T mx(0), mz(0);
    for (const auto& p : parts_) {
      Box2<T> b = MakeBox(blocks[p.block], p.shape);
      double a = 4 * p.shape.hw * p.shape.hd;
      mx += T(a) * b.pose.x;
      mz += T(a) * b.pose.z;
    }
    T dx = mx / T(total_) - T(centre_.x()), dz = mz / T(total_) - T(centre_.y());
    if (dx < T(0)) dx = -dx;
    if (dz < T(0)) dz = -dz;
    r[0] = Hinge(dx / T(half_.x()) - T(ratio_));
    r[1] = Hinge(dz / T(half_.y()) - T(ratio_));
    return true;
  }

  // num_blocks pose blocks of size 3; parts refer to them by index.
  static ceres::CostFunction* Create(std::vector<Part> parts, int num_blocks, Vec2 centre, Vec2 half_extent,
                                     double max_ratio) {
    auto* f = new ceres::DynamicAutoDiffCostFunction<VisualBalanceCost, 4>(
        new VisualBalanceCost(std::move(parts), centre, half_extent, max_ratio));
    for (int k = 0; k < num_blocks; ++k) f->AddParameterBlock(3);
    f->SetNumResiduals(2);
    return f;
  }

 private:
  std::vector<Part> parts_;
  Vec2 centre_, half_;
  double ratio_;
  double total_ = 0;
};

// The same goal for a room of many items, without one residual over every
// block (a dense normal matrix: at 200 items the T5 stage's Ceres time per
// iteration grew 1.7x): the centroid's excess along one axis, measured on
// the layout the terms are built from, is shared out over the movable
// blocks in least-norm shares (delta_b = D w_b / sum w^2, w_b the block's
// share of the area, D the centroid shift that brings it 0.9 ratio inside),
// and each block is pulled one-sidedly toward its share:
//   r_b = w_b / (H sqrt(sum w^2)) max(0, s (t_b - p_b[axis])),
//   t_b = p_b0[axis] + delta_b,
// s the sign of D, H the floor's half extent; the scale makes the pulls
// together as strong as the one dense residual. Re-derived every pass, as
// the paths are; with every pull met, the centroid has moved by D.
class AxisPullCost {
 public:
  AxisPullCost(int axis, double target, double sign, double weight)
      : axis_(axis), target_(target), sign_(sign), weight_(weight) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(weight_) * Hinge(T(sign_) * (T(target_) - p[axis_]));
    return true;
  }
  static ceres::CostFunction* Create(int axis, double target, double sign, double weight) {
    return new ceres::AutoDiffCostFunction<AxisPullCost, 1, 3>(new AxisPullCost(axis, target, sign, weight));
  }

 private:
  const int axis_;
  const double target_, sign_, weight_;
};

}  // namespace f2s
