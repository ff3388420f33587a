// The repair loop does what the paper says: constraints in tier order, each
// checked exactly in each of its modes; a move that breaks an already
// satisfied higher-priority constraint is undone and the constraint skipped;
// a move that makes the violation worse is undone; T1 is re-checked at the
// end in every mode; the caps hold; moves are validated and applied to the
// right pose.
#include <gtest/gtest.h>

#include <cmath>

#include "checks/evaluate.h"
#include "tests/repair/repair_support.h"

namespace f2s {
namespace {

using testing::FindOutcome;
using testing::FindResult;
using testing::ListPolicy;
using testing::MakeRepairCase;
using testing::Move;

std::string Source(const std::string& rel) {
  const char* dir = std::getenv("F2S_SOURCE_DIR");
  return (dir ? std::string(dir) + "/" : std::string()) + rel;
}

Json OverlapAndNear() {
  return Json::array({
      {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
      {{"id", "chair-desk"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "chair"}, {"b", "desk"}, {"max_m", 0.5}},
  });
}

// desk | cabinet | chair in a row: the chair cannot reach the desk without
// passing through the cabinet.
testing::RepairCase RowCase() {
  return MakeRepairCase(4.0, 3.0,
                        {{"desk", -0.9, -1.0, 1.2, 0.6, 180}, {"cabinet", 0.2, -1.0, 0.6, 0.6, 180},
                         {"chair", 1.1, -1.0, 0.5, 0.5, 270}},
                        OverlapAndNear());
}

TEST(RepairLoop, MoveBreakingASatisfiedHigherTierIsUndoneAndTheConstraintSkipped) {
  auto c = RowCase();
  ListPolicy policy({Move("chair", -1.0, 0.0), Move("chair", -0.1, 0.0)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy);
  const ConstraintOutcome* near = FindOutcome(r, "chair-desk");
  ASSERT_NE(near, nullptr);
  EXPECT_EQ(near->status, "skipped");
  EXPECT_NE(near->note.find("T1 overlap"), std::string::npos) << near->note;
  ASSERT_EQ(r.steps.size(), 1u) << "the paper skips the constraint: no second proposal";
  EXPECT_EQ(r.steps[0].attempt.outcome, AttemptOutcome::kBroke);
  EXPECT_EQ(policy.seen.size(), 1u);
  // Undone: the chair is where it was.
  EXPECT_DOUBLE_EQ(r.scene.FindItem("chair")->location.x(), 1.1);
  EXPECT_EQ(FindOutcome(r, "overlap")->status, "passed");
  EXPECT_TRUE(r.t1_recheck_pass);
  EXPECT_EQ(r.undone, 1);
  EXPECT_EQ(r.kept, 0);
  // Exact checks: overlap, near; the trial's near and overlap; overlap on the
  // current layout (to tell a new violation from an old one); the final T1 re-check.
  EXPECT_EQ(r.check_evaluations, 6);
}

TEST(RepairLoop, MoveThatPassesIsKeptAndTheConstraintRepaired) {
  auto c = RowCase();
  // Out of the row and back toward the desk's corner, clear of the cabinet.
  ListPolicy policy({Move("chair", -0.8, 0.6)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy);
  EXPECT_EQ(FindOutcome(r, "chair-desk")->status, "repaired");
  EXPECT_EQ(r.kept, 1);
  EXPECT_NEAR(r.scene.FindItem("chair")->location.x(), 0.3, 1e-12);
  EXPECT_NEAR(r.scene.FindItem("chair")->location.z(), -0.4, 1e-12);
  EXPECT_TRUE(FindResult(r.after, "chair-desk")->pass());
  EXPECT_TRUE(r.t1_recheck_pass);
}

TEST(RepairLoop, WorseMoveIsUndoneAndTheNextProposalSeesIt) {
  auto c = MakeRepairCase(4.0, 3.0, {{"big", 0.0, 0.0, 1.2, 1.0, 180}, {"small", 0.5, 0.0, 0.4, 0.4, 180}},
                          Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}}}));
  ListPolicy policy({Move("small", -0.2, 0.0), Move("small", 0.35, 0.0)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].attempt.outcome, AttemptOutcome::kWorse);
  EXPECT_GT(r.steps[0].attempt.violation_after, r.steps[0].attempt.violation_before);
  EXPECT_EQ(r.steps[1].attempt.outcome, AttemptOutcome::kRepaired);
  EXPECT_EQ(policy.seen, (std::vector<std::string>{"overlap@default#0", "overlap@default#1"}));
  EXPECT_NEAR(r.scene.FindItem("small")->location.x(), 0.85, 1e-12) << "the worse move was not applied";
  EXPECT_TRUE(r.t1_recheck_pass);
}

Json InsideAndSwing() {
  return Json::array({
      {{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
      {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}},
  });
}

TEST(RepairLoop, SameTierBreakIsNotProtectedAndTheFinalT1RecheckReportsIt) {
  // The cabinet stands in the door swing; the proposed move clears the swing
  // by pushing it through the south wall. Under the paper's rule only lower
  // tier numbers are protected, so the move is kept; the final T1 re-check
  // finds inside_room broken.
  auto c = MakeRepairCase(4.0, 3.0, {{"cabinet", 1.0, 1.2, 0.6, 0.4, 0}}, InsideAndSwing(), 1.0);
  ASSERT_TRUE(FindResult(Evaluate(c.scene, c.room, c.set), "in")->pass());
  ASSERT_TRUE(FindResult(Evaluate(c.scene, c.room, c.set), "swing")->fail());
  ListPolicy policy({Move("cabinet", 0.0, 0.6)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy);
  EXPECT_EQ(FindOutcome(r, "in")->status, "passed");
  EXPECT_EQ(FindOutcome(r, "swing")->status, "repaired");
  EXPECT_FALSE(r.t1_recheck_pass);
  bool in_fails = false;
  for (const auto& t : r.t1_recheck) in_fails = in_fails || (t.id == "in" && t.fail());
  EXPECT_TRUE(in_fails);
  EXPECT_FALSE(r.after.t1_all_pass());

  // Protecting every earlier satisfied constraint: the same move is undone.
  RepairOptions opt;
  opt.protect = RepairProtect::kEarlier;
  ListPolicy again({Move("cabinet", 0.0, 0.6)});
  RepairResult q = RepairLayout(c.scene, c.room, c.set, again, opt);
  EXPECT_EQ(FindOutcome(q, "swing")->status, "skipped");
  EXPECT_DOUBLE_EQ(q.scene.FindItem("cabinet")->location.z(), 1.2);
  EXPECT_FALSE(q.t1_recheck_pass) << "the swing is still blocked";
}

TEST(RepairLoop, FinalRecheckCoversEveryT1ConstraintInEveryMode) {
  Json extra = {{"modes", Json::array({{{"id", "day"}}, {{"id", "night"}}})}};
  auto c = MakeRepairCase(4.0, 3.0, {{"desk", -1.2, -1.0, 1.2, 0.6, 180}, {"cabinet", 1.0, -1.0, 0.6, 0.6, 180}},
                          Json::array({{{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                                       {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                                       {{"id", "near"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "cabinet"},
                                        {"b", "desk"}, {"max_m", 3.0}}}),
                          0.0, extra);
  auto policy = MakeScriptedPolicy();
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  ASSERT_EQ(r.t1_recheck.size(), 4u);
  std::set<std::string> seen;
  for (const auto& t : r.t1_recheck) {
    EXPECT_EQ(t.tier, 1);
    seen.insert(t.id + "@" + t.mode);
  }
  EXPECT_EQ(seen, (std::set<std::string>{"in@day", "in@night", "overlap@day", "overlap@night"}));
  EXPECT_TRUE(r.t1_recheck_pass);
  // Tier order: every T1 outcome comes before the S3 ones.
  ASSERT_GE(r.outcomes.size(), 6u);
  EXPECT_EQ(r.outcomes[0].id, "in");
  EXPECT_EQ(r.outcomes[0].mode, "day");
  EXPECT_EQ(r.outcomes[1].mode, "night");
  EXPECT_EQ(r.outcomes[4].id, "near");
}

TEST(RepairLoop, AMoveForOneModeMayNotBreakTheSameConstraintInAnother) {
  // The table has a pose of its own at night, on top of the chair; moving
  // the chair's shared pose onto the table's day spot clears the night and
  // breaks the day: that trades the violation, it does not resolve it.
  Json scene = testing::SceneJson(4.0, 3.0, {{"table", 1.0, 0.0, 0.8, 0.8, 180}, {"chair", -0.9, 0.0, 0.4, 0.4, 180}});
  scene["furniture"][0]["poses"] = {{"night", {{"location", {-1.0, 0.4, 0.0}}, {"facing", 180}}}};
  testing::RepairCase c;
  c.scene = SceneFromJson(scene, "t.scene.json");
  c.room = BuildRoom(c.scene, "t.scene.json");
  c.set = ParseConstraints(
      testing::ConstraintsJson(Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}}}),
                               {{"modes", Json::array({{{"id", "day"}}, {{"id", "night"}, {"moves", {"table"}}}})}}),
      "t.constraints.json");
  BindToScene(&c.set, c.scene);
  RepairOptions opt;
  opt.limits.max_step_m = 3.0;
  ListPolicy policy({Move("chair", 1.9, 0.0)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy, opt);
  EXPECT_EQ(FindOutcome(r, "overlap", "day")->status, "passed");
  EXPECT_EQ(FindOutcome(r, "overlap", "night")->status, "skipped");
  EXPECT_NE(FindOutcome(r, "overlap", "night")->note.find("overlap (day)"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.scene.FindItem("chair")->location.x(), -0.9);
}

TEST(RepairLoop, CapsPerConstraintAndInAll) {
  auto c = MakeRepairCase(4.0, 3.0,
                          {{"big", 0.0, 0.0, 1.2, 1.0, 180}, {"small", 0.5, 0.0, 0.4, 0.4, 180}, {"other", -1.5, -1.0, 0.4, 0.4, 180},
                           {"blocker", -0.45, 1.2, 0.5, 0.4, 0}},
                          Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                                       {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}}}));
  ASSERT_TRUE(FindResult(Evaluate(c.scene, c.room, c.set), "overlap")->fail());
  ASSERT_TRUE(FindResult(Evaluate(c.scene, c.room, c.set), "swing")->fail());
  // Moves of an uninvolved item: kept (not worse), never passing.
  std::vector<RepairMove> neutral;
  for (int k = 0; k < 10; ++k) neutral.push_back(Move("other", k % 2 ? 0.05 : -0.05, 0.0));
  {
    RepairOptions opt;
    opt.max_actions_per_constraint = 3;
    ListPolicy policy(neutral);
    RepairResult r = RepairLayout(c.scene, c.room, c.set, policy, opt);
    EXPECT_EQ(FindOutcome(r, "overlap")->status, "failed");
    EXPECT_EQ(FindOutcome(r, "overlap")->actions, 3);
    EXPECT_NE(FindOutcome(r, "overlap")->note.find("action cap"), std::string::npos);
    EXPECT_EQ(FindOutcome(r, "swing")->actions, 3);
    EXPECT_EQ(r.actions, 6);
  }
  {
    RepairOptions opt;
    opt.max_actions_per_constraint = 5;
    opt.max_total_actions = 2;
    ListPolicy policy(neutral);
    RepairResult r = RepairLayout(c.scene, c.room, c.set, policy, opt);
    EXPECT_EQ(r.actions, 2);
    EXPECT_TRUE(r.hit_total_cap);
    EXPECT_EQ(FindOutcome(r, "overlap")->status, "failed");
    EXPECT_EQ(FindOutcome(r, "swing")->status, "not_reached");
  }
}

TEST(RepairLoop, InvalidMovesAreRejectedNotApplied) {
  auto c = RowCase();
  RepairMove nan = Move("chair", std::nan(""), 0.0);
  RepairMove huge = Move("chair", -5.0, 0.0);
  ListPolicy policy({Move("sofa", 0.1, 0.0), nan, huge, Move("chair", -0.8, 0.6)});
  RepairResult r = RepairLayout(c.scene, c.room, c.set, policy);
  ASSERT_EQ(r.steps.size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r.steps[k].attempt.outcome, AttemptOutcome::kRejected) << k;
  EXPECT_NE(r.steps[0].attempt.note.find("unknown item"), std::string::npos);
  EXPECT_NE(r.steps[1].attempt.note.find("non-finite"), std::string::npos);
  EXPECT_NE(r.steps[2].attempt.note.find("exceeds the bound"), std::string::npos);
  EXPECT_EQ(r.steps[3].attempt.outcome, AttemptOutcome::kRepaired);
  EXPECT_EQ(r.rejected, 3);
}

TEST(ValidateMove, RefusesWhatCannotBeApplied) {
  auto c = RowCase();
  c.scene.FindItem("cabinet")->fixed = true;
  MoveLimits lim;
  EXPECT_EQ(ValidateMove(Move("chair", 0.2, -0.1, 15), c.scene, c.set, lim), "");
  EXPECT_NE(ValidateMove(Move("", 0.2, 0), c.scene, c.set, lim), "");
  EXPECT_NE(ValidateMove(Move("nothing", 0.2, 0), c.scene, c.set, lim).find("unknown item"), std::string::npos);
  EXPECT_NE(ValidateMove(Move("cabinet", 0.2, 0), c.scene, c.set, lim).find("fixed"), std::string::npos);
  EXPECT_NE(ValidateMove(Move("chair", std::numeric_limits<double>::infinity(), 0), c.scene, c.set, lim).find("non-finite"),
            std::string::npos);
  EXPECT_NE(ValidateMove(Move("chair", 0, 0, std::nan("")), c.scene, c.set, lim).find("non-finite"), std::string::npos);
  EXPECT_NE(ValidateMove(Move("chair", 0, 1.5), c.scene, c.set, lim).find("exceeds"), std::string::npos);
  EXPECT_NE(ValidateMove(Move("chair", 0, 0, 270), c.scene, c.set, lim).find("exceeds"), std::string::npos);
  EXPECT_NE(ValidateMove(Move("chair", 0, 0, 0), c.scene, c.set, lim).find("changes nothing"), std::string::npos);
  RepairMove g = Move("chair", 0.1, 0);
  g.group = {"ghost"};
  EXPECT_NE(ValidateMove(g, c.scene, c.set, lim).find("unknown group item"), std::string::npos);
  RepairMove m = Move("chair", 0.1, 0);
  m.mode = "nope";
  EXPECT_NE(ValidateMove(m, c.scene, c.set, lim).find("unknown mode"), std::string::npos);
  lim.max_step_m = 2.0;
  EXPECT_EQ(ValidateMove(Move("chair", 0, 1.5), c.scene, c.set, lim), "");
}

TEST(ApplyMove, ChildrenRideAlongAndModePosesStayApart) {
  Json scene = testing::SceneJson(4.0, 3.0, {{"desk", -1.0, -1.0, 1.2, 0.6, 180}, {"table", 1.0, 0.0, 1.0, 0.5, 180}});
  scene["furniture"].push_back({{"name", "lamp"}, {"location", {-0.7, 0.95, -1.1}}, {"dimensions", {0.2, 0.3, 0.2}},
                                {"facing", 180}, {"placement", "on:desk"}});
  scene["furniture"][1]["poses"] = {{"party", {{"location", {1.0, 0.4, 1.0}}, {"facing", 90}}}};
  Scene s = SceneFromJson(scene, "t.scene.json");
  ConstraintSet set = ParseConstraints(
      testing::ConstraintsJson(Json::array({{{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}}}),
                               {{"modes", Json::array({{{"id", "day"}}, {{"id", "party"}, {"moves", {"table"}}}})}}),
      "t.constraints.json");
  BindToScene(&set, s);
  // Turning the desk by 180 deg about its centre carries the lamp to the mirrored spot.
  Scene a = s;
  RepairMove m = Move("desk", 0.5, 0.0, 180);
  auto changed = ApplyMove(m, &a, set);
  EXPECT_EQ(changed, (std::vector<std::string>{"day", "party"}));
  EXPECT_NEAR(a.FindItem("desk")->location.x(), -0.5, 1e-12);
  EXPECT_NEAR(a.FindItem("desk")->facing, 0.0, 1e-9);
  EXPECT_NEAR(a.FindItem("lamp")->location.x(), -0.8, 1e-9);
  EXPECT_NEAR(a.FindItem("lamp")->location.z(), -0.9, 1e-9);
  // The table's shared pose shows in "day" only; its party pose is its own.
  Scene b = s;
  RepairMove t = Move("table", 0.0, -0.3);
  t.mode = "party";
  EXPECT_EQ(ApplyMove(t, &b, set), (std::vector<std::string>{"party"}));
  EXPECT_NEAR(b.FindItem("table")->poses.at("party").location.z(), 0.7, 1e-12);
  EXPECT_NEAR(b.FindItem("table")->location.z(), 0.0, 1e-12);
  t.mode = "day";
  Scene d = s;
  EXPECT_EQ(ApplyMove(t, &d, set), (std::vector<std::string>{"day"}));
  EXPECT_NEAR(d.FindItem("table")->location.z(), -0.3, 1e-12);
  EXPECT_NEAR(d.FindItem("table")->poses.at("party").location.z(), 1.0, 1e-12);
}

TEST(ScriptedPolicy, NoOverlapPushesTheSmallerItemAlongThePenetrationAxis) {
  auto c = MakeRepairCase(4.0, 3.0, {{"big", 0.0, 0.0, 1.2, 1.0, 180}, {"small", 0.5, 0.0, 0.4, 0.4, 180}},
                          Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}}}));
  auto policy = MakeScriptedPolicy();
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  ASSERT_FALSE(r.steps.empty());
  const RepairMove& m = r.steps[0].attempt.move;
  EXPECT_EQ(m.item, "small");
  EXPECT_NEAR(m.dx, 0.31, 1e-9) << "0.3 m of x penetration plus 1 cm";
  EXPECT_NEAR(m.dz, 0.0, 1e-9);
  EXPECT_EQ(r.steps[0].attempt.outcome, AttemptOutcome::kRepaired);
  EXPECT_EQ(FindOutcome(r, "overlap")->status, "repaired");
}

TEST(ScriptedPolicy, PathClearanceMovesTheBottleneckOffenderOutwardFromThePath) {
  // Two blocks leave 0.75 m beside each and 0.5 m between them; 0.9 m is asked.
  auto c = MakeRepairCase(4.0, 3.0,
                          {{"left", -0.75, 0.0, 1.0, 1.0, 180}, {"right", 0.75, 0.0, 1.0, 1.0, 180},
                           {"desk", 0.0, -1.35, 1.0, 0.3, 180}},
                          Json::array({{{"id", "path"}, {"criterion", "E1"}, {"kind", "path_clearance"},
                                        {"from", "door:door_main"}, {"to", "desk"}, {"min_width_m", 0.9}}}));
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  const CheckResult* p = FindResult(before, "path");
  ASSERT_TRUE(p->fail());
  Vec2 bn(p->data["bottleneck"][0].get<double>(), p->data["bottleneck"][1].get<double>());
  auto policy = MakeScriptedPolicy();
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  ASSERT_FALSE(r.steps.empty());
  const RepairMove& m = r.steps[0].attempt.move;
  ASSERT_TRUE(m.item == "left" || m.item == "right") << m.item;
  const Item* it = c.scene.FindItem(m.item);
  Vec2 away = Vec2(it->location.x(), it->location.z()) - bn;
  EXPECT_GT(Vec2(m.dx, m.dz).dot(away), 0.0) << "moved away from the bottleneck";
  EXPECT_GE(Vec2(m.dx, m.dz).norm(), 0.9 - p->data["max_width_m"].get<double>());
  EXPECT_EQ(FindOutcome(r, "path")->status, "repaired");
  EXPECT_TRUE(FindResult(r.after, "path")->pass());
}

TEST(ScriptedPolicy, FlawedDraftEndsWithT1Passing) {
  // Overlapping items, one partly outside, one in the door swing.
  auto c = MakeRepairCase(4.0, 3.5,
                          {{"desk", -1.0, -1.3, 1.4, 0.7, 180}, {"bed", 0.2, -0.3, 1.6, 2.0, 90},
                           {"cabinet", 2.0, 0.2, 0.8, 0.5, 270}, {"chair", 0.1, 1.3, 0.6, 0.6, 0}},
                          Json::array({{{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                                       {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                                       {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}},
                                       {{"id", "approach"}, {"criterion", "S2"}, {"kind", "door_approach_clear"},
                                        {"depth_m", 0.6}}}));
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_GE(before.tiers[1].failed, 3);
  auto policy = MakeScriptedPolicy();
  RepairOptions opt;
  opt.protect = RepairProtect::kEarlier;
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy, opt);
  EXPECT_TRUE(r.t1_recheck_pass);
  EXPECT_TRUE(r.after.t1_all_pass());
  Evaluation again = Evaluate(r.scene, c.room, c.set);
  EXPECT_TRUE(again.t1_all_pass()) << "the report and a fresh check agree";
}

TEST(ScriptedPolicy, NoLocalActionForReplacementKinds) {
  auto c = MakeRepairCase(3.0, 3.0, {{"bed", 0.0, 0.0, 2.0, 2.0, 180}},
                          Json::array({{{"id", "size"}, {"criterion", "S4"}, {"kind", "size_ratio"}, {"targets", "bed"},
                                        {"max_percent", 20}}}));
  auto policy = MakeScriptedPolicy();
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  EXPECT_EQ(FindOutcome(r, "size")->status, "no_action");
  EXPECT_NE(FindOutcome(r, "size")->note.find("replacement"), std::string::npos);
  EXPECT_EQ(r.actions, 0);
}

TEST(RepairLoop, SpareRoomIsDeterministicAndCountsItsChecks) {
  Scene scene = LoadScene(Source("examples/spare_room/scene.json"));
  RoomModel room = BuildRoom(scene, "scene");
  ConstraintSet set = LoadConstraints(Source("examples/spare_room/constraints.json"));
  BindToScene(&set, scene);
  auto p1 = MakeScriptedPolicy(), p2 = MakeScriptedPolicy();
  RepairResult a = RepairLayout(scene, room, set, *p1), b = RepairLayout(scene, room, set, *p2);
  EXPECT_EQ(SceneToJson(a.scene).dump(), SceneToJson(b.scene).dump());
  EXPECT_EQ(a.check_evaluations, b.check_evaluations);
  EXPECT_GT(a.check_evaluations, int(set.constraints.size()));
  EXPECT_GT(a.after.numeric_passed(), a.before.numeric_passed());
  EXPECT_LT(a.after.tiers[1].failed, a.before.tiers[1].failed);
  // Every numeric (constraint, mode) has an outcome; the judged ones are marked not checked.
  int judged = 0, per_mode = 0;
  for (const auto& o : a.outcomes) (o.status == "not_checked" && o.mode.empty() ? judged : per_mode)++;
  EXPECT_GT(judged, 0);
  EXPECT_EQ(per_mode + judged, int(a.outcomes.size()));
  Json report = RepairReport(a, "s", "c");
  EXPECT_EQ(report["method"], "repair");
  EXPECT_EQ(report["policy"], "scripted");
  EXPECT_EQ(report["check_evaluations"], a.check_evaluations);
  EXPECT_EQ(report["steps"].size(), a.steps.size());
}

}  // namespace
}  // namespace f2s
