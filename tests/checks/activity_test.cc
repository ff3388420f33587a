// A1, A3, E3, E4: zone_free (lattice witness and the exact CGAL
// construction), zone_separation, workflow, reach, body_fit, viewing.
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

// ------------------------------------------------------------------ zone_free

// A 2.0 x 1.5 m room (x [-1, 1], z [-0.75, 0.75]) with a 1.2 x 0.6 desk
// against the north wall (z [-0.75, -0.15]): the free band in front of it is
// 2.0 wide and 0.9 deep; beside the desk only 0.4 m strips remain.
Json SmallStudy() {
  return SceneJson(RectRoomStructure(2.0, 1.5, 0.1), Json::array({Floor("desk", 0, -0.45, 1.2, 0.6, 0.75)}));
}
Json ZoneFile(double w, double d) {
  return Json{{"clusters", Json::array({{{"id", "work"}, {"anchor", "desk"}}})},
              {"zones", Json::array({{{"id", "desk_area"}, {"cluster", "work"}, {"size_m", {w, d}}, {"max_distance_m", 0.5}}})}};
}
Json ZoneFree() { return K("zone_free", "A1", {{"targets", "zone:desk_area"}}); }

// The reported rectangle lies in the floor and off the desk.
void ExpectRectangleFree(const CheckResult& r, double w, double d) {
  ASSERT_TRUE(r.data.contains("rectangle"));
  Box b{PoseFromFacing(0, 0, 180), 0.5 * w, 0.5 * d};
  b.pose.x = r.data["rectangle"]["center"][0].get<double>();
  b.pose.z = r.data["rectangle"]["center"][1].get<double>();
  b.pose.phi = -DegToRad(r.data["rectangle"]["angle_deg"].get<double>());
  Polygon floor({{-1, -0.75}, {1, -0.75}, {1, 0.75}, {-1, 0.75}});
  EXPECT_LE(BoxOutsideDepth(b, floor), 1e-9);
  Box desk{PoseFromFacing(0, -0.45, 180), 0.6, 0.3};
  EXPECT_LE(BoxBoxPenetration(b, desk), 1e-9);
}

TEST(ZoneFree, RectangleFitsInFrontOfTheDesk) {
  // 1.0 x 0.8 fits the 0.9 m band; the 10 cm lattice finds a witness.
  CheckResult r = CheckOne(SmallStudy(), ZoneFree(), ZoneFile(1.0, 0.8));
  EXPECT_TRUE(r.pass()) << r.detail;
  EXPECT_NEAR(r.measured, 1.0, 1e-12);
  EXPECT_EQ(r.unit, "found");
  EXPECT_FALSE(r.data.contains("feasible_centre_area_m2"));  // a witness: area not measured
  ExpectRectangleFree(r, 1.0, 0.8);
}

TEST(ZoneFree, TightFitFoundByTheExactConstruction) {
  // 1.0 x 0.85: feasible centres |x| <= 0.5, z in [-0.15 + 0.425, 0.75 - 0.425]
  // = [0.275, 0.325]. The lattice around the desk's centre (z = -0.45 + k 0.1)
  // has no row there, so the exact Minkowski/Boolean construction decides:
  // feasible area 1.0 x 0.05.
  CheckResult r = CheckOne(SmallStudy(), ZoneFree(), ZoneFile(1.0, 0.85));
  EXPECT_TRUE(r.pass()) << r.detail;
  ASSERT_TRUE(r.data.contains("feasible_centre_area_m2"));
  EXPECT_NEAR(r.data["feasible_centre_area_m2"].get<double>(), 0.05, 1e-9);
  ExpectRectangleFree(r, 1.0, 0.85);
}

TEST(ZoneFree, NoRoomForASquareMetre) {
  // 1.0 x 1.0 needs 1.0 m of depth either way round; the band has 0.9.
  CheckResult r = CheckOne(SmallStudy(), ZoneFree(), ZoneFile(1.0, 1.0));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_LT(r.margin, 0.0);
  EXPECT_THAT(r.offenders, ElementsAre("desk"));
  EXPECT_NEAR(r.data["feasible_centre_area_m2"].get<double>(), 0.0, 1e-12);
  EXPECT_FALSE(r.data.contains("rectangle"));
}

// ------------------------------------------------------------ zone_separation

Json TwoZones(double min_m) {
  return K("zone_separation", "A1", {{"a", "zone:study"}, {"b", "zone:sleep"}, {"min_m", min_m}});
}
// study: desk x [-1.7, -0.7], z [-1.75, -1.25] and chair x [-0.7, -0.2],
// z [-1.15, -0.65]; sleep: bed x [0.7, 1.7], z [-1, 1]. The hulls' nearest
// points: the chair's east face x = -0.2 and the bed's west face x = 0.7.
Json TwoZonesScene() {
  return SceneJson(Room4(), Json::array({Floor("desk", -1.2, -1.5, 1.0, 0.5, 0.75), Floor("chair", -0.45, -0.9, 0.5, 0.5, 0.9),
                                         Floor("bed", 1.2, 0, 1.0, 2.0, 0.5)}));
}
Json TwoZonesFile() {
  return Json{{"clusters", Json::array({{{"id", "study_c"}, {"anchor", "desk"}, {"members", {"chair"}}}, {{"id", "sleep_c"}, {"anchor", "bed"}}})},
              {"zones", Json::array({{{"id", "study"}, {"cluster", "study_c"}}, {{"id", "sleep"}, {"cluster", "sleep_c"}}})}};
}

TEST(ZoneSeparation, HullsFarEnoughApartPass) {
  CheckResult r = CheckOne(TwoZonesScene(), TwoZones(0.8), TwoZonesFile());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.9, 1e-9);
  EXPECT_EQ(r.relation, ">=");
}

TEST(ZoneSeparation, TooCloseNamesBothAnchors) {
  CheckResult r = CheckOne(TwoZonesScene(), TwoZones(1.0), TwoZonesFile());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.9, 1e-9);
  EXPECT_NEAR(r.margin, -0.1, 1e-9);
  EXPECT_THAT(r.offenders, UnorderedElementsAre("desk", "bed"));
}

// ------------------------------------------------------------------- workflow

Json WorkflowScene() {
  // Door in the south wall at x = 1 (approach point 0.5 m in: (1, 1.5));
  // desk facing south, front-face midpoint (0, -1.4); bed facing west at
  // (1.4, 0), 1.0 deep: front-face midpoint (0.9, 0).
  return SceneJson(Room4(Json::array({OpeningEntry("door_main", "door", 1, 2.05, 0.9, 0, 2.1, 0)})),
                   Json::array({Floor("desk", 0, -1.7, 1.2, 0.6, 0.75), Floor("bed", 1.4, 0, 1.6, 1.0, 0.5, 270)}));
}
const double kWorkflowLength = std::hypot(1.0, 2.9) + std::hypot(0.9, 1.4);  // 3.068 + 1.664 = 4.732

TEST(Workflow, SequenceLengthWithinTheLimitPasses) {
  CheckResult r = CheckOne(WorkflowScene(), K("workflow", "A3", {{"sequence", {"door:door_main", "desk", "bed"}}, {"max_length_m", 5.0}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, kWorkflowLength, 1e-9);
  ASSERT_EQ(r.data["points"].size(), 3u);
  EXPECT_NEAR(r.data["points"][0][0].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(r.data["points"][0][1].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(r.data["points"][2][0].get<double>(), 0.9, 1e-9);
}

TEST(Workflow, TooLongFailsAndActivitySequencesWork) {
  Json extra = {{"activities", Json::array({{{"id", "routine"}, {"sequence", {"door:door_main", "desk", "bed"}}}})}};
  CheckResult r = CheckOne(WorkflowScene(), K("workflow", "A3", {{"activity", "routine"}, {"max_length_m", 4.5}}), extra);
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, kWorkflowLength, 1e-9);
  EXPECT_NEAR(r.margin, 4.5 - kWorkflowLength, 1e-9);
  EXPECT_THAT(r.offenders, IsEmpty());  // a length has no single culprit
  // Without a limit the length is reported to be minimized.
  CheckResult open = CheckOne(WorkflowScene(), K("workflow", "A3", {{"activity", "routine"}}), extra);
  EXPECT_TRUE(open.pass());
  EXPECT_EQ(open.relation, "min");
  EXPECT_NEAR(open.measured, kWorkflowLength, 1e-9);
}

// ---------------------------------------------------------------------- reach

Json ShelfScene(double bottom, double top) {
  return SceneJson(Room4(), Json::array({Placed("wall", "shelf", 0, 0.5 * (bottom + top), -1.85, 1.0, top - bottom, 0.3)}));
}
Json People() {
  return Json{{"personas", Json::array({{{"id", "owner"}}, {{"id", "rider"}, {"mobility", "wheelchair"}}})}};
}

TEST(Reach, ShelfWithinTheAdultRangePasses) {
  // Adult reach: 0.305 .. 1.829 m. Top 1.6: 0.229 to spare.
  CheckResult r = CheckOne(ShelfScene(1.3, 1.6), K("reach", "E3", {{"targets", "shelf"}, {"persona", "owner"}}), People());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 1.6, 1e-9);
  EXPECT_NEAR(r.threshold, 1.829, 1e-9);
  EXPECT_NEAR(r.margin, 0.229, 1e-9);
}

TEST(Reach, TooHighForTheAdultOrTheWheelchairUser) {
  CheckResult adult = CheckOne(ShelfScene(1.7, 2.0), K("reach", "E3", {{"targets", "shelf"}, {"persona", "owner"}}), People());
  EXPECT_TRUE(adult.fail());
  EXPECT_NEAR(adult.measured, 2.0, 1e-9);
  EXPECT_NEAR(adult.margin, 1.829 - 2.0, 1e-9);
  EXPECT_THAT(adult.offenders, ElementsAre("shelf"));
  // ADA side reach 48" = 1.219: the 1.6 shelf fails for the rider, and
  // persona:* takes the most demanding of both.
  CheckResult rider = CheckOne(ShelfScene(1.3, 1.6), K("reach", "E3", {{"targets", "shelf"}, {"persona", "rider"}}), People());
  EXPECT_TRUE(rider.fail());
  EXPECT_NEAR(rider.margin, 1.219 - 1.6, 1e-9);
  CheckResult any = CheckOne(ShelfScene(1.3, 1.6), K("reach", "E3", {{"targets", "shelf"}}), People());
  EXPECT_TRUE(any.fail());
  EXPECT_NEAR(any.threshold, 1.219, 1e-9);
}

TEST(Reach, BottomRange) {
  // A low drawer unit at 0.2: below the adult's 0.305 low reach.
  CheckResult r = CheckOne(ShelfScene(0.2, 0.6), K("reach", "E3", {{"targets", "shelf"}, {"persona", "owner"}, {"range", "bottom"}}), People());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.2, 1e-9);
  EXPECT_NEAR(r.threshold, 0.305, 1e-9);
  EXPECT_NEAR(r.margin, 0.2 - 0.305, 1e-9);
  EXPECT_TRUE(CheckOne(ShelfScene(0.4, 0.6), K("reach", "E3", {{"targets", "shelf"}, {"persona", "owner"}, {"range", "both"}}), People()).pass());
}

// ------------------------------------------------------------------- body_fit

Json SeatAndDesk(double desk_height) {
  return SceneJson(Room4(), Json::array({Floor("desk", 0, -1.6, 1.2, 0.6, desk_height), Floor("chair", 0, -0.9, 0.5, 0.5, 0.9, 0),
                                         Floor("lamp", 1.5, 1.5, 0.3, 0.3, 1.5)}));
}

TEST(BodyFit, SeatAndSurfaceInRangePass) {
  // Adult seat 0.406 .. 0.483 (0.43: margin 0.024); surface 0.711 .. 0.762
  // (desk top 0.74: margin 0.022, the worse one).
  CheckResult r = CheckOne(SeatAndDesk(0.74), K("body_fit", "E4", {{"targets", {"desk", "chair", "lamp"}}, {"persona", "owner"}, {"seat_height_m", 0.43}}), People());
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.74, 1e-9);
  EXPECT_NEAR(r.threshold, 0.711, 1e-9);
  EXPECT_NEAR(r.threshold_hi, 0.762, 1e-9);
  EXPECT_EQ(r.data["items"].size(), 2u);  // the lamp is neither
  // For both personas (persona:*) the seat ranges intersect to
  // [0.432, 0.483]: the 0.43 seat is now the worst, 2 mm low, inside the 1 cm tolerance.
  CheckResult both = CheckOne(SeatAndDesk(0.74), K("body_fit", "E4", {{"targets", {"desk", "chair"}}, {"seat_height_m", 0.43}}), People());
  EXPECT_TRUE(both.pass());
  EXPECT_NEAR(both.measured, 0.43, 1e-9);
  EXPECT_NEAR(both.threshold, 0.432, 1e-9);
  EXPECT_NEAR(both.margin, -0.002, 1e-9);
}

TEST(BodyFit, DeskTooHighFails) {
  // persona:* over owner and rider intersects the surface ranges:
  // [max(0.711, 0.711), min(0.762, 0.864)].
  CheckResult r = CheckOne(SeatAndDesk(0.9), K("body_fit", "E4", {{"targets", {"desk", "chair"}}, {"seat_height_m", 0.45}}), People());
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.9, 1e-9);
  EXPECT_NEAR(r.threshold_hi, 0.762, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("desk"));
}

// Undeclared seat heights come from the box: half a chair's height (at most
// 0.47), a stool's top.
TEST(BodyFit, SeatHeightsAreEstimatedFromTheBox) {
  Json scene = SceneJson(Room4(), Json::array({With(Floor("kid_chair", 0, 0, 0.4, 0.4, 0.56, 0), "category", "chair"),
                                               With(Floor("step_stool", 1, 0, 0.4, 0.4, 0.3, 0), "category", "chair"),
                                               With(Floor("armchair", -1, 0, 0.8, 0.8, 1.1, 0), "category", "chair")}));
  CheckResult r = CheckOne(scene, K("body_fit", "E4", {{"targets", {"kid_chair", "step_stool", "armchair"}}, {"persona", "owner"}}),
                           People());
  ASSERT_EQ(r.data["items"].size(), 3u);
  EXPECT_NEAR(r.data["items"][0]["height_m"].get<double>(), 0.28, 1e-9);
  EXPECT_NEAR(r.data["items"][1]["height_m"].get<double>(), 0.3, 1e-9);
  EXPECT_NEAR(r.data["items"][2]["height_m"].get<double>(), 0.47, 1e-9);
  EXPECT_EQ(r.data["items"][0]["source"], "estimated");
  // The adult range 0.406 .. 0.483: the armchair fits, the child's seat and the stool do not.
  EXPECT_THAT(r.offenders, UnorderedElementsAre("kid_chair", "step_stool"));
}

TEST(BodyFit, NothingToFitIsSkipped) {
  CheckResult r = CheckOne(SeatAndDesk(0.74), K("body_fit", "E4", {{"targets", "lamp"}}), People());
  EXPECT_EQ(r.status, CheckStatus::kSkipped);
}

// -------------------------------------------------------------------- viewing

Json TvScene(double sofa_x, double sofa_z) {
  // The tv faces south from (0, -1.8).
  return SceneJson(Room4(), Json::array({Floor("tv", 0, -1.8, 1.2, 0.1, 1.2), Floor("sofa", sofa_x, sofa_z, 1.6, 0.8, 0.85, 0)}));
}
Json Viewing(double max_m, double angle = 30) {
  return K("viewing", "E4", {{"screen", "tv"}, {"viewer", "sofa"}, {"min_m", 1.5}, {"max_m", max_m}, {"angle_deg", angle}});
}

TEST(Viewing, DistanceInRangeOnAxisPasses) {
  CheckResult r = CheckOne(TvScene(0, 1.0), Viewing(3.0));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 2.8, 1e-9);  // centre to centre
  EXPECT_NEAR(r.data["off_axis_deg"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(r.margin, 0.2, 1e-9);
}

TEST(Viewing, TooFarOrTooFarOffAxisFails) {
  CheckResult far = CheckOne(TvScene(0, 1.0), Viewing(2.5));
  EXPECT_TRUE(far.fail());
  EXPECT_NEAR(far.measured, 2.8, 1e-9);
  EXPECT_NEAR(far.margin, -0.3, 1e-9);
  EXPECT_THAT(far.offenders, ElementsAre("tv"));
  // Viewer at (1, 0.2): (1, 2) from the screen, sqrt(5) away, atan(1/2) = 26.57 deg off axis.
  const double off = RadToDeg(std::atan2(1.0, 2.0));
  CheckResult ok = CheckOne(TvScene(1.0, 0.2), Viewing(3.0, 30));
  EXPECT_TRUE(ok.pass());
  EXPECT_NEAR(ok.measured, std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(ok.data["off_axis_deg"].get<double>(), off, 1e-9);
  CheckResult side = CheckOne(TvScene(1.0, 0.2), Viewing(3.0, 20));
  EXPECT_TRUE(side.fail());
  // The distance is fine, the angle fails: the angle is the measured value.
  EXPECT_NEAR(side.measured, off, 1e-9);
  EXPECT_EQ(side.unit, "deg");
  EXPECT_EQ(side.relation, "<=");
  EXPECT_NEAR(side.threshold, 20.0, 1e-12);
  EXPECT_NEAR(side.data["distance_m"].get<double>(), std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(side.margin, DegToRad(20 - off), 1e-9);
  EXPECT_THAT(side.offenders, ElementsAre("tv"));
}

}  // namespace
}  // namespace f2s
