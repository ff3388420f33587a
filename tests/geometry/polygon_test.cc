// Floor polygons: area, centroid, containment, distances, and how far a box
// sticks out of a non-convex floor.
#include <gtest/gtest.h>

#include "geometry/polygon.h"

namespace f2s {
namespace {

// The L of the tests: the square [-2, 2]^2 without its quadrant [0, 2]^2,
// given clockwise in the (x, z) plane (the constructor makes it CCW).
Polygon LFloor() { return Polygon({{-2, -2}, {-2, 2}, {0, 2}, {0, 0}, {2, 0}, {2, -2}}); }

TEST(Polygon, RectangleBasics) {
  Polygon r({{-2, -1.5}, {2, -1.5}, {2, 1.5}, {-2, 1.5}});
  EXPECT_NEAR(r.Area(), 12.0, 1e-12);
  EXPECT_LT((r.Centroid() - Vec2(0, 0)).norm(), 1e-12);
  EXPECT_TRUE(r.IsConvex());
  EXPECT_TRUE(r.Contains({1.9, 1.4}));
  EXPECT_TRUE(r.Contains({2.0, 0.0}));  // boundary counts as inside
  EXPECT_FALSE(r.Contains({2.01, 0.0}));
  EXPECT_NEAR(r.BoundaryDistance({1.5, 0}), 0.5, 1e-12);
  EXPECT_NEAR(r.SignedDistance({1.5, 0}), -0.5, 1e-12);
  EXPECT_NEAR(r.SignedDistance({3, 2.5}), std::sqrt(2.0), 1e-12);
  Vec2 lo, hi;
  r.BoundingBox(&lo, &hi);
  EXPECT_LT((lo - Vec2(-2, -1.5)).norm(), 1e-12);
  EXPECT_LT((hi - Vec2(2, 1.5)).norm(), 1e-12);
  // Counter-clockwise: edge 0 runs east along z = -1.5, so its outward normal is -z.
  Vec2 n = EdgeOutwardNormal(r, 0);
  EXPECT_LT((n - Vec2(0, -1)).norm(), 1e-12);
}

TEST(Polygon, LShape) {
  Polygon l = LFloor();
  EXPECT_NEAR(l.Area(), 12.0, 1e-12);
  // (16 (0, 0) - 4 (1, 1)) / 12.
  EXPECT_LT((l.Centroid() - Vec2(-1.0 / 3, -1.0 / 3)).norm(), 1e-12);
  EXPECT_FALSE(l.IsConvex());
  auto reflex = l.ReflexVertices();
  ASSERT_EQ(reflex.size(), 1u);
  EXPECT_LT((l.vertices()[reflex[0]] - Vec2(0, 0)).norm(), 1e-12);
  EXPECT_TRUE(l.Contains({-1, -1}));
  EXPECT_TRUE(l.Contains({1, -1}));
  EXPECT_TRUE(l.Contains({-1, 1}));
  EXPECT_FALSE(l.Contains({1, 1}));  // the notch
  EXPECT_TRUE(l.Contains({0, 0}));   // the reflex corner itself
  EXPECT_FALSE(l.Contains({3, 0}));
  EXPECT_NEAR(l.SignedDistance({1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(l.SignedDistance({1, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(l.SignedDistance({-1, -1}), -1.0, 1e-12);
  EXPECT_NEAR(l.SignedDistance({-0.5, 0.5}), -0.5, 1e-12);  // the notch's west edge
  EXPECT_EQ(l.SimplicityProblem(), "");
}

TEST(Polygon, SimplicityProblems) {
  EXPECT_NE(Polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).SimplicityProblem(), "");  // bow-tie
  EXPECT_NE(Polygon({{0, 0}, {1, 0}, {2, 0}}).SimplicityProblem(), "");          // no area
  EXPECT_NE(Polygon({{0, 0}, {0, 0}, {1, 1}}).SimplicityProblem(), "");          // 2 distinct
  // Repeated vertices (walls meeting exactly) are dropped.
  Polygon p({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}});
  EXPECT_EQ(p.size(), 4u);
  EXPECT_EQ(p.SimplicityProblem(), "");
}

// A segment's stretch outside an L: none along an edge or inside, the
// crossing of the notch, all of one wholly outside.
TEST(SegmentLengthOutside, CountsOnlyTheStretchOutside) {
  Polygon sq({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_NEAR(SegmentLengthOutside({0.5, 0.5}, {1.5, 1.5}, sq), 0.0, 1e-12);
  EXPECT_NEAR(SegmentLengthOutside({0, 0}, {2, 0}, sq), 0.0, 1e-12);     // along an edge
  EXPECT_NEAR(SegmentLengthOutside({1, 1}, {3, 1}, sq), 1.0, 1e-12);     // out through a wall
  EXPECT_NEAR(SegmentLengthOutside({3, 0}, {3, 2}, sq), 2.0, 1e-12);     // wholly outside
  // Square minus its (1..2, 1..2) quarter: (1.8, 0.5) -> (0.5, 1.8) cuts the notch's corner.
  Polygon l({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_NEAR(SegmentLengthOutside({1.8, 0.5}, {0.5, 1.8}, l), std::hypot(0.3, 0.3), 1e-9);
}

TEST(BoxOutsideDepth, InsideIsZero) {
  Polygon l = LFloor();
  EXPECT_EQ(BoxOutsideDepth(Box{PoseFromFacing(-1, -1, 180), 0.5, 0.5}, l), 0.0);
  EXPECT_EQ(BoxOutsideDepth(Box{PoseFromFacing(1, -1, 30), 0.4, 0.3}, l), 0.0);
  // Flush against the notch's edges from inside: still 0.
  EXPECT_NEAR(BoxOutsideDepth(Box{PoseFromFacing(1, -0.5, 180), 1.0, 0.5}, l), 0.0, 1e-12);
}

TEST(BoxOutsideDepth, StraddlingTheNotch) {
  Polygon l = LFloor();
  // [-0.2, 0.8]^2: corner (0.8, 0.8) is 0.8 m into the notch.
  EXPECT_NEAR(BoxOutsideDepth(Box{PoseFromFacing(0.3, 0.3, 180), 0.5, 0.5}, l), 0.8, 1e-9);
  // A diamond whose four corners are all inside the L, (0.4, -0.3), (-0.3, 0.4),
  // (-1, -0.3), (-0.3, -1), but which contains the reflex corner (0, 0): its
  // face x + z = 0.1 is 0.1 / sqrt2 beyond the corner.
  Box diamond{PoseFromFacing(-0.3, -0.3, 45), 0.7 * std::sqrt(0.5), 0.7 * std::sqrt(0.5)};
  for (const auto& c : diamond.Corners()) ASSERT_TRUE(l.Contains(c)) << c.transpose();
  EXPECT_NEAR(BoxOutsideDepth(diamond, l), 0.1 * std::sqrt(0.5), 1e-9);
  // Sticking out of the outer wall by 0.25.
  EXPECT_NEAR(BoxOutsideDepth(Box{PoseFromFacing(-2, -1, 180), 0.25, 0.5}, l), 0.25, 1e-12);
}

TEST(BoxOutsideDepth, ThinWallCrossingTheBox) {
  // A U-shaped floor with a 0.02 m slot: x in [0, 3], z in [0, 2] minus the
  // slot x in [1.49, 1.51], z in [0, 1.5]. A box spanning the slot has every
  // corner inside and no reflex corner inside it (the slot's tip is beyond
  // it); only the slot's edges, crossing the box, show that it is cut.
  Polygon u({{0, 0}, {1.49, 0}, {1.49, 1.5}, {1.51, 1.5}, {1.51, 0}, {3, 0}, {3, 2}, {0, 2}});
  ASSERT_EQ(u.SimplicityProblem(), "");
  // Box x in [1, 2], z in [0.2, 1.0]: the slot's tip (z = 1.5) is beyond the box.
  Box b{PoseFromFacing(1.5, 0.6, 180), 0.5, 0.4};
  for (const auto& c : b.Corners()) ASSERT_TRUE(u.Contains(c));
  // The slot's edges run through the box: a point on them at (1.49, 0.6) is
  // 0.4 from the box's nearest faces (z = 0.2 / 1.0) and 0.49 from x = 1.
  EXPECT_NEAR(BoxOutsideDepth(b, u), 0.4, 1e-6);
}

}  // namespace
}  // namespace f2s
