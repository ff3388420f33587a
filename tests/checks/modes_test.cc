// Modes (A4): item states change footprints per mode, per-mode poses for the
// items a mode moves, and whole evaluations over every mode. The scene is
// tests/fixtures/checks/sofa_bed.scene.json (numbers in its _comment).
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;

Case Fixture(const std::string& constraints) {
  Case c;
  const std::string scene = FixturePath("checks/sofa_bed.scene.json");
  c.scene = LoadScene(scene);
  c.room = BuildRoom(c.scene, scene);
  c.set = LoadConstraints(FixturePath("checks/" + constraints));
  BindToScene(&c.set, c.scene);
  return c;
}

const CheckResult* Find(const Evaluation& e, const std::string& id, const std::string& mode) {
  for (const auto& r : e.results)
    if (r.id == id && r.mode == mode) return &r;
  return nullptr;
}

TEST(Modes, StatesAndPosesInTheLayout) {
  Case c = Fixture("sofa_bed.constraints.json");
  const Mode& day = *c.set.FindMode("day");
  const Mode& night = *c.set.FindMode("night");
  int bed = c.scene.ItemIndex("sofa_bed"), table = c.scene.ItemIndex("coffee_table");
  ModeLayout d = BuildModeLayout(c.scene, day), n = BuildModeLayout(c.scene, night);
  // Folded: centre (0, -1.55), 2.0 x 0.9, 0.85 high.
  EXPECT_NEAR(d.items[bed].box.pose.z, -1.55, 1e-12);
  EXPECT_NEAR(d.items[bed].box.half_d, 0.45, 1e-12);
  EXPECT_NEAR(d.items[bed].top, 0.85, 1e-12);
  // Deployed: offset 0.6 m along its front (south), 2.1 deep, 0.45 high, on the floor.
  EXPECT_NEAR(n.items[bed].box.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(n.items[bed].box.pose.z, -0.95, 1e-12);
  EXPECT_NEAR(n.items[bed].box.half_d, 1.05, 1e-12);
  EXPECT_NEAR(n.items[bed].bottom, 0.0, 1e-12);
  EXPECT_NEAR(n.items[bed].top, 0.45, 1e-12);
  // The coffee table: its own pose at night (the mode moves it), the base pose by day.
  EXPECT_FALSE(ModeMovesItem(day, "coffee_table"));
  EXPECT_TRUE(ModeMovesItem(night, "coffee_table"));
  EXPECT_NEAR(d.items[table].box.pose.x, 0.0, 1e-12);
  EXPECT_NEAR(d.items[table].box.pose.z, -0.5, 1e-12);
  EXPECT_NEAR(d.items[table].facing, 180, 1e-12);
  EXPECT_NEAR(n.items[table].box.pose.x, 2.2, 1e-12);
  EXPECT_NEAR(n.items[table].box.pose.z, 1.5, 1e-12);
  EXPECT_NEAR(n.items[table].facing, 90, 1e-12);
  // Facing east, its 1.0 m width runs along z: z in [1.0, 2.0].
  auto corners = n.items[table].box.Corners();
  double zmin = 1e9, zmax = -1e9;
  for (const auto& p : corners) { zmin = std::min(zmin, p.y()); zmax = std::max(zmax, p.y()); }
  EXPECT_NEAR(zmin, 1.0, 1e-12);
  EXPECT_NEAR(zmax, 2.0, 1e-12);
}

TEST(Modes, DeployedSofaBedBlocksTheRouteThatIsClearByDay) {
  Case c = Fixture("sofa_bed.constraints.json");
  Evaluation e = Evaluate(c.scene, c.room, c.set);
  const CheckResult* day = Find(e, "E1-route", "day");
  const CheckResult* night = Find(e, "E1-route", "night");
  ASSERT_TRUE(day && night);
  // Day: the table (z <= -0.25) and the wardrobe (z >= 0.8) leave 1.05 m.
  EXPECT_TRUE(day->pass()) << day->detail;
  EXPECT_NEAR(day->data["max_width_m"].get<double>(), 1.05, 2e-3);
  EXPECT_THAT(day->offenders, IsEmpty());
  EXPECT_FALSE(day->data["path"].empty());
  // Night: the deployed bed reaches z = 0.1: 0.70 m to the wardrobe.
  EXPECT_TRUE(night->fail());
  EXPECT_NEAR(night->measured, 0.70, 2e-3);
  EXPECT_NEAR(night->data["max_width_m"].get<double>(), 0.70, 2e-3);
  EXPECT_NEAR(night->data["bottleneck"][1].get<double>(), 0.45, 1e-6);
  EXPECT_THAT(night->offenders, UnorderedElementsAre("sofa_bed", "wardrobe"));
  EXPECT_TRUE(night->data["path"].empty());
  // The moved table no longer overlaps the deployed bed; T1 holds in both modes.
  EXPECT_TRUE(Find(e, "S1-overlap", "night")->pass());
  EXPECT_TRUE(e.t1_all_pass());
  // The deployed bed is 2.0 x 2.1 = 4.2 m2 of 24 m2: 17.5 %; folded 7.5 %.
  EXPECT_NEAR(Find(e, "S4-bed-size", "day")->measured, 7.5, 1e-9);
  EXPECT_NEAR(Find(e, "S4-bed-size", "night")->measured, 17.5, 1e-9);
  EXPECT_TRUE(Find(e, "S4-bed-size", "night")->fail());
  // A constraint limited to one mode runs only there.
  EXPECT_NE(Find(e, "E1-door-route", "day"), nullptr);
  EXPECT_EQ(Find(e, "E1-door-route", "night"), nullptr);
  // Tiers: T1 4/4; T2 passes E1-route, E1-door-route, S4 by day, fails
  // E1-route and S4 at night, skips the judged check twice.
  EXPECT_EQ(e.tiers[1].passed, 4);
  EXPECT_EQ(e.tiers[1].failed, 0);
  EXPECT_EQ(e.tiers[2].passed, 3);
  EXPECT_EQ(e.tiers[2].failed, 2);
  EXPECT_EQ(e.tiers[2].skipped, 2);
  EXPECT_EQ(e.numeric_total(), 9);
  EXPECT_EQ(e.numeric_passed(), 7);
  EXPECT_EQ(e.failures_by_tier()[2], 2);
  // The solver's objective: T2 violations 0.914 - 0.701 (the failing path's
  // measured is capped 1 mm under its threshold, here the 0.70 passage) + 2.5 %.
  EXPECT_NEAR(e.violation_by_tier()[2], (0.914 - night->measured) + 2.5, 1e-9);
}

TEST(Modes, OnlyModeEvaluatesOneMode) {
  Case c = Fixture("sofa_bed.constraints.json");
  EvaluateOptions opt;
  opt.only_mode = "night";
  Evaluation e = Evaluate(c.scene, c.room, c.set, opt);
  for (const auto& r : e.results) EXPECT_EQ(r.mode, "night") << r.id;
  EXPECT_EQ(e.results.size(), 5u);  // every constraint but the day-only one
}

TEST(Modes, PosesAreIgnoredUnlessTheModeMovesTheItem) {
  // overlap.constraints.json: the night mode deploys the bed without moving
  // the table. Table z [-0.75, -0.25] inside the bed's z [-2, 0.1]: SAT depth
  // along z = 0.25 + 1.05 - |(-0.5) - (-0.95)| = 0.85.
  Case c = Fixture("overlap.constraints.json");
  Evaluation e = Evaluate(c.scene, c.room, c.set);
  const CheckResult* night = Find(e, "S1-overlap", "night");
  ASSERT_NE(night, nullptr);
  EXPECT_TRUE(night->fail());
  EXPECT_NEAR(night->measured, 0.85, 1e-9);
  EXPECT_THAT(night->offenders, UnorderedElementsAre("sofa_bed", "coffee_table"));
  EXPECT_NEAR(night->data["pairs"][0]["overlap_ratio"].get<double>(), 1.0, 1e-9);  // the table wholly under the bed
  EXPECT_TRUE(Find(e, "S1-overlap", "day")->pass());
  EXPECT_FALSE(e.t1_all_pass());
}

TEST(Modes, MovesWithoutAPoseKeepTheBasePose) {
  // A mode that lists the wardrobe under moves but the wardrobe has no pose for it.
  Json scene = ReadJsonFile(FixturePath("checks/sofa_bed.scene.json"));
  Json doc = Doc(Json::array({{{"id", "S1-overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}}}),
                 {{"modes", Json::array({{{"id", "tidy"}, {"moves", {"wardrobe"}}}})}});
  Case c = Load(scene, doc);
  ModeLayout l = BuildModeLayout(c.scene, c.set.modes[0]);
  int w = c.scene.ItemIndex("wardrobe");
  EXPECT_NEAR(l.items[w].box.pose.z, 1.4, 1e-12);
  EXPECT_NEAR(l.items[w].facing, 0, 1e-12);
}

}  // namespace
}  // namespace f2s
