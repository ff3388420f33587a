// S3 relations (near, facing, aligned, cluster_coherent) and the E1/E2/A2
// checks beside paths (sightline, clearance_zone, use_face_open).
#include <cmath>

#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

Json K(const std::string& kind, const std::string& criterion, Json params) {
  params["kind"] = kind;
  params["criterion"] = criterion;
  return params;
}

// ----------------------------------------------------------------------- near

Json DeskAndChair() {
  // Desk z [-1.1, -0.5], chair z [-0.25, 0.25]: edge distance 0.25.
  return SceneJson(Room4(), Json::array({Floor("desk", 0, -0.8, 1.2, 0.6, 0.75), Floor("chair", 0, 0, 0.5, 0.5, 0.9, 0)}));
}

TEST(Near, WithinRangePasses) {
  CheckResult r = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "desk"}, {"max_m", 0.5}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.25, 1e-9);
  EXPECT_EQ(r.relation, "in");
  EXPECT_NEAR(r.threshold, 0.0, 1e-12);
  EXPECT_NEAR(r.threshold_hi, 0.5, 1e-12);
  EXPECT_NEAR(r.margin, 0.25, 1e-9);
}

TEST(Near, TooFarOrTooCloseFails) {
  CheckResult far = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "desk"}, {"max_m", 0.2}}));
  EXPECT_TRUE(far.fail());
  EXPECT_NEAR(far.measured, 0.25, 1e-9);
  EXPECT_NEAR(far.margin, -0.05, 1e-9);
  EXPECT_THAT(far.offenders, ElementsAre("chair"));
  CheckResult close = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "desk"}, {"min_m", 0.3}, {"max_m", 1.0}}));
  EXPECT_TRUE(close.fail());
  EXPECT_NEAR(close.margin, -0.05, 1e-9);
  EXPECT_THAT(close.offenders, ElementsAre("chair"));
}

TEST(Near, WithoutMaxMItIsAtLeastMinM) {
  // The spec marks neither bound required: no max_m, no upper end.
  CheckResult close = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "desk"}, {"min_m", 0.3}}));
  EXPECT_TRUE(close.fail());
  EXPECT_NEAR(close.measured, 0.25, 1e-9);
  EXPECT_EQ(close.relation, ">=");
  EXPECT_NEAR(close.margin, -0.05, 1e-9);
  EXPECT_THAT(close.offenders, ElementsAre("chair"));
  CheckResult apart = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "desk"}, {"min_m", 0.2}}));
  EXPECT_TRUE(apart.pass());
  EXPECT_NEAR(apart.margin, 0.05, 1e-9);
  EXPECT_NE(apart.detail.find(">= 0.200"), std::string::npos) << apart.detail;
}

TEST(Near, PointAndDoorEnds) {
  // A point selector is a one-vertex shape: (0, 1) is 0.75 from the chair's south edge.
  CheckResult r = CheckOne(DeskAndChair(), K("near", "S3", {{"a", "chair"}, {"b", "point:[0, 1]"}, {"max_m", 1.0}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.75, 1e-9);
}

// --------------------------------------------------------------------- facing

Json SofaAndTv(double tv_x, double tv_z) {
  // Sofa at (0, 1) facing north (0).
  return SceneJson(Room4(), Json::array({Floor("sofa", 0, 1.0, 1.8, 0.9, 0.85, 0), Floor("tv", tv_x, tv_z, 1.0, 0.3, 1.2)}));
}

TEST(Facing, StraightAtTheTargetPasses) {
  CheckResult r = CheckOne(SofaAndTv(0, -1.5), K("facing", "S3", {{"a", "sofa"}, {"b", "tv"}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-9);
  EXPECT_EQ(r.unit, "deg");
}

TEST(Facing, OffToTheSide) {
  // Sofa (0, 1) to tv (1, -1): bearing atan2(1, 2) = 26.565 deg east of north.
  const double err = RadToDeg(std::atan2(1.0, 2.0));
  CheckResult pass = CheckOne(SofaAndTv(1, -1), K("facing", "S3", {{"a", "sofa"}, {"b", "tv"}, {"angle_deg", 30}}));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, err, 1e-9);
  EXPECT_NEAR(pass.margin, DegToRad(30 - err), 1e-9);  // margins in radians
  CheckResult fail = CheckOne(SofaAndTv(1, -1), K("facing", "S3", {{"a", "sofa"}, {"b", "tv"}, {"angle_deg", 20}}));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, err, 1e-9);
  EXPECT_THAT(fail.offenders, ElementsAre("sofa"));
}

TEST(Facing, AxialUsesEitherEndAndSymmetricPasses) {
  // Facing south (180) but axial: its back end points at the tv.
  Json scene = SceneJson(Room4(), Json::array({With(Floor("bench", 0, 1.0, 1.2, 0.4, 0.45, 180), "orientation", "axial"),
                                               With(Floor("stool", 1.0, 1.0, 0.4, 0.4, 0.45, 180), "orientation", "symmetric"),
                                               Floor("tv", 0, -1.5, 1.0, 0.3, 1.2)}));
  CheckResult axial = CheckOne(scene, K("facing", "S3", {{"a", "bench"}, {"b", "tv"}, {"angle_deg", 5}}));
  EXPECT_TRUE(axial.pass());
  EXPECT_NEAR(axial.measured, 0.0, 1e-9);
  EXPECT_TRUE(CheckOne(scene, K("facing", "S3", {{"a", "stool"}, {"b", "tv"}, {"angle_deg", 5}})).pass());
}

// Three chairs round a table at (0, 0), facing it or turned away: the
// verdict and the margin follow the worst chair, the violation the solver
// compares sums every chair's excess, so turning one of two away-facing
// chairs back is progress.
TEST(Facing, ViolationSumsTheExcessOfEveryTarget) {
  auto chairs = [](double f_east, double f_west) {
    return SceneJson(Room4(), Json::array({Floor("table", 0, 0, 0.8, 0.8, 0.75, 0),
                                           Floor("chair_s", 0, 0.8, 0.45, 0.45, 0.9, 0),
                                           Floor("chair_e", 0.8, 0, 0.45, 0.45, 0.9, f_east),
                                           Floor("chair_w", -0.8, 0, 0.45, 0.45, 0.9, f_west)}));
  };
  Json c = K("facing", "S3", {{"a", Json::array({"chair_s", "chair_e", "chair_w"})}, {"b", "table"}, {"angle_deg", 15}});
  // chair_e faces east (90) instead of west (270): 180 off; chair_w faces
  // south (180) instead of east (90): 90 off.
  CheckResult both = CheckOne(chairs(90, 180), c);
  CheckResult one = CheckOne(chairs(270, 180), c);
  EXPECT_TRUE(both.fail());
  EXPECT_TRUE(one.fail());
  EXPECT_NEAR(both.measured, 180.0, 1e-6);
  EXPECT_NEAR(one.measured, 90.0, 1e-6);
  EXPECT_NEAR(both.violation(), DegToRad((180 - 15) + (90 - 15)), 1e-9);
  EXPECT_NEAR(one.violation(), DegToRad(90 - 15), 1e-9);
  // The worst chair alone: the margin is the same -75 deg for a layout with
  // chair_w off by 90 whether or not chair_e is mended; the violation differs.
  CheckResult worst_w = CheckOne(chairs(270 + 30, 180), c);  // chair_e now 30 off
  EXPECT_NEAR(worst_w.margin, one.margin, 1e-9);
  EXPECT_NEAR(worst_w.violation(), DegToRad((30 - 15) + (90 - 15)), 1e-9);
  EXPECT_GT(worst_w.violation(), one.violation());
  EXPECT_TRUE(CheckOne(chairs(270, 90), c).pass());
  EXPECT_EQ(CheckOne(chairs(270, 90), c).violation(), 0.0);
}

TEST(Near, ViolationSumsTheExcessOfEveryTarget) {
  // Two chairs 0.25 and 0.45 m from the desk (x [-0.6, 0.6]; the second's
  // x [1.05, 1.55]), wanted within 0.2: the margin is the farther one's,
  // the violation both.
  Json scene = SceneJson(Room4(), Json::array({Floor("desk", 0, -0.8, 1.2, 0.6, 0.75), Floor("chair", 0, 0, 0.5, 0.5, 0.9, 0),
                                               Floor("chair_2", 1.3, -0.8, 0.5, 0.5, 0.9, 270)}));
  CheckResult r = CheckOne(scene, K("near", "S3", {{"a", Json::array({"chair", "chair_2"})}, {"b", "desk"}, {"max_m", 0.2}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.margin, -0.25, 1e-9);
  EXPECT_NEAR(r.violation(), 0.05 + 0.25, 1e-9);
}

// -------------------------------------------------------------------- aligned

Json TwoFacings(double fa, double fb) {
  return SceneJson(Room4(), Json::array({Floor("a", -1, 0, 0.5, 0.5, 0.5, fa), Floor("b", 1, 0, 0.5, 0.5, 0.5, fb)}));
}

TEST(Aligned, ParallelPerpendicularRightAngle) {
  // 180 vs 187: 7 deg from parallel.
  CheckResult par = CheckOne(TwoFacings(180, 187), K("aligned", "S3", {{"a", "a"}, {"b", "b"}}));
  EXPECT_TRUE(par.fail());
  EXPECT_NEAR(par.measured, 7.0, 1e-9);
  EXPECT_THAT(par.offenders, UnorderedElementsAre("a", "b"));
  EXPECT_TRUE(CheckOne(TwoFacings(180, 183), K("aligned", "S3", {{"a", "a"}, {"b", "b"}})).pass());
  // Opposite facings are parallel too (180 vs 2: 2 deg).
  CheckResult opp = CheckOne(TwoFacings(180, 2), K("aligned", "S3", {{"a", "a"}, {"b", "b"}}));
  EXPECT_TRUE(opp.pass());
  EXPECT_NEAR(opp.measured, 2.0, 1e-9);
  // 180 vs 90: perpendicular exactly, 90 from parallel.
  CheckResult perp = CheckOne(TwoFacings(180, 90), K("aligned", "S3", {{"a", "a"}, {"b", "b"}, {"relation", "perpendicular"}}));
  EXPECT_TRUE(perp.pass());
  EXPECT_NEAR(perp.measured, 0.0, 1e-9);
  CheckResult notpar = CheckOne(TwoFacings(180, 90), K("aligned", "S3", {{"a", "a"}, {"b", "b"}}));
  EXPECT_TRUE(notpar.fail());
  EXPECT_NEAR(notpar.measured, 90.0, 1e-9);
  // right_angle: 180 vs 93 is 3 deg from a multiple of 90; 180 vs 135 is 45.
  CheckResult ra = CheckOne(TwoFacings(180, 93), K("aligned", "S3", {{"a", "a"}, {"b", "b"}, {"relation", "right_angle"}}));
  EXPECT_TRUE(ra.pass());
  EXPECT_NEAR(ra.measured, 3.0, 1e-9);
  CheckResult diag = CheckOne(TwoFacings(180, 135), K("aligned", "S3", {{"a", "a"}, {"b", "b"}, {"relation", "right_angle"}}));
  EXPECT_TRUE(diag.fail());
  EXPECT_NEAR(diag.measured, 45.0, 1e-9);
}

// ----------------------------------------------------------- cluster_coherent

Json DeskCluster(bool intruder) {
  // desk x [-0.6, 0.6], z [-1.9, -1.3]; chair 0.15 in front; cabinet x
  // [1.25, 1.75]: 0.65 from the desk. An intruder on the desk-cabinet line.
  Json f = Json::array({Floor("desk", 0, -1.6, 1.2, 0.6, 0.75), Floor("chair", 0, -0.9, 0.5, 0.5, 0.9, 0),
                        Floor("cabinet", 1.5, -1.6, 0.5, 0.5, 1.0)});
  if (intruder) f.push_back(Floor("hamper", 0.9, -1.6, 0.3, 0.3, 0.6));  // x [0.75, 1.05]
  return SceneJson(Room4(), f);
}
Json Clusters() {
  return Json{{"clusters", Json::array({{{"id", "work"}, {"anchor", "desk"}, {"members", {"chair", "cabinet"}}}})}};
}

TEST(ClusterCoherent, MembersWithinTheRadiusPass) {
  CheckResult r = CheckOne(DeskCluster(false), K("cluster_coherent", "S3", {{"cluster", "work"}, {"radius_m", 1.0}}), Clusters());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.65, 1e-9);  // the farthest member
  EXPECT_NEAR(r.threshold, 1.0, 1e-12);
}

TEST(ClusterCoherent, FarMemberOrForeignItemBetweenFails) {
  CheckResult far = CheckOne(DeskCluster(false), K("cluster_coherent", "S3", {{"cluster", "work"}, {"radius_m", 0.5}}), Clusters());
  EXPECT_TRUE(far.fail());
  EXPECT_NEAR(far.measured, 0.65, 1e-9);
  EXPECT_THAT(far.offenders, ElementsAre("cabinet"));
  // The hamper sits on the segment from the desk's centre to the cabinet's:
  // 0.3 m of it inside the hamper, more than 5 cm.
  CheckResult between = CheckOne(DeskCluster(true), K("cluster_coherent", "S3", {{"cluster", "work"}, {"radius_m", 1.0}}), Clusters());
  EXPECT_TRUE(between.fail());
  EXPECT_NEAR(between.measured, 0.65, 1e-9);
  EXPECT_NEAR(between.margin, -0.05, 1e-12);
  EXPECT_THAT(between.offenders, ElementsAre("hamper"));
  ASSERT_EQ(between.data["intruders"].size(), 1u);
  EXPECT_EQ(between.data["intruders"][0]["between"], "cabinet");
}

TEST(ClusterCoherent, AListOfClustersHoldsEachToTheRadius) {
  // Two clusters of the same desk: the chair's (0.15 m) passes 0.5 m, the
  // cabinet's (0.65 m) does not; together they fail by the cabinet.
  Json clusters = Json{{"clusters", Json::array({{{"id", "seat"}, {"anchor", "desk"}, {"members", {"chair"}}},
                                                 {{"id", "store"}, {"anchor", "desk"}, {"members", {"cabinet"}}}})}};
  Json both = Json::array({"cluster:seat", "cluster:store"});
  CheckResult r = CheckOne(DeskCluster(false), K("cluster_coherent", "S3", {{"targets", both}, {"radius_m", 0.5}}), clusters);
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.65, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("cabinet"));
  CheckResult seat = CheckOne(DeskCluster(false), K("cluster_coherent", "S3", {{"targets", "cluster:seat"}, {"radius_m", 0.5}}), clusters);
  EXPECT_TRUE(seat.pass());
  EXPECT_NEAR(seat.measured, 0.15, 1e-9);
}

// ------------------------------------------------------------------ sightline

Json SightScene(double blocker_height) {
  return SceneJson(Room4(), Json::array({Floor("screen_wall", 0, 0, 0.4, 0.4, blocker_height)}));
}
Json Sight(bool clear) {
  return K("sightline", "E1", {{"from", "point:[-1.5, 0]"}, {"to", "point:[1.5, 0]"}, {"clear", clear}});
}

TEST(Sightline, TallItemOnTheLineBlocksIt) {
  // The segment crosses 0.4 m of the footprint at eye height 1.575 < 2.0.
  CheckResult r = CheckOne(SightScene(2.0), Sight(true));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.4, 1e-9);
  EXPECT_NEAR(r.data["blocked_length_m"].get<double>(), 0.4, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("screen_wall"));
}

TEST(Sightline, LowItemDoesNotBlock) {
  CheckResult r = CheckOne(SightScene(1.0), Sight(true));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_THAT(r.offenders, IsEmpty());
}

TEST(Sightline, PrivacyWantsTheViewScreened) {
  CheckResult screened = CheckOne(SightScene(2.0), Sight(false));
  EXPECT_TRUE(screened.pass());
  EXPECT_EQ(screened.relation, ">=");
  EXPECT_NEAR(screened.measured, 0.4, 1e-9);
  CheckResult open = CheckOne(SightScene(1.0), Sight(false));
  EXPECT_TRUE(open.fail());
  EXPECT_NEAR(open.measured, 0.0, 1e-12);
  EXPECT_NEAR(open.margin, -0.05, 1e-12);
}

// Walls screen a view: in an L-shaped floor (the 4 x 4 room without its
// x > 0, z > 0 quarter) a line across the missing quarter runs 0.707 m
// through walls, whatever stands on the floor.
TEST(Sightline, WallsScreenAViewAcrossTheMissingQuarterOfAnLShape) {
  Json rs = Room4();
  rs.push_back({{"name", "floor"}, {"polygon", {{-2, -2}, {2, -2}, {2, 0}, {0, 0}, {0, 2}, {-2, 2}}}});
  Json scene = SceneJson(rs, Json::array({Floor("stool", -1.5, -1.5, 0.4, 0.4, 0.45)}));
  auto sight = [](bool clear) {
    return K("sightline", "A2", {{"from", "point:[1.5, -1]"}, {"to", "point:[-1, 1.5]"}, {"clear", clear}});
  };
  CheckResult blocked = CheckOne(scene, sight(true));
  EXPECT_TRUE(blocked.fail());
  EXPECT_NEAR(blocked.data["through_walls_m"].get<double>(), 0.2 * std::hypot(2.5, 2.5), 1e-9);
  EXPECT_THAT(blocked.offenders, ElementsAre("wall"));
  EXPECT_TRUE(CheckOne(scene, sight(false)).pass());
  // Along the inside of the notch the view stays open.
  CheckResult open = CheckOne(scene, K("sightline", "A2", {{"from", "point:[1.5, -1]"}, {"to", "point:[-1, -1]"}, {"clear", true}}));
  EXPECT_TRUE(open.pass()) << open.detail;
  EXPECT_NEAR(open.data["through_walls_m"].get<double>(), 0.0, 1e-12);
}

// A view of a window looks past the window's own curtain (hung 1.4 m wide
// across the north window, 0.9-2.3 m up), not past a curtain elsewhere on
// the line or a wardrobe.
TEST(Sightline, AWindowsOwnCurtainDoesNotBlockTheViewOfIt) {
  Json window = OpeningEntry("window_n", "window", 0, -2.05, 1.0, 0.9, 2.1, 180);
  Json curtain = With(Placed("wall", "curtain", 0, 1.6, -1.95, 1.4, 1.4, 0.1), "category", "curtain");
  Json view = K("sightline", "A2", {{"from", "point:[0, 1.5]"}, {"to", "window:window_n"}, {"clear", true}});
  CheckResult r = CheckOne(SceneJson(Room4(Json::array({window})), Json::array({curtain})), view);
  EXPECT_TRUE(r.pass()) << r.detail;
  // The same curtain hung as a screen mid-room blocks; so does a wardrobe at the window.
  Json screen = With(Placed("floor", "curtain", 0, 1.0, 0, 1.4, 2.0, 0.1), "category", "curtain");
  EXPECT_TRUE(CheckOne(SceneJson(Room4(Json::array({window})), Json::array({screen})), view).fail());
  Json wardrobe = Floor("wardrobe", 0, -1.7, 1.0, 0.6, 2.0);
  CheckResult w = CheckOne(SceneJson(Room4(Json::array({window})), Json::array({curtain, wardrobe})), view);
  EXPECT_TRUE(w.fail());
  EXPECT_THAT(w.offenders, ElementsAre("wardrobe"));
}

// ------------------------------------------------------------- clearance_zone

Json DeskWith(const Json& other) {
  // Desk x [-0.6, 0.6], z [-2, -1.4], facing south: its front box (0.9 deep)
  // is x [-0.6, 0.6], z [-1.4, -0.5].
  Json f = Json::array({Floor("desk", 0, -1.7, 1.2, 0.6, 0.75)});
  if (!other.is_null()) f.push_back(other);
  return SceneJson(Room4(), f);
}
Json Pullout(Json extra = Json::object()) {
  Json j = K("clearance_zone", "E2", {{"targets", "desk"}, {"side", "front"}, {"depth_m", 0.9}});
  for (auto& [k, v] : extra.items()) j[k] = v;
  return j;
}

TEST(ClearanceZone, FreeFrontPasses) {
  CheckResult r = CheckOne(DeskWith(Floor("ottoman", 1.2, 0, 0.5, 0.5, 0.4)), Pullout());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  ASSERT_EQ(r.data["zones"].size(), 1u);
  // The box's corners: x +-0.6, z -1.4 and -0.5.
  for (const auto& p : r.data["zones"][0]["box"]) {
    EXPECT_NEAR(std::fabs(p[0].get<double>()), 0.6, 1e-9);
    double z = p[1].get<double>();
    EXPECT_TRUE(std::fabs(z + 1.4) < 1e-9 || std::fabs(z + 0.5) < 1e-9) << z;
  }
}

TEST(ClearanceZone, OttomanInThePulloutFails) {
  // Ottoman x [0.3, 0.8], z [-0.85, -0.35]: 0.3 along x, 0.35 along z.
  CheckResult r = CheckOne(DeskWith(Floor("ottoman", 0.55, -0.6, 0.5, 0.5, 0.4)), Pullout());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.3, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("ottoman"));
  // Allowed (the chair that belongs there), it passes.
  EXPECT_TRUE(CheckOne(DeskWith(Floor("ottoman", 0.55, -0.6, 0.5, 0.5, 0.4)), Pullout({{"allow", "ottoman"}})).pass());
  // A narrower box (0.5 wide: x [-0.25, 0.25]) misses it.
  EXPECT_TRUE(CheckOne(DeskWith(Floor("ottoman", 0.55, -0.6, 0.5, 0.5, 0.4)), Pullout({{"width_m", 0.5}})).pass());
}

TEST(ClearanceZone, BoxThroughTheWallNamesTheWall) {
  // The back box of a desk against the north wall lies wholly outside: 0.3 m.
  CheckResult r = CheckOne(DeskWith(Json()), Pullout({{"side", "back"}, {"depth_m", 0.3}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.3, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("wall"));
}

TEST(ClearanceZone, SidesFollowTheItemsFrame) {
  // A bed facing east (90) at the origin, 1.6 wide (along z), 2.0 deep
  // (along x). Its right (local +X) is the right of a person standing east
  // of it looking west: north (-z). A nightstand south of the bed is on its
  // left side.
  Json bed = Floor("bed", 0, 0, 1.6, 2.0, 0.5, 90);           // x [-1, 1], z [-0.8, 0.8]
  Json stand = Floor("nightstand", 0.6, 1.0, 0.4, 0.4, 0.5);  // z [0.8, 1.2]: 0.4 into a 0.6 box
  Json scene = SceneJson(Room4(), Json::array({bed, stand}));
  CheckResult left = CheckOne(scene, K("clearance_zone", "E2", {{"targets", "bed"}, {"side", "left"}, {"depth_m", 0.6}}));
  EXPECT_TRUE(left.fail());
  EXPECT_NEAR(left.measured, 0.4, 1e-9);
  EXPECT_THAT(left.offenders, ElementsAre("nightstand"));
  CheckResult right = CheckOne(scene, K("clearance_zone", "E2", {{"targets", "bed"}, {"side", "right"}, {"depth_m", 0.6}}));
  EXPECT_TRUE(right.pass());
  // The right box: z [-1.4, -0.8], along the bed's 2.0 m side.
  for (const auto& p : right.data["zones"][0]["box"]) {
    EXPECT_NEAR(std::fabs(p[0].get<double>()), 1.0, 1e-9);
    EXPECT_LE(p[1].get<double>(), -0.8 + 1e-9);
  }
}

// -------------------------------------------------------------- use_face_open

Json Armchair(double facing) {
  // 0.8 x 0.8 at (0, -1.5), 0.1 m off the north wall.
  return SceneJson(Room4(), Json::array({Floor("armchair", 0, -1.5, 0.8, 0.8, 0.9, facing)}));
}

TEST(UseFaceOpen, FacingTheOpenRoomPasses) {
  // The free floor within 1.5 + 0.4 m of the chair lies south of it (the
  // wall cuts the disc at z = -2), symmetric in x: its centroid is due south.
  CheckResult r = CheckOne(Armchair(180), K("use_face_open", "S2", {{"targets", "armchair"}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.0, 1e-6);
  EXPECT_EQ(r.unit, "deg");
  EXPECT_GT(r.data["items"][0]["open_centroid"][1].get<double>(), -1.5);
}

TEST(UseFaceOpen, FacingTheWallFails) {
  CheckResult r = CheckOne(Armchair(0), K("use_face_open", "S2", {{"targets", "armchair"}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 180.0, 1e-6);
  EXPECT_THAT(r.offenders, ElementsAre("armchair"));
  // Facing east: 90 deg from the open side.
  CheckResult side = CheckOne(Armchair(90), K("use_face_open", "S2", {{"targets", "armchair"}}));
  EXPECT_TRUE(side.fail());
  EXPECT_NEAR(side.measured, 90.0, 1e-6);
}

}  // namespace
}  // namespace f2s
