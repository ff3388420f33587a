// The paper's evaluation tools against hand-computed values.
#include <gtest/gtest.h>

#include "checks/layout.h"
#include "checks/paper_tools.h"
#include "dsl/constraints_io.h"
#include "dsl/scene_io.h"

namespace f2s {
namespace {

Json Wall(const std::string& name, double x, double z, double len, double facing) {
  return {{"name", name}, {"location", {x, 1.25, z}}, {"dimensions", {len, 2.5, 0.1}}, {"facing", facing}};
}
Json Box(const std::string& name, double x, double z, double w, double d, double facing, double h = 0.8) {
  return {{"name", name}, {"orientation", "directional"}, {"location", {x, h / 2, z}}, {"dimensions", {w, h, d}}, {"facing", facing}};
}

class PaperTools : public ::testing::Test {
 protected:
  void SetUp() override {
    // A 4 x 4 m room (inner faces at +-2), a window in the north wall.
    Json rs = Json::array({Wall("wall_n", 0, -2.05, 4.2, 180), Wall("wall_e", 2.05, 0, 4.2, 270), Wall("wall_s", 0, 2.05, 4.2, 0),
                           Wall("wall_w", -2.05, 0, 4.2, 90)});
    rs.push_back({{"name", "window_n"}, {"type", "window"}, {"location", {0, 1.5, -2.05}}, {"dimensions", {1.0, 1.0, 0.05}}, {"facing", 180}});
    Json f = Json::array({Box("a", -0.5, 0, 1, 1, 180), Box("b", 0.3, 0, 1, 1, 180),          // overlap 0.2 x 1
                          Box("c", -1.0, 1.4, 1, 1, 180), Box("d", 0.8, 1.4, 1, 1, 180),        // a 0.8 m gap at x in [-0.5, 0.3]
                          Box("tall", 1.0, -1.6, 0.6, 0.6, 150, 2.2),                           // 150 deg, 2.2 m high
                          Box("chair", -1.2, -1.0, 0.5, 0.5, 0)});                              // faces north: 0.75 m to the wall
    scene_ = SceneFromJson({{"room_structure", rs}, {"furniture", f}}, "tools.scene.json");
    room_ = BuildRoom(scene_, "tools.scene.json");
    Mode m;
    m.id = "default";
    set_.modes.push_back(m);
    layout_ = BuildModeLayout(scene_, set_.modes[0]);
    ctx_ = std::make_unique<CheckContext>(scene_, room_, set_, set_.modes[0], layout_);
  }
  Json Run(const std::string& name, const Json& args) { return RunPaperTool(name, args, *ctx_); }

  Scene scene_;
  RoomModel room_;
  ConstraintSet set_;
  ModeLayout layout_;
  std::unique_ptr<CheckContext> ctx_;
};

TEST_F(PaperTools, OverlapRatioIsIntersectionOverTheSmallerFootprint) {
  EXPECT_NEAR(Run("bbox_collision", {{"obj_a", "a"}, {"obj_b", "b"}}).get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(Run("bbox_collision", {{"obj_a", "a"}, {"obj_b", "d"}}).get<double>(), 0.0, 1e-12);
}

TEST_F(PaperTools, BoundaryAndSizeRatio) {
  EXPECT_TRUE(Run("boundary_check", {{"obj", "a"}}).get<bool>());
  EXPECT_NEAR(Run("size_ratio", {{"obj", "a"}}).get<double>(), 100.0 / 16.0, 1e-9);
  EXPECT_TRUE(Run("object_exist", {{"name", "tall"}}).get<bool>());
  EXPECT_FALSE(Run("object_exist", {{"name", "ghost"}}).get<bool>());
  Json info = Run("object_info", {{"name", "tall"}});
  EXPECT_NEAR(info["dimensions"][1].get<double>(), 2.2, 1e-9);
  EXPECT_NEAR(info["location"][0].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(info["facing"].get<double>(), 150.0, 1e-9);
}

TEST_F(PaperTools, WallAngleIsTheFacingAgainstTheNearestWallsNormal) {
  // "tall" stands 0.1 m from the north wall (facing 180), 0.7 m from the east one.
  EXPECT_NEAR(Run("wall_angle_check", {{"obj", "tall"}}).get<double>(), 30.0, 1e-9);
}

TEST_F(PaperTools, PathWidthIsTwiceTheClearanceOfTheGivenPath) {
  // Straight through the 0.8 m gap between c and d, 0.5 m from the south wall.
  Json r = Run("path_width", {{"path", {{-0.1, 0.6}, {-0.1, 1.9}}}});
  EXPECT_NEAR(r["min_width"].get<double>(), 0.2, 1e-9) << "0.1 m from the south wall at z = 1.9";
  r = Run("path_width", {{"path", {{-0.1, 1.0}, {-0.1, 1.5}}}});
  EXPECT_NEAR(r["min_width"].get<double>(), 0.8, 1e-9);
}

TEST_F(PaperTools, PathfindingAvoidsObstaclesAtTheGivenWidth) {
  Json path = Run("pathfinding", {{"start", {-1.7, 1.7}}, {"end", {1.7, -0.8}}, {"width", 0.3}});
  ASSERT_TRUE(path.is_array());
  EXPECT_GE(path.size(), 2u);
  Json w = Run("path_width", {{"path", path}});
  EXPECT_GE(w["min_width"].get<double>(), 0.3 - 1e-3);
  EXPECT_TRUE(Run("pathfinding", {{"start", {-1.7, 1.7}}, {"end", {1.7, -0.8}}, {"width", 3.0}}).is_null());
}

TEST_F(PaperTools, ChairClearanceFrontAndRear) {
  Json r = Run("chair_clearance", {{"chair", "chair"}});
  EXPECT_NEAR(r["front_clearance"].get<double>(), 0.75, 1e-6);  // front face at z = -1.25, wall at -2
  EXPECT_NEAR(r["rear_clearance"].get<double>(), 1.65, 1e-6);   // rear face at z = -0.75; box c starts at z = 0.9 (a, b end at x = -1)
}

TEST_F(PaperTools, SightlinesAndReach) {
  Json r = Run("inbetween_check", {{"point_a", {-1.8, 0.0}}, {"point_b", {1.8, 0.0}}, {"height", 0.5}});
  EXPECT_EQ(r["status"], "blocked");
  r = Run("inbetween_check", {{"point_a", {-1.8, 0.0}}, {"point_b", {1.8, 0.0}}, {"height", 1.5}});
  EXPECT_EQ(r["status"], "clear");
  EXPECT_EQ(Run("reach_check", {{"obj", "tall"}}).get<std::string>(), "too_high");
  EXPECT_EQ(Run("reach_check", {{"obj", "a"}}).get<std::string>(), "reachable");
  EXPECT_NEAR(Run("total_path_length", {{"sequence", {"point:[0, 0]", "point:[3, 4]"}}}).get<double>(), 5.0, 1e-12);
}

TEST_F(PaperTools, BadArgumentsNameThePointer) {
  try {
    Run("bbox_collision", {{"obj_a", "a"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "");
    EXPECT_NE(std::string(e.what()).find("obj_b"), std::string::npos);
  }
  EXPECT_THROW(Run("no_such_tool", Json::object()), InputError);
}

}  // namespace
}  // namespace f2s
