// geometry/free_space: exact free area and free rectangles (CGAL), and the
// memo in front of them returning exactly what the computation does.
#include "geometry/free_space.h"

#include <gtest/gtest.h>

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
    FreeRegion a = FreeArea(floor, region, obstacles), b = FreeArea(floor, region, obstacles);
    FreeRegion c = FreeAreaUncached(floor, region, obstacles);
    EXPECT_EQ(a.area, c.area);
    EXPECT_EQ(a.centroid, c.centroid);
    EXPECT_EQ(b.area, c.area);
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
    EXPECT_EQ(FreeArea(floor, region, obstacles).area, FreeAreaUncached(floor, region, obstacles).area);
  }
}

}  // namespace
}  // namespace f2s
