// The clearance solver's grid of site boxes: each query visits a box once,
// skips only boxes it may skip, and the nearest-site answer is the one a
// scan of every site in order gives (value and tie-break alike).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "geometry/box_grid.h"
#include "geometry/clearance.h"
#include "geometry/distance.h"
#include "geometry/pose.h"

namespace f2s {
namespace {

double PointBoxDistance(const Vec2& p, const std::pair<Vec2, Vec2>& b) {
  return (p.cwiseMax(b.first).cwiseMin(b.second) - p).norm();
}

std::vector<std::pair<Vec2, Vec2>> RandomBoxes(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> pos(-3.0, 9.0), size(0.0, 2.5);
  std::vector<std::pair<Vec2, Vec2>> boxes;
  for (int i = 0; i < n; ++i) {
    Vec2 lo(pos(rng), pos(rng));
    boxes.push_back({lo, lo + Vec2(size(rng), i % 7 == 0 ? 0.0 : size(rng))});  // some flat, like walls
  }
  return boxes;
}

TEST(BoxGrid, ARectangleQueryVisitsEachMeetingBoxOnce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 10.0), size(0.0, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    auto boxes = RandomBoxes(rng, 1 + trial % 60);
    BoxGrid grid(boxes);
    Vec2 lo(pos(rng), pos(rng)), hi = lo + Vec2(size(rng), size(rng));
    std::map<int, int> seen;
    grid.ForEachMeeting(lo, hi, [&](int i) { ++seen[i]; });
    for (const auto& [i, count] : seen) EXPECT_EQ(count, 1) << "box " << i;
    for (size_t i = 0; i < boxes.size(); ++i) {
      bool meets = boxes[i].first.x() <= hi.x() && boxes[i].second.x() >= lo.x() && boxes[i].first.y() <= hi.y() &&
                   boxes[i].second.y() >= lo.y();
      if (meets) {
        EXPECT_EQ(seen.count(int(i)), 1u) << "trial " << trial << " box " << i;
      }
    }
  }
}

TEST(BoxGrid, AnOutwardWalkBoundsWhatItHasNotVisited) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-4.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    auto boxes = RandomBoxes(rng, 1 + trial % 60);
    BoxGrid grid(boxes);
    const Vec2 p(pos(rng), pos(rng));
    // Walked to the end, every box once.
    std::map<int, int> seen;
    grid.ForEachOutward(p, [&](int i) { ++seen[i]; }, [](double) { return false; });
    ASSERT_EQ(seen.size(), boxes.size()) << "trial " << trial;
    for (const auto& [i, count] : seen) EXPECT_EQ(count, 1) << "box " << i;
    // Ring by ring, the bound holds for every box not yet visited.
    std::vector<char> visited(boxes.size(), 0);
    int rings = 0;
    grid.ForEachOutward(
        p, [&](int i) { visited[size_t(i)] = 1; },
        [&](double bound) {
          for (size_t i = 0; i < boxes.size(); ++i)
            if (!visited[i]) {
              EXPECT_GE(PointBoxDistance(p, boxes[i]), bound - 1e-12) << "trial " << trial << " box " << i;
            }
          return ++rings > 3;
        });
  }
}

TEST(BoxGrid, AnExtentNoCellDividesIsOneCell) {
  // hi - lo overflows to infinity: every query visits every box, once.
  BoxGrid grid({{Vec2(-1e308, 0), Vec2(1e308, 1)}, {Vec2(0, 0), Vec2(1, 1)}});
  int met = 0, walked = 0;
  grid.ForEachMeeting(Vec2(5, 5), Vec2(6, 6), [&](int) { ++met; });
  grid.ForEachOutward(Vec2(0.5, 0.5), [&](int) { ++walked; }, [](double) { return false; });
  EXPECT_EQ(met, 2);
  EXPECT_EQ(walked, 2);
}

TEST(ClearanceSolver, TheNearestSiteIsTheOneAScanInOrderFinds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(0.0, 12.0), z(0.0, 8.0), half(0.1, 1.0), yaw(0.0, 360.0);
  const Polygon floor({{0, 0}, {12, 0}, {12, 5}, {7, 5}, {7, 8}, {0, 8}});  // an L
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<ClearanceObstacle> obstacles;
    const int n = 1 + trial * 3;
    for (int i = 0; i < n; ++i) {
      // Some square to the walls and on a shared line, for exact ties.
      const double a = i % 3 == 0 ? 90.0 * (i % 4) : yaw(rng);
      const Vec2 c = i % 5 == 0 ? Vec2(1.0 + 0.5 * (i % 20), 2.0) : Vec2(x(rng), z(rng));
      Box b{PoseFromFacing(c.x(), c.y(), a), i % 5 == 0 ? 0.25 : half(rng), i % 5 == 0 ? 0.25 : half(rng)};
      auto corners = b.Corners();
      obstacles.push_back({std::vector<Vec2>(corners.begin(), corners.end()), 100 + i});
    }
    ClearanceSolver solver(floor, obstacles);
    for (int q = 0; q < 300; ++q) {
      const Vec2 p = q % 10 == 0 ? Vec2(0.5 * (q % 24), 2.625) : Vec2(x(rng), z(rng));
      double best = std::numeric_limits<double>::infinity();
      int best_id = -2;
      if (floor.Contains(p)) {
        for (const auto& o : obstacles) {
          double d = PointConvexDistance(p, Polygon(o.polygon).vertices());
          if (d < best) { best = d; best_id = o.id; }
        }
        for (size_t k = 0; k < floor.size(); ++k) {
          double d = PointSegmentDistance(p, floor.EdgeStart(k), floor.EdgeEnd(k));
          if (d < best) { best = d; best_id = -1; }
        }
      } else {
        best = 0.0;
        best_id = -1;
      }
      int nearest = -2;
      EXPECT_DOUBLE_EQ(solver.Clearance(p, &nearest), best) << "trial " << trial << " point " << p.transpose();
      EXPECT_EQ(nearest, best_id) << "trial " << trial << " point " << p.transpose();
    }
  }
}

}  // namespace
}  // namespace f2s
