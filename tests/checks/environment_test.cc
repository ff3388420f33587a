// N1-N4: daylight (distance and obstruction), glare (direct and reflected),
// acoustic_separation (distance or mass between), heat_clearance (radiators
// and heat-source items).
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

// North window at x = 0: jambs (-0.5, -2) and (0.5, -2), sill 0.9.
Json NorthWindow() { return OpeningEntry("window_n", "window", 0, -2.05, 1.0, 0.9, 2.1, 180); }

// ------------------------------------------------------------------- daylight

Json DaylightScene() {
  // Desk x [0.5, 1.5], z [-0.8, -0.2], 0.75 high (below the sill): 1.2 m from
  // the jamb (0.5, -2). Bookcase x [0.1, 0.5] against the window wall, 2.0
  // high: 0.4 of the window's 1.0 m width.
  return SceneJson(Room4(Json::array({NorthWindow()})),
                   Json::array({Floor("desk", 1.0, -0.5, 1.0, 0.6, 0.75), Floor("bookcase", 0.3, -1.8, 0.4, 0.4, 2.0)}));
}

TEST(Daylight, NearAWindowWithLittleObstructionPasses) {
  CheckResult r = CheckOne(DaylightScene(), K("daylight", "N1", {{"targets", "desk"}, {"max_m", 3.0}, {"max_ratio", 0.5}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 1.2, 1e-9);
  EXPECT_NEAR(r.data["window_distance_m"].get<double>(), 1.2, 1e-9);
  EXPECT_NEAR(r.data["obstruction_ratio"].get<double>(), 0.4, 1e-9);
}

TEST(Daylight, TooFarOrTooObstructedFails) {
  CheckResult far = CheckOne(DaylightScene(), K("daylight", "N1", {{"targets", "desk"}, {"max_m", 1.0}, {"max_ratio", 0.5}}));
  EXPECT_TRUE(far.fail());
  EXPECT_NEAR(far.measured, 1.2, 1e-9);
  EXPECT_NEAR(far.margin, -0.2, 1e-9);
  EXPECT_THAT(far.offenders, ElementsAre("desk"));
  CheckResult dark = CheckOne(DaylightScene(), K("daylight", "N1", {{"targets", "desk"}, {"max_m", 3.0}, {"max_ratio", 0.3}}));
  EXPECT_TRUE(dark.fail());
  EXPECT_NEAR(dark.margin, 0.3 - 0.4, 1e-9);
  EXPECT_THAT(dark.offenders, ElementsAre("bookcase"));
}

TEST(Daylight, NoWindowFails) {
  CheckResult r = CheckOne(SceneJson(Room4(), Json::array({Floor("desk", 1.0, -0.5, 1.0, 0.6, 0.75)})),
                           K("daylight", "N1", {{"targets", "desk"}}));
  EXPECT_TRUE(r.fail());
  EXPECT_EQ(r.detail, "the room has no window");
}

// ---------------------------------------------------------------------- glare

Json GlareScene(double chair_facing, bool with_monitor) {
  Json f = Json::array({Floor("chair", 0, 0, 0.5, 0.5, 0.9, chair_facing)});
  if (with_monitor) f.push_back(Floor("monitor", 0, 1.0, 0.6, 0.2, 1.2));
  return SceneJson(Room4(Json::array({NorthWindow()})), f);
}

TEST(Glare, WindowStraightAheadFails) {
  // Facing north from (0, 0): the forward ray crosses the window.
  CheckResult r = CheckOne(GlareScene(0, false), K("glare", "N2", {{"viewer", "chair"}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_EQ(r.relation, ">=");
  EXPECT_NEAR(r.threshold, 30.0, 1e-12);
  EXPECT_THAT(r.offenders, ElementsAre("chair"));
}

TEST(Glare, WindowToTheSidePasses) {
  // Facing east: the nearer jamb (0.5, -2) is acos(0.5 / sqrt(4.25)) = 75.96 deg off.
  const double off = RadToDeg(std::acos(0.5 / std::sqrt(4.25)));
  CheckResult r = CheckOne(GlareScene(90, false), K("glare", "N2", {{"viewer", "chair"}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, off, 1e-9);
  EXPECT_NEAR(r.margin, DegToRad(off - 30), 1e-9);
}

TEST(Glare, WindowBehindReflectsInTheScreen) {
  // Facing the monitor to the south, the window behind: no direct glare
  // (180 - atan(0.5 / 2) = 165.96 deg), but the mirrored cone crosses it.
  CheckResult direct = CheckOne(GlareScene(180, false), K("glare", "N2", {{"viewer", "chair"}}));
  EXPECT_TRUE(direct.pass());
  EXPECT_NEAR(direct.measured, 180.0 - RadToDeg(std::atan(0.25)), 1e-9);
  CheckResult reflected = CheckOne(GlareScene(180, true), K("glare", "N2", {{"viewer", "chair"}, {"screen", "monitor"}}));
  EXPECT_TRUE(reflected.fail());
  EXPECT_NEAR(reflected.measured, 0.0, 1e-12);
  EXPECT_THAT(reflected.offenders, ElementsAre("chair"));
  EXPECT_NE(reflected.detail.find("reflects"), std::string::npos) << reflected.detail;
}

TEST(Glare, OnlyTheViewersWithGlareOffend) {
  // Two viewers: the first faces the window, the second (listed after it)
  // faces east, 76 deg off it: only the first is named.
  Json scene = SceneJson(Room4(Json::array({NorthWindow()})),
                         Json::array({Floor("chair", 0, 0, 0.5, 0.5, 0.9, 0), Floor("stool", 0, 1.0, 0.4, 0.4, 0.45, 90)}));
  CheckResult r = CheckOne(scene, K("glare", "N2", {{"viewer", {"chair", "stool"}}}));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, 0.0, 1e-12);
  EXPECT_THAT(r.offenders, ElementsAre("chair"));
}

// -------------------------------------------------------- acoustic_separation

Json AcousticScene(bool bookcase) {
  // Bed x [-1.8, -0.2], z [-1.5, -0.5]; desk x [0.7, 1.7], z [0.9, 1.5]:
  // nearest corners (-0.2, -0.5) and (0.7, 0.9), sqrt(0.81 + 1.96) apart.
  Json f = Json::array({Floor("bed", -1.0, -1.0, 1.6, 1.0, 0.5), Floor("desk", 1.2, 1.2, 1.0, 0.6, 0.75)});
  // A 1.8 m bookcase on the centre line (-1, -1) -> (1.2, 1.2).
  if (bookcase) f.push_back(Floor("bookcase", 0.1, 0.1, 0.4, 0.4, 1.8));
  return SceneJson(Room4(), f);
}
const double kAcousticGap = std::sqrt(0.81 + 1.96);  // 1.664

TEST(AcousticSeparation, FarEnoughApartPasses) {
  CheckResult r = CheckOne(AcousticScene(false), K("acoustic_separation", "N3", {{"a", "bed"}, {"b", "desk"}, {"min_m", 1.5}}));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, kAcousticGap, 1e-9);
  EXPECT_FALSE(r.data["mass_between"].get<bool>());
}

TEST(AcousticSeparation, TooCloseFailsUnlessATallItemStandsBetween) {
  CheckResult close = CheckOne(AcousticScene(false), K("acoustic_separation", "N3", {{"a", "bed"}, {"b", "desk"}, {"min_m", 2.0}}));
  EXPECT_TRUE(close.fail());
  EXPECT_NEAR(close.measured, kAcousticGap, 1e-9);
  EXPECT_NEAR(close.margin, kAcousticGap - 2.0, 1e-9);
  EXPECT_THAT(close.offenders, UnorderedElementsAre("bed", "desk"));
  CheckResult screened = CheckOne(AcousticScene(true), K("acoustic_separation", "N3", {{"a", "bed"}, {"b", "desk"}, {"min_m", 2.0}}));
  EXPECT_TRUE(screened.pass());
  EXPECT_NEAR(screened.measured, kAcousticGap, 1e-9);
  EXPECT_NEAR(screened.margin, 0.0, 1e-12);
  EXPECT_TRUE(screened.data["mass_between"].get<bool>());
  // Not tall enough with tall_m 2.0.
  EXPECT_TRUE(CheckOne(AcousticScene(true), K("acoustic_separation", "N3", {{"a", "bed"}, {"b", "desk"}, {"min_m", 2.0}, {"tall_m", 2.0}})).fail());
}

// ------------------------------------------------------------- heat_clearance

Json Radiator() {
  // Against the north wall: footprint x [-0.5, 0.5], z [-2, -1.9], 0.05 .. 0.65 high.
  return Json{{"name", "radiator_n"}, {"type", "radiator"}, {"location", {0, 0.35, -1.95}}, {"dimensions", {1.0, 0.6, 0.1}}, {"facing", 180}};
}

TEST(HeatClearance, SofaClearOfTheRadiatorPasses) {
  // Sofa z [-1.5, -0.7]: 0.4 from the radiator, 0.1 more than the 0.3 clearance.
  CheckResult r = CheckOne(SceneJson(Room4(Json::array({Radiator()})), Json::array({Floor("sofa", 0, -1.1, 0.8, 0.8, 0.85)})),
                           K("heat_clearance", "N4", Json::object()));
  EXPECT_TRUE(r.pass());
  EXPECT_NEAR(r.measured, 0.1, 1e-9);
  EXPECT_EQ(r.relation, ">=");
}

TEST(HeatClearance, SofaAgainstTheRadiatorFails) {
  // Sofa z [-1.7, -0.9]: 0.2 from the radiator: margin -0.1.
  CheckResult r = CheckOne(SceneJson(Room4(Json::array({Radiator()})), Json::array({Floor("sofa", 0, -1.3, 0.8, 0.8, 0.85)})),
                           K("heat_clearance", "N4", Json::object()));
  EXPECT_TRUE(r.fail());
  EXPECT_NEAR(r.measured, -0.1, 1e-9);
  EXPECT_THAT(r.offenders, ElementsAre("sofa"));
}

TEST(HeatClearance, TargetsAwayFromHeatSourceItems) {
  // A stove x [1.2, 1.8], z [1.2, 1.8]; an armchair x [0.1, 0.9] is 0.3 from
  // it (min_m 0.9: margin -0.6); at x [-0.8, 0] it is 1.2 away (margin 0.3).
  auto scene = [](double chair_x) {
    return SceneJson(Room4(), Json::array({Floor("stove", 1.5, 1.5, 0.6, 0.6, 0.9), Floor("armchair", chair_x, 1.5, 0.8, 0.8, 0.9)}));
  };
  CheckResult fail = CheckOne(scene(0.5), K("heat_clearance", "N4", {{"targets", "armchair"}}));
  EXPECT_TRUE(fail.fail());
  EXPECT_NEAR(fail.measured, -0.6, 1e-9);
  EXPECT_THAT(fail.offenders, ElementsAre("armchair"));
  CheckResult pass = CheckOne(scene(-0.4), K("heat_clearance", "N4", {{"targets", "armchair"}}));
  EXPECT_TRUE(pass.pass());
  EXPECT_NEAR(pass.measured, 0.3, 1e-9);
}

}  // namespace
}  // namespace f2s
