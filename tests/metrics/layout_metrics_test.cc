// metrics/: the constraint-free layout metrics (collisions in 3-D, out of
// bounds, door swings, navigability on the raster, front accessibility).
//
// The 6 x 4 m room x in [-3, 3], z in [-2, 2], door in the west wall at z = 0.
#include "metrics/layout_metrics.h"
#include "metrics/occupancy_grid.h"
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

LayoutMetrics Measure(const Json& furniture, LayoutMetricsOptions o = {}) {
  Scene scene = SceneFromJson(SceneJson(Room6x4WithDoor(), furniture), "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  return ComputeLayoutMetrics(scene, room, o);
}

TEST(OccupancyGrid, ClearanceAndReachInAnEmptySquare) {
  Polygon floor({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  OccupancyGrid g(floor, {}, 0.02);
  double best = 0;
  for (int k = 0; k < g.nx() * g.nz(); ++k) best = std::max(best, g.Clearance(k));
  EXPECT_NEAR(best, 1.0, 0.03);
  // A disc of radius 0.5 may stand in the central 1 x 1 square.
  auto reached = g.Reach({Vec2(0, 0)}, 0.5, 0.05);
  double area = std::count(reached.begin(), reached.end(), 1) * g.cell_area();
  EXPECT_NEAR(area, 1.0, 0.1);
  // An obstacle across the middle leaves two halves, apart for any disc.
  OccupancyGrid split(floor, {{{-1.1, -0.05}, {1.1, -0.05}, {1.1, 0.05}, {-1.1, 0.05}}}, 0.02);
  auto half = split.Reach({Vec2(0, -0.5)}, 0.1, 0.05);
  EXPECT_EQ(half[split.CellOf(Vec2(0, 0.5))], 0);
  EXPECT_EQ(half[split.CellOf(Vec2(0.5, -0.5))], 1);
}

TEST(LayoutMetrics, AnOpenRoomIsCleanAndNavigable) {
  LayoutMetrics m = Measure(Json::array({Floor("armchair", 0.5, 0.5, 0.8, 0.8, 0.8, 0)}));
  EXPECT_TRUE(m.collisions.empty());
  EXPECT_TRUE(m.out_of_bounds.empty());
  EXPECT_TRUE(m.door_swings_blocked.empty());
  EXPECT_EQ(m.entry, "door_main");
  EXPECT_GT(m.navigability, 0.99);
  ASSERT_EQ(m.access.size(), 1u);
  EXPECT_TRUE(m.access[0].reachable);
  EXPECT_GT(m.min_access_width_m, 1.0);
  EXPECT_NEAR(m.free_area_m2, 24.0 - 0.64, 0.1);
}

TEST(LayoutMetrics, CollisionsAreBetweenBoxesInThreeDimensions) {
  Json desk = Floor("desk", 1.0, -1.6, 1.2, 0.6, 0.75);
  // On the desk: touches it, does not overlap it.
  Json monitor = Placed("on:desk", "monitor", 1.0, 0.75 + 0.2, -1.7, 0.5, 0.4, 0.2);
  Json rug = With(Floor("rug", -1.0, 0.5, 2.0, 1.5, 0.01), "category", "rug");
  Json chair = Floor("armchair", -1.0, 0.5, 0.8, 0.8, 0.8);
  LayoutMetrics clean = Measure(Json::array({desk, monitor, rug, chair}));
  EXPECT_TRUE(clean.collisions.empty());
  // A chair tucked 0.3 m under the desk collides with it (a file may allow it; the metric does not).
  Json tucked = Floor("desk_chair", 1.0, -1.3 - 0.3 + 0.25, 0.5, 0.5, 0.9, 0);
  LayoutMetrics m = Measure(Json::array({desk, monitor, tucked}));
  ASSERT_EQ(m.collisions.size(), 1u);
  EXPECT_EQ(m.collisions[0].a, "desk");
  EXPECT_EQ(m.collisions[0].b, "desk_chair");
  EXPECT_NEAR(m.collisions[0].depth_m, 0.3, 1e-6);
  // A shelf on the wall above the desk does not touch it.
  Json shelf = Placed("wall", "shelf", 1.0, 1.6, -1.85, 1.0, 0.3, 0.3);
  EXPECT_TRUE(Measure(Json::array({desk, shelf})).collisions.empty());
}

TEST(LayoutMetrics, OutOfBoundsThroughAWallOrTheCeiling) {
  LayoutMetrics m = Measure(Json::array({Floor("cabinet", 2.8, 0, 0.6, 0.6, 1.0),
                                         Floor("wardrobe", 0, 0, 1.0, 0.6, 2.7)}));
  ASSERT_EQ(m.out_of_bounds.size(), 2u);
  EXPECT_EQ(m.out_of_bounds[0].item, "cabinet");
  EXPECT_NEAR(m.out_of_bounds[0].depth_m, 0.1, 1e-6);
  EXPECT_EQ(m.out_of_bounds[1].item, "wardrobe");
  EXPECT_NEAR(m.out_of_bounds[1].depth_m, 0.2, 1e-6);
}

TEST(LayoutMetrics, AnItemInTheDoorSwing) {
  LayoutMetrics m = Measure(Json::array({Floor("plant", -2.7, 0, 0.4, 0.4, 1.0)}));
  ASSERT_EQ(m.door_swings_blocked.size(), 1u);
  EXPECT_EQ(m.door_swings_blocked[0].door, "door_main");
  EXPECT_EQ(m.door_swings_blocked[0].item, "plant");
}

TEST(LayoutMetrics, APartitionCutsOffTheFarSide) {
  // Shelves from wall to wall at x = 0: the east half is out of reach.
  Json row = Json::array({Floor("shelf_a", 0, -1.0, 2.0, 0.4, 1.8, 270), Floor("shelf_b", 0, 1.0, 2.0, 0.4, 1.8, 270),
                          Floor("armchair", 1.8, 0, 0.8, 0.8, 0.8, 270)});
  LayoutMetrics closed = Measure(row);
  EXPECT_LT(closed.navigability, 0.6);
  EXPECT_GT(closed.navigability, 0.4);
  int reachable = 0;
  for (const auto& a : closed.access) {
    if (a.item == "armchair") {
      EXPECT_FALSE(a.reachable);
    }
    reachable += a.reachable;
  }
  EXPECT_EQ(closed.accessible, reachable);
  EXPECT_EQ(closed.min_access_width_m, 0.0);
  // A 0.8 m gap at the south end opens it.
  row[1] = Floor("shelf_b", 0, 0.6, 1.2, 0.4, 1.8, 270);
  LayoutMetrics open = Measure(row);
  EXPECT_GT(open.navigability, 0.99);
  for (const auto& a : open.access)
    if (a.item == "armchair") {
      EXPECT_TRUE(a.reachable);
      EXPECT_NEAR(a.widest_m, 0.8, 0.01);
    }
}

TEST(LayoutMetrics, AHugeFloorGetsACoarserRaster) {
  // 80 x 80 m at 2 cm would be 16 million cells; at most 4 million are used.
  Json rs = RectRoomStructure(80.0, 80.0, 0.1);
  rs.push_back(OpeningEntry("door_main", "door", -40.05, 0, 0.9, 0, 2.1, 90));
  Scene scene = SceneFromJson(SceneJson(rs, Json::array({Floor("armchair", 0, 0, 0.8, 0.8)})), "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  LayoutMetrics m = ComputeLayoutMetrics(scene, room);
  EXPECT_GT(m.cell_m, 0.039);
  EXPECT_LT(m.cell_m, 0.045);
  EXPECT_GT(m.navigability, 0.99);
  EXPECT_EQ(m.accessible, 1);
}

TEST(LayoutMetrics, TheAgentWidthDecides) {
  // A 0.45 m gap between two cabinets is the only way to the chair behind them.
  Json furniture = Json::array({Floor("cabinet_a", 1.0, -1.1125, 0.4, 1.775, 1.0),
                                Floor("cabinet_b", 1.0, 1.1125, 0.4, 1.775, 1.0),
                                Floor("armchair", 2.4, 0, 0.8, 0.8, 0.8, 270)});
  LayoutMetricsOptions narrow;
  narrow.agent_width = 0.4;
  LayoutMetricsOptions wide;
  wide.agent_width = 0.6;
  auto find = [](const LayoutMetrics& m) {
    for (const auto& a : m.access)
      if (a.item == "armchair") return a;
    return ItemAccess{};
  };
  EXPECT_TRUE(find(Measure(furniture, narrow)).reachable);
  EXPECT_FALSE(find(Measure(furniture, wide)).reachable);
  EXPECT_NEAR(find(Measure(furniture, wide)).widest_m, 0.45, 0.01);
}


TEST(LayoutMetrics, TheNavigableCheckAgreesWithTheRaster) {
  // Two independent measures of one thing: the metric's 2 cm raster (a
  // distance transform and a flood fill) and the `navigable` check (exact
  // components, 5 cm lattice areas). Random boxes in the 6 x 4 m room.
  uint64_t seed = 3;
  auto u = [&](double lo, double hi) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(seed >> 11) / 9007199254740992.0;
  };
  int cut = 0;
  for (int scene = 0; scene < 16; ++scene) {
    Json items = Json::array();
    for (int k = 0; k < 8 + scene % 5; ++k)
      items.push_back(Floor("box_" + std::to_string(k), u(-2.6, 2.6), u(-1.6, 1.6), u(0.3, 1.8), u(0.3, 0.9), 0.8,
                            std::round(u(0, 4)) * 90 + (scene % 3 == 0 ? u(-20, 20) : 0)));
    Json json = SceneJson(Room6x4WithDoor(), items);
    LayoutMetrics m = Measure(items);
    Json nav{{"criterion", "E1"}, {"kind", "navigable"}, {"min_width_m", 0.5}, {"cell_m", 0.05}};
    CheckResult r = CheckOne(json, nav);
    double standable = r.data["standable_area_m2"].get<double>();
    double share = standable > 0 ? r.data["reachable_area_m2"].get<double>() / standable : 0.0;
    EXPECT_NEAR(share, m.navigability, 0.05) << "scene " << scene << ": " << r.detail;
    EXPECT_NEAR(standable, m.standable_area_m2, 0.05 * m.standable_area_m2 + 0.05) << "scene " << scene;
    cut += m.navigability < 0.97;
  }
  EXPECT_GE(cut, 3);  // the sample has pockets to agree on
}

}  // namespace
}  // namespace f2s
