// The templated geometry is what the Ceres residuals differentiate: check the
// autodiff Jacobians against central differences with ceres::GradientChecker
// at generic configurations (away from ties between separating axes and away
// from the box's diagonals, where the exact functions have kinks).
//
// GradientChecker differentiates numerically with Ridders' method, whose
// first step is 2^5 x max(1e-2, 1e-2 |x|) = 0.32 by default: far wider than
// the distance to the nearest kink of these piecewise functions, so the
// initial step is made 100 times smaller (first step 3.2e-3; every probe
// point below is at least 1e-2 from a kink).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <ceres/autodiff_cost_function.h>
#include <ceres/gradient_checker.h>
#include <memory>

#include "costs/balance_cost.h"
#include "geometry/distance.h"
#include "geometry/sat.h"

namespace f2s {
namespace {

struct BoxBoxResidual {
  BoxBoxResidual(double ahw, double ahd, double bhw, double bhd, double eps)
      : ahw_(ahw), ahd_(ahd), bhw_(bhw), bhd_(bhd), eps_(eps) {}
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    Box2<T> A{Pose2<T>{a[0], a[1], a[2]}, T(ahw_), T(ahd_)};
    Box2<T> B{Pose2<T>{b[0], b[1], b[2]}, T(bhw_), T(bhd_)};
    r[0] = BoxBoxPenetration(A, B, eps_);
    return true;
  }
  const double ahw_, ahd_, bhw_, bhd_, eps_;
};

struct PointBoxResidual {
  PointBoxResidual(double hw, double hd) : hw_(hw), hd_(hd) {}
  template <typename T>
  bool operator()(const T* p, const T* pose, T* r) const {
    Box2<T> B{Pose2<T>{pose[0], pose[1], pose[2]}, T(hw_), T(hd_)};
    r[0] = PointBoxSignedDistance<T>(Vec2T<T>(p[0], p[1]), B);
    return true;
  }
  const double hw_, hd_;
};

// The four per-axis overlaps of BoxBoxPenetration (the test's precondition:
// the minimum is unique by a margin, so the function is smooth there).
std::array<double, 4> AxisOverlaps(const Box& a, const Box& b, double eps) {
  const Vec2 axes[4] = {a.pose.right(), a.pose.front(), b.pose.right(), b.pose.front()};
  Vec2 d = b.pose.center() - a.pose.center();
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i)
    out[i] = BoxRadiusAlong(a, axes[i], eps) + BoxRadiusAlong(b, axes[i], eps) - SmoothAbs(d.dot(axes[i]), eps);
  return out;
}

double MinGap(std::array<double, 4> v) {
  std::sort(v.begin(), v.end());
  return v[1] - v[0];
}

struct BoxCase {
  std::array<double, 3> a, b;
  double ahw, ahd, bhw, bhd, eps;
};

TEST(GradientCheck, BoxBoxPenetration) {
  const std::vector<BoxCase> cases = {
      {{0.1, -0.2, 0.3}, {0.9, 0.35, 1.1}, 0.6, 0.4, 0.5, 0.3, 1e-3},     // overlapping
      {{0.1, -0.2, 0.3}, {0.9, 0.35, 1.1}, 0.6, 0.4, 0.5, 0.3, 0.05},     // heavier smoothing
      {{0.0, 0.0, -0.4}, {2.1, 0.8, -0.7}, 0.5, 0.5, 0.4, 0.25, 1e-3},    // separated
      {{0.3, 0.1, 0.0}, {1.05, 0.5, 1.5808}, 0.5, 0.3, 0.45, 0.2, 1e-3},  // almost at right angles
      {{-1.0, 2.0, 2.5}, {-0.2, 2.3, -2.9}, 1.0, 0.45, 0.3, 0.3, 1e-2},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("case a=(" + std::to_string(c.a[0]) + "," + std::to_string(c.a[1]) + "," + std::to_string(c.a[2]) +
                 ") eps=" + std::to_string(c.eps));
    Box a{{c.a[0], c.a[1], c.a[2]}, c.ahw, c.ahd}, b{{c.b[0], c.b[1], c.b[2]}, c.bhw, c.bhd};
    ASSERT_GT(MinGap(AxisOverlaps(a, b, c.eps)), 1e-3) << "probe point too close to an axis tie";
    auto cost = std::make_unique<ceres::AutoDiffCostFunction<BoxBoxResidual, 1, 3, 3>>(
        new BoxBoxResidual(c.ahw, c.ahd, c.bhw, c.bhd, c.eps));
    ceres::NumericDiffOptions options;
    options.ridders_relative_initial_step_size = 1e-4;
    const std::vector<const ceres::Manifold*>* manifolds = nullptr;
    ceres::GradientChecker checker(cost.get(), manifolds, options);
    ceres::GradientChecker::ProbeResults results;
    const double* params[2] = {c.a.data(), c.b.data()};
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << results.error_log;
    // The residual is the penetration itself, and it depends on both poses.
    EXPECT_NEAR(results.residuals[0], BoxBoxPenetration(a, b, c.eps), 1e-12);
    EXPECT_GT(results.jacobians[0].norm(), 0.1);
    EXPECT_GT(results.jacobians[1].norm(), 0.1);
    // Moving B shifts the depth opposite to moving A (translation invariance).
    EXPECT_NEAR(results.jacobians[0](0, 0), -results.jacobians[1](0, 0), 1e-9);
    EXPECT_NEAR(results.jacobians[0](0, 1), -results.jacobians[1](0, 1), 1e-9);
  }
}

TEST(GradientCheck, PointBoxSignedDistance) {
  struct Case {
    std::array<double, 2> p;
    std::array<double, 3> pose;
    double hw, hd;
  };
  const std::vector<Case> cases = {
      {{0.35, 0.1}, {0.2, -0.1, 0.4}, 0.8, 0.5},   // inside, nearest the z faces
      {{0.9, -0.2}, {0.2, -0.1, 0.4}, 0.8, 0.5},   // inside, nearest an x face
      {{1.9, 0.3}, {0.2, -0.1, 0.4}, 0.8, 0.5},    // outside a face
      {{1.6, 1.4}, {0.2, -0.1, 0.4}, 0.8, 0.5},    // outside a corner
      {{-2.0, 0.7}, {-0.5, 0.4, -2.2}, 0.3, 0.6},  // rotated the other way
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("point (" + std::to_string(c.p[0]) + ", " + std::to_string(c.p[1]) + ")");
    Box b{{c.pose[0], c.pose[1], c.pose[2]}, c.hw, c.hd};
    Vec2 q = b.pose.ToLocal({c.p[0], c.p[1]});
    double dx = std::abs(q.x()) - c.hw, dz = std::abs(q.y()) - c.hd;
    // Away from the kinks: the box's medial axis (dx = dz inside), the faces,
    // the lines through the corners (dx = 0 or dz = 0 outside) and the axes.
    ASSERT_GT(std::abs(dx - dz), 1e-2);
    ASSERT_GT(std::abs(dx), 1e-2);
    ASSERT_GT(std::abs(dz), 1e-2);
    ASSERT_GT(std::abs(q.x()), 1e-2);
    ASSERT_GT(std::abs(q.y()), 1e-2);
    auto cost =
        std::make_unique<ceres::AutoDiffCostFunction<PointBoxResidual, 1, 2, 3>>(new PointBoxResidual(c.hw, c.hd));
    ceres::NumericDiffOptions options;
    options.ridders_relative_initial_step_size = 1e-4;
    const std::vector<const ceres::Manifold*>* manifolds = nullptr;
    ceres::GradientChecker checker(cost.get(), manifolds, options);
    ceres::GradientChecker::ProbeResults results;
    const double* params[2] = {c.p.data(), c.pose.data()};
    EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << results.error_log;
    EXPECT_NEAR(results.residuals[0], PointBoxSignedDistance<double>({c.p[0], c.p[1]}, b), 1e-12);
    // A distance field: unit gradient in the point.
    EXPECT_NEAR(results.jacobians[0].norm(), 1.0, 1e-9);
  }
}

// The balance term over three blocks, one carrying two footprints (an offset
// one, as an on: item rides its parent), off centre in both axes so both
// hinges are active: Jacobians against central differences, and the
// residuals against the check's formula.
TEST(GradientCheck, VisualBalance) {
  std::vector<VisualBalanceCost::Part> parts = {
      {0, {0.8, 0.5, 0.0, 0.0, 0.0}}, {1, {0.3, 0.3, 0.0, 0.0, 0.0}}, {1, {0.2, 0.1, 0.1, -0.25, 0.3}},
      {2, {1.0, 0.45, 0.0, 0.0, 0.0}}};
  const Vec2 centre(0.1, -0.2), half(2.0, 1.6);
  const double ratio = 0.1;
  std::unique_ptr<ceres::CostFunction> cost(VisualBalanceCost::Create(parts, 3, centre, half, ratio));
  std::array<double, 3> a{1.2, 0.9, 0.4}, b{1.5, -0.1, 1.2}, c{0.6, 0.8, -0.3};
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-4;
  const std::vector<const ceres::Manifold*>* manifolds = nullptr;
  ceres::GradientChecker checker(cost.get(), manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  const double* params[3] = {a.data(), b.data(), c.data()};
  EXPECT_TRUE(checker.Probe(params, 1e-6, &results)) << results.error_log;
  // The check's formula: area-weighted centroid of the footprint centres.
  const std::array<double, 3>* blocks[3] = {&a, &b, &c};
  double area = 0;
  Vec2 m = Vec2::Zero();
  for (const auto& p : parts) {
    Box2<double> box = MakeBox(blocks[p.block]->data(), p.shape);
    area += box.Area();
    m += box.Area() * box.pose.center();
  }
  Vec2 d = m / area - centre;
  EXPECT_NEAR(results.residuals[0], std::fabs(d.x()) / half.x() - ratio, 1e-12);
  EXPECT_NEAR(results.residuals[1], std::fabs(d.y()) / half.y() - ratio, 1e-12);
  EXPECT_GT(results.residuals[0], 0.05);
  EXPECT_GT(results.residuals[1], 0.05);
  // The offset footprint makes the centroid depend on its block's yaw.
  EXPECT_GT(std::fabs(results.jacobians[1](0, 2)) + std::fabs(results.jacobians[1](1, 2)), 1e-4);
}

}  // namespace
}  // namespace f2s
