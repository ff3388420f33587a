// Point-box signed distance and the exact segment / convex distances.
#include <gtest/gtest.h>

#include "geometry/distance.h"

namespace f2s {
namespace {

TEST(PointBoxSignedDistance, AxisAligned) {
  // Box centred (1, 2), 2 m wide (x), 1 m deep (z).
  Box b{PoseFromFacing(1, 2, 180), 1.0, 0.5};
  EXPECT_NEAR(PointBoxSignedDistance<double>({1.2, 2.1}, b), -0.4, 1e-12);  // nearer the z faces
  EXPECT_NEAR(PointBoxSignedDistance<double>({1.8, 2.0}, b), -0.2, 1e-12);  // nearer the x faces
  EXPECT_NEAR(PointBoxSignedDistance<double>({1.0, 2.0}, b), -0.5, 1e-12);  // centre
  EXPECT_NEAR(PointBoxSignedDistance<double>({2.5, 2.0}, b), 0.5, 1e-12);   // outside a face
  EXPECT_NEAR(PointBoxSignedDistance<double>({1.3, 1.2}, b), 0.3, 1e-12);
  EXPECT_NEAR(PointBoxSignedDistance<double>({2.3, 2.9}, b), 0.5, 1e-9);    // corner: 3-4-5
  EXPECT_NEAR(PointBoxSignedDistance<double>({-0.3, 1.1}, b), 0.5, 1e-9);
  EXPECT_NEAR(PointBoxSignedDistance<double>({2.0, 2.5}, b), 0.0, 1e-9);    // on the corner
}

TEST(PointBoxSignedDistance, Rotated) {
  // Facing east: width (u) along z, depth (v) along x.
  Box b{PoseFromFacing(0, 0, 90), 1.0, 0.5};
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.8, 0.0}, b), 0.3, 1e-12);
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.0, 1.3}, b), 0.3, 1e-12);
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.0, 0.8}, b), -0.2, 1e-12);
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.9, -1.3}, b), 0.5, 1e-9);  // corner (0.5, -1): 0.4, 0.3
  // 45 degrees: a unit square as a diamond with vertices 0.7071 from the centre.
  Box d{PoseFromFacing(0, 0, 45), 0.5, 0.5};
  EXPECT_NEAR(PointBoxSignedDistance<double>({1.0, 0.0}, d), 1.0 - std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.5, 0.5}, d), std::sqrt(0.5) - 0.5, 1e-9);  // face normal
  EXPECT_NEAR(PointBoxSignedDistance<double>({0.1, 0.0}, d), 0.1 * std::sqrt(0.5) - 0.5, 1e-12);
}

TEST(Segments, Distances) {
  EXPECT_NEAR(PointSegmentDistance({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(PointSegmentDistance({3, 4}, {-1, 0}, {0, 0}), 5.0, 1e-12);  // beyond the end
  Vec2 c = ClosestPointOnSegment({0.5, 2}, {0, 0}, {2, 0});
  EXPECT_NEAR(c.x(), 0.5, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));  // touching at an end
  Vec2 pa, pc;
  EXPECT_NEAR(SegmentSegmentDistance({0, 0}, {1, 0}, {2, 1}, {2, 3}, &pa, &pc), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(pa.x(), 1.0, 1e-12);
  EXPECT_NEAR(pc.y(), 1.0, 1e-12);
  EXPECT_EQ(SegmentSegmentDistance({0, 0}, {2, 2}, {0, 2}, {2, 0}), 0.0);
}

TEST(Convex, DistancesAndClipping) {
  std::vector<Vec2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Vec2> sq_cw(sq.rbegin(), sq.rend());
  EXPECT_TRUE(PointInConvex({0.5, 0.5}, sq));
  EXPECT_TRUE(PointInConvex({0.5, 0.5}, sq_cw));
  EXPECT_FALSE(PointInConvex({1.5, 0.5}, sq));
  EXPECT_NEAR(PointConvexDistance({2, 2}, sq), std::sqrt(2.0), 1e-12);
  std::vector<Vec2> other = {{3, 0}, {4, 0}, {4, 1}, {3, 1}};
  EXPECT_NEAR(ConvexConvexDistance(sq, other), 2.0, 1e-12);
  std::vector<Vec2> overlapping = {{0.5, 0.5}, {2, 0.5}, {2, 2}, {0.5, 2}};
  EXPECT_EQ(ConvexConvexDistance(sq, overlapping), 0.0);
  EXPECT_TRUE(SegmentHitsConvex({-1, 0.5}, {2, 0.5}, sq));
  EXPECT_FALSE(SegmentHitsConvex({-1, 1.5}, {2, 1.5}, sq));
  EXPECT_NEAR(SegmentLengthInConvex({-1, 0.5}, {2, 0.5}, sq), 1.0, 1e-12);
  EXPECT_NEAR(SegmentLengthInConvex({-1, -1}, {2, 2}, sq_cw), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(SegmentLengthInConvex({-1, 1.5}, {2, 1.5}, sq), 0.0);
}

}  // namespace
}  // namespace f2s
