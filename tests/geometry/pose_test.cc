// The scene conventions of geometry/pose.h against hand-computed numbers:
// facing 0 = north = -Z, 90 = east = +X; yaw = 180deg - facing; local +Z is
// the front, local +X the right of a person in front of the item looking at it.
#include <gtest/gtest.h>

#include "geometry/box.h"
#include "geometry/pose.h"

namespace f2s {
namespace {

const double kS = std::sqrt(0.5);

void ExpectVec(const Vec2& v, double x, double z, double tol = 1e-12) {
  EXPECT_NEAR(v.x(), x, tol) << v.transpose();
  EXPECT_NEAR(v.y(), z, tol) << v.transpose();
}

TEST(Bearing, Directions) {
  ExpectVec(BearingDir(0), 0, -1);    // north
  ExpectVec(BearingDir(90), 1, 0);    // east
  ExpectVec(BearingDir(180), 0, 1);   // south
  ExpectVec(BearingDir(270), -1, 0);  // west
  ExpectVec(BearingDir(30), 0.5, -std::sqrt(3.0) / 2);
  ExpectVec(BearingDir(225), -kS, kS);
  EXPECT_NEAR(DirToBearing({1, 0}), 90, 1e-12);
  EXPECT_NEAR(DirToBearing({0, 1}), 180, 1e-12);
  EXPECT_NEAR(DirToBearing({-1, 0}), 270, 1e-12);
  EXPECT_NEAR(DirToBearing({0, -1}), 0, 1e-12);
  EXPECT_NEAR(DirToBearing({0.5, -std::sqrt(3.0) / 2}), 30, 1e-12);
}

TEST(Bearing, Angles) {
  EXPECT_NEAR(FacingToYaw(180), 0, 1e-15);  // facing south is the identity
  EXPECT_NEAR(FacingToYaw(0), kPi, 1e-15);
  EXPECT_NEAR(FacingToYaw(90), kPi / 2, 1e-15);
  EXPECT_NEAR(FacingToYaw(270), -kPi / 2, 1e-15);
  EXPECT_NEAR(FacingToYaw(30), DegToRad(150), 1e-15);
  EXPECT_NEAR(YawToFacing(kPi / 2), 90, 1e-12);
  EXPECT_NEAR(YawToFacing(-kPi / 2), 270, 1e-12);
  EXPECT_NEAR(YawToFacing(FacingToYaw(30)), 30, 1e-12);
  EXPECT_NEAR(NormalizeBearing(-30), 330, 1e-12);
  EXPECT_NEAR(NormalizeBearing(725), 5, 1e-12);
  EXPECT_NEAR(AngleDiffDeg(350, 10), 20, 1e-12);
  EXPECT_NEAR(AngleDiffDeg(90, 270), 180, 1e-12);
  EXPECT_NEAR(AngleDiffDeg(-45, 45), 90, 1e-12);
}

TEST(Pose2, FrontAndRight) {
  struct Case {
    double facing, fx, fz, rx, rz;
  };
  // Right = the right hand of a person in front of the item, looking at it:
  // an item facing south is looked at from the south, facing north; their right is east.
  for (const Case& c : {Case{180, 0, 1, 1, 0}, Case{0, 0, -1, -1, 0}, Case{90, 1, 0, 0, -1}, Case{270, -1, 0, 0, 1},
                        Case{30, 0.5, -std::sqrt(3.0) / 2, -std::sqrt(3.0) / 2, -0.5}}) {
    SCOPED_TRACE("facing " + std::to_string(c.facing));
    Pose2<double> p = PoseFromFacing(0, 0, c.facing);
    ExpectVec(p.front(), c.fx, c.fz);
    ExpectVec(p.right(), c.rx, c.rz);
    ExpectVec(p.front(), BearingDir(c.facing).x(), BearingDir(c.facing).y());
    // So the right side points along the bearing facing - 90.
    ExpectVec(p.right(), BearingDir(c.facing - 90).x(), BearingDir(c.facing - 90).y());
  }
}

TEST(Pose2, LocalToWorld) {
  // Item at (1, 2) facing east: phi = 90 deg. Footprint point u = 0.5 (right),
  // v = 0.2 (front): x = 1 + 0.5 cos 90 + 0.2 sin 90 = 1.2,
  // z = 2 - 0.5 sin 90 + 0.2 cos 90 = 1.5 (0.5 m north, its right).
  Pose2<double> p = PoseFromFacing(1, 2, 90);
  ExpectVec(p.ToWorld(0.5, 0.2), 1.2, 1.5);
  ExpectVec(p.ToLocal({1.2, 1.5}), 0.5, 0.2);
  // Facing 30: phi = 150 deg; (u, v) = (1, 0) -> (cos 150, -sin 150) = (-0.866, -0.5).
  Pose2<double> q = PoseFromFacing(-1, 0.5, 30);
  ExpectVec(q.ToWorld(1, 0), -1 - std::sqrt(3.0) / 2, 0.5 - 0.5);
  ExpectVec(q.ToWorld(0, 2), -1 + 1.0, 0.5 - std::sqrt(3.0));
  for (double u : {-0.7, 0.0, 0.3})
    for (double v : {-1.1, 0.4}) {
      Vec2 w = q.ToWorld(u, v);
      ExpectVec(q.ToLocal(w), u, v);
    }
  // Facing 180 is the identity rotation.
  ExpectVec(PoseFromFacing(0.3, -0.4, 180).ToWorld(0.5, 0.25), 0.8, -0.15);
}

TEST(Box2, CornersAndSideBoxes) {
  Box b{PoseFromFacing(0, 0, 90), 0.5, 0.3};  // 1.0 wide, 0.6 deep, front east
  EXPECT_NEAR(b.Area(), 0.6, 1e-12);
  double xmin = 1e9, xmax = -1e9, zmin = 1e9, zmax = -1e9;
  for (const auto& c : b.Corners()) {
    xmin = std::min(xmin, c.x()); xmax = std::max(xmax, c.x());
    zmin = std::min(zmin, c.y()); zmax = std::max(zmax, c.y());
  }
  EXPECT_NEAR(xmin, -0.3, 1e-12);  // depth along x
  EXPECT_NEAR(xmax, 0.3, 1e-12);
  EXPECT_NEAR(zmin, -0.5, 1e-12);  // width along z
  EXPECT_NEAR(zmax, 0.5, 1e-12);
  // 0.6 m in front (east): centre x = 0.3 + 0.3, width = the front's length.
  Box front = SideBox(b, Side::kFront, 0.6, 0.0);
  ExpectVec(front.pose.center(), 0.6, 0);
  EXPECT_NEAR(front.half_w, 0.5, 1e-12);
  EXPECT_NEAR(front.half_d, 0.3, 1e-12);
  Box back = SideBox(b, Side::kBack, 0.4, 0.8, 0.1);
  ExpectVec(back.pose.center(), -0.3 - 0.1 - 0.2, 0);
  EXPECT_NEAR(back.half_w, 0.4, 1e-12);
  // Right of an item facing east is north (-z).
  Box right = SideBox(b, Side::kRight, 0.2, 0.0);
  ExpectVec(right.pose.center(), 0, -0.6);
  EXPECT_NEAR(right.half_w, 0.1, 1e-12);
  EXPECT_NEAR(right.half_d, 0.3, 1e-12);
  ExpectVec(SideBox(b, Side::kLeft, 0.2, 0.0).pose.center(), 0, 0.6);
}

}  // namespace
}  // namespace f2s
