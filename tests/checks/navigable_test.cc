// navigable [ext]: every spot where a disc of min_width_m fits is reachable
// from the entry; measured is the lattice area of the pockets cut off.
//
// The 6 x 4 m room x in [-3, 3], z in [-2, 2], door in the west wall at z = 0.
// Where a 0.5 m disc's centre fits in the empty room: [-2.75, 2.75] x
// [-1.75, 1.75], 19.25 m2.
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

Json Nav(double width = 0.5) { return Json{{"criterion", "E1"}, {"kind", "navigable"}, {"min_width_m", width}}; }

// A partition wall to wall along x at z in [0.8, 1.0]: the strip beyond it
// (south, away from the door), z in [1.0, 2.0], is cut off; a 0.5 m disc's centre fits in z in [1.25, 1.75]:
// 5.5 x 0.5 = 2.75 m2.
Json Partition(double x0 = -3.0, double x1 = 3.0) { return Floor("partition", 0.5 * (x0 + x1), 0.9, x1 - x0, 0.2, 1.0); }

TEST(Navigable, AnEmptyRoomIsNavigable) {
  CheckResult r = CheckOne(SceneJson(Room6x4WithDoor(), Json::array()), Nav());
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_EQ(r.measured, 0.0);
  EXPECT_EQ(r.unit, "m2");
  EXPECT_NEAR(r.data["standable_area_m2"].get<double>(), 19.25, 0.3);
  EXPECT_EQ(r.data["standable_area_m2"], r.data["reachable_area_m2"]);
  EXPECT_TRUE(r.data["pockets"].empty());
  // The data keys docs/report.md lists for the kind, and no others.
  std::set<std::string> keys;
  for (auto it = r.data.begin(); it != r.data.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys, (std::set<std::string>{"pockets", "min_width_m", "cell_m", "standable_area_m2", "reachable_area_m2",
                                         "blockers"}));
}

TEST(Navigable, AStripBehindAPartitionIsAPocket) {
  CheckResult r = CheckOne(SceneJson(Room6x4WithDoor(), Json::array({Partition()})), Nav());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 2.75, 0.15);
  ASSERT_EQ(r.data["pockets"].size(), 1u);
  const Json& pk = r.data["pockets"][0];
  // Its deepest spot is midway across the strip.
  EXPECT_NEAR(pk["witness"][1].get<double>(), 1.5, 0.051);
  EXPECT_THAT(pk["items"].get<std::vector<std::string>>(), ElementsAre("partition"));
  EXPECT_THAT(r.offenders, ElementsAre("partition"));
  EXPECT_TRUE(r.data.contains("bottleneck"));
  for (auto it = pk.begin(); it != pk.end(); ++it)
    EXPECT_TRUE(it.key() == "witness" || it.key() == "area_m2" || it.key() == "items") << it.key();
  // Standable: the room south of the partition, z in [-1.75, 0.55], and the strip.
  EXPECT_NEAR(r.data["standable_area_m2"].get<double>(), 5.5 * 2.3 + 2.75, 0.3);
  // A 0.6 m gap at the east end opens it; a 0.45 m gap does not.
  EXPECT_TRUE(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({Partition(-3.0, 2.4)})), Nav()).pass());
  EXPECT_TRUE(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({Partition(-3.0, 2.55)})), Nav()).fail());
  // A narrower disc needs less: 0.4 m passes the 0.45 m gap.
  EXPECT_TRUE(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({Partition(-3.0, 2.55)})), Nav(0.4)).pass());
}

TEST(Navigable, PocketsBelowTheAllowanceAndStripsTooNarrowToStandIn) {
  // Moved south to z in [1.2, 1.4]: 0.6 m behind it, centres fit in
  // z in [1.65, 1.75] only, 5.5 x 0.1 = 0.55 m2 (the lattice of 2 cm cells
  // measures it closely).
  Json north = Floor("partition", 0, 1.3, 6.0, 0.2, 1.0);
  Json fine = Nav();
  fine["cell_m"] = 0.02;
  CheckResult r = CheckOne(SceneJson(Room6x4WithDoor(), Json::array({north})), fine);
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.55, 0.06);
  // Allowed up to 0.6 m2 of pockets, it passes.
  fine["min_area_m2"] = 0.6;
  EXPECT_TRUE(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({north})), fine).pass());
  // 0.45 m behind it (z in [1.35, 1.55]) no disc centre fits: no pocket.
  Json closer = Floor("partition", 0, 1.45, 6.0, 0.2, 1.0);
  EXPECT_TRUE(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({closer})), Nav()).pass());
}

TEST(Navigable, WithoutADoorTheLargestRegionIsTheOneWalkedIn) {
  Json scene = SceneJson(RectRoomStructure(6.0, 4.0, 0.1), Json::array({Partition()}));
  CheckResult r = CheckOne(scene, Nav());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 2.75, 0.15);  // the strip, not the larger south part
  // From a point inside the strip, the south part is the pocket.
  Json from = Nav();
  from["from"] = "point:[0, 1.5]";
  EXPECT_NEAR(CheckOne(scene, from).measured, 5.5 * 2.3, 0.3);
}

TEST(Navigable, BlockersAtTheWayIntoThePocket) {
  // Two cabinets leave a 0.3 m slot at x in [1.0, 1.3] into the strip; the
  // widest way to the pocket narrows there, between them.
  Json a = Floor("west_part", -1.0, 0.9, 4.0, 0.2, 1.0);
  Json b = Floor("east_part", 2.15, 0.9, 1.7, 0.2, 1.0);
  CheckResult r = CheckOne(SceneJson(Room6x4WithDoor(), Json::array({a, b})), Nav());
  EXPECT_TRUE(r.fail());
  EXPECT_THAT(r.data["blockers"].get<std::vector<std::string>>(), UnorderedElementsAre("west_part", "east_part"));
  EXPECT_NEAR(r.data["bottleneck"][0].get<double>(), 1.15, 0.02);
}

}  // namespace
}  // namespace f2s
