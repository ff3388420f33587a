// What the loader infers where the file is silent: placements and categories.
#include <gtest/gtest.h>

#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

using f2s_test::FixturePath;
using f2s_test::Item;

TEST(PlacementInference, SmallRoomFixture) {
  // small_room: inner faces x = +-2, z = +-1.5; ceiling entry at 2.5 m.
  Scene s = LoadScene(FixturePath("small_room.scene.json"));
  // desk: bottom 0.375 - 0.75 / 2 = 0.
  EXPECT_EQ(s.FindItem("desk")->placement.kind, PlacementKind::kFloor);
  // desk_lamp: bottom 0.95 - 0.2 = 0.75 = the desk's top, centre over the desk.
  EXPECT_EQ(s.FindItem("desk_lamp")->placement.kind, PlacementKind::kOn);
  EXPECT_EQ(s.FindItem("desk_lamp")->placement.parent, "desk");
  // wall_shelf: facing east, 0.2 deep, centre x = -1.9: its back is on the
  // west wall's inner face (x = -2); bottom 1.35.
  EXPECT_EQ(s.FindItem("wall_shelf")->placement.kind, PlacementKind::kWall);
  // pendant_light: top 2.35 + 0.15 = 2.5, the ceiling.
  EXPECT_EQ(s.FindItem("pendant_light")->placement.kind, PlacementKind::kCeiling);
  for (const auto& it : s.furniture) EXPECT_FALSE(it.placement_given) << it.name;
}

Json Room() { return f2s_test::RectRoomStructure(4.0, 3.0, 0.1, 0.0, 2.5); }

PlacementKind PlacementOf(const Json& item, const std::string& name, Json extra_items = Json::array()) {
  Json furn = extra_items;
  furn.push_back(item);
  Scene s = SceneFromJson(f2s_test::SceneJson(Room(), furn), "test");
  return s.FindItem(name)->placement.kind;
}

TEST(PlacementInference, Boundaries) {
  // Within 2 cm of the floor counts as on it (bottom 0.015).
  EXPECT_EQ(PlacementOf(Item("box", 0, 0.265, 0, 0.5, 0.5, 0.5), "box"), PlacementKind::kFloor);
  // Off the floor, 0.3 m from every wall, on nothing: not a wall item.
  EXPECT_NE(PlacementOf(Item("box", 0, 1.0, 0, 0.5, 0.5, 0.5), "box"), PlacementKind::kWall);
  // The same box with its back against the north wall's inner face (z = -1.5).
  EXPECT_EQ(PlacementOf(Item("box", 0, 1.0, -1.25, 0.5, 0.5, 0.5), "box"), PlacementKind::kWall);
  // Top 1 cm below the ceiling (2.5 m, the walls' top here: no ceiling entry).
  EXPECT_EQ(PlacementOf(Item("fan", 0, 2.34, 0, 0.6, 0.3, 0.6), "fan"), PlacementKind::kCeiling);
}

TEST(PlacementInference, OnTopNeedsTheCentreOverTheParent) {
  Json table = Json::array({Item("table", 0, 0.375, 0, 1.0, 0.75, 0.6)});
  // Centre (0.4, 0.2) is over the 1.0 x 0.6 top: on:table.
  Json vase = Item("vase", 0.4, 0.9, 0.2, 0.2, 0.3, 0.2);
  Json furn = table;
  furn.push_back(vase);
  Scene s = SceneFromJson(f2s_test::SceneJson(Room(), furn), "t");
  EXPECT_EQ(s.FindItem("vase")->placement.kind, PlacementKind::kOn);
  EXPECT_EQ(s.FindItem("vase")->placement.parent, "table");
  // Centre 0.1 m beyond the table's east edge: not on it.
  EXPECT_NE(PlacementOf(Item("vase", 0.6, 0.9, 0, 0.2, 0.3, 0.2), "vase", table), PlacementKind::kOn);
}

TEST(PlacementInference, GivenPlacementIsKept) {
  Json furn = Json::array({Item("desk", 0, 0.375, 0, 1.2, 0.75, 0.6)});
  Json mon = Item("monitor", 0, 0.95, -0.1, 0.5, 0.4, 0.2);
  mon["placement"] = "wall";
  furn.push_back(mon);
  Scene s = SceneFromJson(f2s_test::SceneJson(Room(), furn), "t");
  EXPECT_EQ(s.FindItem("monitor")->placement.kind, PlacementKind::kWall);
  EXPECT_TRUE(s.FindItem("monitor")->placement_given);
  EXPECT_EQ(s.FindItem("monitor")->placement.ToString(), "wall");
  furn[1]["placement"] = "on:desk";
  s = SceneFromJson(f2s_test::SceneJson(Room(), furn), "t");
  EXPECT_EQ(s.FindItem("monitor")->placement.ToString(), "on:desk");
}

TEST(CategoryInference, FromTheName) {
  EXPECT_EQ(InferCategory("office_chair"), "chair");
  EXPECT_EQ(InferCategory("sofa_bed"), "sofa");  // the compound wins over the head noun
  EXPECT_EQ(InferCategory("coffee_table"), "table");
  EXPECT_EQ(InferCategory("desk_lamp"), "lamp");  // the head noun is last
  EXPECT_EQ(InferCategory("bunk_bed"), "bed");
  EXPECT_EQ(InferCategory("floor_lamp"), "lamp");
  EXPECT_EQ(InferCategory("TV-Stand"), "storage");
  EXPECT_EQ(InferCategory("Bookshelf 2"), "storage");
  EXPECT_EQ(InferCategory("monitor_left"), "screen");
  EXPECT_EQ(InferCategory("rug"), "rug");
  EXPECT_EQ(InferCategory("xyzzy"), "other");
}

TEST(CategoryInference, AppliedOnLoadUnlessGiven) {
  Scene s = LoadScene(f2s_test::SourcePath("examples/spare_room/scene.json"));
  EXPECT_EQ(s.FindItem("office_chair")->category, "chair");
  EXPECT_EQ(s.FindItem("coffee_table")->category, "table");
  EXPECT_EQ(s.FindItem("task_lamp")->category, "lamp");
  EXPECT_EQ(s.FindItem("bookshelf")->category, "storage");
  // Given: media_console would infer storage too; tv is given "screen".
  EXPECT_EQ(s.FindItem("tv")->category, "screen");
  EXPECT_TRUE(s.FindItem("tv")->category_given);
  EXPECT_FALSE(s.FindItem("office_chair")->category_given);
}

}  // namespace
}  // namespace f2s
