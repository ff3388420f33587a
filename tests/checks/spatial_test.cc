// S1, S2, S4, S5: inside_room (rectangles and L-shapes), no_overlap,
// supported, against_wall, wall_mount_solid, size_ratio, visual_balance.
// A pass and a fail for each, with the measured value worked out by hand.
#include <cmath>

#include "checks/floor_area_bound.h"
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;
using ::testing::HasSubstr;

Json C(const std::string& kind, const std::string& criterion, Json params = Json::object()) {
  params["kind"] = kind;
  params["criterion"] = criterion;
  return params;
}

// ---------------------------------------------------------------- inside_room

TEST(InsideRoom, PassesInsideTheRectangle) {
  // 1 x 1 box at the centre of the 4 x 4 room; another touching the east wall.
  Json scene = SceneJson(Room4(), Json::array({Floor("box", 0, 0, 1, 1), Floor("crate", 1.5, 0, 1, 1)}));
  CheckResult r = CheckOne(scene, C("inside_room", "S1"));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_EQ(r.relation, "<=");
  EXPECT_THAT(r.offenders, IsEmpty());
}

TEST(InsideRoom, FailsThroughTheEastWall) {
  // x in [1.3, 2.3]: 0.3 m past the inner face x = 2.
  Json scene = SceneJson(Room4(), Json::array({Floor("box", 0, 0, 1, 1), Floor("crate", 1.8, 0.5, 1, 1)}));
  CheckResult r = CheckOne(scene, C("inside_room", "S1"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.3, 1e-9);
  EXPECT_NEAR(r.margin, -0.3, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("crate"));
  ASSERT_EQ(r.data["outside"].size(), 1u);
  EXPECT_NEAR(r.data["outside"][0]["outside_m"].get<double>(), 0.3, 1e-9);
  EXPECT_NEAR(r.violation(), 0.3, 1e-9);
}

TEST(InsideRoom, MarginShrinksTheFloor) {
  // The crate touches the wall: inside, but not with a 5 cm margin.
  Json scene = SceneJson(Room4(), Json::array({Floor("crate", 1.5, 0, 1, 1)}));
  EXPECT_TRUE(CheckOne(scene, C("inside_room", "S1")).pass());
  CheckResult r = CheckOne(scene, C("inside_room", "S1", {{"margin_m", 0.05}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.05, 1e-9);
}

TEST(InsideRoom, LShapeBoxInTheLegPasses) {
  // The L: [-2, 2]^2 minus the notch [0, 2]^2; reflex corner (0, 0).
  // 1.5 x 1.0 in the west leg, 0.1 m from the notch wall x = 0; another in the north leg.
  Json scene = SceneJson(LRoomStructure(), Json::array({Floor("chest", -0.85, 1.2, 1.5, 1.0),  // x [-1.6, -0.1]
                                                        Floor("bench", 1.2, -1.0, 1.2, 0.5)}));
  CheckResult r = CheckOne(scene, C("inside_room", "S1"));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
}

TEST(InsideRoom, LShapeBoxStraddlingTheNotchIsOutside) {
  // [-0.2, 0.8]^2: its corner (0.8, 0.8) lies 0.8 m inside the notch (to
  // both notch walls), and the reflex corner lies inside the box.
  Json scene = SceneJson(LRoomStructure(), Json::array({Floor("chest", 0.3, 0.3, 1.0, 1.0)}));
  CheckResult r = CheckOne(scene, C("inside_room", "S1"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.8, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("chest"));
}

TEST(InsideRoom, LShapeReflexCornerPokingIntoADiamond) {
  // A square turned 45 deg, centre (-0.3, -0.3), half-diagonal 0.8: corners
  // (0.5, -0.3), (-0.3, 0.5), (-1.1, -0.3), (-0.3, -1.1) all on the floor,
  // yet the reflex corner (0, 0) is inside it, at |dx| + |dz| = 0.6:
  // depth (0.8 - 0.6) / sqrt(2) from the square's edges.
  const double side = 0.8 * std::sqrt(2.0);
  Json scene = SceneJson(LRoomStructure(), Json::array({Floor("table", -0.3, -0.3, side, side, 0.75, 45)}));
  CheckResult r = CheckOne(scene, C("inside_room", "S1"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.2 / std::sqrt(2.0), 1e-9);  // 0.141
  EXPECT_THAT(r.offenders, ElementsAre("table"));
}

TEST(InsideRoom, CeilingItemsAreNotChecked) {
  Json lamp = ItemAt("pendant", 1.9, 2.35, 0, 0.6, 0.3, 0.6);  // x up to 2.2, but on the ceiling
  lamp["placement"] = "ceiling";
  EXPECT_TRUE(CheckOne(SceneJson(Room4(), Json::array({lamp})), C("inside_room", "S1")).pass());
}

// ----------------------------------------------------------------- no_overlap

TEST(NoOverlap, SeparatedBoxesPass) {
  Json scene = SceneJson(Room4(), Json::array({Floor("a", -1, 0, 1, 1), Floor("b", 0.5, 0, 1, 1)}));  // 0.5 apart
  CheckResult r = CheckOne(scene, C("no_overlap", "S1"));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_FALSE(r.data.contains("pairs"));
}

TEST(NoOverlap, OverlappingBoxesFailWithDepthAndRatio) {
  // b at (0.7, 0.2): overlap 0.3 along x, 0.8 along z. Depth = the smaller.
  Json scene = SceneJson(Room4(), Json::array({Floor("a", 0, 0, 1, 1), Floor("b", 0.7, 0.2, 1, 1), Floor("c", -1.5, -1.5, 0.5, 0.5)}));
  CheckResult r = CheckOne(scene, C("no_overlap", "S1"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.3, 1e-9);
  EXPECT_THAT(r.offenders, UnorderedElementsAre("a", "b"));
  ASSERT_EQ(r.data["pairs"].size(), 1u);
  EXPECT_NEAR(r.data["pairs"][0]["depth_m"].get<double>(), 0.3, 1e-9);
  EXPECT_NEAR(r.data["pairs"][0]["overlap_ratio"].get<double>(), 0.3 * 0.8 / 1.0, 1e-9);
}

TEST(NoOverlap, AllowedPairsRugsOnItemsAndHeightsAreExempt) {
  Json desk = Floor("desk", 0, -1.6, 1.2, 0.6, 0.75);
  Json chair = Floor("office_chair", 0, -1.2, 0.5, 0.5, 0.9);  // tucked 0.15 under the desk
  Json rug = With(Floor("rug", 0, 0.5, 2.0, 1.4, 0.01), "category", "rug");
  Json table = Floor("coffee_table", 0, 0.5, 1.0, 0.5, 0.4);   // on the rug
  Json lamp = ItemAt("lamp", 0.4, 0.85, -1.6, 0.2, 0.2, 0.2);    // on the desk top
  lamp["placement"] = "on:desk";
  Json console = Floor("console", 1.5, 1.8, 1.0, 0.4, 0.6);
  Json tv = ItemAt("tv", 1.5, 1.3, 1.95, 1.0, 0.6, 0.1);        // wall-mounted above the console: 1.0 .. 1.6
  tv["placement"] = "wall";
  tv["facing"] = 0;
  Json scene = SceneJson(Room4(), Json::array({desk, chair, rug, table, lamp, console, tv}));
  CheckResult tucked = CheckOne(scene, C("no_overlap", "S1"));
  EXPECT_TRUE(tucked.fail());
  EXPECT_NEAR(tucked.measured, 0.15, 1e-9);
  EXPECT_THAT(tucked.offenders, UnorderedElementsAre("desk", "office_chair"));
  CheckResult allowed = CheckOne(scene, C("no_overlap", "S1", {{"allow", Json::array({Json::array({"office_chair", "desk"})})}}));
  EXPECT_TRUE(allowed.pass()) << allowed.detail;
  EXPECT_NEAR(allowed.measured, 0.0, 1e-12);
}

// A radiator is a box too (docs/format.md §3.5): a chest may not swallow
// one; a shelf above it and a bench lower than its bottom clear it in 3-D.
TEST(NoOverlap, ItemsStayClearOfRadiatorsIn3D) {
  // North wall's inner face at z = -2; the radiator 1.0 wide, 0.1 deep, 0.15 .. 0.75 m.
  Json room = Room4(Json::array({OpeningEntry("radiator_n", "radiator", 0, -1.95, 1.0, 0.15, 0.75, 180)}));
  Json chest = Floor("chest", 0.3, -1.75, 1.0, 0.5, 0.8);  // z in [-2, -1.5]: 0.1 into it
  Json shelf = Placed("wall", "shelf", 0, 1.2, -1.85, 1.0, 0.3, 0.3);
  Json bench = Floor("bench", -1.2, -1.75, 1.0, 0.5, 0.12);  // top 0.12 under its bottom
  CheckResult r = CheckOne(SceneJson(room, Json::array({chest, shelf, bench})), C("no_overlap", "S1"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.1, 1e-9);
  EXPECT_THAT(r.offenders, UnorderedElementsAre("chest", "radiator"));
  ASSERT_EQ(r.data["pairs"].size(), 1u);
  EXPECT_EQ(r.data["pairs"][0]["b"], "radiator_n");
  chest["location"][2] = -1.6;  // its back 0.05 off the radiator
  CheckResult clear = CheckOne(SceneJson(room, Json::array({chest, shelf, bench})), C("no_overlap", "S1"));
  EXPECT_TRUE(clear.pass()) << clear.detail;
}

// Against a radiator is against the wall: the desk standing on its front
// face passes a 0.05 m gap; beside it, the same 0.1 m is a gap.
TEST(AgainstWall, BackedOntoARadiatorIsAgainstTheWall) {
  Json room = Room4(Json::array({OpeningEntry("radiator_n", "radiator", 0, -1.95, 1.0, 0.15, 0.75, 180)}));
  Json desk = Floor("desk", 0.2, -1.55, 1.2, 0.6, 0.75);  // back at z = -1.85, on the radiator's front -1.9 + 0.05
  CheckResult r = CheckOne(SceneJson(room, Json::array({desk})), C("against_wall", "S2", {{"targets", "desk"}, {"gap_m", 0.06}}));
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.measured, 0.05, 1e-9);
  desk["location"][0] = 1.3;  // x in [0.7, 1.9]: clear of the radiator's [-0.5, 0.5]
  CheckResult beside = CheckOne(SceneJson(room, Json::array({desk})), C("against_wall", "S2", {{"targets", "desk"}, {"gap_m", 0.06}}));
  EXPECT_TRUE(beside.fail());
  EXPECT_NEAR(beside.measured, 0.15, 1e-9);
}

TEST(NoOverlap, AnAllowedTuckHasADepthAndStaysClearOfWhatStandsOnThePartner) {
  // The desk spans z -1.9 .. -1.3; the chair (0.5 deep) at z -1.45 goes in
  // 0.4: past half its depth (0.25) by 0.15. The monitor on the desk spans
  // z -1.775 .. -1.625 at heights 0.75 .. 1.15; the chair (to 0.9) reaches
  // z -1.7: 0.075 into it.
  Json desk = Floor("desk", 0, -1.6, 1.2, 0.6, 0.75);
  Json chair = Floor("office_chair", 0, -1.45, 0.5, 0.5, 0.9);
  Json monitor = Placed("on:desk", "monitor", 0, 0.95, -1.7, 0.5, 0.4, 0.15);
  Json allow = Json::array({Json::array({"office_chair", "desk"})});
  Json deep = SceneJson(Room4(), Json::array({desk, chair}));
  // By default any depth (the brief's allow); at half the chair's depth, too deep.
  EXPECT_TRUE(CheckOne(deep, C("no_overlap", "S1", {{"allow", allow}})).pass());
  CheckResult r = CheckOne(deep, C("no_overlap", "S1", {{"allow", allow}, {"tuck_depth_ratio", 0.5}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.15, 1e-9);
  EXPECT_THAT(r.offenders, UnorderedElementsAre("desk", "office_chair"));
  ASSERT_EQ(r.data["pairs"].size(), 1u);
  EXPECT_EQ(r.data["pairs"][0]["tuck"], "too deep");
  EXPECT_TRUE(CheckOne(deep, C("no_overlap", "S1", {{"allow", allow}, {"tuck_depth_ratio", 0.8}})).pass());

  Json with_monitor = SceneJson(Room4(), Json::array({desk, chair, monitor}));
  CheckResult m = CheckOne(with_monitor, C("no_overlap", "S1", {{"allow", allow}}));
  EXPECT_TRUE(m.fail());
  EXPECT_NEAR(m.measured, 0.075, 1e-9);
  EXPECT_THAT(m.offenders, UnorderedElementsAre("monitor", "office_chair"));
  EXPECT_EQ(m.data["pairs"][0]["tuck"], "into what stands on the partner");
  // Pulled back to a 0.15 tuck it clears both.
  Json shallow = SceneJson(Room4(), Json::array({desk, Floor("office_chair", 0, -1.2, 0.5, 0.5, 0.9), monitor}));
  EXPECT_TRUE(CheckOne(shallow, C("no_overlap", "S1", {{"allow", allow}, {"tuck_depth_ratio", 0.5}})).pass());
}

// ------------------------------------------------------------------ supported

TEST(Supported, FloorWallAndOnItemsPass) {
  Json shelf = ItemAt("shelf", 0, 1.5, -1.85, 1.0, 0.3, 0.3);  // back on the north wall's inner face z = -2
  shelf["placement"] = "wall";
  Json lamp = ItemAt("lamp", 0.4, 0.95, 0, 0.2, 0.4, 0.2);     // bottom 0.75 on the desk's top
  lamp["placement"] = "on:desk";
  Json scene = SceneJson(Room4(), Json::array({Floor("desk", 0, 0, 1.2, 0.6, 0.75), shelf, lamp}));
  CheckResult r = CheckOne(scene, C("supported", "S2"));
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.measured, 0.0, 1e-9);
  EXPECT_NEAR(r.threshold, 0.02, 1e-12);
}

TEST(Supported, FloatingFloorItemAndOverhangingLampFail) {
  Json crate = ItemAt("crate", -1.5, 0.6, 1.5, 0.5, 1.0, 0.5);  // placement floor, bottom 0.1
  crate["placement"] = "floor";
  Json lamp = ItemAt("lamp", 0.65, 0.95, 0, 0.2, 0.4, 0.2);    // x up to 0.75 over a desk ending at 0.6
  lamp["placement"] = "on:desk";
  Json scene = SceneJson(Room4(), Json::array({Floor("desk", 0, 0, 1.2, 0.6, 0.75), crate, lamp}));
  CheckResult r = CheckOne(scene, C("supported", "S2"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.15, 1e-9);  // the lamp's corner 0.15 past the desk's edge
  EXPECT_THAT(r.offenders, UnorderedElementsAre("crate", "lamp"));
  ASSERT_EQ(r.data["items"].size(), 2u);
  for (const auto& it : r.data["items"])
    EXPECT_NEAR(it["off_m"].get<double>(), it["item"] == "crate" ? 0.1 : 0.15, 1e-9) << it.dump();
}

// --------------------------------------------------------------- against_wall

TEST(AgainstWall, BackWithinTheGapPasses) {
  // 1.0 x 0.4 cabinet facing south, centre z = -1.77: back face z = -1.97.
  Json scene = SceneJson(Room4(), Json::array({Floor("cabinet", 0, -1.77, 1.0, 0.4, 0.9)}));
  CheckResult r = CheckOne(scene, C("against_wall", "S2", {{"targets", "cabinet"}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.03, 1e-9);
  EXPECT_NEAR(r.threshold, 0.05, 1e-12);
  EXPECT_EQ(r.data["items"][0]["wall"], "wall_n");
  EXPECT_NEAR(r.data["items"][0]["angle_deg"].get<double>(), 0.0, 1e-9);
}

TEST(AgainstWall, TooFarOrTurnedFails) {
  // Centre z = -1.7: back face 0.1 from the wall.
  Json scene = SceneJson(Room4(), Json::array({Floor("cabinet", 0, -1.7, 1.0, 0.4, 0.9)}));
  CheckResult far = CheckOne(scene, C("against_wall", "S2", {{"targets", "cabinet"}}));
  EXPECT_TRUE(far.fail());
  EXPECT_NEAR(far.measured, 0.1, 1e-9);
  EXPECT_NEAR(far.margin, -0.05, 1e-9);
  EXPECT_THAT(far.offenders, ElementsAre("cabinet"));
  // Turned 10 deg (facing 190): 10 > 5 deg, and the back corners are
  // 0.3 - 0.2 cos 10 -+ 0.5 sin 10 from the wall (0.016 and 0.190).
  Json turned = SceneJson(Room4(), Json::array({Floor("cabinet", 0, -1.7, 1.0, 0.4, 0.9, 190)}));
  CheckResult r = CheckOne(turned, C("against_wall", "S2", {{"targets", "cabinet"}}));
  EXPECT_TRUE(r.fail());
  const double s10 = std::sin(DegToRad(10)), c10 = std::cos(DegToRad(10));
  EXPECT_NEAR(r.data["items"][0]["angle_deg"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(r.measured, 0.3 - 0.2 * c10 + 0.5 * s10, 1e-9);
  EXPECT_NEAR(r.margin, 0.05 - (0.3 - 0.2 * c10 + 0.5 * s10), 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("cabinet"));
  // Against the wall at the right distance, only the angle fails: 0.2 wide,
  // turned 3 deg: passes at 5 deg, fails at 2 deg.
  Json small = SceneJson(Room4(), Json::array({Floor("cabinet", 0, -1.78, 0.2, 0.4, 0.9, 183)}));
  EXPECT_TRUE(CheckOne(small, C("against_wall", "S2", {{"targets", "cabinet"}})).pass());
  CheckResult angle = CheckOne(small, C("against_wall", "S2", {{"targets", "cabinet"}, {"angle_deg", 2}}));
  EXPECT_TRUE(angle.fail());
  EXPECT_LE(angle.measured, 0.05);
  EXPECT_NEAR(angle.margin, DegToRad(2.0 - 3.0), 1e-9);
}

// ----------------------------------------------------------- wall_mount_solid

Json WindowRoom() {
  // Window on the north wall at x = 0: 1.0 wide, sill 0.9, head 2.1.
  return Room4(Json::array({OpeningEntry("window_n", "window", 0, -2.05, 1.0, 0.9, 2.1, 180)}));
}
Json Shelf(double x) {
  Json s = ItemAt("shelf", x, 1.5, -1.9, 1.0, 0.3, 0.2);  // 1.35 .. 1.65 high, back on the wall
  s["placement"] = "wall";
  return s;
}

TEST(WallMountSolid, ShelfBesideTheWindowPasses) {
  CheckResult r = CheckOne(SceneJson(WindowRoom(), Json::array({Shelf(1.3)})), C("wall_mount_solid", "S2"));  // u [0.8, 1.8]
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
}

TEST(WallMountSolid, ShelfAcrossTheWindowFails) {
  // u [0.3, 1.3] against the window's [-0.5, 0.5]: 0.2 along the wall,
  // 0.3 in height (1.35 .. 1.65 inside 0.9 .. 2.1): the smaller, 0.2.
  CheckResult r = CheckOne(SceneJson(WindowRoom(), Json::array({Shelf(0.8)})), C("wall_mount_solid", "S2"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.2, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("shelf"));
  // A curtain rail across the window is exempt.
  Json rail = With(Shelf(0.8), "category", "curtain");
  EXPECT_TRUE(CheckOne(SceneJson(WindowRoom(), Json::array({rail})), C("wall_mount_solid", "S2")).pass());
}

TEST(WallMountSolid, ACurtainAcrossADoorFails) {
  // The exemption is a curtain's over its window: hung across a door (the
  // same 1.0 m opening as a door, head 2.1) it is in the way like a shelf
  // (outside_rooms_6 F3: a curtain ended over the bathroom door).
  Json door_room = Room4(Json::array({OpeningEntry("door_n", "door", 0, -2.05, 1.0, 0.0, 2.1, 180)}));
  Json rail = With(Shelf(0.8), "category", "curtain");
  CheckResult r = CheckOne(SceneJson(door_room, Json::array({rail})), C("wall_mount_solid", "S2"));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.2, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("shelf"));
}

// ----------------------------------------------------------------- size_ratio

TEST(SizeRatio, BedShareOfTheFloor) {
  // 1.6 x 2.0 = 3.2 m2 of the 16 m2 floor: 20 %.
  Json scene = SceneJson(Room4(), Json::array({Floor("bed", 0, 0.5, 1.6, 2.0, 0.5), Floor("stool", -1.5, -1.5, 0.4, 0.4)}));
  CheckResult pass = CheckOne(scene, C("size_ratio", "S4", {{"max_percent", 25}}));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, 20.0, 1e-9);
  EXPECT_EQ(pass.unit, "%");
  CheckResult fail = CheckOne(scene, C("size_ratio", "S4", {{"max_percent", 15}}));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, 20.0, 1e-9);
  EXPECT_THAT(fail.offenders, ElementsAre("bed"));
}

// ------------------------------------------------------------- visual_balance

TEST(VisualBalance, AreaWeightedCentroid) {
  // 1 x 1 at (1, 0.5) and 2 x 1 at (-0.5, 0.5): centroid x = (1 - 1) / 3 = 0,
  // z = 0.5; half extents 2: ratio max(0, 0.5 / 2) = 0.25. A wall shelf does not count.
  Json shelf = ItemAt("shelf", 1.5, 1.5, -1.9, 1.0, 0.3, 0.2);
  shelf["placement"] = "wall";
  Json scene = SceneJson(Room4(), Json::array({Floor("a", 1, 0.5, 1, 1), Floor("b", -0.5, 0.5, 2, 1), shelf}));
  CheckResult pass = CheckOne(scene, C("visual_balance", "S5", {{"max_offset_ratio", 0.3}}));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, 0.25, 1e-9);
  EXPECT_NEAR(pass.data["centroid"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(pass.data["centroid"][1].get<double>(), 0.5, 1e-9);
  CheckResult fail = CheckOne(scene, C("visual_balance", "S5", {{"max_offset_ratio", 0.2}}));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, 0.25, 1e-9);
  EXPECT_NEAR(fail.margin, -0.05, 1e-9);
}

TEST(VisualBalance, LShapeUsesThePolygonCentroid) {
  // The L's centroid: (16 * 0 - 4 * (1, 1)) / 12 = (-1/3, -1/3); bounding box 4 x 4.
  // One box at the origin: offset 1/3 / 2 = 1/6 on both axes.
  Json scene = SceneJson(LRoomStructure(), Json::array({Floor("a", -0.5, -0.5, 1, 1)}));
  // Centroid (-0.5, -0.5) - (-1/3, -1/3) = (-1/6, -1/6): ratio (1/6) / 2.
  CheckResult r = CheckOne(scene, C("visual_balance", "S5"));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, (1.0 / 6.0) / 2.0, 1e-9);
}

TEST(NoOverlap, OnItemsCountWithTheFlagButNotAgainstTheirOwnStack) {
  // A monitor on the desk reaches 0.75 + 0.45 = 1.2 m; the TV above the desk
  // hangs from 1.0 m and its box takes the monitor's back 5 cm: a collision
  // the spec's no_overlap exempts (on: items) and a metric counts.
  Json desk = Floor("desk", 0, -1.7, 1.2, 0.6, 0.75);
  Json monitor = ItemAt("monitor", 0, 0.975, -1.75, 0.5, 0.45, 0.2);  // z -1.85 .. -1.65
  monitor["placement"] = "on:desk";
  Json lamp = ItemAt("lamp", 0.4, 0.85, -1.75, 0.2, 0.2, 0.2);        // on the desk too, clear of the TV
  lamp["placement"] = "on:desk";
  Json tv = ItemAt("tv", 0, 1.3, -1.85, 1.0, 0.6, 0.1);              // z -1.9 .. -1.8, y 1.0 .. 1.6
  tv["placement"] = "wall";
  tv["facing"] = 180;
  Json rug = With(Floor("rug", 0, -1.5, 2.0, 1.0, 0.01), "category", "rug");
  Json scene = SceneJson(Room4(), Json::array({desk, monitor, lamp, tv, rug}));
  EXPECT_TRUE(CheckOne(scene, C("no_overlap", "S1")).pass());
  CheckResult r = CheckOne(scene, C("no_overlap", "S1", {{"on_items", true}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.05, 1e-9);
  // Not the monitor on its desk, nor the two on one desk, nor the rug.
  EXPECT_THAT(r.offenders, UnorderedElementsAre("monitor", "tv"));
  // Hung 0.25 m higher, the TV clears it.
  scene["furniture"][3]["location"][1] = 1.55;
  EXPECT_TRUE(CheckOne(scene, C("no_overlap", "S1", {{"on_items", true}})).pass());
}

// ---------------------------------------------------------- the floor's area

TEST(FloorAreaBound, TwentySquareMetresOfCratesDoNotFitSixteen) {
  // The 4 x 4 room (16 m2): four 2 x 2 crates fit exactly; a fifth does not,
  // wherever the crates stand (here on top of one another).
  auto constraints = Doc(Json::array({C("inside_room", "S1", {{"id", "in"}}), C("no_overlap", "S1", {{"id", "apart"}})}));
  Json four = Json::array(), five;
  for (int k = 0; k < 4; ++k) four.push_back(Floor("crate_" + std::to_string(k), 0, 0, 2, 2));
  five = four;
  five.push_back(Floor("crate_4", 0, 0, 2, 2));
  Case fits = Load(SceneJson(Room4(), four), constraints);
  EXPECT_THAT(FloorAreaExcesses(fits.scene, fits.room, fits.set), IsEmpty());
  Case over = Load(SceneJson(Room4(), five), constraints);
  auto e = FloorAreaExcesses(over.scene, over.room, over.set);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].no_overlap, "apart");
  EXPECT_EQ(e[0].inside_room, "in");
  EXPECT_EQ(e[0].items, 5);
  EXPECT_NEAR(e[0].footprints_m2, 20.0, 1e-9);
  EXPECT_NEAR(e[0].floor_m2, 16.0, 1e-9);
  EXPECT_THAT(Describe(e[0]), HasSubstr("20.00 m2 of footprint; the floor has 16.00 m2"));
}

TEST(FloorAreaBound, WhatMayOverlapOrStandsOnOthersIsNotCounted) {
  // Five crates again, but one may tuck into another, a rug and an on: item
  // add nothing, and without inside_room nothing keeps them on the floor.
  Json items = Json::array();
  for (int k = 0; k < 5; ++k) items.push_back(Floor("crate_" + std::to_string(k), 0, 0, 2, 2));
  items.push_back(With(Floor("rug", 0, 0, 3, 3, 0.01), "category", "rug"));
  items.push_back(Placed("on:crate_0", "lamp", 0, 0.9, 0, 0.3, 0.2, 0.3));
  Json tucked = C("no_overlap", "S1", {{"id", "apart"}, {"allow", Json::array({Json::array({"crate_3", "crate_4"})})}});
  Case tuck = Load(SceneJson(Room4(), items), Doc(Json::array({C("inside_room", "S1", {{"id", "in"}}), tucked})));
  EXPECT_THAT(FloorAreaExcesses(tuck.scene, tuck.room, tuck.set), IsEmpty());
  Case loose = Load(SceneJson(Room4(), items), Doc(Json::array({C("no_overlap", "S1", {{"id", "apart"}})})));
  EXPECT_THAT(FloorAreaExcesses(loose.scene, loose.room, loose.set), IsEmpty());
}

}  // namespace
}  // namespace f2s
