// The solver end to end: flawed drafts end with every T1 check passing, the
// result is never lexicographically worse than the input, the same seed
// gives the same scene for any thread count, infeasible inputs end cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "checks/checks.h"
#include "checks/evaluate.h"
#include "checks/layout.h"
#include "dsl/constraints_io.h"
#include "dsl/implicit_constraints.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "geometry/distance.h"
#include "geometry/sat.h"
#include "solver/constructive_start.h"
#include "solver/group_moves.h"
#include "solver/hygiene.h"
#include "solver/layout_solver.h"
#include "solver/lexicographic.h"
#include "solver/move_util.h"
#include "solver/targeted_moves.h"

namespace f2s {
namespace {

std::string Source(const std::string& rel) {
  const char* dir = std::getenv("F2S_SOURCE_DIR");
  return (dir ? std::string(dir) + "/" : std::string()) + rel;
}

// A rectangular room W x D with a door on the south wall and items given as
// (name, x, z, w, d, facing); constraints as a JSON array.
struct Case {
  Scene scene;
  RoomModel room;
  ConstraintSet set;
};

Json Wall(const std::string& name, double x, double z, double len, double facing) {
  return {{"name", name}, {"location", {x, 1.25, z}}, {"dimensions", {len, 2.5, 0.1}}, {"facing", facing}};
}

// The four 0.1 m walls of a W x D room centred on the origin.
Json RectWalls(double W, double D) {
  return Json::array({Wall("wall_n", 0, -D / 2 - 0.05, W + 0.2, 180), Wall("wall_e", W / 2 + 0.05, 0, D + 0.2, 270),
                      Wall("wall_s", 0, D / 2 + 0.05, W + 0.2, 0), Wall("wall_w", -W / 2 - 0.05, 0, D + 0.2, 90)});
}

Case MakeCase(double W, double D, const std::vector<std::tuple<std::string, double, double, double, double, double>>& items,
              const Json& constraints, double door_x = 0.0) {
  Json rs = RectWalls(W, D);
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {door_x, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"hinge", "left"}});
  Json furniture = Json::array();
  for (const auto& [name, x, z, w, d, f] : items)
    furniture.push_back({{"name", name}, {"orientation", "directional"}, {"location", {x, 0.4, z}},
                         {"dimensions", {w, 0.8, d}}, {"facing", f}});
  Json scene = {{"room_structure", rs}, {"furniture", furniture}};
  Case c;
  c.scene = SceneFromJson(scene, "test.scene.json");
  c.room = BuildRoom(c.scene, "test.scene.json");
  c.set = ParseConstraints({{"format", "function2scene/constraints@1"}, {"constraints", constraints}}, "test.constraints.json");
  BindToScene(&c.set, c.scene);
  return c;
}

Json BasicConstraints() {
  return Json::array({
      {{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
      {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
      {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}},
      {{"id", "approach"}, {"criterion", "S2"}, {"kind", "door_approach_clear"}, {"depth_m", 0.6}},
  });
}

CheckResult ResultOf(const Evaluation& e, const std::string& id) {
  for (const auto& r : e.results)
    if (r.id == id) return r;
  return CheckResult{};
}

TEST(Solver, FlawedDraftEndsWithT1Passing) {
  // Overlapping items, one partly outside, one in the door swing, and a
  // path from the door to the far item that the draft blocks.
  Json cons = BasicConstraints();
  cons.push_back({{"id", "path"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                  {"to", "desk"}, {"min_width_m", 0.914}});
  Case c = MakeCase(4.0, 3.5,
                    {{"desk", -1.0, -1.3, 1.4, 0.7, 180},
                     {"bed", -0.9, -0.9, 1.6, 2.0, 90},
                     {"cabinet", 2.0, 0.2, 0.8, 0.5, 270},
                     {"chair", 0.1, 1.3, 0.6, 0.6, 0}},
                    cons);
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_FALSE(before.t1_all_pass());
  SolveOptions opt;
  opt.time_limit_s = 20;
  opt.verbose = std::getenv("F2S_TEST_VERBOSE") != nullptr;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  if (opt.verbose) std::cerr << SceneToJson(r.scene)["furniture"].dump() << "\n";
  Evaluation again = Evaluate(r.scene, c.room, c.set);
  EXPECT_TRUE(again.t1_all_pass()) << "the report and a fresh check agree";
  for (const auto& res : again.results)
    if (res.id == "path") {
      EXPECT_TRUE(res.pass()) << res.detail;
    }
  for (const auto& it : r.scene.furniture) {
    EXPECT_TRUE(std::isfinite(it.location.x()) && std::isfinite(it.location.z()));
    EXPECT_EQ(it.facing, std::round(it.facing)) << "facings are written as whole degrees";
  }
}

// A squeeze Ceres would settle by turning items a few degrees: items that
// start square to the walls end square (docs/solver.md "Square items stay
// square") with T1 met; with free yaws some end askew (printed, not
// asserted: how many depends on the run).
TEST(Solver, SquareItemsStaySquareThroughASqueeze) {
  Json cons = BasicConstraints();
  cons.push_back({{"id", "path"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                  {"to", "desk"}, {"min_width_m", 0.914}});
  cons.push_back({{"id", "front"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "sofa"},
                  {"side", "front"}, {"depth_m", 0.6}});
  Case c = MakeCase(4.0, 3.5,
                    {{"desk", -1.0, -1.3, 1.4, 0.7, 180},
                     {"bed", -0.9, -0.9, 1.6, 2.0, 90},
                     {"sofa", 1.2, -0.6, 1.8, 0.9, 270},
                     {"cabinet", 1.6, 1.0, 0.8, 0.5, 270},
                     {"chair", 0.1, 1.3, 0.6, 0.6, 0}},
                    cons);
  for (bool hold : {true, false}) {
    SolveOptions opt;
    opt.time_limit_s = 20;
    opt.hold_square_yaw = hold;
    SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
    EXPECT_TRUE(r.after.t1_all_pass());
    int askew = 0;
    for (const auto& it : r.scene.furniture)
      if (std::fmod(it.facing, 90.0) != 0.0) ++askew;
    if (hold) {
      EXPECT_EQ(askew, 0) << SceneToJson(r.scene)["furniture"].dump();
    } else {
      std::cerr << "with free yaws " << askew << " of 5 items end askew\n";
    }
  }
}

// The aimed move for wall_mount_solid: a TV hung over the north window is
// moved to a stretch of solid wall (its own, or another), flush and facing
// into the room, and the exact checks agree.
TEST(Solver, AWallItemOverAWindowIsHungOnSolidWall) {
  const double W = 4.0, D = 3.5;
  Json rs = RectWalls(W, D);
  rs.push_back({{"name", "window_n"}, {"type", "window"}, {"location", {0.3, 1.5, -D / 2 - 0.03}},
                {"dimensions", {1.6, 1.2, 0.05}}, {"facing", 180}});
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {0.0, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"hinge", "left"}});
  Json furniture = Json::array({{{"name", "tv"}, {"orientation", "directional"}, {"location", {0.2, 1.4, -D / 2 + 0.03}},
                                 {"dimensions", {1.2, 0.7, 0.06}}, {"facing", 180}, {"placement", "wall"}},
                                {{"name", "mirror"}, {"orientation", "directional"}, {"location", {-1.4, 1.4, -D / 2 + 0.02}},
                                 {"dimensions", {0.5, 0.8, 0.04}}, {"facing", 180}, {"placement", "wall"}}});
  Scene scene = SceneFromJson({{"room_structure", rs}, {"furniture", furniture}}, "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  ConstraintSet set = ParseConstraints(
      {{"format", "function2scene/constraints@1"},
       {"constraints", Json::array({{{"id", "solid"}, {"criterion", "S2"}, {"kind", "wall_mount_solid"}},
                                    {{"id", "flush"}, {"criterion", "S2"}, {"kind", "supported"}},
                                    {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}}})}},
      "test.constraints.json");
  BindToScene(&set, scene);
  Evaluation before = Evaluate(scene, room, set);
  ASSERT_FALSE(before.t1_all_pass());
  int hung = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    for (const Move& m : ProposeTargetedMoves(scene, room, set, before, 1, &rng, 4)) {
      if (m.description.rfind("hang tv", 0) != 0) continue;  // the TV alone: the mirror is fine
      ++hung;
      Evaluation after = Evaluate(m.scene, room, set);
      EXPECT_TRUE(after.t1_all_pass()) << m.description << ": " << SceneToJson(m.scene)["furniture"].dump();
    }
  }
  EXPECT_GT(hung, 0);
}

// A sofa facing north with its coffee table in front and the wall TV on the
// east wall: turning the sofa where it stands faces the screen from beside
// it; the aimed move sets it in front of the screen at the middle of the
// viewing range, square to the room, and carries the table along.
TEST(Solver, ASofaIsSetInFrontOfItsScreenWithItsTable) {
  const double W = 5.0, D = 4.0;
  Json rs = RectWalls(W, D);
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {-1.5, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"hinge", "left"}});
  Json furniture = Json::array(
      {{{"name", "tv"}, {"orientation", "directional"}, {"location", {W / 2 - 0.03, 1.2, -0.5}},
        {"dimensions", {1.2, 0.7, 0.06}}, {"facing", 270}, {"placement", "wall"}, {"category", "screen"}},
       {{"name", "sofa"}, {"orientation", "directional"}, {"location", {-1.0, 0.4, 1.2}},
        {"dimensions", {2.0, 0.8, 0.9}}, {"facing", 0}, {"category", "sofa"}},
       {{"name", "coffee_table"}, {"orientation", "axial"}, {"location", {-1.0, 0.2, 0.2}},
        {"dimensions", {1.0, 0.4, 0.5}}, {"facing", 0}, {"category", "table"}}});
  Scene scene = SceneFromJson({{"room_structure", rs}, {"furniture", furniture}}, "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  ConstraintSet set = ParseConstraints(
      {{"format", "function2scene/constraints@1"},
       {"clusters", Json::array({{{"id", "lounge"}, {"anchor", "sofa"}, {"members", Json::array({"coffee_table"})}}})},
       {"constraints", Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                                    {{"id", "face"}, {"criterion", "S3"}, {"kind", "facing"}, {"a", "sofa"}, {"b", "tv"},
                                     {"angle_deg", 20}},
                                    {{"id", "view"}, {"criterion", "S3"}, {"kind", "viewing"}, {"screen", "tv"},
                                     {"viewer", "sofa"}, {"min_m", 1.8}, {"max_m", 3.0}, {"angle_deg", 30}}})}},
      "test.constraints.json");
  BindToScene(&set, scene);
  Evaluation before = Evaluate(scene, room, set);
  ASSERT_TRUE(before.t1_all_pass());
  ASSERT_TRUE(ResultOf(before, "face").fail()) << ResultOf(before, "face").detail;
  const Item& sofa0 = scene.furniture[1];
  const Item& table0 = scene.furniture[2];
  const double gap0 = (Vec2(table0.location.x(), table0.location.z()) - Vec2(sofa0.location.x(), sofa0.location.z())).norm();
  int set_in_front = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    for (const Move& m : ProposeTargetedMoves(scene, room, set, before, 2, &rng, 4)) {
      if (m.description.rfind("set sofa in front of tv", 0) != 0) continue;
      ++set_in_front;
      const Item& sofa = m.scene.furniture[1];
      const Item& table = m.scene.furniture[2];
      EXPECT_NEAR(sofa.facing, 90.0, 1e-9);  // square to the room, toward the east wall
      EXPECT_NEAR(sofa.location.x(), W / 2 - 0.03 - 2.4, 1e-9);  // the viewing range's middle
      // The table came along, still in front of the sofa.
      EXPECT_NEAR((Vec2(table.location.x(), table.location.z()) - Vec2(sofa.location.x(), sofa.location.z())).norm(), gap0, 1e-9);
      EXPECT_GT(table.location.x(), sofa.location.x());
      Evaluation after = Evaluate(m.scene, room, set);
      EXPECT_TRUE(ResultOf(after, "face").pass()) << ResultOf(after, "face").detail;
      EXPECT_TRUE(ResultOf(after, "view").pass()) << ResultOf(after, "view").detail;
      EXPECT_TRUE(after.t1_all_pass());
    }
  }
  EXPECT_GT(set_in_front, 0);
}

// Radiators are solid (docs/format.md §3.5): a chest drafted over one ends
// clear of it, T1 met.
TEST(Solver, AChestOverARadiatorIsMovedOffIt) {
  const double W = 4.0, D = 3.5;
  Json rs = RectWalls(W, D);
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {1.2, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}});
  rs.push_back({{"name", "radiator_n"}, {"type", "radiator"}, {"location", {0.0, 0.45, -D / 2 + 0.05}},
                {"dimensions", {1.0, 0.6, 0.1}}, {"facing", 180}});
  Json furniture = Json::array({{{"name", "chest"}, {"orientation", "directional"}, {"location", {0.2, 0.4, -D / 2 + 0.25}},
                                 {"dimensions", {1.0, 0.8, 0.5}}, {"facing", 180}, {"category", "storage"}}});
  Scene scene = SceneFromJson({{"room_structure", rs}, {"furniture", furniture}}, "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  ConstraintSet set = ParseConstraints({{"format", "function2scene/constraints@1"}, {"constraints", BasicConstraints()}},
                                       "test.constraints.json");
  BindToScene(&set, scene);
  ASSERT_TRUE(ResultOf(Evaluate(scene, room, set), "overlap").fail());
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(scene, room, set, opt);
  EXPECT_TRUE(r.after.t1_all_pass()) << ResultOf(r.after, "overlap").detail;
  const ItemGeom g = ItemGeometry(r.scene, 0, set.modes[0]);
  EXPECT_LE(BoxBoxPenetration(g.box, room.heat_sources[0].footprint), 0.01);
}

// Items on a desk have no variables of their own: a laptop dropped onto the
// monitor and a lamp hanging half off the desk's edge are set apart, inside
// the top, before solving, and stay so wherever the desk goes.
TEST(Solver, ItemsSharingATopAreSetApartOnIt) {
  Json cons = BasicConstraints();
  cons.push_back({{"id", "support"}, {"criterion", "S2"}, {"kind", "supported"}});
  Case c = MakeCase(4.0, 3.5, {{"desk", 2.0, -1.2, 1.4, 0.7, 180}}, cons, 1.2);
  Json on = Json::array({{{"name", "monitor"}, {"location", {1.9, 1.0, -1.3}}, {"dimensions", {0.6, 0.4, 0.2}}},
                         {{"name", "laptop"}, {"location", {2.0, 0.815, -1.25}}, {"dimensions", {0.35, 0.03, 0.25}}},
                         {{"name", "desk_lamp"}, {"location", {2.7, 1.05, -1.0}}, {"dimensions", {0.2, 0.5, 0.2}}}});
  Json scene = SceneToJson(c.scene);
  for (auto& it : on) {
    it["orientation"] = "directional";
    it["facing"] = 180;
    it["placement"] = "on:desk";
    scene["furniture"].push_back(it);
  }
  c.scene = SceneFromJson(scene, "test.scene.json");
  BindToScene(&c.set, c.scene);
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(ResultOf(before, "in").fail());  // the desk is through the east wall
  ASSERT_TRUE(ResultOf(before, "support").fail()) << ResultOf(before, "support").detail;
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(ResultOf(r.after, "support").pass()) << ResultOf(r.after, "support").detail;
  const Mode& m = c.set.modes[0];
  for (int a = 1; a <= 3; ++a)
    for (int b = a + 1; b <= 3; ++b) {
      ItemGeom ga = ItemGeometry(r.scene, a, m), gb = ItemGeometry(r.scene, b, m);
      if (std::min(ga.top, gb.top) <= std::max(ga.bottom, gb.bottom)) continue;  // apart in height
      EXPECT_LE(BoxBoxPenetration(ga.box, gb.box), 1e-6) << r.scene.furniture[a].name << " / " << r.scene.furniture[b].name;
    }
}

// A T1 failure no move can mend (a fixed counter through the wall) does not
// keep the search from the other tiers: the chair turned from its table is
// turned back.
TEST(Solver, AT1FailureNoMoveCanMendLeavesTheOtherTiersToTheSearch) {
  Json cons = BasicConstraints();
  cons.push_back({{"id", "face"}, {"criterion", "S3"}, {"kind", "facing"}, {"a", "chair"}, {"b", "table"}, {"angle_deg", 30}});
  Case c = MakeCase(4.0, 3.5,
                    {{"counter", -1.9, -1.2, 0.6, 1.2, 90}, {"table", 0.3, -0.3, 1.0, 0.8, 180},
                     {"chair", 0.3, 0.45, 0.5, 0.5, 180}},
                    cons, 1.2);
  c.scene.furniture[0].fixed = true;
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(ResultOf(before, "in").fail());
  ASSERT_TRUE(ResultOf(before, "face").fail()) << ResultOf(before, "face").detail;
  SolveOptions opt;
  opt.time_limit_s = 30;
  opt.verbose = std::getenv("F2S_TEST_VERBOSE") != nullptr;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(ResultOf(r.after, "in").fail());
  EXPECT_TRUE(ResultOf(r.after, "face").pass()) << ResultOf(r.after, "face").detail;
  for (const auto& it : r.scene.furniture) EXPECT_EQ(it.facing, std::round(it.facing));
}

// An item every mode moves has a base pose no mode checks; the solved
// scene's base geometry (what an evaluator reads) still keeps it inside
// (reachable as drafted, nothing else would move it).
TEST(Solver, TheBasePoseOfAnItemEveryModeMovesStaysInside) {
  Case c = MakeCase(4.0, 3.5, {{"bed", -1.0, -0.6, 1.4, 2.0, 180}, {"toy_box", 1.95, 0.5, 0.6, 0.4, 270}}, BasicConstraints());
  c.set = ParseConstraints({{"format", "function2scene/constraints@1"},
                            {"modes", Json::array({{{"id", "play"}, {"moves", Json::array({"toy_box"})}},
                                                   {{"id", "sleep"}, {"moves", Json::array({"toy_box"})}}})},
                            {"constraints", BasicConstraints()}},
                           "test.constraints.json");
  BindToScene(&c.set, c.scene);
  auto base_outside = [&](const Scene& s) {
    return BoxOutsideDepth(ItemGeometry(s, 1, Mode{}).box, c.room.floor);
  };
  ASSERT_GT(base_outside(c.scene), 0.1);  // 0.15 through the east wall, its front to the room
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_LE(base_outside(r.scene), 0.01);
}

Json NightModes() { return Json::array({{{"id", "day"}}, {{"id", "night"}, {"moves", Json::array({"table"})}}}); }

// A wardrobe on the north wall and a table whose night pose is its own
// (modes day and night, night moves the table), the night pose at
// (x, z) facing south.
Case NightTableCase(double x, double z) {
  Case c = MakeCase(4.0, 3.5, {{"wardrobe", 0.0, -1.45, 1.0, 0.6, 180}, {"table", 1.0, 0.5, 1.2, 0.6, 180}},
                    BasicConstraints(), 1.2);
  c.set = ParseConstraints({{"format", "function2scene/constraints@1"}, {"modes", NightModes()},
                            {"constraints", BasicConstraints()}},
                           "test.constraints.json");
  BindToScene(&c.set, c.scene);
  Item& table = c.scene.furniture[1];
  table.poses["night"].location = Eigen::Vector3d(x, 0.4, z);
  table.poses["night"].facing = 180;
  return c;
}

// One question asked by night on its own, not through the goals.
CheckResult AskByNight(const Case& c, const Scene& s, const std::string& kind, double width) {
  ConstraintSet probe = c.set;
  probe.constraints = ParseConstraints({{"format", "function2scene/constraints@1"}, {"modes", NightModes()},
                                        {"constraints", Json::array({{{"id", "probe"}, {"criterion", "E1"},
                                                                      {"kind", kind}, {"min_width_m", width},
                                                                      {"modes", {"night"}}}})}},
                                       "probe.json")
                          .constraints;
  return ResultOf(Evaluate(s, c.room, probe), "probe");
}

// The hygiene goal `id` is asked by night and not on the base geometry.
bool NightGoal(const Case& c, const std::string& id) {
  for (const auto& g : HygieneConstraints(c.room, c.set).constraints)
    if (g.id == id && g.InMode("night") && !g.InMode(kHygieneBaseMode)) return true;
  return false;
}

// The night table at (x, z) fails `kind` at `width` by night; the hygiene
// goal `goal` holds by night, and the solve mends it.
void ExpectTheNightMended(double x, double z, const std::string& goal, const std::string& kind, double width) {
  Case c = NightTableCase(x, z);
  EXPECT_TRUE(NightGoal(c, goal));
  ASSERT_TRUE(AskByNight(c, c.scene, kind, width).fail()) << AskByNight(c, c.scene, kind, width).detail;
  ASSERT_TRUE(Evaluate(c.scene, c.room, c.set).t1_all_pass());
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(AskByNight(c, r.scene, kind, width).pass()) << AskByNight(c, r.scene, kind, width).detail;
}

// No constraint of the file asks for reachability, yet by night the table's
// own pose stands across the wardrobe's doors (5 cm off their front): the
// hygiene goals hold in each of the file's modes too, and the night pose is
// moved off them.
TEST(Solver, ItemsStayReachableInEveryMode) {
  ExpectTheNightMended(0.0, -0.8, "hygiene-reach-0.52-modes", "reachable", 0.52);
}

// By night the table's own pose closes a pocket behind it, between the
// west wall and the wardrobe (0.2 and 0.18 m gaps): the navigability goal
// holds in each mode with moves too (outside_rooms_6 F5), and the night
// pose is moved so the floor behind it opens or closes.
TEST(Solver, NoPocketIsLeftInAModeOfItsOwn) {
  ExpectTheNightMended(-1.2, -0.7, "hygiene-navigable-modes", "navigable", 0.5);
}

// A cluster moved as one keeps every member where it was relative to the
// anchor (distance and relative bearing); a relocated or re-walled group
// lands inside the floor touching nothing outside it.
TEST(Solver, GroupMovesCarryAClusterRigidly) {
  Case c = MakeCase(5.0, 4.0,
                    {{"desk", -1.6, -1.65, 1.2, 0.6, 180}, {"chair", -1.45, -1.0, 0.5, 0.5, 10},
                     {"shelf", 1.9, -1.75, 0.9, 0.4, 180}, {"basket", 1.2, -1.7, 0.4, 0.4, 180},
                     {"sofa", 0.5, 0.6, 1.8, 0.8, 0}},
                    BasicConstraints());
  c.set.clusters.push_back(Cluster{"work", "desk", {"chair"}});
  c.set.clusters.push_back(Cluster{"store", "shelf", {"basket"}});
  const int desk = c.scene.ItemIndex("desk"), chair = c.scene.ItemIndex("chair");
  auto relative = [&](const Scene& s) {
    const Item &d = s.furniture[desk], &ch = s.furniture[chair];
    Pose2<double> desk_pose = PoseFromFacing(d.location.x(), d.location.z(), d.facing);
    Vec2 local = desk_pose.ToLocal(Vec2(ch.location.x(), ch.location.z()));
    return std::make_pair(local, NormalizeBearing(ch.facing - d.facing));
  };
  const auto before = relative(c.scene);
  std::map<std::string, int> kinds;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    for (const Move& m : ProposeGroupMoves(c.scene, c.room, c.set, {desk}, &rng, 2)) {
      kinds[m.description.substr(0, m.description.find(' '))]++;
      auto after = relative(m.scene);
      EXPECT_NEAR((after.first - before.first).norm(), 0.0, 1e-9) << m.description;
      EXPECT_NEAR(AngleDiffDeg(after.second, before.second), 0.0, 1e-9) << m.description;
      if (m.description.rfind("relocate", 0) == 0 || m.description.rfind("move", 0) == 0) {
        for (int i : {desk, chair}) {
          const Item& it = m.scene.furniture[i];
          Vec2 at(it.location.x(), it.location.z());
          EXPECT_TRUE(FitsIgnoring(m.scene, c.room, i, at, it.facing, 0.0, {desk, chair})) << m.description;
        }
      }
    }
  }
  for (const char* k : {"relocate", "move", "turn", "swap"}) EXPECT_GT(kinds[k], 0) << k;
}

// A file without clusters still moves a sofa with its coffee table: a
// close `near` ties the smaller item to the larger, chains end at the
// largest, and a loose `near` (2 m) ties nothing.
TEST(Solver, NearConstraintsImplyGroupsAFileDoesNotName) {
  Json cons = BasicConstraints();
  auto near = [](const std::string& id, const std::string& a, const std::string& b, double max_m) {
    return Json{{"id", id}, {"criterion", "S3"}, {"kind", "near"}, {"a", a}, {"b", b}, {"max_m", max_m}};
  };
  cons.push_back(near("n1", "coffee_table", "sofa", 0.5));
  cons.push_back(near("n2", "bed", "nightstand", 0.1));  // the larger item named first
  cons.push_back(near("n3", "lamp", "nightstand", 0.2));
  cons.push_back(near("n4", "shelf", "sofa", 2.0));
  Case c = MakeCase(6.0, 5.0,
                    {{"sofa", 0.0, 1.5, 2.0, 0.9, 0}, {"coffee_table", 0.0, 0.6, 1.0, 0.5, 0},
                     {"bed", -1.5, -1.2, 1.6, 2.0, 180}, {"nightstand", -0.4, -2.0, 0.45, 0.4, 180},
                     {"lamp", -0.4, -1.5, 0.3, 0.3, 180}, {"shelf", 2.5, 0.0, 0.9, 0.4, 270}},
                    cons);
  auto groups = MoveGroups(c.scene, c.set);
  auto idx = [&](const char* n) { return c.scene.ItemIndex(n); };
  std::vector<std::vector<int>> want = {{idx("sofa"), idx("coffee_table")},
                                        {idx("bed"), idx("nightstand"), idx("lamp")}};
  for (auto& g : groups) std::sort(g.begin() + 1, g.end());
  for (auto& g : want) std::sort(g.begin() + 1, g.end());
  std::sort(groups.begin(), groups.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(groups, want);
  // A declared cluster takes its items out of the implied groups.
  c.set.clusters.push_back(Cluster{"sleep", "bed", {"nightstand"}});
  groups = MoveGroups(c.scene, c.set);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<int>{idx("bed"), idx("nightstand")}));
  EXPECT_EQ(groups[1], (std::vector<int>{idx("sofa"), idx("coffee_table")}));
}

// A search candidate frees what its move changed and what stands near it.
TEST(Solver, ACandidateFreesTheMovedItemsAndTheirNeighbours) {
  Case c = MakeCase(6.0, 5.0,
                    {{"desk", -2.0, -2.0, 1.2, 0.6, 180}, {"chair", -2.0, -1.3, 0.5, 0.5, 0},
                     {"shelf", 2.5, -2.2, 0.8, 0.4, 180}, {"sofa", 1.5, 1.5, 1.8, 0.8, 0}},
                    BasicConstraints());
  Scene moved = c.scene;
  PlaceItem(&moved, moved.ItemIndex("desk"), -1.9, -2.0, 180);
  std::vector<char> free_items = ItemsNearMove(c.scene, moved, 1.0);
  EXPECT_TRUE(free_items[moved.ItemIndex("desk")]);
  EXPECT_TRUE(free_items[moved.ItemIndex("chair")]);   // 0.1 m from the desk
  EXPECT_FALSE(free_items[moved.ItemIndex("shelf")]);  // across the room
  EXPECT_FALSE(free_items[moved.ItemIndex("sofa")]);
  std::vector<char> none = ItemsNearMove(c.scene, c.scene, 1.0);
  EXPECT_TRUE(std::none_of(none.begin(), none.end(), [](char f) { return f; }));
}

TEST(Solver, AnUnreachableItemCountsAsOneFailureOfItsTier) {
  Evaluation e;
  CheckResult reach, near;
  reach.kind = "reachable";
  reach.tier = near.tier = 2;
  reach.status = near.status = CheckStatus::kFail;
  reach.measured = 3;  // three items cut off
  reach.failure_units = 3;
  near.kind = "near";
  e.results = {reach, near};
  EXPECT_EQ(TierScore::Of(e).failures[2], 4);
  // One cut-off item less beats one other constraint more.
  Evaluation f = e;
  f.results[0].measured = 1;
  f.results[0].failure_units = 1;
  f.results.push_back(near);
  EXPECT_TRUE(TierScore::Of(f).BetterThan(TierScore::Of(e)));
}

TEST(Solver, ReachabilityOpensTheWayToABoxedInShelf) {
  // A cabinet against the north wall with a sofa 0.3 m in front of it:
  // nobody reaches the cabinet's front.
  Json cons = BasicConstraints();
  cons.push_back({{"id", "reach"}, {"criterion", "E1"}, {"kind", "reachable"}});
  Case c = MakeCase(4.0, 3.5, {{"cabinet", 0.5, -1.5, 1.0, 0.5, 180}, {"sofa", 0.5, -0.7, 2.0, 0.9, 180}}, cons);
  auto reach = [&](const Evaluation& e) {
    for (const auto& r : e.results)
      if (r.id == "reach") return r;
    return CheckResult{};
  };
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(before.t1_all_pass());
  ASSERT_TRUE(reach(before).fail()) << reach(before).detail;
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(reach(r.after).pass()) << reach(r.after).detail;
}

// The file's `balance` constraint fails in the draft and passes after the
// solve, and Ceres did it: in the T5 stage, before any discrete move (which
// could also relocate an item).
void ExpectBalancedByTheT5Stage(const Case& c, double time_limit_s) {
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(before.t1_all_pass());
  ASSERT_TRUE(ResultOf(before, "balance").fail()) << ResultOf(before, "balance").detail;
  SolveOptions opt;
  opt.time_limit_s = time_limit_s;
  // The hygiene goals below every tier: ranked right after T1 (the
  // default), a circulation goal may trade the balance the stage reached
  // (under a sanitizer's slower clock, the forty-box room ended 0.201 of
  // its 0.2).
  opt.hygiene_rank = 6;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(ResultOf(r.after, "balance").pass()) << ResultOf(r.after, "balance").detail;
  bool staged = false;
  for (const auto& t : r.tiers)
    if (t.tier == 5) {
      staged = true;
      EXPECT_EQ(t.failures_after[5], 0);
    }
  EXPECT_TRUE(staged);
}

TEST(Solver, VisualBalanceIsOptimized) {
  // Four cabinets crowded into the west third of a 6 x 4 m room: their
  // centroid is 0.6 of the half width off centre, and only the balance
  // term (nothing else asks) brings it within 0.2.
  Json cons = BasicConstraints();
  cons.push_back({{"id", "balance"}, {"criterion", "S5"}, {"kind", "visual_balance"}, {"max_offset_ratio", 0.2}});
  Case c = MakeCase(6.0, 4.0,
                    {{"cab_a", -2.2, -1.0, 1.0, 0.5, 90}, {"cab_b", -1.6, 0.0, 1.0, 0.5, 90},
                     {"cab_c", -2.2, 1.0, 1.0, 0.5, 90}, {"cab_d", -1.0, -1.2, 1.0, 0.5, 180}},
                    cons);
  ExpectBalancedByTheT5Stage(c, 10);
}

TEST(Solver, VisualBalanceIsOptimizedInALargeRoomByPerItemPulls) {
  // Forty boxes in the west half of a 12 x 6 m room, more blocks than one
  // dense balance term is built for: the per-block pulls bring the
  // centroid within 0.2 of the half width in the T5 stage.
  Json cons = BasicConstraints();
  cons.push_back({{"id", "balance"}, {"criterion", "S5"}, {"kind", "visual_balance"}, {"max_offset_ratio", 0.2}});
  std::vector<std::tuple<std::string, double, double, double, double, double>> items;
  for (int k = 0; k < 40; ++k)
    items.emplace_back("box_" + std::to_string(k), -5.2 + 0.9 * (k % 5), -2.2 + 0.9 * (k / 5) * 0.6, 0.5, 0.4, 0.0);
  Case c = MakeCase(12.0, 6.0, items, cons, 3.0);
  ExpectBalancedByTheT5Stage(c, 20);
}

TEST(Solver, AWallShelfOutOfReachIsHungLower) {
  // A wall shelf (with a box on it) whose top is 2.1 m, above an adult's
  // 1.83 m reach: heights are no solver variable, the aimed move lowers the
  // shelf and what stands on it, and the solve keeps it.
  const double W = 4.0, D = 3.5;
  Json rs = RectWalls(W, D);
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {0.0, 1.05, D / 2 + 0.05}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 0}, {"hinge", "left"}});
  Json furniture = Json::array(
      {{{"name", "shelf"}, {"orientation", "directional"}, {"location", {-0.5, 1.9, -D / 2 + 0.15}},
        {"dimensions", {1.0, 0.4, 0.3}}, {"facing", 180}, {"placement", "wall"}},
       {{"name", "box"}, {"orientation", "symmetric"}, {"location", {-0.5, 2.15, -D / 2 + 0.15}},
        {"dimensions", {0.3, 0.1, 0.2}}, {"facing", 180}, {"placement", "on:shelf"}}});
  Scene scene = SceneFromJson({{"room_structure", rs}, {"furniture", furniture}}, "test.scene.json");
  RoomModel room = BuildRoom(scene, "test.scene.json");
  ConstraintSet set = ParseConstraints(
      {{"format", "function2scene/constraints@1"},
       {"personas", Json::array({{{"id", "owner"}}})},
       {"constraints", Json::array({{{"id", "flush"}, {"criterion", "S2"}, {"kind", "supported"}},
                                    {{"id", "reach"}, {"criterion", "E3"}, {"kind", "reach"}, {"targets", "shelf"}}})}},
      "test.constraints.json");
  BindToScene(&set, scene);
  Evaluation before = Evaluate(scene, room, set);
  ASSERT_TRUE(before.t1_all_pass());
  const CheckResult out_of_reach = ResultOf(before, "reach");
  ASSERT_TRUE(out_of_reach.fail()) << out_of_reach.detail;
  const double high = out_of_reach.data["reach_high_m"].get<double>();
  ASSERT_LT(high, 2.0);
  std::mt19937 rng(1);
  auto moves = ProposeTargetedMoves(scene, room, set, before, out_of_reach.tier, &rng, 2);
  ASSERT_FALSE(moves.empty());
  const Scene& lowered = moves[0].scene;
  EXPECT_EQ(moves[0].description.rfind("hang shelf down", 0), 0u) << moves[0].description;
  EXPECT_NEAR(lowered.furniture[0].top(), high - 0.01, 1e-9);
  // The box rides down with its shelf, resting on it as before.
  EXPECT_NEAR(lowered.furniture[1].bottom(), lowered.furniture[0].top(), 1e-9);
  EXPECT_TRUE(ResultOf(Evaluate(lowered, room, set), "reach").pass());
  SolveOptions opt;
  opt.time_limit_s = 5;
  SolveResult r = SolveLayout(scene, room, set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(ResultOf(r.after, "reach").pass()) << ResultOf(r.after, "reach").detail;
}

// A path to a fixed point the bed stands on: no path reaches it, and an
// aimed move takes the bed off it along one of its axes, the point then
// half the path's width clear and the path passing.
TEST(Solver, ABedIsTakenOffAPathsPointEnd) {
  Json cons = BasicConstraints();
  cons.push_back({{"id", "bedside"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                  {"to", "point:[0.3, -0.6]"}, {"min_width_m", 0.6}});
  Case c = MakeCase(4.0, 3.5, {{"bed", 0.0, -0.6, 1.4, 2.0, 180}}, cons);
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(before.t1_all_pass());
  const CheckResult path = ResultOf(before, "bedside");
  ASSERT_TRUE(path.fail()) << path.detail;
  int taken = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    for (const Move& m : ProposeTargetedMoves(c.scene, c.room, c.set, before, path.tier, &rng, 2)) {
      if (m.description != "take bed off the end of bedside") continue;
      ++taken;
      const Item& bed = m.scene.furniture[0];
      Vec2 local = PoseFromFacing(bed.location.x(), bed.location.z(), bed.facing).ToLocal(Vec2(0.3, -0.6));
      EXPECT_TRUE(std::abs(local.x()) >= 0.7 + 0.3 - 1e-9 || std::abs(local.y()) >= 1.0 + 0.3 - 1e-9)
          << local.transpose();
      EXPECT_TRUE(ResultOf(Evaluate(m.scene, c.room, c.set), "bedside").pass());
    }
  }
  EXPECT_GT(taken, 0);
}

TEST(Solver, NavigabilityOpensOrClosesAPocketBehindASofa) {
  // A sofa 0.8 m off the north wall, a cabinet closing the strip behind it
  // at its west end, the east wall at the other: a disc's centre fits in
  // about 0.45 m2 back there that nobody can walk to.
  Json cons = BasicConstraints();
  cons.push_back({{"id", "nav"}, {"criterion", "E1"}, {"kind", "navigable"}});
  Case c = MakeCase(4.0, 3.5, {{"sofa", 1.0, -0.5, 2.0, 0.9, 180}, {"cabinet", -0.25, -1.35, 0.5, 0.8, 180}}, cons);
  auto nav = [&](const Evaluation& e) {
    for (const auto& r : e.results)
      if (r.id == "nav") return r;
    return CheckResult{};
  };
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(before.t1_all_pass());
  ASSERT_TRUE(nav(before).fail()) << nav(before).detail;
  EXPECT_GT(nav(before).measured, 0.3);
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(nav(r.after).pass()) << nav(r.after).detail;
}

// The hygiene stage (solver/hygiene.h): what no constraint asks for.
CheckResult HygieneResult(const Evaluation& e, const std::string& id) {
  for (const auto& r : e.results)
    if (r.id == id) return r;
  return CheckResult{};
}

TierScore Failing(std::initializer_list<std::pair<int, int>> tier_failures, double violation = 0) {
  TierScore s;
  for (auto [tier, n] : tier_failures) {
    s.failures[tier] = n;
    s.violation[tier] = violation;
  }
  return s;
}

TEST(Solver, TheHygieneOrderRanksCirculationAtItsRankAndTheRestBelowEveryTier) {
  const int circulation = kHygieneCirculationTiers, tiers = kHygieneTiers;
  // One more T2 failure for one item made reachable (hygiene tier 2).
  TierScore file_a = Failing({{2, 1}}), hyg_a = Failing({});
  TierScore file_b = Failing({}), hyg_b = Failing({{2, 1}});
  EXPECT_TRUE(HygieneOrderBetter(file_a, hyg_a, file_b, hyg_b, 1, circulation, tiers));
  EXPECT_FALSE(HygieneOrderBetter(file_b, hyg_b, file_a, hyg_a, 1, circulation, tiers));
  EXPECT_FALSE(HygieneOrderBetter(file_a, hyg_a, file_b, hyg_b, 2, circulation, tiers));
  EXPECT_FALSE(HygieneOrderBetter(file_a, hyg_a, file_b, hyg_b, 6, circulation, tiers));
  EXPECT_TRUE(HygieneOrderBetter(file_b, hyg_b, file_a, hyg_a, 6, circulation, tiers));
  // The file's T1 comes first whatever the rank.
  EXPECT_FALSE(HygieneOrderBetter(Failing({{1, 1}}), hyg_a, file_b, hyg_b, 1, circulation, tiers));
  // A goal after the circulation ones (hygiene tier 5, the wider reach)
  // never outranks a pass of the file, even in T6...
  TierScore widened = Failing({{6, 1}}), narrow = Failing({{5, 1}});
  EXPECT_FALSE(HygieneOrderBetter(widened, Failing({}), Failing({}), narrow, 1, circulation, tiers));
  // ...and decides when every count of the file ties.
  EXPECT_TRUE(HygieneOrderBetter(Failing({}), Failing({}), Failing({}), narrow, 1, circulation, tiers));
  // Violations only break a tie of all counts: the hygiene's before the file's.
  EXPECT_TRUE(HygieneOrderBetter(Failing({{3, 1}}, 0.5), Failing({{2, 1}}, 0.1), Failing({{3, 1}}, 0.1),
                                 Failing({{2, 1}}, 0.2), 1, circulation, tiers));
  EXPECT_FALSE(HygieneOrderBetter(Failing({{3, 1}}, 0.1), Failing({{2, 1}}, 0.2), Failing({{3, 1}}, 0.5),
                                  Failing({{2, 1}}, 0.1), 1, circulation, tiers));
}

TEST(Solver, HygieneUntucksAChairNothingNeedsUnderTheDesk) {
  // The file allows the chair under the desk; nothing else asks for it.
  Json cons = Json::array({{{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                           {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"},
                            {"allow", Json::array({Json::array({"desk", "chair"})})}}});
  Case c = MakeCase(4.0, 3.5, {{"desk", 0.0, -1.4, 1.4, 0.7, 180}, {"chair", 0.0, -1.2, 0.5, 0.5, 0}}, cons);
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  // The tuck the file allows passes the overlap goal; only the last goal
  // (no overlap at all) counts it.
  EXPECT_TRUE(HygieneResult(r.hygiene_before, "hygiene-no-overlap").pass());
  EXPECT_TRUE(HygieneResult(r.hygiene_before, "hygiene-no-tuck").fail());
  EXPECT_TRUE(HygieneResult(r.hygiene_after, "hygiene-no-tuck").pass())
      << HygieneResult(r.hygiene_after, "hygiene-no-tuck").detail;
  EXPECT_GT(r.hygiene_accepted, 0);
  EXPECT_EQ(r.after.numeric_passed(), r.after.numeric_total());
}

TEST(Solver, AChairPushedThroughItsDesksMonitorsEndsInAShallowTuck) {
  // The draft has the chair wholly under the desk, through the monitor on
  // it; the file allows a tuck of half the chair's depth (checks/checks.h
  // TuckFaults; clear of the monitor whatever the depth).
  Json cons = Json::array({{{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                           {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"},
                            {"allow", Json::array({Json::array({"desk", "chair"})})}, {"tuck_depth_ratio", 0.5}}});
  Case base = MakeCase(4.0, 3.5, {{"desk", 0.0, -1.4, 1.4, 0.7, 180}, {"chair", 0.0, -1.45, 0.6, 0.6, 0}}, cons);
  Json scene = SceneToJson(base.scene);
  scene["furniture"].push_back({{"name", "monitor"}, {"placement", "on:desk"}, {"location", {0.0, 1.0, -1.55}},
                                {"dimensions", {0.6, 0.4, 0.2}}, {"facing", 180}});
  scene["furniture"][1]["dimensions"] = {0.6, 1.0, 0.6};  // an office chair's back rises above the desk top
  Case c;
  c.scene = SceneFromJson(scene, "test.scene.json");
  c.room = BuildRoom(c.scene, "test.scene.json");
  c.set = base.set;
  BindToScene(&c.set, c.scene);
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_TRUE(HygieneResult(before, "overlap").fail()) << "the draft's tuck is too deep";
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass()) << HygieneResult(r.after, "overlap").detail;
  ModeLayout layout = BuildModeLayout(r.scene, c.set.modes.front());
  EXPECT_LE(BoxBoxPenetration(layout.items[0].box, layout.items[1].box), 0.3 + 1e-4) << "desk and chair";
  EXPECT_LE(ItemPenetration(layout.items[1], layout.items[2]), 1e-4) << "chair and monitor";
}

TEST(Solver, HygieneOpensTheWayToACutOffCabinetWithoutCostingAPass) {
  // The cabinet's front is cut off by the sofa (as in the test above), but
  // the file has no reachable constraint: the hygiene stage opens it anyway.
  Case c = MakeCase(4.0, 3.5, {{"cabinet", 0.5, -1.5, 1.0, 0.5, 180}, {"sofa", 0.5, -0.7, 2.0, 0.9, 180}},
                    BasicConstraints());
  c.scene.furniture[0].category = "storage";
  c.scene.furniture[1].category = "sofa";
  Evaluation before = Evaluate(c.scene, c.room, c.set);
  ASSERT_EQ(before.numeric_passed(), before.numeric_total());
  SolveOptions opt;
  opt.time_limit_s = 20;
  opt.hygiene_rank = 6;  // below every tier of the file
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_EQ(r.after.numeric_passed(), r.after.numeric_total());
  EXPECT_TRUE(HygieneResult(r.hygiene_before, "hygiene-reach-0.52").fail());
  EXPECT_TRUE(HygieneResult(r.hygiene_after, "hygiene-reach-0.62").pass())
      << HygieneResult(r.hygiene_after, "hygiene-reach-0.62").detail;
}

TEST(Solver, HygieneRemovesAPocketNoConstraintAsksAbout) {
  // The pocket behind the sofa of the navigable test above, with a file
  // that does not mention navigability: the stage's fourth goal removes it,
  // and every item stays reachable.
  Case c = MakeCase(4.0, 3.5, {{"sofa", 1.0, -0.5, 2.0, 0.9, 180}, {"cabinet", -0.25, -1.35, 0.5, 0.8, 180}},
                    BasicConstraints());
  c.scene.furniture[0].category = "sofa";
  c.scene.furniture[1].category = "storage";
  SolveOptions opt;
  opt.time_limit_s = 20;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(HygieneResult(r.hygiene_before, "hygiene-navigable").fail());
  EXPECT_TRUE(HygieneResult(r.hygiene_after, "hygiene-navigable").pass())
      << HygieneResult(r.hygiene_after, "hygiene-navigable").detail;
  EXPECT_TRUE(HygieneResult(r.hygiene_after, "hygiene-reach-0.52").pass())
      << HygieneResult(r.hygiene_after, "hygiene-reach-0.52").detail;
}

// The last step rounds facings to whole degrees and polishes what that
// cost; judged by the file's tiers alone, that polish pulled the office
// chair the hygiene stage had drawn out back under its desk (a home office
// written from the specs alone, bench/data/outside_rooms_2).
TEST(Solver, TheLastPolishKeepsWhatTheHygieneStageWon) {
  const std::string dir = Source("bench/data/outside_rooms_2/home_office/");
  Scene scene = LoadScene(dir + "scene.json");
  RoomModel room = BuildRoom(scene, "scene");
  ConstraintSet set = LoadConstraints(dir + "constraints.json");
  BindToScene(&set, scene);
  SolveOptions opt;
  opt.time_limit_s = 1000;  // ends by its rounds: the same scene on any machine
  opt.search_rounds = 24;
  SolveResult r = SolveLayout(scene, room, set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  ASSERT_FALSE(r.hygiene_after.results.empty());
  for (const auto& h : r.hygiene_after.results)
    if (h.id == "hygiene-no-tuck") {
      EXPECT_TRUE(h.pass()) << h.detail;
    }
}

// With no supported constraint in the file, the implicit one puts a wall
// cabinet back on its wall (outside_rooms_6 F2: one floated 0.44 m off).
TEST(Solver, AWallItemGoesBackToAWallWithoutASupportedRule) {
  Json cons = BasicConstraints();
  Case c = MakeCase(3.0, 2.5, {{"sink", 0.0, -0.95, 0.6, 0.5, 180}}, cons);
  // The north wall's inner face is z = -1.25: the cabinet's back is 0.4 m off it.
  Json cabinet = {{"name", "cabinet"}, {"placement", "wall"}, {"location", {0.9, 1.5, -0.675}},
                  {"dimensions", {1.0, 0.6, 0.35}}, {"facing", 180}};
  Json sj = SceneToJson(c.scene);
  sj["furniture"].push_back(cabinet);
  Scene scene = SceneFromJson(sj, "scene");
  ConstraintSet set = ParseConstraints(Json{{"format", "function2scene/constraints@1"}, {"constraints", cons}}, "c.json");
  BindToScene(&set, scene);
  AddImplicitConstraints(&set);
  ASSERT_TRUE(std::any_of(set.constraints.begin(), set.constraints.end(),
                          [](const Constraint& k) { return k.id == "implicit-supported"; }));
  ASSERT_TRUE(ResultOf(Evaluate(scene, c.room, set), "implicit-supported").fail());
  SolveOptions opt;
  opt.time_limit_s = 5;
  SolveResult r = SolveLayout(scene, c.room, set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_TRUE(ResultOf(r.after, "implicit-supported").pass()) << ResultOf(r.after, "implicit-supported").detail;
}

// solver/constructive_start: a layout built afresh for the third start.
// Five items piled on one spot come apart, each inside, on nothing, clear
// of the door, the largest in a corner, the one a constraint sends to a
// named wall against that wall, a fixed item where it stood and a lamp on
// the nightstand with it.
TEST(ConstructiveStart, APileOfItemsIsFurnishedAlongTheWalls) {
  Json cons = BasicConstraints();
  cons.push_back({{"id", "wall"}, {"criterion", "S2"}, {"kind", "against_wall"}, {"targets", "desk"}, {"wall", "wall_e"}});
  cons.push_back({{"id", "near"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "nightstand"}, {"b", "bed"}, {"max_m", 0.3}});
  Case c = MakeCase(4.0, 3.5,
                    {{"bed", 0.0, 0.0, 1.6, 2.0, 0}, {"wardrobe", 0.1, 0.0, 1.2, 0.6, 0}, {"desk", 0.0, 0.1, 1.4, 0.7, 0},
                     {"nightstand", 0.1, 0.1, 0.5, 0.4, 0}, {"radiator", 1.2, -1.65, 0.8, 0.15, 180}},
                    cons, 1.2);
  Json scene = SceneToJson(c.scene);
  scene["furniture"][4]["fixed"] = true;
  scene["furniture"].push_back({{"name", "lamp"}, {"orientation", "directional"}, {"location", {0.15, 0.95, 0.1}},
                                {"dimensions", {0.2, 0.3, 0.2}}, {"facing", 0}, {"placement", "on:nightstand"}});
  c.scene = SceneFromJson(scene, "test.scene.json");
  BindToScene(&c.set, c.scene);
  ASSERT_FALSE(Evaluate(c.scene, c.room, c.set).t1_all_pass());
  std::mt19937 rng(1);
  Scene built = ConstructiveLayout(c.scene, c.room, c.set, &rng);
  Evaluation e = Evaluate(built, c.room, c.set);
  for (const char* id : {"in", "overlap", "swing", "approach", "wall"}) EXPECT_TRUE(ResultOf(e, id).pass()) << id << ": " << ResultOf(e, id).detail;
  EXPECT_TRUE(ResultOf(e, "near").pass()) << ResultOf(e, "near").detail;
  const Item& bed = *built.FindItem("bed");
  Box bed_box{PoseFromFacing(bed.location.x(), bed.location.z(), bed.facing), 0.8, 1.0};
  int walls = 0;
  for (const auto& w : c.room.walls) {
    int near = 0;
    for (const auto& p : BoxPolygon(bed_box)) near += PointSegmentDistance(p, w.start, w.end) < 0.03;
    walls += near >= 2;
  }
  EXPECT_EQ(walls, 2) << "the bed at " << bed.location.x() << ", " << bed.location.z();
  const Item &radiator = *built.FindItem("radiator"), &r0 = *c.scene.FindItem("radiator");
  EXPECT_EQ(radiator.location, r0.location);
  const Item &lamp = *built.FindItem("lamp"), &stand = *built.FindItem("nightstand");
  EXPECT_NEAR((Vec2(lamp.location.x(), lamp.location.z()) - Vec2(stand.location.x(), stand.location.z())).norm(),
              std::hypot(0.05, 0.0), 1e-9);
  // The same seed builds the same layout.
  std::mt19937 rng2(1);
  EXPECT_EQ(SceneToJson(ConstructiveLayout(c.scene, c.room, c.set, &rng2)), SceneToJson(built));
}

// A room with no walls to furnish along is left as it came.
TEST(ConstructiveStart, ARoomWithoutWallsIsLeftAsItCame) {
  Case c = MakeCase(4.0, 3.5, {{"bed", 0.0, 0.0, 1.6, 2.0, 0}}, BasicConstraints());
  c.room.walls.clear();
  std::mt19937 rng(1);
  EXPECT_EQ(SceneToJson(ConstructiveLayout(c.scene, c.room, c.set, &rng)), SceneToJson(c.scene));
}

TEST(Solver, SpareRoomT1PassesInEveryMode) {
  Scene scene = LoadScene(Source("examples/spare_room/scene.json"));
  RoomModel room = BuildRoom(scene, "scene");
  ConstraintSet set = LoadConstraints(Source("examples/spare_room/constraints.json"));
  BindToScene(&set, scene);
  SolveOptions opt;
  opt.time_limit_s = 30;
  SolveResult r = SolveLayout(scene, room, set, opt);
  EXPECT_TRUE(r.after.t1_all_pass());
  EXPECT_GT(r.after.numeric_passed(), r.before.numeric_passed());
}

TEST(Solver, NeverLexicographicallyWorseOnRandomInstances) {
  std::mt19937 rng(7);
  for (int instance = 0; instance < 12; ++instance) {
    auto u = [&](double lo, double hi) { return lo + (hi - lo) * (double(rng()) / 4294967296.0); };
    double W = u(3.0, 5.0), D = u(3.0, 4.5);
    std::vector<std::tuple<std::string, double, double, double, double, double>> items;
    int n = 3 + int(rng() % 4);
    for (int k = 0; k < n; ++k)
      items.emplace_back("item" + std::to_string(k), u(-W / 2, W / 2), u(-D / 2, D / 2), u(0.4, 1.4), u(0.4, 1.0),
                         90.0 * (rng() % 4));
    Json cons = BasicConstraints();
    cons.push_back({{"id", "path"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                    {"to", "item0"}, {"min_width_m", 0.8}});
    cons.push_back({{"id", "front"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "item1"},
                    {"side", "front"}, {"depth_m", 0.5}});
    cons.push_back({{"id", "near"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "item2"}, {"b", "item0"},
                    {"max_m", 1.0}});
    Case c = MakeCase(W, D, items, cons, u(-W / 2 + 0.6, W / 2 - 0.6));
    SolveOptions opt;
    opt.seed = unsigned(instance + 1);
    opt.time_limit_s = 10;
    opt.search_rounds = 2;
    SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
    TierScore before = TierScore::Of(r.before), after = TierScore::Of(r.after);
    EXPECT_FALSE(before.BetterThan(after)) << "instance " << instance;
    // Stage by stage: solving a later tier never makes an earlier one worse.
    for (size_t k = 1; k < r.tiers.size(); ++k) {
      const auto& prev = r.tiers[k - 1].failures_after;
      const auto& cur = r.tiers[k].failures_after;
      for (int t = 1; t <= r.tiers[k - 1].tier; ++t) {
        if (cur[t] != prev[t]) {
          EXPECT_LT(cur[t], prev[t]) << "instance " << instance << " stage " << r.tiers[k].tier << " tier " << t;
          break;
        }
      }
    }
  }
}

TEST(Solver, SameSeedSameSceneWhateverTheThreadCount) {
  Scene scene = LoadScene(Source("examples/spare_room/scene.json"));
  RoomModel room = BuildRoom(scene, "scene");
  ConstraintSet set = LoadConstraints(Source("examples/spare_room/constraints.json"));
  BindToScene(&set, scene);
  SolveOptions opt;
  opt.seed = 3;
  opt.time_limit_s = 1e6;  // a time limit would make the result depend on speed
  opt.search_rounds = 3;
  opt.starts = 2;  // a later start too (the built third one uses no threads; its own test checks its seed)
  opt.threads = 1;
  SolveResult a = SolveLayout(scene, room, set, opt);
  opt.threads = 3;
  SolveResult b = SolveLayout(scene, room, set, opt);
  EXPECT_EQ(a.starts_run, 2);
  EXPECT_EQ(a.start_chosen, b.start_chosen);
  EXPECT_EQ(SceneToJson(a.scene).dump(), SceneToJson(b.scene).dump());
}

TEST(Solver, OvercrowdedRoomEndsWithAClearReport) {
  // Three 1.5 m squares cannot all fit in a 2.2 x 2.2 m room.
  Case c = MakeCase(2.2, 2.2, {{"a", 0, 0, 1.5, 1.5, 0}, {"b", 0.2, 0.1, 1.5, 1.5, 0}, {"c", -0.1, 0.2, 1.5, 1.5, 0}},
                    BasicConstraints());
  SolveOptions opt;
  opt.time_limit_s = 5;
  SolveResult r = SolveLayout(c.scene, c.room, c.set, opt);
  EXPECT_FALSE(r.after.t1_all_pass());
  EXPECT_LT(r.time_s, 15.0);
  bool reported = false;
  for (const auto& res : r.after.results) reported = reported || (res.id == "overlap" && res.fail() && !res.offenders.empty());
  EXPECT_TRUE(reported);
  for (const auto& it : r.scene.furniture) EXPECT_TRUE(std::isfinite(it.location.x()) && std::isfinite(it.location.z()));
}

TEST(Solver, ItemLargerThanTheRoomIsRejectedWithItsPointer) {
  try {
    MakeCase(2.0, 2.0, {{"bed", 0, 0, 2.5, 1.6, 0}}, BasicConstraints());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/furniture/0/dimensions");
    EXPECT_NE(std::string(e.what()).find("cannot fit the room"), std::string::npos);
  }
}

}  // namespace
}  // namespace f2s
