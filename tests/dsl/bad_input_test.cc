// Bad input: every fixture under tests/fixtures/bad/ must raise an
// f2s::InputError (never another exception, never a crash) whose JSON
// pointer is exactly the offending value and whose message says what is
// wrong. Then: mutations of the valid example files never crash either.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <typeinfo>

#include "dsl/constraints_io.h"
#include "dsl/scene_io.h"
#include "tests/dsl/test_support.h"

namespace f2s {
namespace {

// BindToScene on a set that is not needed afterwards.
void BindCopy(ConstraintSet set, const Scene& scene) { BindToScene(&set, scene); }

using f2s_test::FixturePath;
using f2s_test::SourcePath;

enum class Stage { kScene, kConstraints, kBind };

struct BadCase {
  const char* file;
  Stage stage;
  const char* pointer;
  std::vector<std::string> message_parts;
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.file; }

// Constraint files are bound to this valid scene (desk, office_chair,
// desk_lamp, sofa_bed with state "deployed", door_main, window_n, ...).
const char* kBindScene = "small_room.scene.json";

const std::vector<BadCase>& Cases() {
  static const std::vector<BadCase> cases = {
      // Constraint files on their own.
      {"constraints_unknown_top_key.json", Stage::kConstraints, "/persona",
       {"unknown key \"persona\"", "accepted keys: \"format\", \"scene\", \"personas\", \"activities\""}},
      {"constraints_unknown_kind.json", Stage::kConstraints, "/constraints/1/kind",
       {"unknown kind \"no_overlaps\"", "accepted kinds: \"inside_room\", \"no_overlap\", \"supported\"",
        "\"llm_check\", \"vlm_check\""}},
      {"constraints_unknown_criterion.json", Stage::kConstraints, "/constraints/0/criterion",
       {"unknown criterion \"S9\"", "accepted: \"S1\", \"S2\""}},
      {"constraints_tier_7.json", Stage::kConstraints, "/constraints/0/tier", {"expected a tier from 1 to 6, got 7"}},
      {"constraints_duplicate_id.json", Stage::kConstraints, "/constraints/2/id", {"duplicate id \"S1-inside\""}},
      {"constraints_missing_zone.json", Stage::kConstraints, "/constraints/0/targets",
       {"unknown zone \"reading_nook\"", "declared: \"desk_area\""}},
      {"constraints_missing_persona.json", Stage::kConstraints, "/constraints/0/min_width_m",
       {"unknown persona \"guest\"", "declared: \"owner\""}},
      {"constraints_huge_number.json", Stage::kConstraints, "/constraints/0/max_m",
       {"1e+300 is out of range", "|x| <= 1e6"}},
      {"constraints_infinite_number.json", Stage::kConstraints, "",
       {"invalid JSON", "number overflow", "1e400"}},
      {"constraints_nan_literal.json", Stage::kConstraints, "",
       {"invalid JSON at line 4, column 101", "invalid literal"}},
      {"constraints_string_for_number.json", Stage::kConstraints, "/constraints/0/depth_m",
       {"expected a number or \"persona:<id>.<param>\", got \"0.9\""}},
      {"constraints_wrong_format.json", Stage::kConstraints, "/format",
       {"expected \"function2scene/constraints@1\", got \"function2scene/constraints@2\""}},
      {"constraints_malformed.json", Stage::kConstraints, "", {"invalid JSON at line 4, column 34", "syntax error", "unexpected string literal"}},
      {"constraints_range_as_number.json", Stage::kConstraints, "/constraints/0/depth_m",
       {"\"persona:owner.seat_height_m\" is a range; use \".min\" or \".max\" for a number"}},
      {"constraints_unknown_param.json", Stage::kConstraints, "/constraints/0/maximum_m",
       {"unknown key \"maximum_m\"", "\"max_m\"", "\"min_m\""}},
      {"constraints_unknown_mode.json", Stage::kConstraints, "/constraints/0/modes/1",
       {"unknown mode \"evening\"", "declared: \"day\", \"night\""}},
      // Constraint files that are fine alone but do not fit the scene.
      {"constraints_missing_item.json", Stage::kBind, "/constraints/0/b/1",
       {"\"bookcase\" is not an item of the scene", "\"optional\": true"}},
      {"constraints_selector_matches_nothing.json", Stage::kBind, "/constraints/0/targets/1",
       {"selector \"category:piano\" matches nothing in the scene", "\"optional\": true"}},
      {"constraints_mode_unknown_state.json", Stage::kBind, "/modes/1/states/sofa_bed",
       {"item \"sofa_bed\" has no state \"folded_out\"", "its states: \"deployed\""}},
      {"constraints_missing_door.json", Stage::kBind, "/constraints/0/from",
       {"\"front_door\" is not a door or opening of the scene", "it has: \"door_main\""}},
      // Scene files.
      {"scene_duplicate_item.json", Stage::kScene, "/furniture/2/name", {"duplicate name \"desk\""}},
      {"scene_negative_dimension.json", Stage::kScene, "/furniture/1/dimensions/1",
       {"expected a positive dimension, got -1.0"}},
      {"scene_zero_wall_length.json", Stage::kScene, "/room_structure/2/dimensions/0",
       {"expected a positive dimension, got 0"}},
      {"scene_item_larger_than_room.json", Stage::kScene, "/furniture/2/dimensions",
       {"item \"sofa\": footprint 3.500 x 3.200 m cannot fit the room", "floor 4.000 x 3.000 m"}},
      {"scene_state_larger_than_room.json", Stage::kScene, "/furniture/0/states/open/dimensions",
       {"item \"desk\" in state \"open\"", "cannot fit the room"}},
      {"scene_walls_face_out.json", Stage::kScene, "/room_structure/1/facing",
       {"wall \"wall_n\" faces out of the room", "inward normal"}},
      {"scene_wall_without_facing.json", Stage::kScene, "/room_structure/1",
       {"missing required key \"facing\""}},
      {"scene_unknown_placement.json", Stage::kScene, "/furniture/0/placement",
       {"unknown placement \"shelf\"", "\"floor\", \"wall\", \"ceiling\", \"on:<item name>\""}},
      {"scene_on_missing_parent.json", Stage::kScene, "/furniture/2/placement",
       {"placement names \"table\", which is not an item of this scene"}},
      {"scene_door_on_no_wall.json", Stage::kScene, "/room_structure/5/location",
       {"door \"door_main\" does not sit on any wall's plane"}},
      {"scene_hole_beyond_wall.json", Stage::kScene, "/room_structure/3/holes/0",
       {"hole extends beyond the ends of wall \"wall_s\""}},
      {"scene_string_for_number.json", Stage::kScene, "/furniture/1/location/1", {"expected a number, got string"}},
      {"scene_huge_number.json", Stage::kScene, "/furniture/0/location/0", {"1e+300 is out of range"}},
      {"scene_unknown_structure_type.json", Stage::kScene, "/room_structure/6/type",
       {"unknown value \"skylight\"", "accepted values: \"wall\", \"floor\", \"ceiling\", \"door\", \"window\", "
                                      "\"opening\", \"vent\", \"radiator\""}},
      {"scene_malformed.json", Stage::kScene, "", {"invalid JSON at line 4, column 99", "syntax error"}},
  };
  return cases;
}

void RunCase(const BadCase& c) {
  const std::string path = FixturePath(std::string("bad/") + c.file);
  switch (c.stage) {
    case Stage::kScene: LoadScene(path); break;
    case Stage::kConstraints: LoadConstraints(path); break;
    case Stage::kBind: {
      Scene scene = LoadScene(FixturePath(kBindScene));
      ConstraintSet set = LoadConstraints(path);
      BindToScene(&set, scene);
      break;
    }
  }
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, RaisesInputErrorWithPointerAndMessage) {
  const BadCase& c = GetParam();
  try {
    RunCase(c);
    FAIL() << c.file << " loaded without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), c.pointer) << e.what();
    for (const auto& part : c.message_parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "message lacks [" << part << "]: " << e.what();
    // The message names the file, and the pointer (or "/" for the whole file).
    const std::string what = e.what();
    EXPECT_NE(e.file().find(c.file), std::string::npos) << e.file();
    EXPECT_EQ(what.rfind(e.file() + ": at " + (c.pointer[0] ? c.pointer : "/") + ": ", 0), 0u) << what;
  } catch (const std::exception& e) {
    FAIL() << c.file << " raised a " << typeid(e).name() << " instead of f2s::InputError: " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadInput, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           std::string n = info.param.file;
                           n = n.substr(0, n.find('.'));
                           return n;
                         });

TEST(BadInputBaseline, BaselinesAreValid) {
  // The scene fixtures are one-change variants of this file, and the
  // constraint fixtures are bound to small_room: both load cleanly.
  EXPECT_NO_THROW(LoadScene(FixturePath("bad_base.scene.json")));
  Scene scene = LoadScene(FixturePath(kBindScene));
  EXPECT_NO_THROW(BindCopy(LoadConstraints(FixturePath("small_room.constraints.json")), scene));
}

TEST(BadInputBaseline, EveryBadFixtureIsListed) {
  EXPECT_GE(Cases().size(), 15u);
  std::set<std::string> listed;
  for (const auto& c : Cases()) EXPECT_TRUE(listed.insert(c.file).second) << "listed twice: " << c.file;
  for (const auto& entry : std::filesystem::directory_iterator(FixturePath("bad")))
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << "fixture without a case: " << entry.path();
}

TEST(BadInputOptional, SelectorMatchingNothingIsAcceptedWhenOptional) {
  Scene scene = LoadScene(FixturePath(kBindScene));
  Json j = ReadJsonFile(FixturePath("bad/constraints_selector_matches_nothing.json"));
  j["constraints"][0]["optional"] = true;
  ConstraintSet set = ParseConstraints(j, "optional.json");
  EXPECT_NO_THROW(BindToScene(&set, scene));
  // A missing item is accepted the same way.
  j = ReadJsonFile(FixturePath("bad/constraints_missing_item.json"));
  j["constraints"][0]["optional"] = true;
  EXPECT_NO_THROW(BindCopy(ParseConstraints(j, "optional.json"), scene));
  // optional does not excuse a missing door (a typo, not an absent item).
  j = ReadJsonFile(FixturePath("bad/constraints_missing_door.json"));
  j["constraints"][0]["optional"] = true;
  EXPECT_THROW(BindCopy(ParseConstraints(j, "optional.json"), scene), InputError);
}

// --- Bad input written inline: each expects an exact pointer and message. ---

// Loads `j` as a scene (when it has room_structure) or as a constraint file
// bound to small_room; returns "pointer | message" of the InputError.
std::string ErrorOf(const Json& j) {
  try {
    if (j.contains("room_structure")) {
      SceneFromJson(j, "inline.json");
    } else {
      Scene scene = LoadScene(FixturePath(kBindScene));
      BindCopy(ParseConstraints(j, "inline.json"), scene);
    }
  } catch (const InputError& e) {
    return e.pointer() + " | " + e.detail();
  } catch (const std::exception& e) {
    return std::string("non-InputError: ") + e.what();
  }
  return "<no error>";
}

Json Constraints(const std::vector<Json>& list, const Json& extra = Json::object()) {
  Json j = {{"format", "function2scene/constraints@1"}, {"constraints", Json::array()}};
  for (const auto& c : list) j["constraints"].push_back(c);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void ExpectError(const Json& j, const std::string& pointer, const std::string& part) {
  std::string e = ErrorOf(j);
  EXPECT_EQ(e.substr(0, e.find(" | ")), pointer) << e;
  EXPECT_NE(e.find(part), std::string::npos) << "lacks [" << part << "]: " << e;
}

// A free-text key the spec does not name loads, with a warning naming the
// file and pointer; a key that reads as a parameter (a unit suffix, a
// bound, another kind's parameter) stays an error.
TEST(BadInputInline, FreeTextKeysInAConstraintAreIgnoredWithAWarning) {
  Json note = {{"id", "n"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "desk"}, {"b", "office_chair"},
               {"max_m", 0.5}, {"note", "keep the chair by the desk"}};
  ConstraintSet set = ParseConstraints(Constraints({note}), "c.json");
  ASSERT_EQ(set.warnings.size(), 1u);
  EXPECT_NE(set.warnings[0].find("c.json: at /constraints/0/note: unknown key \"note\""), std::string::npos)
      << set.warnings[0];
  EXPECT_DOUBLE_EQ(set.constraints[0].Num("max_m"), 0.5);
  for (const char* key : {"maximum_m", "min_distance", "angle", "min_width_m", "clear"}) {
    Json typo = note;
    typo.erase("note");
    typo[key] = 1.0;
    ExpectError(Constraints({typo}), std::string("/constraints/0/") + key, "accepted keys:");
  }
  // The same rule for the other entries.
  Json file = Constraints({}, {{"personas", {{{"id", "owner"}, {"age", "42"}}}},
                               {"modes", {{{"id", "night"}, {"label", "by night"}}}}});
  EXPECT_EQ(ParseConstraints(file, "c.json").warnings.size(), 2u);
  ExpectError(Constraints({}, {{"personas", {{{"id", "owner"}, {"height", 1.8}}}}}), "/personas/0/height",
              "unknown key \"height\" for a persona");
}

TEST(BadInputInline, KindSpecificRules) {
  Json near = {{"id", "n"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "desk"}, {"b", "office_chair"},
               {"min_m", 0.8}, {"max_m", 0.5}};
  ExpectError(Constraints({near}), "/constraints/0/min_m", "min_m is larger than max_m");
  Json facing = {{"id", "f"}, {"criterion", "S3"}, {"kind", "facing"}, {"a", "office_chair"}, {"b", "desk"},
                 {"angle_deg", 200}};
  ExpectError(Constraints({facing}), "/constraints/0/angle_deg", "expected an angle in [0, 180] degrees");
  Json missing = {{"id", "m"}, {"criterion", "E4"}, {"kind", "viewing"}, {"screen", "desk"}, {"viewer", "office_chair"}};
  ExpectError(Constraints({missing}), "/constraints/0", "kind \"viewing\" requires \"max_m\"");
  Json neg = {{"id", "m"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "desk"}, {"depth_m", -0.5}};
  ExpectError(Constraints({neg}), "/constraints/0/depth_m", "expected a non-negative number, got -0.5");
  Json side = {{"id", "s"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "desk"}, {"depth_m", 0.5},
               {"side", "top"}};
  ExpectError(Constraints({side}), "/constraints/0/side", "accepted values: \"front\", \"back\", \"left\", \"right\"");
  Json zone = {{"id", "z"}, {"criterion", "A1"}, {"kind", "zone_free"}, {"targets", "desk"}};
  ExpectError(Constraints({zone}), "/constraints/0/targets", "expected \"zone:<id>\" selectors");
  Json cl = {{"id", "c"}, {"criterion", "S3"}, {"kind", "cluster_coherent"}};
  ExpectError(Constraints({cl}), "/constraints/0", "cluster_coherent needs \"cluster\"");
  Json cl2 = {{"id", "c"}, {"criterion", "S3"}, {"kind", "cluster_coherent"}, {"cluster", "nope"}};
  ExpectError(Constraints({cl2}), "/constraints/0", "unknown cluster \"nope\"");
  Json cl3 = {{"id", "c"}, {"criterion", "S3"}, {"kind", "cluster_coherent"}, {"targets", {"cluster:nope", "desk"}}};
  ExpectError(Constraints({cl3}), "/constraints/0/targets", "expected \"cluster:<id>\" selectors");
  Json wf = {{"id", "w"}, {"criterion", "A3"}, {"kind", "workflow"}};
  ExpectError(Constraints({wf}), "/constraints/0", "workflow needs \"sequence\" or an \"activity\" with a sequence");
  Json reach = {{"id", "r"}, {"criterion", "E3"}, {"kind", "reach"}, {"targets", "desk"}, {"persona", "ghost"}};
  ExpectError(Constraints({reach}), "/constraints/0/persona", "unknown persona \"ghost\"");
  Json llm = {{"id", "l"}, {"criterion", "E1"}, {"kind", "llm_check"}, {"tool", "vibe_check"}};
  ExpectError(Constraints({llm}), "/constraints/0/tool", "unknown value \"vibe_check\"");
  Json act = {{"id", "a"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"activity", "cooking"}};
  ExpectError(Constraints({act}), "/constraints/0/activity", "unknown activity \"cooking\"; the file declares no activities");
  Json weight = {{"id", "w"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"weight", 0}};
  ExpectError(Constraints({weight}), "/constraints/0/weight", "expected a positive number, got 0");
  Json tier = {{"id", "t"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"tier", 2.5}};
  ExpectError(Constraints({tier}), "/constraints/0/tier", "expected an integer, got 2.5");
  Json sel = {{"id", "s"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"targets", {"desk", "item:chair"}}};
  ExpectError(Constraints({sel}), "/constraints/0/targets/1", "unknown selector \"item:chair\"");
  Json empty = {{"id", "s"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"targets", Json::array()}};
  ExpectError(Constraints({empty}), "/constraints/0/targets", "expected at least one selector");
  ExpectError(Json{{"format", "function2scene/constraints@1"}}, "", "missing required key \"constraints\"");
  ExpectError(Constraints({}, {{"zones", {{{"id", "z"}, {"cluster", "none"}}}}}), "/zones/0/cluster",
              "unknown cluster \"none\"; the file declares no clusters");
}

TEST(BadInputInline, BindingToTheScene) {
  Json ok = {{"id", "k"}, {"criterion", "S1"}, {"kind", "inside_room"}};
  ExpectError(Constraints({ok}, {{"modes", {{{"id", "n"}, {"moves", {"coffee_table", "piano"}}}}}}), "/modes/0/moves/1",
              "\"piano\" is not an item of the scene");
  ExpectError(Constraints({ok}, {{"modes", {{{"id", "n"}, {"states", {{"bed", "deployed"}}}}}}}), "/modes/0/states/bed",
              "\"bed\" is not an item of the scene");
  ExpectError(Constraints({ok}, {{"modes", {{{"id", "n"}, {"states", {{"desk", "raised"}}}}}}}), "/modes/0/states/desk",
              "item \"desk\" has no state \"raised\"; it declares no states");
  ExpectError(Constraints({ok}, {{"clusters", {{{"id", "c"}, {"anchor", "table"}}}}}), "/clusters/0/anchor",
              "\"table\" is not an item of the scene");
  ExpectError(Constraints({ok}, {{"clusters", {{{"id", "c"}, {"anchor", "desk"}, {"members", {"office_chair", "pc"}}}}}}),
              "/clusters/0/members/1", "\"pc\" is not an item of the scene");
  ExpectError(Constraints({ok}, {{"activities", {{{"id", "a"}, {"objects", {"desk", "pc"}}}}}}), "/activities/0/objects/1",
              "\"pc\" is not an item of the scene");
  Json win = {{"id", "w"}, {"criterion", "N1"}, {"kind", "daylight"}, {"targets", "desk"}, {"windows", "window:door_main"}};
  ExpectError(Constraints({win}), "/constraints/0/windows", "\"door_main\" is not a window of the scene; it has: \"window_n\"");
  Json allow = {{"id", "o"}, {"criterion", "S1"}, {"kind", "no_overlap"}, {"allow", Json::array({Json::array({"office_chair", "table"})})}};
  ExpectError(Constraints({allow}), "/constraints/0/allow", "\"table\" is not an item of the scene");
  Json wall = {{"id", "w"}, {"criterion", "S2"}, {"kind", "against_wall"}, {"targets", "desk"}, {"wall", "door_main"}};
  ExpectError(Constraints({wall}), "/constraints/0/wall", "\"door_main\" is not a wall of the scene");
  Json zone = {{"id", "z"}, {"criterion", "S1"}, {"kind", "inside_room"}, {"targets", "category:sofa"}};
  EXPECT_EQ(ErrorOf(Constraints({zone})), "<no error>");  // sofa_bed infers "sofa"
}

TEST(BadInputInline, SceneStructureAndItems) {
  Json base = ReadJsonFile(FixturePath("bad_base.scene.json"));
  EXPECT_EQ(ErrorOf(base), "<no error>");
  Json j = base;
  j["furniture"][0]["states"] = {{"half/open", {{"dimensions", {3.2, 0.75, 3.2}}}}};
  ExpectError(j, "/furniture/0/states/half~1open/dimensions", "in state \"half/open\"");
  j = base;
  j["furniture"][0]["placement"] = "on:office_chair";
  j["furniture"][1]["placement"] = "on:desk";
  ExpectError(j, "/furniture/0/placement", "placement cycle: desk on office_chair on desk");
  // An item leading into the loop is not the culprit: the loop's first member is.
  Json lamp = f2s_test::Item("lamp", -1.2, 1.25, -1.15, 0.2, 0.5, 0.2);
  lamp["placement"] = "on:desk";
  j["furniture"].insert(j["furniture"].begin(), lamp);
  ExpectError(j, "/furniture/1/placement", "placement cycle: desk on office_chair on desk");
  j = base;
  j["furniture"][0]["placement"] = "on:desk";
  ExpectError(j, "/furniture/0/placement", "an item cannot be placed on itself");
  j = base;
  j["furniture"][0]["name"] = "";
  ExpectError(j, "/furniture/0/name", "expected a non-empty name");
  j = base;
  j["furniture"][0]["orientation"] = "radial";
  ExpectError(j, "/furniture/0/orientation", "accepted values: \"directional\", \"axial\", \"symmetric\"");
  j = base;
  j["furniture"][0]["poses"] = {{"night", {{"location", {0, 0.375, 0}}, {"yaw", 1}}}};
  ExpectError(j, "/furniture/0/poses/night/yaw", "unknown key \"yaw\"");
  j = base;
  j["furniture"][0]["location"] = {1, 2};
  ExpectError(j, "/furniture/0/location", "expected an array of 3 numbers, got an array of 2");
  j = base;
  j["room_structure"][2]["name"] = "wall_n";
  ExpectError(j, "/room_structure/2/name", "duplicate name \"wall_n\"");
  j = base;
  j["room_structure"].push_back({{"name", "sofa"}, {"location", {0, 0, 0}}, {"dimensions", {1, 1, 1}}});
  ExpectError(j, "/room_structure/6", "cannot tell the kind of \"sofa\"");
  j = base;
  j["room_structure"][5]["swing"] = "inwards";
  ExpectError(j, "/room_structure/5/swing", "accepted values: \"in\", \"out\", \"sliding\", \"none\"");
  j = base;
  j["room_structure"][5]["location"] = {2.3, 1.05, 1.55};  // on wall_s's line, 0.2 m beyond its end
  ExpectError(j, "/room_structure/5/location", "lies beyond the ends of wall \"wall_s\"");
  j = base;
  j["room_structure"][0]["polygon"] = {{0, 0}, {3, 0}, {0, 1}, {1, 2}};  // edges 1 and 3 cross, area 1
  ExpectError(j, "/room_structure/0/polygon", "cross");
  j = base;
  j["room_structure"] = Json::array({j["room_structure"][1], j["room_structure"][3]});
  ExpectError(j, "/room_structure", "cannot derive the floor");
  j = base;
  j["room_structure"][2]["location"] = {6.05, 1.25, 0};  // wall_e moved 4 m east
  ExpectError(j, "/room_structure/1", "walls \"wall_e\" and \"wall_n\" do not meet");
  j = base;
  j["furniture"] = Json::object();
  ExpectError(j, "/furniture", "expected an array, got object");
}

// --- Mutations: whatever is done to a valid file, the loaders answer with an
// InputError or a scene, never with another exception or a crash. ---

void ForEachNode(const Json& j, const std::string& ptr, const std::function<void(const std::string&)>& f) {
  f(ptr);
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) ForEachNode(it.value(), ptr + "/" + EscapePointerToken(it.key()), f);
  else if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) ForEachNode(j[i], ptr + "/" + std::to_string(i), f);
}

std::vector<Json> Replacements() {
  return {Json(nullptr), Json("x"), Json(-1), Json(0), Json(1e7), Json::array(), Json::object(), Json(true),
          Json::array({1, 2, 3})};
}

// Applies every mutation at every node of `base`; `load` must throw only InputError.
int Mutate(const Json& base, const std::function<void(const Json&)>& load, const std::string& label) {
  int count = 0, failures = 0;
  ForEachNode(base, "", [&](const std::string& ptr) {
    std::vector<Json> variants;
    if (!ptr.empty()) {
      Json removed = base;
      Json::json_pointer jp(ptr);
      Json& parent = removed[jp.parent_pointer()];
      if (parent.is_object()) parent.erase(jp.back());
      else parent.erase(parent.begin() + std::stoi(jp.back()));
      variants.push_back(removed);
    }
    for (const auto& r : Replacements()) {
      Json v = base;
      v[Json::json_pointer(ptr)] = r;
      variants.push_back(v);
    }
    for (const auto& v : variants) {
      ++count;
      try {
        load(v);
      } catch (const InputError&) {
      } catch (const std::exception& e) {
        if (++failures <= 10) ADD_FAILURE() << label << ": mutation at \"" << ptr << "\" raised " << e.what();
      }
    }
  });
  EXPECT_EQ(failures, 0) << label;
  return count;
}

TEST(BadInputMutations, SceneNeverCrashes) {
  for (const char* file : {"examples/spare_room/scene.json", "tests/fixtures/small_room.scene.json"}) {
    Json base = ReadJsonFile(SourcePath(file));
    int n = Mutate(base, [](const Json& j) { SceneFromJson(j, "mutated.json"); }, file);
    EXPECT_GT(n, 500) << file;
  }
}

TEST(BadInputMutations, ConstraintsNeverCrash) {
  Scene scene = LoadScene(FixturePath("small_room.scene.json"));
  Json base = ReadJsonFile(FixturePath("small_room.constraints.json"));
  int n = Mutate(base, [&](const Json& j) { BindCopy(ParseConstraints(j, "mutated.json"), scene); }, "small_room");
  EXPECT_GT(n, 500);
}

TEST(BadInputMutations, SpareRoomConstraintsNeverCrash) {
  Scene scene = LoadScene(SourcePath("examples/spare_room/scene.json"));
  Json base = ReadJsonFile(SourcePath("examples/spare_room/constraints.json"));
  int n = Mutate(base, [&](const Json& j) { BindCopy(ParseConstraints(j, "mutated.json"), scene); }, "spare_room");
  EXPECT_GT(n, 5000);
}

TEST(BadInputText, TruncatedAndNestedTextNeverCrashes) {
  std::string text;
  {
    std::ifstream in(SourcePath("examples/spare_room/constraints.json"));
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  for (size_t cut = 0; cut < text.size(); cut += 97) {
    try {
      ParseJsonText(text.substr(0, cut), "cut.json");
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cut at " << cut << ": " << e.what();
    }
  }
  std::string deep(100000, '[');
  try {
    ParseJsonText(deep, "deep.json");
    ADD_FAILURE() << "absurd nesting accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("levels deep"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace f2s
