// Scene files: load -> SceneToJson -> SceneFromJson gives the same scene,
// field by field; unknown keys survive; facings are normalized.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

using f2s_test::FixturePath;
using f2s_test::SourcePath;

void ExpectVecNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  EXPECT_NEAR(a.x(), b.x(), 1e-9) << what;
  EXPECT_NEAR(a.y(), b.y(), 1e-9) << what;
  EXPECT_NEAR(a.z(), b.z(), 1e-9) << what;
}

void ExpectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.extra, b.extra);
  EXPECT_EQ(a.zones, b.zones);
  ASSERT_EQ(a.structure.size(), b.structure.size());
  for (size_t i = 0; i < a.structure.size(); ++i) {
    const StructureElement& x = a.structure[i];
    const StructureElement& y = b.structure[i];
    SCOPED_TRACE("structure " + x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.kind_explicit, y.kind_explicit);
    ExpectVecNear(x.location, y.location, "location");
    ExpectVecNear(x.dimensions, y.dimensions, "dimensions");
    ASSERT_EQ(x.facing.has_value(), y.facing.has_value());
    if (x.facing) {
      EXPECT_NEAR(*x.facing, *y.facing, 1e-9);
    }
    EXPECT_EQ(x.color, y.color);
    EXPECT_EQ(x.has_holes_key, y.has_holes_key);
    ASSERT_EQ(x.holes.size(), y.holes.size());
    for (size_t h = 0; h < x.holes.size(); ++h) {
      EXPECT_NEAR(x.holes[h].u, y.holes[h].u, 1e-9);
      EXPECT_NEAR(x.holes[h].v, y.holes[h].v, 1e-9);
      EXPECT_NEAR(x.holes[h].width, y.holes[h].width, 1e-9);
      EXPECT_NEAR(x.holes[h].height, y.holes[h].height, 1e-9);
      EXPECT_EQ(x.holes[h].extra, y.holes[h].extra);
    }
    EXPECT_EQ(x.swing, y.swing);
    EXPECT_EQ(x.hinge, y.hinge);
    EXPECT_EQ(x.main, y.main);
    ASSERT_EQ(x.polygon.has_value(), y.polygon.has_value());
    if (x.polygon) {
      ASSERT_EQ(x.polygon->size(), y.polygon->size());
      for (size_t k = 0; k < x.polygon->size(); ++k) EXPECT_LT(((*x.polygon)[k] - (*y.polygon)[k]).norm(), 1e-9);
    }
    EXPECT_EQ(x.extra, y.extra);
  }
  ASSERT_EQ(a.furniture.size(), b.furniture.size());
  for (size_t i = 0; i < a.furniture.size(); ++i) {
    const Item& x = a.furniture[i];
    const Item& y = b.furniture[i];
    SCOPED_TRACE("item " + x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.orientation, y.orientation);
    ExpectVecNear(x.location, y.location, "location");
    ExpectVecNear(x.dimensions, y.dimensions, "dimensions");
    EXPECT_NEAR(x.facing, y.facing, 1e-9);
    EXPECT_EQ(x.color, y.color);
    EXPECT_EQ(x.category, y.category);
    EXPECT_EQ(x.category_given, y.category_given);
    EXPECT_EQ(x.placement.kind, y.placement.kind);
    EXPECT_EQ(x.placement.parent, y.placement.parent);
    EXPECT_EQ(x.placement_given, y.placement_given);
    EXPECT_EQ(x.fixed, y.fixed);
    ASSERT_EQ(x.states.size(), y.states.size());
    for (const auto& [name, st] : x.states) {
      ASSERT_TRUE(y.states.count(name)) << name;
      const ItemState& sy = y.states.at(name);
      ASSERT_EQ(st.dimensions.has_value(), sy.dimensions.has_value());
      if (st.dimensions) ExpectVecNear(*st.dimensions, *sy.dimensions, "state dimensions");
      ExpectVecNear(st.offset, sy.offset, "state offset");
      EXPECT_EQ(st.extra, sy.extra);
    }
    ASSERT_EQ(x.poses.size(), y.poses.size());
    for (const auto& [mode, p] : x.poses) {
      ASSERT_TRUE(y.poses.count(mode)) << mode;
      ExpectVecNear(p.location, y.poses.at(mode).location, "pose location");
      EXPECT_NEAR(p.facing, y.poses.at(mode).facing, 1e-9);
    }
    EXPECT_EQ(x.extra, y.extra);
  }
}

TEST(SceneRoundTrip, SpareRoomExample) {
  const std::string path = SourcePath("examples/spare_room/scene.json");
  Scene a = LoadScene(path);
  ASSERT_EQ(a.structure.size(), 10u);
  ASSERT_EQ(a.furniture.size(), 16u);
  Scene b = SceneFromJson(SceneToJson(a), "roundtrip");
  ExpectSameScene(a, b);
  // What was inferred stays inferred, what was given stays given.
  const Item* chair = b.FindItem("office_chair");
  ASSERT_NE(chair, nullptr);
  EXPECT_EQ(chair->category, "chair");
  EXPECT_FALSE(chair->category_given);
  const Item* monitor = b.FindItem("monitor_left");
  ASSERT_NE(monitor, nullptr);
  EXPECT_EQ(monitor->placement.kind, PlacementKind::kOn);
  EXPECT_EQ(monitor->placement.parent, "desk");
  EXPECT_TRUE(monitor->placement_given);
  const Item* sofa = b.FindItem("sofa_bed");
  ASSERT_NE(sofa, nullptr);
  ASSERT_TRUE(sofa->states.count("deployed"));
  EXPECT_NEAR(sofa->states.at("deployed").offset.z(), 0.575, 1e-12);
  EXPECT_NEAR(sofa->states.at("deployed").dimensions->z(), 2.1, 1e-12);
  // The spec's `"holes": []` is kept as written.
  EXPECT_TRUE(b.FindStructure("wall_e")->has_holes_key);
  EXPECT_TRUE(SceneToJson(b)["room_structure"][3].contains("holes"));
}

TEST(SceneRoundTrip, PaperSampleRoom) {
  Scene a = LoadScene(FixturePath("paper_room.scene.json"));
  const StructureElement* wn = a.FindStructure("wall_n");
  ASSERT_NE(wn, nullptr);
  EXPECT_EQ(wn->kind, StructureKind::kWall);  // from the name prefix
  EXPECT_FALSE(wn->kind_explicit);
  EXPECT_EQ(wn->location, Eigen::Vector3d(0, 1.2, -2.26));
  EXPECT_EQ(wn->dimensions, Eigen::Vector3d(3.5, 2.4, 0.02));
  ASSERT_TRUE(wn->facing.has_value());
  EXPECT_EQ(*wn->facing, 180.0);
  ASSERT_EQ(wn->holes.size(), 1u);
  EXPECT_EQ(wn->holes[0].u, 1.1);
  EXPECT_EQ(wn->holes[0].v, -0.15);
  EXPECT_EQ(wn->holes[0].width, 0.9);
  EXPECT_EQ(wn->holes[0].height, 2.1);
  const Item* bed = a.FindItem("bunk_bed");
  ASSERT_NE(bed, nullptr);
  EXPECT_EQ(bed->location, Eigen::Vector3d(0.75, 0.825, -1.75));
  EXPECT_EQ(bed->dimensions, Eigen::Vector3d(2.0, 1.65, 1.0));
  EXPECT_EQ(bed->facing, 180.0);
  EXPECT_EQ(bed->category, "bed");
  EXPECT_EQ(bed->placement.kind, PlacementKind::kFloor);  // bottom 0.825 - 1.65/2 = 0

  Json out = SceneToJson(a);
  Scene b = SceneFromJson(out, "roundtrip");
  ExpectSameScene(a, b);

  // Unknown keys survive, at their own level.
  EXPECT_EQ(out["_convention"].get<std::string>().substr(0, 24), "the paper's layout DSL s");
  EXPECT_EQ(out["room_structure"][4]["material"], "plaster");
  EXPECT_EQ(out["room_structure"][2]["holes"][0]["material"], "oak");
  EXPECT_EQ(out["furniture"][0]["material"], "pine");
  EXPECT_EQ(b.extra.at("_convention"), a.extra.at("_convention"));
  EXPECT_EQ(b.FindStructure("wall_s")->extra.at("material"), "plaster");
  EXPECT_EQ(b.FindStructure("wall_n")->holes[0].extra.at("material"), "oak");
  EXPECT_EQ(b.FindItem("bunk_bed")->extra.at("material"), "pine");
  // Derived fields are not written back as if they had been given.
  EXPECT_FALSE(out["furniture"][0].contains("category"));
  EXPECT_FALSE(out["furniture"][0].contains("placement"));
  EXPECT_FALSE(out["room_structure"][2].contains("type"));
}

TEST(SceneRoundTrip, OptionalAdditions) {
  Json j = ReadJsonFile(SourcePath("examples/spare_room/scene.json"));
  j["description"] = "the desk gets daylight";
  j["zones"] = Json::array({{{"id", "desk_area"}, {"center", {-0.9, -0.6}}, {"size_m", {1.0, 1.0}}}});
  j["room_structure"].push_back({{"name", "vent_1"}, {"type", "vent"}, {"location", {2.0, 0.05, 1.0}},
                                 {"dimensions", {0.3, 0.1, 0.3}}, {"facing", 270}, {"_note", "floor grille"}});
  for (auto& it : j["furniture"]) {
    if (it["name"] == "coffee_table")
      it["poses"] = {{"sleep", {{"location", {1.9, 0.21, -1.2}}, {"facing", 90}}}};
    if (it["name"] == "armchair") it["facing"] = 30.5;
    if (it["name"] == "bookshelf") it["fixed"] = true;
    if (it["name"] == "sofa_bed") it["states"]["deployed"]["label"] = "bed";
  }
  Scene a = SceneFromJson(j, "in");
  ASSERT_TRUE(a.description.has_value());
  const Item* table = a.FindItem("coffee_table");
  ASSERT_EQ(table->poses.size(), 1u);
  EXPECT_EQ(table->poses.at("sleep").facing, 90.0);
  EXPECT_EQ(a.FindItem("armchair")->facing, 30.5);
  EXPECT_TRUE(a.FindItem("bookshelf")->fixed);
  EXPECT_EQ(a.FindStructure("vent_1")->kind, StructureKind::kVent);

  Json out = SceneToJson(a);
  Scene b = SceneFromJson(out, "roundtrip");
  ExpectSameScene(a, b);
  EXPECT_EQ(out["description"], "the desk gets daylight");
  EXPECT_EQ(out["zones"], j["zones"]);
  EXPECT_EQ(out["room_structure"].back()["_note"], "floor grille");
  EXPECT_EQ(out["room_structure"].back()["type"], "vent");
  EXPECT_EQ(b.FindItem("sofa_bed")->states.at("deployed").extra.at("label"), "bed");
}

// Keys a file gave at their default values are written back: a floor
// centred on the origin keeps its `location`, a state its zero `offset`
// (readers of the paper's files index them).
TEST(SceneRoundTrip, DefaultValuedKeysStayWritten) {
  Json j = ReadJsonFile(SourcePath("examples/spare_room/scene.json"));
  for (auto& e : j["room_structure"])
    if (e["name"] == "floor") e["location"] = {0.0, 0.0, 0.0};
  for (auto& it : j["furniture"])
    if (it["name"] == "sofa_bed") it["states"]["deployed"]["offset"] = {0.0, 0.0, 0.0};
  Json out = SceneToJson(SceneFromJson(j, "in"));
  for (const auto& e : out["room_structure"])
    if (e["name"] == "floor") {
      EXPECT_EQ(e["location"], Json({0.0, 0.0, 0.0}));
    }
  for (const auto& it : out["furniture"])
    if (it["name"] == "sofa_bed") {
      EXPECT_EQ(it["states"]["deployed"]["offset"], Json({0.0, 0.0, 0.0}));
    }
}

TEST(SceneRoundTrip, ThroughAFileOnDisk) {
  Scene a = LoadScene(FixturePath("paper_room.scene.json"));
  const std::string path = ::testing::TempDir() + "/f2s_scene_roundtrip.json";
  WriteScene(a, path);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  ASSERT_FALSE(ss.str().empty());
  EXPECT_EQ(ss.str().back(), '\n');
  Scene b = LoadScene(path);
  ExpectSameScene(a, b);
  std::remove(path.c_str());
}

TEST(SceneFacing, NormalizedOnLoadAndWrittenCompactly) {
  Json j = ReadJsonFile(FixturePath("paper_room.scene.json"));
  j["furniture"][0]["facing"] = -180;  // the same bearing as 180
  j["furniture"].push_back(f2s_test::Item("stool", -1.0, 0.25, 1.0, 0.4, 0.5, 0.4, 450));  // 90
  j["furniture"].push_back(f2s_test::Item("chair", 1.0, 0.45, 1.0, 0.5, 0.9, 0.5, 359.9999999999));  // 0
  j["furniture"].push_back(f2s_test::Item("lamp", -1.0, 0.8, -0.5, 0.3, 1.6, 0.3, 30.25));
  Scene s = SceneFromJson(j, "in");
  EXPECT_EQ(s.FindItem("bunk_bed")->facing, 180.0);
  EXPECT_EQ(s.FindItem("stool")->facing, 90.0);
  EXPECT_EQ(s.FindItem("chair")->facing, 0.0);
  EXPECT_EQ(s.FindItem("lamp")->facing, 30.25);
  Json out = SceneToJson(s);
  EXPECT_TRUE(out["furniture"][1]["facing"].is_number_integer());
  EXPECT_EQ(out["furniture"][1]["facing"].get<int>(), 90);
  EXPECT_EQ(out["furniture"][2]["facing"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(out["furniture"][3]["facing"].get<double>(), 30.25);
}

TEST(SceneOutput, RoundsFloatNoise) {
  EXPECT_EQ(RoundForOutput(0.1 + 0.2), 0.3);
  EXPECT_EQ(RoundForOutput(1.23456749), 1.234567);
  EXPECT_FALSE(std::signbit(RoundForOutput(-1e-9)));  // no "-0" in files
  EXPECT_EQ(NormalizeBearingForOutput(-90), 270.0);
  EXPECT_EQ(NormalizeBearingForOutput(720), 0.0);
}

TEST(SceneStructure, KindFromTypeOrNamePrefix) {
  Scene s = LoadScene(SourcePath("examples/spare_room/scene.json"));
  EXPECT_EQ(s.FindStructure("floor")->kind, StructureKind::kFloor);
  EXPECT_EQ(s.FindStructure("ceiling")->kind, StructureKind::kCeiling);
  EXPECT_EQ(s.FindStructure("door_main")->kind, StructureKind::kDoor);
  EXPECT_EQ(s.FindStructure("radiator_n")->kind, StructureKind::kRadiator);
  EXPECT_EQ(s.FindStructure("door_main")->EffectiveHinge(), Hinge::kRight);
  EXPECT_EQ(s.FindStructure("door_main")->EffectiveSwing(), DoorSwing::kIn);
  // An explicit type wins over the name.
  Json j = ReadJsonFile(FixturePath("paper_room.scene.json"));
  j["room_structure"].push_back({{"name", "door_to_hall"}, {"type", "opening"}, {"location", {-1.76, 1.0, 1.0}},
                                 {"dimensions", {0.8, 2.0, 0.02}}, {"facing", 90}});
  Scene t = SceneFromJson(j, "in");
  EXPECT_EQ(t.FindStructure("door_to_hall")->kind, StructureKind::kOpening);
}

}  // namespace
}  // namespace f2s
