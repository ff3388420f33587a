// Constraint files: what the loader understands from a valid file (tiers,
// kind defaults, selectors, modes, clusters, zones) and binding to a scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "dsl/constraint_kinds.h"
#include "dsl/constraints_io.h"
#include "dsl/resolve.h"
#include "dsl/scene_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

using f2s_test::FixturePath;
using f2s_test::SourcePath;

const Constraint* Find(const ConstraintSet& set, const std::string& id) {
  for (const auto& c : set.constraints)
    if (c.id == id) return &c;
  return nullptr;
}

Json Minimal(const Json& constraints) {
  return {{"format", "function2scene/constraints@1"}, {"constraints", constraints}};
}

TEST(ConstraintKinds, DefaultTiersFollowThePaperTable) {
  // Paper, Table 1 (as the shared spec lists it).
  const std::map<std::string, int> expected = {{"S1", 1}, {"S2", 1}, {"S3", 2}, {"S4", 2}, {"E1", 2}, {"A1", 3},
                                               {"A2", 3}, {"E2", 4}, {"E3", 4}, {"E4", 4}, {"S5", 5}, {"A3", 5},
                                               {"A4", 5}, {"N2", 5}, {"N3", 5}, {"N1", 6}, {"N4", 6}};
  ASSERT_EQ(Criteria().size(), 17u);
  for (const auto& c : Criteria()) {
    ASSERT_TRUE(expected.count(c)) << c;
    EXPECT_EQ(DefaultTier(c), expected.at(c)) << c;
  }
  EXPECT_EQ(DefaultTier("S6"), 0);
  EXPECT_EQ(DefaultTier("s1"), 0);
}

TEST(ConstraintKinds, EveryKindOfTheSpecIsKnown) {
  const std::vector<std::string> spec = {
      "inside_room",   "no_overlap",     "supported",        "against_wall",    "wall_mount_solid",
      "door_swing_clear", "door_approach_clear", "threshold_clear", "window_clear", "use_face_open",
      "path_clearance", "sightline",     "clearance_zone",   "near",            "facing",
      "aligned",       "cluster_coherent", "size_ratio",     "visual_balance",  "reach",
      "body_fit",      "viewing",        "zone_free",        "zone_separation", "workflow",
      "daylight",      "glare",          "acoustic_separation", "heat_clearance", "llm_check",
      "vlm_check"};
  for (const auto& k : spec) EXPECT_NE(FindKind(k), nullptr) << k;
  // Kinds beyond the spec are extensions, each documented in docs/format.md.
  const std::vector<std::string> extensions = {"reachable", "navigable"};
  for (const auto& k : extensions) EXPECT_NE(FindKind(k), nullptr) << k;
  EXPECT_EQ(KindNames().size(), spec.size() + extensions.size());
  EXPECT_EQ(FindKind("size_ratio")->cls, KindClass::kCheckOnly);
  EXPECT_EQ(FindKind("body_fit")->cls, KindClass::kCheckOnly);
  EXPECT_EQ(FindKind("llm_check")->cls, KindClass::kJudged);
  EXPECT_EQ(FindKind("near")->cls, KindClass::kNumeric);
  // Parameter names are unique within a kind and never shadow a common field.
  std::set<std::string> common(CommonConstraintFields().begin(), CommonConstraintFields().end());
  for (const auto& k : ConstraintKinds()) {
    std::set<std::string> names;
    for (const auto& p : k.params) {
      EXPECT_TRUE(names.insert(p.name).second) << k.name << "." << p.name;
      EXPECT_FALSE(common.count(p.name)) << k.name << "." << p.name;
    }
  }
}

TEST(ConstraintsLoad, SpareRoomExample) {
  const std::string path = SourcePath("examples/spare_room/constraints.json");
  ConstraintSet set = LoadConstraints(path);
  Scene scene = LoadScene(SourcePath("examples/spare_room/scene.json"));
  EXPECT_NO_THROW(BindToScene(&set, scene));
  ASSERT_TRUE(set.scene_path.has_value());
  EXPECT_EQ(std::filesystem::path(*set.scene_path).filename(), "scene.json");
  EXPECT_EQ(std::filesystem::path(*set.scene_path).parent_path(), std::filesystem::path(path).parent_path());

  EXPECT_EQ(set.personas.size(), 2u);
  EXPECT_EQ(set.activities.size(), 3u);
  ASSERT_EQ(set.modes.size(), 3u);
  EXPECT_FALSE(set.modes[0].implicit);
  EXPECT_EQ(set.FindMode("sleep")->states.at("sofa_bed"), "deployed");
  EXPECT_EQ(set.FindMode("sleep")->moves, std::vector<std::string>{"coffee_table"});
  EXPECT_EQ(set.FindCluster("lounge")->anchor, "sofa_bed");
  EXPECT_EQ(set.FindZone("desk_area")->anchor, "desk");  // the cluster's anchor
  EXPECT_DOUBLE_EQ(set.FindZone("lounge_area")->width, 1.2);
  EXPECT_DOUBLE_EQ(set.FindZone("lounge_area")->depth, 0.8);
  EXPECT_DOUBLE_EQ(set.FindZone("lounge_area")->max_distance, 1.8);

  // Default tiers from the criterion.
  EXPECT_EQ(Find(set, "S1-no-overlap")->tier, 1);
  EXPECT_EQ(Find(set, "E1-door-desk")->tier, 2);
  EXPECT_EQ(Find(set, "E2-chair-pullout")->tier, 4);
  EXPECT_EQ(Find(set, "N4-heat")->tier, 6);
  // Persona references resolved: two standing adults.
  EXPECT_DOUBLE_EQ(Find(set, "S2-door-approach")->Num("depth_m"), 0.610);
  EXPECT_DOUBLE_EQ(Find(set, "E1-door-desk")->Num("min_width_m"), 0.914);
  EXPECT_DOUBLE_EQ(Find(set, "E2-chair-pullout")->Num("depth_m"), 0.762);
  EXPECT_DOUBLE_EQ(Find(set, "E1-entry-sightline")->Num("height_m"), 1.575);
  // Defaults of the kinds table where the file is silent.
  EXPECT_DOUBLE_EQ(Find(set, "S2-door-swing")->Num("margin_m"), 0.0);
  EXPECT_DOUBLE_EQ(Find(set, "S1-floor-inside")->Num("margin_m"), 0.0);
  EXPECT_DOUBLE_EQ(Find(set, "S2-use-face")->Num("depth_m"), 0.45);
  EXPECT_DOUBLE_EQ(Find(set, "S3-chair-faces-desk")->Num("angle_deg"), 20);  // given
  EXPECT_EQ(Find(set, "E2-storage-sweep")->Str("side"), "front");
  EXPECT_FALSE(Find(set, "E2-storage-sweep")->HasNum("width_m"));  // optional, no default
  EXPECT_TRUE(Find(set, "E1-entry-sightline")->Flag("clear"));
  EXPECT_EQ(Find(set, "E3-storage-reach")->Str("range"), "top");
  // Lists and pairs.
  EXPECT_EQ(Find(set, "S1-no-overlap")->allow_pairs.size(), 1u);
  EXPECT_EQ(Find(set, "S1-no-overlap")->allow_pairs[0].first, "office_chair");
  EXPECT_EQ(Find(set, "S3-monitors-aligned")->Sel("a").size(), 2u);
  // Modes and workflow sequences inherited from the activity.
  EXPECT_TRUE(Find(set, "E1-door-sofa")->InMode("movie"));
  EXPECT_FALSE(Find(set, "E1-door-sofa")->InMode("sleep"));
  EXPECT_TRUE(Find(set, "S1-no-overlap")->InMode("sleep"));  // no modes: every mode
  const Constraint* wf = Find(set, "A3-office-workflow");
  ASSERT_EQ(wf->Sel("sequence").size(), 3u);
  EXPECT_EQ(wf->Sel("sequence")[0].kind, SelectorKind::kDoor);
  EXPECT_EQ(wf->Sel("sequence")[0].name, "door_main");
  EXPECT_EQ(Find(set, "S3-desk-cluster")->ClusterIds(), std::vector<std::string>{"desk_work"});
  EXPECT_EQ(Find(set, "E1-door-desk")->rule.substr(0, 25), "the main circulation path");
}

// `targets` takes a selector or a list everywhere, cluster_coherent's too:
// each cluster is held to the radius.
TEST(ConstraintsLoad, ClusterCoherentTakesAListOfClusters) {
  Json file = Minimal(Json::array({{{"id", "c"}, {"criterion", "S3"}, {"kind", "cluster_coherent"},
                                    {"targets", {"cluster:work", "cluster:rest", "cluster:work"}}}}));
  file["clusters"] = {{{"id", "work"}, {"anchor", "desk"}, {"members", {"office_chair"}}},
                      {{"id", "rest"}, {"anchor", "sofa_bed"}, {"members", {"desk_lamp"}}}};
  ConstraintSet set = ParseConstraints(file, "t.json");
  EXPECT_EQ(set.constraints[0].ClusterIds(), (std::vector<std::string>{"work", "rest"}));
}

TEST(ConstraintsLoad, FileWithoutModesHasOneImplicitMode) {
  ConstraintSet set = ParseConstraints(Minimal(Json::array()), "t.json");
  ASSERT_EQ(set.modes.size(), 1u);
  EXPECT_EQ(set.modes[0].id, "default");
  EXPECT_TRUE(set.modes[0].implicit);
  EXPECT_FALSE(set.scene_path.has_value());
}

TEST(ConstraintsLoad, ExplicitTierAndWeight) {
  Json c = {{"id", "n"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "desk"}, {"b", "office_chair"},
            {"max_m", 0.5}, {"tier", 1}, {"weight", 2.5}, {"optional", true}};
  ConstraintSet set = ParseConstraints(Minimal(Json::array({c})), "t.json");
  EXPECT_EQ(set.constraints[0].tier, 1);
  EXPECT_DOUBLE_EQ(set.constraints[0].weight, 2.5);
  EXPECT_TRUE(set.constraints[0].optional);
  EXPECT_DOUBLE_EQ(set.constraints[0].Num("min_m"), 0.0);  // default
  EXPECT_EQ(set.constraints[0].pointer, "/constraints/0");
}

TEST(ConstraintsLoad, CommentKeysAcceptedAnywhere) {
  Json j = {{"format", "function2scene/constraints@1"},
            {"_comment", "top"},
            {"personas", {{{"id", "owner"}, {"_why", "the user"}, {"overrides", {{"_note", "none yet"}}}}}},
            {"modes", {{{"id", "day"}, {"_x", 1}}}},
            {"clusters", {{{"id", "c"}, {"anchor", "desk"}, {"_x", 1}}}},
            {"zones", {{{"id", "z"}, {"cluster", "c"}, {"_x", 1}}}},
            {"activities", {{{"id", "a"}, {"_x", 1}}}},
            {"constraints", {{{"id", "x"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"_x", "why"}}}}};
  EXPECT_NO_THROW(ParseConstraints(j, "t.json"));
}

TEST(ConstraintsLoad, SelectorsParse) {
  struct Case {
    std::string text;
    SelectorKind kind;
    std::string name;
  };
  for (const Case& c : std::vector<Case>{{"desk", SelectorKind::kItem, "desk"},
                                         {"all", SelectorKind::kAll, ""},
                                         {"floor", SelectorKind::kFloor, ""},
                                         {"wall", SelectorKind::kWall, ""},
                                         {"category:chair", SelectorKind::kCategory, "chair"},
                                         {"cluster:desk_work", SelectorKind::kCluster, "desk_work"},
                                         {"zone:desk_area", SelectorKind::kZone, "desk_area"},
                                         {"door:door_main", SelectorKind::kDoor, "door_main"},
                                         {"window:window_n", SelectorKind::kWindow, "window_n"}}) {
    Selector s;
    ASSERT_EQ(ParseSelector(c.text, &s), "") << c.text;
    EXPECT_EQ(s.kind, c.kind) << c.text;
    EXPECT_EQ(s.name, c.name) << c.text;
    EXPECT_EQ(s.text, c.text);
  }
  Selector p;
  ASSERT_EQ(ParseSelector("point:[1.5, -0.25]", &p), "");
  EXPECT_EQ(p.kind, SelectorKind::kPoint);
  EXPECT_DOUBLE_EQ(p.point.x(), 1.5);
  EXPECT_DOUBLE_EQ(p.point.y(), -0.25);
  EXPECT_NE(ParseSelector("point:[1.5]", &p), "");
  EXPECT_NE(ParseSelector("point:[a, 1]", &p), "");
  EXPECT_NE(ParseSelector("category:", &p), "");
  EXPECT_NE(ParseSelector("", &p), "");
  std::string err = ParseSelector("item:desk", &p);
  EXPECT_NE(err.find("unknown selector \"item:desk\""), std::string::npos) << err;
}

TEST(ConstraintsBind, SmallRoomSelectorsResolve) {
  Scene scene = LoadScene(FixturePath("small_room.scene.json"));
  ConstraintSet set = LoadConstraints(FixturePath("small_room.constraints.json"));
  EXPECT_NO_THROW(BindToScene(&set, scene));
  // persona:* over owner and rider: the wheelchair's 1.067 m.
  EXPECT_DOUBLE_EQ(Find(set, "E1-path")->Num("min_width_m"), 1.067);
  auto items = [&](const std::string& text) {
    Selector s;
    EXPECT_EQ(ParseSelector(text, &s), "");
    std::vector<std::string> names;
    for (int i : ResolveItems(s, scene, set)) names.push_back(scene.furniture[i].name);
    return names;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(items("cluster:desk_work"), (V{"desk", "office_chair", "desk_lamp"}));  // anchor first
  EXPECT_EQ(items("zone:desk_area"), (V{"desk", "office_chair", "desk_lamp"}));
  EXPECT_EQ(items("category:chair"), (V{"office_chair"}));
  EXPECT_EQ(items("wall"), (V{"wall_shelf"}));
  EXPECT_EQ(items("floor"), (V{"desk", "office_chair", "sofa_bed", "coffee_table"}));
  EXPECT_EQ(items("all").size(), 7u);
  EXPECT_EQ(items("door:door_main").size(), 0u);
}


// The spec's own sample writes a door by its bare name in an activity's
// sequence; where an opening can stand (path and sightline ends, workflow
// steps, the doors and windows of their kinds) a bare opening name selects it.
TEST(ConstraintsBind, BareOpeningNamesSelectOpenings) {
  Scene scene = LoadScene(FixturePath("small_room.scene.json"));
  Json j = Json::parse(R"({
    "format": "function2scene/constraints@1",
    "activities": [{"id": "work", "objects": ["desk"], "sequence": ["door_main", "desk"]}],
    "constraints": [
      {"id": "flow", "criterion": "A3", "kind": "workflow", "activity": "work", "max_length_m": 9},
      {"id": "path", "criterion": "E1", "kind": "path_clearance", "from": "door_main", "to": "desk", "min_width_m": 0.6},
      {"id": "light", "criterion": "N1", "kind": "window_clear", "windows": ["window_n"]}]})");
  ConstraintSet set = ParseConstraints(j, "bare.json");
  ASSERT_NO_THROW(BindToScene(&set, scene));
  EXPECT_EQ(set.activities[0].sequence[0].kind, SelectorKind::kDoor);
  EXPECT_EQ(set.activities[0].sequence[1].kind, SelectorKind::kItem);
  EXPECT_EQ(Find(set, "flow")->Sel("sequence")[0].kind, SelectorKind::kDoor);
  EXPECT_EQ(Find(set, "path")->Sel("from")[0].kind, SelectorKind::kDoor);
  EXPECT_EQ(Find(set, "light")->Sel("windows")[0].kind, SelectorKind::kWindow);
  // Elsewhere a bare name is an item and an opening's name is still an error.
  j["constraints"].push_back(
      {{"id", "n"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "door_main"}, {"b", "desk"}, {"max_m", 1.0}});
  ConstraintSet bad = ParseConstraints(j, "bare.json");
  try {
    BindToScene(&bad, scene);
    ADD_FAILURE() << "a door as a near target was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/constraints/3/a"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace f2s
