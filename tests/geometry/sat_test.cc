// Separating-axis penetration depth against hand-computed values.
#include <gtest/gtest.h>

#include "geometry/sat.h"

namespace f2s {
namespace {

const double kS = std::sqrt(0.5);

Box AxisBox(double x, double z, double hw, double hd) { return Box{PoseFromFacing(x, z, 180), hw, hd}; }

TEST(BoxBoxPenetration, AxisAlignedOverlap) {
  // Two 1 x 1 boxes 0.8 m apart along x: overlap 0.5 + 0.5 - 0.8 = 0.2 along x, 1.0 along z.
  Box a = AxisBox(0, 0, 0.5, 0.5), b = AxisBox(0.8, 0, 0.5, 0.5);
  EXPECT_NEAR(BoxBoxPenetration(a, b), 0.2, 1e-12);
  EXPECT_NEAR(BoxBoxPenetration(b, a), 0.2, 1e-12);  // symmetric
  // Offset in z as well: min(1 - 0.8, 1 - 0.7) along x and z.
  EXPECT_NEAR(BoxBoxPenetration(a, AxisBox(0.8, 0.7, 0.5, 0.5)), 0.2, 1e-12);
  EXPECT_NEAR(BoxBoxPenetration(a, AxisBox(0.6, 0.7, 0.5, 0.5)), 0.3, 1e-12);
  // Unequal sizes: 1.2 x 0.4 against 0.6 x 0.6 at (0.7, 0.1): x 0.6 + 0.3 - 0.7 = 0.2, z 0.2 + 0.3 - 0.1 = 0.4.
  EXPECT_NEAR(BoxBoxPenetration(AxisBox(0, 0, 0.6, 0.2), AxisBox(0.7, 0.1, 0.3, 0.3)), 0.2, 1e-12);
  // A small box inside a big one: the translation to push it out along the best axis.
  EXPECT_NEAR(BoxBoxPenetration(AxisBox(0, 0, 2, 2), AxisBox(0.5, 0, 0.25, 0.25)), 2 + 0.25 - 0.5, 1e-12);
}

TEST(BoxBoxPenetration, SeparatedIsNegative) {
  Box a = AxisBox(0, 0, 0.5, 0.5);
  EXPECT_NEAR(BoxBoxPenetration(a, AxisBox(1.5, 0, 0.5, 0.5)), -0.5, 1e-12);
  // Separated on both axes: the most separating axis, a lower bound on the true gap (0.583).
  EXPECT_NEAR(BoxBoxPenetration(a, AxisBox(1.5, 1.3, 0.5, 0.5)), -0.5, 1e-12);
  // Touching: zero.
  EXPECT_NEAR(BoxBoxPenetration(a, AxisBox(1.0, 0.3, 0.5, 0.5)), 0.0, 1e-12);
}

TEST(BoxBoxPenetration, Rotated45AgainstAxisAligned) {
  // A = 2 x 2 at the origin. B = 1 x 1 turned 45 degrees (facing 45): its
  // radius along x or z is 0.5 cos45 + 0.5 sin45 = 0.7071; along its own axes
  // A's radius is cos45 + sin45 = 1.4142.
  Box a = AxisBox(0, 0, 1, 1);
  Box b{PoseFromFacing(2.2, 0, 45), 0.5, 0.5};
  // x: 1 + 0.7071 - 2.2 = -0.4929 (B's left vertex at 1.4929, A's edge at 1).
  // B's axes: 1.4142 + 0.5 - 2.2 * 0.7071 = 0.3586. Min: x.
  EXPECT_NEAR(BoxBoxPenetration(a, b), 1 + kS - 2.2, 1e-12);
  b.pose.x = 1.5;  // the vertex 0.2071 into A
  EXPECT_NEAR(BoxBoxPenetration(a, b), 1 + kS - 1.5, 1e-12);
  EXPECT_NEAR(BoxBoxPenetration(b, a), 1 + kS - 1.5, 1e-12);
}

TEST(BoxBoxPenetration, RotatedAxisGivesTheMinimum) {
  // A = 1 x 1 at the origin; B = the same square turned 45 degrees at (0.6, 0.6),
  // its lower-left face toward A's corner (0.5, 0.5).
  // On A's axes: 0.5 + 0.7071 - 0.6 = 0.6071.
  // On n = (1, 1)/sqrt2: A's corner projects to 0.7071, B's near face to
  // 0.6 sqrt2 - 0.5 = 0.3485, so the depth is 0.7071 - 0.3485 = 0.3586.
  Box a = AxisBox(0, 0, 0.5, 0.5);
  Box b{PoseFromFacing(0.6, 0.6, 45), 0.5, 0.5};
  const double expected = kS + 0.5 - 0.6 * std::sqrt(2.0);
  EXPECT_NEAR(expected, 0.358578643762690, 1e-12);
  EXPECT_NEAR(BoxBoxPenetration(a, b), expected, 1e-12);
  EXPECT_NEAR(ConvexPenetration(BoxPolygon(a), BoxPolygon(b)), expected, 1e-12);
}

TEST(BoxBoxPenetration, SmoothedIsCloseToExact) {
  Box a{PoseFromFacing(0.1, -0.2, 17), 0.6, 0.4};
  Box b{PoseFromFacing(0.9, 0.35, 63), 0.5, 0.3};
  double exact = BoxBoxPenetration(a, b);
  double smooth = BoxBoxPenetration(a, b, 1e-3);
  EXPECT_NEAR(smooth, exact, 2e-3);
  EXPECT_NE(smooth, exact);
}

TEST(ConvexPenetration, MatchesBoxBoxForBoxes) {
  for (double facing : {180.0, 45.0, 100.0}) {
    Box a = AxisBox(0, 0, 1, 1);
    Box b{PoseFromFacing(1.5, 0.3, facing), 0.5, 0.4};
    EXPECT_NEAR(ConvexPenetration(BoxPolygon(a), BoxPolygon(b)), BoxBoxPenetration(a, b), 1e-9) << facing;
  }
}

TEST(ConvexPenetration, TriangleAgainstSquare) {
  // Triangle (0,0) (2,0) (0,2); square [0.8, 1.8]^2 whose corner (0.8, 0.8)
  // lies 0.4 / sqrt2 inside the hypotenuse x + z = 2.
  std::vector<Vec2> tri = {{0, 0}, {2, 0}, {0, 2}};
  std::vector<Vec2> sq = {{0.8, 0.8}, {1.8, 0.8}, {1.8, 1.8}, {0.8, 1.8}};
  EXPECT_NEAR(ConvexPenetration(tri, sq), 0.4 / std::sqrt(2.0), 1e-12);
  // Either winding.
  std::vector<Vec2> tri_cw = {{0, 0}, {0, 2}, {2, 0}};
  EXPECT_NEAR(ConvexPenetration(tri_cw, sq), 0.4 / std::sqrt(2.0), 1e-12);
  // Square [2, 3]^2: 2 / sqrt2 from the hypotenuse.
  std::vector<Vec2> far = {{2, 2}, {3, 2}, {3, 3}, {2, 3}};
  EXPECT_NEAR(ConvexPenetration(tri, far), -std::sqrt(2.0), 1e-12);
}

TEST(SmoothAbs, BoundsAndKink) {
  EXPECT_GE(SmoothAbs(0.0, 1e-3), 0.0);
  EXPECT_NEAR(SmoothAbs(0.0, 1e-3), 1e-3, 1e-15);
  EXPECT_GE(SmoothAbs(-0.2, 1e-3), 0.2);
  EXPECT_NEAR(SmoothAbs(-0.2, 1e-3), 0.2, 3e-6);
  EXPECT_EQ(Hinge(-0.5), 0.0);
  EXPECT_EQ(Hinge(0.25), 0.25);
  EXPECT_NEAR(SafeNorm(3.0, 4.0), 5.0, 1e-12);
}

}  // namespace
}  // namespace f2s
