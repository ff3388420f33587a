// The SVG plan: well-formed XML with the elements a reader looks for.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "render/plan.h"
#include "render/svg_canvas.h"
#include "tests/render/render_test_support.h"

namespace {

using namespace f2s_render_test;
using f2s::render::PlanInput;
using f2s::render::PlanOptions;
using f2s::render::RenderPlanSvg;

std::unique_ptr<XmlNode> ParseOrFail(const std::string& svg) {
  XmlParser p(svg);
  auto root = p.Parse();
  EXPECT_TRUE(root) << p.error();
  return root;
}

// The plan group of one mode.
const XmlNode* ModePlan(const XmlNode& root, const std::string& mode) {
  auto plans = root.All("g", "mode-" + mode);
  return plans.empty() ? nullptr : plans[0];
}

TEST(PlanSvg, WellFormedWithWallsDoorArcLabelsAndPath) {
  Case c = MakeCase();
  std::string svg = RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day");
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u);
  auto root = ParseOrFail(svg);
  ASSERT_TRUE(root);
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->Attr("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(root->Attr("width"), "1000");
  EXPECT_FALSE(root->Attr("viewBox").empty());

  // Four walls, each a filled polygon with thickness (four distinct corners).
  auto walls = root->All("polygon", "wall");
  EXPECT_EQ(walls.size(), 4u);
  // The hinged door: one swing arc (an SVG arc command) and one leaf.
  auto arcs = root->All("path", "door-arc");
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_NE(arcs[0]->Attr("d").find(" A "), std::string::npos);
  EXPECT_EQ(root->All("line", "door-leaf").size(), 1u);
  EXPECT_EQ(root->All("g", "window").size(), 1u);
  EXPECT_EQ(root->All("g", "radiator").size(), 1u);

  // Every item labelled, the odd name escaped and read back intact.
  std::set<std::string> labels;
  for (const auto* t : root->All("text", "item-label")) labels.insert(t->AllText());
  for (const auto& it : c.scene.furniture) EXPECT_TRUE(labels.count(it.name)) << it.name;
  EXPECT_NE(svg.find("lamp &lt;&amp;&gt; &quot;x&quot;"), std::string::npos);
  // Front marks on directional and axial items (desk, chair, sofa, box), none on the symmetric lamp.
  EXPECT_GE(root->All("polygon", "front-mark").size(), 4u);

  // The path constraint passes: its waypoints as a polyline, and the
  // bottleneck with its clear width.
  auto paths = root->All("g", "circulation-path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0]->HasClass("pass"));
  auto lines = paths[0]->All("polyline", "path-line");
  ASSERT_EQ(lines.size(), 1u);
  std::string points = lines[0]->Attr("points");
  EXPECT_GE(std::count(points.begin(), points.end(), ','), 2);
  auto bl = root->All("text", "bottleneck-label");
  ASSERT_FALSE(bl.empty());
  EXPECT_NE(bl[0]->AllText().find(" m clear"), std::string::npos);

  // Clearance box behind the chair, the zone's hull and free rectangle.
  EXPECT_EQ(root->All("g", "clearance-box").size(), 1u);
  EXPECT_EQ(root->All("g", "zone-hull").size(), 1u);
  EXPECT_EQ(root->All("g", "zone-rect").size(), 1u);
  // Legend and scale bar.
  EXPECT_EQ(root->All("g", "legend").size(), 1u);
  EXPECT_EQ(root->All("g", "scale-bar").size(), 1u);
  // No offenders when nothing fails.
  EXPECT_TRUE(root->All("g", "offender").empty());
}

TEST(PlanSvg, OnePlanPerModeWithTheModesStates) {
  Case c = MakeCase();
  std::string svg = RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "");
  auto root = ParseOrFail(svg);
  ASSERT_TRUE(root);
  const XmlNode* day = ModePlan(*root, "day");
  const XmlNode* night = ModePlan(*root, "night");
  ASSERT_TRUE(day);
  ASSERT_TRUE(night);
  // The deployed sofa bed is deeper at night: its footprint polygon differs.
  auto sofa = [](const XmlNode* plan) {
    for (const auto* g : plan->All("g", "item"))
      for (const auto& ch : g->children)
        if (ch->name == "title" && ch->text.rfind("sofa ", 0) == 0) return g->children[1]->Attr("points");
    return std::string();
  };
  EXPECT_FALSE(sofa(day).empty());
  EXPECT_NE(sofa(day), sofa(night));
  // Stacked: the image is taller than one plan.
  f2s::render::PlanView one(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day");
  EXPECT_GT(std::stoi(root->Attr("height")), one.height());
}

TEST(PlanSvg, FailingConstraintsMarkTheirOffenders) {
  f2s::Json furn = TestFurniture();
  // The box pushed into the sofa: no_overlap fails on both, and the box
  // now blocks the door's swing too.
  furn[4]["location"] = {1.3, 0.2, -0.3};
  Case c = MakeCase(furn);
  std::string svg = RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day");
  auto root = ParseOrFail(svg);
  ASSERT_TRUE(root);
  std::set<std::string> tips;
  for (const auto* g : root->All("g", "offender"))
    for (const auto& ch : g->children)
      if (ch->name == "title") tips.insert(ch->text.substr(0, ch->text.find(' ')));
  EXPECT_TRUE(tips.count("box"));
  EXPECT_TRUE(tips.count("sofa"));
  // The failing constraint is listed under the legend.
  bool listed = false;
  for (const auto* t : root->All("text", "failure")) listed = listed || t->AllText().find("S1-overlap") != std::string::npos;
  EXPECT_TRUE(listed);
}

TEST(PlanSvg, BlockedPathShowsTheBottleneck) {
  f2s::Json furn = TestFurniture();
  // A partition from wall to wall between the door and the sofa.
  furn.push_back({{"name", "partition"}, {"orientation", "directional"}, {"location", {0, 1.0, 0.7}},
                  {"dimensions", {4.0, 2.0, 0.3}}, {"facing", 180}});
  Case c = MakeCase(furn);
  auto root = ParseOrFail(RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day"));
  ASSERT_TRUE(root);
  auto paths = root->All("g", "circulation-path");
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0]->HasClass("fail"));
  auto markers = root->All("g", "bottleneck-marker");
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_TRUE(markers[0]->HasClass("fail"));
}

TEST(PlanSvg, APocketIsMarkedWhereItIs) {
  f2s::Json furn = TestFurniture();
  furn.push_back({{"name", "partition"}, {"orientation", "directional"}, {"location", {0, 1.0, 0.7}},
                  {"dimensions", {4.0, 2.0, 0.3}}, {"facing", 180}});
  f2s::Json cons = TestConstraints();
  cons["constraints"].push_back({{"id", "E1-navigable"}, {"criterion", "E1"}, {"kind", "navigable"}});
  Case c = MakeCase(furn, cons);
  auto root = ParseOrFail(RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day"));
  ASSERT_TRUE(root);
  auto pockets = root->All("g", "pocket");
  ASSERT_GE(pockets.size(), 1u);
  bool labelled = false;
  for (const auto* t : root->All("text", "pocket-label")) labelled = labelled || t->AllText().find("m2") != std::string::npos;
  EXPECT_TRUE(labelled);
  // Without a pocket, no marker.
  Case open = MakeCase(TestFurniture(), cons);
  auto root2 = ParseOrFail(RenderPlanSvg(PlanInput{&open.scene, &open.room, &open.set, nullptr}, "day"));
  ASSERT_TRUE(root2);
  EXPECT_TRUE(root2->All("g", "pocket").empty());
}

TEST(PlanSvg, SolverZonesFromTheScene) {
  Case c = MakeCase();
  // What the solver records: a free rectangle per zone and mode.
  c.scene.zones = f2s::Json::parse(
      R"([{"id": "work_area", "mode": "day", "center": [0.3, -0.8], "size_m": [0.8, 0.8], "facing": 180}])");
  auto tip = [](const XmlNode* g) { return g->children.empty() ? std::string() : g->children[0]->text; };
  auto day = ParseOrFail(RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "day"));
  ASSERT_TRUE(day);
  auto rects = day->All("g", "zone-rect");
  ASSERT_EQ(rects.size(), 1u);  // the solver's, instead of the check's
  EXPECT_NE(tip(rects[0]).find("placed by the solver"), std::string::npos);
  auto pts = rects[0]->All("polygon").at(0)->Attr("points");
  // At night the scene has none: the zone_free check's rectangle is drawn.
  auto night = ParseOrFail(RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "night"));
  ASSERT_TRUE(night);
  auto nrects = night->All("g", "zone-rect");
  ASSERT_EQ(nrects.size(), 1u);
  EXPECT_NE(tip(nrects[0]).find("found by the check"), std::string::npos);
  EXPECT_NE(nrects[0]->All("polygon").at(0)->Attr("points"), pts);
}

TEST(PlanSvg, SceneWithoutConstraints) {
  Case c = MakeCase();
  std::string svg = f2s::render::RenderPlanSvg(c.scene, c.room, nullptr, "", 640);
  auto root = ParseOrFail(svg);
  ASSERT_TRUE(root);
  EXPECT_EQ(root->Attr("width"), "640");
  EXPECT_EQ(root->All("polygon", "wall").size(), 4u);
  EXPECT_EQ(root->All("path", "door-arc").size(), 1u);
  EXPECT_TRUE(root->All("g", "circulation").empty());
  EXPECT_TRUE(ModePlan(*root, "default"));
  EXPECT_THROW(f2s::render::RenderPlanSvg(c.scene, c.room, nullptr, "day", 640), std::invalid_argument);
}

TEST(PlanSvg, UnknownModeIsAnError) {
  Case c = MakeCase();
  EXPECT_THROW(RenderPlanSvg(PlanInput{&c.scene, &c.room, &c.set, nullptr}, "evening"), std::invalid_argument);
  EXPECT_EQ(f2s::render::PlanModes(&c.set, "").size(), 2u);
}

TEST(PlanSvg, DoorKindsAndOpenings) {
  f2s::Json rs = TestRoomStructure();
  rs[6]["swing"] = "out";
  // A sliding door on the east wall and an open threshold on the west wall.
  rs.push_back({{"name", "door_closet"}, {"type", "door"}, {"location", {2.05, 1.05, -0.8}},
                {"dimensions", {0.8, 2.1, 0.05}}, {"facing", 270}, {"swing", "sliding"}});
  rs.push_back({{"name", "arch"}, {"type", "opening"}, {"location", {-2.05, 1.05, 0.6}},
                {"dimensions", {0.9, 2.1, 0.05}}, {"facing", 90}});
  f2s::Scene s = f2s::SceneFromJson(f2s::Json{{"room_structure", rs}, {"furniture", f2s::Json::array()}}, "t.json");
  f2s::RoomModel room = f2s::BuildRoom(s, "t.json");
  auto root = ParseOrFail(f2s::render::RenderPlanSvg(s, room, nullptr, "", 800));
  ASSERT_TRUE(root);
  EXPECT_EQ(root->All("g", "door").size(), 2u);
  EXPECT_EQ(root->All("g", "opening").size(), 1u);
  auto arcs = root->All("path", "door-arc");
  ASSERT_EQ(arcs.size(), 1u);
  EXPECT_TRUE(arcs[0]->HasClass("out"));
}

TEST(SvgCanvas, EscapesAndNumbers) {
  EXPECT_EQ(f2s::render::XmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(f2s::render::SvgNum(1.0), "1");
  EXPECT_EQ(f2s::render::SvgNum(-0.001), "0");
  EXPECT_EQ(f2s::render::SvgNum(2.345), "2.35");
  f2s::render::SvgCanvas c(10, 10);
  c.BeginGroup("x", "tip <1>");
  c.Text(f2s::render::Px(1, 1), "a & b", f2s::render::Font{});
  std::string svg = c.Finish();  // closes the open group
  XmlParser p(svg);
  auto root = p.Parse();
  ASSERT_TRUE(root) << p.error();
  EXPECT_EQ(root->All("text").at(0)->text, "a & b");
  EXPECT_EQ(root->All("g", "x").size(), 1u);
}

}  // namespace
