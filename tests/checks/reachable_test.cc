// reachable [ext]: every floor item's use side reachable from the main door
// by a disc of min_width_m; use sides by category; offenders and blockers.
//
// The 6 x 4 m room x in [-3, 3], z in [-2, 2], door in the west wall at z = 0.
#include "dsl/implicit_constraints.h"
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

Json Reach(double width = 0.6) { return Json{{"criterion", "E1"}, {"kind", "reachable"}, {"min_width_m", width}}; }

// A bookshelf against the north wall, its front (facing 180: +z) to the room.
Json Bookshelf() { return Floor("bookshelf", 2.0, -1.825, 1.0, 0.35, 1.8, 180); }

TEST(Reachable, OpenRoomEveryItemReachable) {
  Json scene = SceneJson(Room6x4WithDoor(), Json::array({Bookshelf(), Floor("armchair", 0, 0.5, 0.8, 0.8, 0.8, 0)}));
  CheckResult r = CheckOne(scene, Reach());
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_EQ(r.measured, 0.0);
  EXPECT_EQ(r.unit, "items");
  ASSERT_EQ(r.data["items"].size(), 2u);
  EXPECT_TRUE(r.offenders.empty());
  // The data keys docs/report.md lists for the kind, and no others.
  std::set<std::string> keys;
  for (auto it = r.data.begin(); it != r.data.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys, (std::set<std::string>{"items", "min_width_m", "blockers"}));
  for (auto it = r.data["items"][0].begin(); it != r.data["items"][0].end(); ++it)
    EXPECT_TRUE(it.key() == "item" || it.key() == "reachable") << it.key();
}

TEST(Reachable, ANarrowGapInFrontOfTheShelfMakesItUnreachable) {
  // A block from x = -0.5 to the east wall, z in [-1.25, 0]: 0.40 m left in
  // front of the shelf's face (z = -1.65), less than a 0.6 m disc needs.
  Json block = Floor("block", 1.25, -0.625, 3.5, 1.25, 0.8, 180);
  Json scene = SceneJson(Room6x4WithDoor(), Json::array({Bookshelf(), block}));
  CheckResult r = CheckOne(scene, Reach(0.6));
  EXPECT_TRUE(r.fail());
  EXPECT_EQ(r.measured, 1.0);
  EXPECT_EQ(r.failure_units, 1);  // one cut-off item, one failure in the solver's score
  EXPECT_NEAR(r.margin, -1.0, 1e-12);
  // The shelf, then what cuts it off: the block (and the wall) at the gap.
  EXPECT_THAT(r.offenders, UnorderedElementsAre("bookshelf", "block"));
  EXPECT_EQ(r.data["blockers"], Json::array({"block"}));
  // Where the way narrows: in the 0.40 m gap between shelf and block.
  ASSERT_TRUE(r.data.contains("bottleneck"));
  double bz = r.data["bottleneck"][1].get<double>();
  EXPECT_GE(bz, -1.66);
  EXPECT_LE(bz, -1.24);
  // With 0.70 m left (the block from z = -0.95), a 0.6 m disc gets there.
  Json wider = SceneJson(Room6x4WithDoor(), Json::array({Bookshelf(), Floor("block", 1.25, -0.475, 3.5, 0.95, 0.8, 180)}));
  EXPECT_TRUE(CheckOne(wider, Reach(0.6)).pass());
  // The block itself is reached from its open sides.
  for (const auto& it : r.data["items"])
    if (it["item"] == "block") {
      EXPECT_TRUE(it["reachable"].get<bool>());
    }
}

TEST(Reachable, SeatsAreReachedFromAnySideStorageOnlyFromItsFront) {
  // Both face the north wall (facing 0: -z) with their fronts 5 cm from it.
  Json chair = Floor("chair", -1.0, -1.7, 0.5, 0.5, 0.9, 0);
  Json cabinet = Floor("cabinet", 1.5, -1.7, 0.8, 0.5, 0.9, 0);
  CheckResult r = CheckOne(SceneJson(Room6x4WithDoor(), Json::array({chair, cabinet})), Reach());
  EXPECT_TRUE(r.fail());
  EXPECT_EQ(r.measured, 1.0);
  EXPECT_EQ(r.offenders.front(), "cabinet");  // the wall is its only blocker
}

TEST(Reachable, FromAnotherEndAndWithoutADoor) {
  Json scene = SceneJson(RectRoomStructure(6.0, 4.0, 0.1), Json::array({Bookshelf()}));
  CheckResult none = CheckOne(scene, Reach());
  EXPECT_EQ(none.status, CheckStatus::kSkipped);
  Json from = Reach();
  from["from"] = "point:[-2, 0]";
  EXPECT_TRUE(CheckOne(scene, from).pass());
  // Rugs and wall items are not targets: nothing to reach.
  Json rug = Floor("rug", 0, 0, 2, 1.5, 0.01, 180);
  Json tv = Placed("wall", "tv", 0, 1.4, -1.97, 1.2, 0.7, 0.06, 180);
  EXPECT_EQ(CheckOne(SceneJson(Room6x4WithDoor(), Json::array({rug, tv})), Reach()).status, CheckStatus::kSkipped);
}

TEST(Reachable, NotAddedImplicitly) {
  ConstraintSet set = ParseConstraints(Doc(Json::array({Json{{"id", "p"}, {"criterion", "S1"}, {"kind", "no_overlap"}}})),
                                       "test.constraints.json");
  AddImplicitConstraints(&set);
  for (const auto& c : set.constraints) EXPECT_NE(c.kind, "reachable") << c.id;
}

}  // namespace
}  // namespace f2s
