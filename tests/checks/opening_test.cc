// S2 around openings: door_swing_clear on both hinge sides and on every wall,
// out-swinging and sliding doors, door_approach_clear, threshold_clear,
// window_clear. The 4 x 4 room: inner faces x, z = +-2.
#include <cmath>

#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

Json SwingCheck() { return Json{{"kind", "door_swing_clear"}, {"criterion", "S2"}}; }

// A 1.0 m door centred on one wall, with the given hinge and swing.
struct WallCase {
  const char* wall;
  double x, z, facing;  // the door's entry on the wall's centre line
  Vec2 left_jamb;       // the -u jamb: hinge "left" as seen from inside
  Vec2 item_left;       // 0.1 m along +u from the left jamb, 0.8 m in
};
// +u per wall: wall_n +x, wall_s -x, wall_e +z, wall_w -z (normal into the room).
const WallCase kWalls[] = {
    {"wall_n", 0, -2.05, 180, {-0.5, -2}, {-0.4, -1.2}},
    {"wall_s", 0, 2.05, 0, {0.5, 2}, {0.4, 1.2}},
    {"wall_e", 2.05, 0, 270, {2, -0.5}, {1.2, -0.4}},
    {"wall_w", -2.05, 0, 90, {-2, 0.5}, {-1.2, 0.4}},
};

Json DoorScene(const WallCase& w, const std::string& hinge, const std::string& swing, const Vec2& item) {
  Json door = OpeningEntry("door_main", "door", w.x, w.z, 1.0, 0, 2.1, w.facing);
  door["hinge"] = hinge;
  door["swing"] = swing;
  return SceneJson(Room4(Json::array({door})), Json::array({Floor("plant", item.x(), item.y(), 0.2, 0.2, 0.6)}));
}

TEST(DoorSwing, HingeLeftIsTheMinusUJambOnEveryWall) {
  for (const auto& w : kWalls) {
    SCOPED_TRACE(w.wall);
    for (const char* hinge : {"left", "right"}) {
      Scene s = SceneFromJson(DoorScene(w, hinge, "in", w.item_left), "t");
      RoomModel room = BuildRoom(s, "t");
      const Opening* o = room.FindOpening("door_main");
      ASSERT_NE(o, nullptr);
      EXPECT_EQ(room.walls[o->wall].name, w.wall);
      Vec2 h = room.HingePoint(*o);
      // The right hinge is the other jamb, 1.0 m along +u.
      Vec2 want = std::string(hinge) == "left" ? w.left_jamb : w.left_jamb + 1.0 * room.walls[o->wall].u_axis;
      EXPECT_NEAR((h - want).norm(), 0.0, 1e-9) << hinge << " hinge at " << h.transpose();
    }
  }
}

TEST(DoorSwing, ItemInTheLeftSectorFailsAndPassesWithTheHingeOnTheRight) {
  // The plant (0.2 x 0.2) spans 0..0.2 m along +u from the left jamb and
  // 0.7..0.9 m into the room: its far corner is sqrt(0.2^2 + 0.9^2) = 0.92 m
  // from the left hinge, inside the 1.0 m quarter disc, so the whole
  // footprint is in the sector and the intrusion (SAT depth) is its 0.2 m size.
  for (const auto& w : kWalls) {
    SCOPED_TRACE(w.wall);
    CheckResult left = CheckOne(DoorScene(w, "left", "in", w.item_left), SwingCheck());
    EXPECT_TRUE(left.fail());
    EXPECT_NEAR(left.measured, 0.2, 1e-9);
    EXPECT_THAT(left.offenders, ElementsAre("plant"));
    ASSERT_EQ(left.data["doors"].size(), 1u);
    EXPECT_NEAR(left.data["doors"][0]["intrusion_m"].get<double>(), 0.2, 1e-9);
    // Right hinge: from the +u jamb the plant's nearest corner is 0.8 m
    // along -u and 0.7 m in: (0.8 + 0.7) / sqrt(2) = 1.061 > 1.0 on the
    // sector's 45 deg tangent, so the footprint is outside the sector.
    CheckResult right = CheckOne(DoorScene(w, "right", "in", w.item_left), SwingCheck());
    EXPECT_TRUE(right.pass()) << right.detail;
    EXPECT_NEAR(right.measured, 0.0, 1e-12);
    EXPECT_THAT(right.offenders, IsEmpty());
  }
}

TEST(DoorSwing, MirroredItemFailsOnlyWithTheRightHinge) {
  // The mirror image of the plant: 0.1..0.3 m along -u from the +u jamb.
  for (const auto& w : kWalls) {
    SCOPED_TRACE(w.wall);
    Scene s = SceneFromJson(DoorScene(w, "left", "in", w.item_left), "t");
    RoomModel room = BuildRoom(s, "t");
    const WallInfo& wall = room.walls[room.FindOpening("door_main")->wall];
    Vec2 mirrored = w.item_left + 0.8 * wall.u_axis;  // 0.2 from the +u jamb's 1.0
    CheckResult right = CheckOne(DoorScene(w, "right", "in", mirrored), SwingCheck());
    EXPECT_TRUE(right.fail());
    EXPECT_NEAR(right.measured, 0.2, 1e-9);
    EXPECT_THAT(right.offenders, ElementsAre("plant"));
    EXPECT_TRUE(CheckOne(DoorScene(w, "left", "in", mirrored), SwingCheck()).pass());
  }
}

TEST(DoorSwing, OutSwingingAndSlidingDoorsSweepNothing) {
  for (const char* swing : {"out", "sliding", "none"}) {
    SCOPED_TRACE(swing);
    CheckResult r = CheckOne(DoorScene(kWalls[0], "left", swing, kWalls[0].item_left), SwingCheck());
    EXPECT_TRUE(r.pass());
    EXPECT_NEAR(r.measured, 0.0, 1e-12);
    EXPECT_TRUE(r.data["doors"].empty());  // no sector to test
  }
}

TEST(DoorSwing, MarginCountsObstaclesNearTheSector) {
  // Empty room: a 5 cm margin finds nothing to complain about.
  Json door = OpeningEntry("door_main", "door", 0, -2.05, 1.0, 0, 2.1, 180);
  CheckResult empty = CheckOne(SceneJson(Room4(Json::array({door}))), With(SwingCheck(), "margin_m", 0.05));
  EXPECT_TRUE(empty.pass()) << empty.detail;
  EXPECT_NEAR(empty.measured, 0.0, 1e-12);
  // The plant beside the right-hinge sector: the best separating axis is the
  // polygon's tangent at 7 * 5.625 = 39.375 deg, where its nearest corner
  // (0.8 along -u, 0.7 in) projects to 0.8 cos + 0.7 sin = 1.0625 against the
  // sector's 1.0: 0.0625 apart.
  const double t = DegToRad(39.375);
  const double gap = 0.8 * std::cos(t) + 0.7 * std::sin(t) - 1.0;
  Json scene = DoorScene(kWalls[0], "right", "in", kWalls[0].item_left);
  CheckResult within = CheckOne(scene, With(SwingCheck(), "margin_m", 0.05));
  EXPECT_TRUE(within.pass());
  EXPECT_THAT(within.offenders, IsEmpty());
  CheckResult beyond = CheckOne(scene, With(SwingCheck(), "margin_m", 0.08));
  EXPECT_TRUE(beyond.fail());
  EXPECT_NEAR(beyond.measured, 0.08 - gap, 1e-9);  // 0.0175
  EXPECT_THAT(beyond.offenders, ElementsAre("plant"));
}

// ----------------------------------------------------------- door_approach_clear

Json ApproachScene(double item_x, double item_z) {
  Json door = OpeningEntry("door_main", "door", 0, -2.05, 1.0, 0, 2.1, 180);
  door["swing"] = "out";
  return SceneJson(Room4(Json::array({door})), Json::array({Floor("bench", item_x, item_z, 0.4, 0.4, 0.45)}));
}

TEST(DoorApproach, FreeApproachPasses) {
  // The approach box: x in [-0.5, 0.5], z in [-2, -1.4] (0.6 m deep).
  CheckResult r = CheckOne(ApproachScene(0.5, -1.0), {{"kind", "door_approach_clear"}, {"criterion", "S2"}});
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
}

TEST(DoorApproach, BenchInTheApproachFails) {
  // Bench x [0.3, 0.7], z [-1.5, -1.1]: 0.2 x 0.1 inside the box, depth 0.1.
  CheckResult r = CheckOne(ApproachScene(0.5, -1.3), {{"kind", "door_approach_clear"}, {"criterion", "S2"}});
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.1, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("bench"));
  // A 0.6 m wide approach (x in [-0.3, 0.3]) only touches the bench.
  CheckResult narrow = CheckOne(ApproachScene(0.5, -1.3),
                                {{"kind", "door_approach_clear"}, {"criterion", "S2"}, {"width_m", 0.6}});
  EXPECT_TRUE(narrow.pass());
  // A deeper one (1.0 m) meets it over its full 0.4 depth... along z: [-1.5, -1.1]
  // lies inside [-2, -1.0]: depth min(0.2 along x, 0.4 along z) = 0.2.
  CheckResult deep = CheckOne(ApproachScene(0.5, -1.3),
                              {{"kind", "door_approach_clear"}, {"criterion", "S2"}, {"depth_m", 1.0}});
  EXPECT_NEAR(deep.measured, 0.2, 1e-9);
}

// --------------------------------------------------------------- threshold_clear

Json ThresholdScene(const Json& furniture) {
  // An open threshold 1.2 m wide in the east wall at z = 0 (+u = +z).
  return SceneJson(Room4(Json::array({OpeningEntry("arch", "opening", 2.05, 0, 1.2, 0, 2.1, 270)})), furniture);
}
Json Threshold() { return Json{{"kind", "threshold_clear"}, {"criterion", "S2"}}; }

TEST(ThresholdClear, EmptyThresholdPassesAtItsWidth) {
  CheckResult r = CheckOne(ThresholdScene(Json::array()), Threshold());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 1.2, 1e-9);
  EXPECT_NEAR(r.threshold, 0.711, 1e-12);
  EXPECT_EQ(r.relation, ">=");
}

TEST(ThresholdClear, PlantInTheBandLeavesTheWiderSide) {
  // The band: x in [1.4, 2], z in [-0.6, 0.6]. Plant z [-0.1, 0.3]: free
  // spans 0.5 (z < -0.1) and 0.3 (z > 0.3).
  CheckResult fail = CheckOne(ThresholdScene(Json::array({Floor("plant", 1.7, 0.1, 0.4, 0.4)})), Threshold());
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, 0.5, 1e-9);
  EXPECT_NEAR(fail.margin, 0.5 - 0.711, 1e-9);
  EXPECT_THAT(fail.offenders, ElementsAre("plant"));
  // Plant z [0.3, 0.7]: 0.9 free; the passing result names no offender.
  CheckResult pass = CheckOne(ThresholdScene(Json::array({Floor("plant", 1.7, 0.5, 0.4, 0.4)})), Threshold());
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, 0.9, 1e-9);
  EXPECT_THAT(pass.offenders, IsEmpty());
}

TEST(ThresholdClear, NoOpeningsPass) {
  CheckResult r = CheckOne(SceneJson(Room4()), Threshold());
  EXPECT_TRUE(r.pass());
  EXPECT_EQ(r.detail, "no open thresholds");
}

// ------------------------------------------------------------------ window_clear

Json WindowScene(const Json& furniture) {
  // North window at x = 0: 1.0 wide, sill 0.9, head 2.1.
  return SceneJson(Room4(Json::array({OpeningEntry("window_n", "window", 0, -2.05, 1.0, 0.9, 2.1, 180)})), furniture);
}
Json WindowCheck() { return Json{{"kind", "window_clear"}, {"criterion", "S2"}}; }

TEST(WindowClear, TallWardrobeInFrontFails) {
  // The 0.3 m band: x [-0.5, 0.5], z [-2, -1.7]. Wardrobe x [0.3, 0.9],
  // z [-2, -1.4], 2.0 high: 0.2 along x, 0.3 along z: depth 0.2.
  CheckResult r = CheckOne(WindowScene(Json::array({Floor("wardrobe", 0.6, -1.7, 0.6, 0.6, 2.0)})), WindowCheck());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.2, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("wardrobe"));
}

TEST(WindowClear, BelowTheSillOrAboveTheHeadPasses) {
  // The same footprint 0.8 high (below the 0.9 sill), a shelf above 2.1, a curtain.
  Json shelf = Placed("wall", "shelf", 0, 2.25, -1.85, 1.2, 0.3, 0.3);  // 2.1 .. 2.4
  Json curtain = With(Placed("wall", "curtain", 0, 1.5, -1.95, 1.4, 1.4, 0.1), "category", "curtain");
  CheckResult r = CheckOne(WindowScene(Json::array({Floor("dresser", 0.6, -1.7, 0.6, 0.6, 0.8), shelf, curtain})),
                           WindowCheck());
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
}

}  // namespace
}  // namespace f2s
