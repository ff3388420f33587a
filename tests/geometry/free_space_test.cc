// geometry/free_space: free area and free rectangles (the slab sweep, held
// to CGAL's exact Booleans), and the memo in front of free rectangles
// returning exactly what the computation does.
#include "geometry/free_space.h"

#include "geometry/sat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace f2s {
namespace {

ConvexPolygon Square(double cx, double cz, double h) {
  return {{cx - h, cz - h}, {cx + h, cz - h}, {cx + h, cz + h}, {cx - h, cz + h}};
}

TEST(FreeSpace, AreaAndCentroidOfTheFloorLessAnObstacle) {
  Polygon floor({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  FreeRegion whole = FreeArea(floor, {}, {});
  EXPECT_NEAR(whole.area, 8.0, 1e-12);
  EXPECT_NEAR(whole.centroid.x(), 2.0, 1e-12);
  // A 2 x 2 obstacle over the east half: the west half is left.
  FreeRegion west = FreeArea(floor, {}, {Square(3, 1, 1)});
  EXPECT_NEAR(west.area, 4.0, 1e-12);
  EXPECT_NEAR(west.centroid.x(), 1.0, 1e-12);
  EXPECT_NEAR(west.centroid.y(), 1.0, 1e-12);
  // Within a region: the square [0, 1]^2.
  EXPECT_NEAR(FreeArea(floor, Square(0.5, 0.5, 0.5), {Square(3, 1, 1)}).area, 1.0, 1e-12);
}

TEST(FreeSpace, FreeRectangleFitsOnlyWhereThereIsRoom) {
  Polygon floor({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  // A 1.8 x 1.8 rectangle fits in the west half, not a 2.2 x 1.8 one.
  ConvexPolygon anywhere = Square(2, 1, 5);
  FreeRectangle fits = FindFreeRectangle(floor, {Square(3, 1, 1)}, 0.0, 0.9, 0.9, anywhere);
  ASSERT_TRUE(fits.found);
  EXPECT_LT(fits.center.x(), 1.2);
  EXPECT_FALSE(FindFreeRectangle(floor, {Square(3, 1, 1)}, 0.0, 1.1, 0.9, anywhere).found);
}

TEST(FreeSpace, TheMemoReturnsWhatTheComputationDoes) {
  Polygon floor({{0, 0}, {5, 0}, {5, 2}, {3, 2}, {3, 4}, {0, 4}});  // an L
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0, 5), z(0, 4), h(0.1, 0.8);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<ConvexPolygon> obstacles;
    for (int k = 0; k < 4; ++k) obstacles.push_back(Square(x(rng), z(rng), h(rng)));
    ConvexPolygon region = DiscPolygon(Vec2(x(rng), z(rng)), 1.5, 24);
    double hw = h(rng), hd = h(rng), angle = 0.3 * trial;
    FreeRectangle r = FindFreeRectangle(floor, obstacles, angle, hw, hd, region);
    FreeRectangle s = FindFreeRectangle(floor, obstacles, angle, hw, hd, region);
    FreeRectangle u = FindFreeRectangleUncached(floor, obstacles, angle, hw, hd, region);
    EXPECT_EQ(r.found, u.found);
    EXPECT_EQ(r.feasible_area, u.feasible_area);
    EXPECT_EQ(r.center, u.center);
    EXPECT_EQ(s.center, u.center);
    // A different obstacle set is a different entry.
    obstacles.pop_back();
    FreeRectangle v = FindFreeRectangle(floor, obstacles, angle, hw, hd, region);
    EXPECT_EQ(v.feasible_area, FindFreeRectangleUncached(floor, obstacles, angle, hw, hd, region).feasible_area);
  }
}

// The slab sweep against CGAL's exact Booleans: random rotated boxes in an
// L room, overlapping each other and the walls, some flush to a wall or to
// each other (coincident edges), with and without a disc region.
TEST(FreeSpace, TheSweepAgreesWithCgal) {
  Polygon floor({{0, 0}, {5, 0}, {5, 2}, {3, 2}, {3, 4}, {0, 4}});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0, 5), z(0, 4), h(0.1, 0.8), turn(0, 3.2);
  auto box = [](double cx, double cz, double hw, double hd, double phi) {
    Vec2 u(std::cos(phi), std::sin(phi)), v(-std::sin(phi), std::cos(phi));
    Vec2 c(cx, cz);
    return ConvexPolygon{c - hw * u - hd * v, c + hw * u - hd * v, c + hw * u + hd * v, c - hw * u + hd * v};
  };
  int found = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<ConvexPolygon> obstacles;
    int n = 1 + trial % 9;
    for (int k = 0; k < n; ++k) {
      double hw = h(rng), hd = h(rng);
      switch (k % 3) {
        case 0: obstacles.push_back(box(x(rng), z(rng), hw, hd, turn(rng))); break;
        case 1: obstacles.push_back(Square(hw, z(rng), hw)); break;  // flush to the west wall
        default:  // flush to the previous obstacle's east side, or overlapping it
          obstacles.push_back(Square(obstacles.back()[1].x() + hw, obstacles.back()[1].y() + hw, hw));
      }
    }
    ConvexPolygon region = trial % 4 == 0 ? ConvexPolygon{} : DiscPolygon(Vec2(x(rng), z(rng)), 1.5, 24);
    FreeRegion sweep = FreeAreaBySweep(floor, region, obstacles), exact = FreeAreaCgal(floor, region, obstacles);
    EXPECT_NEAR(sweep.area, exact.area, 1e-9) << "trial " << trial;
    if (exact.area > 1e-6) {
      EXPECT_NEAR(sweep.centroid.x(), exact.centroid.x(), 1e-8) << "trial " << trial;
      EXPECT_NEAR(sweep.centroid.y(), exact.centroid.y(), 1e-8) << "trial " << trial;
    }
    // Free rectangles: the same verdict and feasible area as CGAL's, and the
    // centre found holds a rectangle inside the floor that touches nothing.
    double hw = h(rng) * 0.6, hd = h(rng) * 0.6, angle = 0.4 * trial;
    ConvexPolygon centres = region.empty() ? Square(2.5, 2, 4) : region;
    FreeRectangle fast = FindFreeRectangleUncached(floor, obstacles, angle, hw, hd, centres);
    FreeRectangle ref = FindFreeRectangleCgal(floor, obstacles, angle, hw, hd, centres);
    EXPECT_NEAR(fast.feasible_area, ref.feasible_area, 1e-9) << "trial " << trial;
    if (ref.feasible_area > 1e-6 || ref.feasible_area < 1e-12) {
      EXPECT_EQ(fast.found, ref.found) << "trial " << trial;
    }
    if (fast.found) {
      ++found;
      Vec2 ax(std::cos(angle), std::sin(angle)), az(-std::sin(angle), std::cos(angle)), c = fast.center;
      ConvexPolygon rect = {c + hw * ax + hd * az, c - hw * ax + hd * az, c - hw * ax - hd * az, c + hw * ax - hd * az};
      EXPECT_NEAR(FreeAreaCgal(floor, rect, {}).area, 4 * hw * hd, 1e-9) << "inside the floor, trial " << trial;
      for (const auto& o : obstacles) EXPECT_LE(ConvexPenetration<double>(rect, o), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(found, 20);
  EXPECT_LT(found, 200);
}

}  // namespace
}  // namespace f2s
