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
      BindToScene(set, scene);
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
  EXPECT_NO_THROW(BindToScene(LoadConstraints(FixturePath("small_room.constraints.json")), scene));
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
  EXPECT_NO_THROW(BindToScene(set, scene));
  // A missing item is accepted the same way.
  j = ReadJsonFile(FixturePath("bad/constraints_missing_item.json"));
  j["constraints"][0]["optional"] = true;
  EXPECT_NO_THROW(BindToScene(ParseConstraints(j, "optional.json"), scene));
  // optional does not excuse a missing door (a typo, not an absent item).
  j = ReadJsonFile(FixturePath("bad/constraints_missing_door.json"));
  j["constraints"][0]["optional"] = true;
  EXPECT_THROW(BindToScene(ParseConstraints(j, "optional.json"), scene), InputError);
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
  int n = Mutate(base, [&](const Json& j) { BindToScene(ParseConstraints(j, "mutated.json"), scene); }, "small_room");
  EXPECT_GT(n, 500);
}

TEST(BadInputMutations, SpareRoomConstraintsNeverCrash) {
  Scene scene = LoadScene(SourcePath("examples/spare_room/scene.json"));
  Json base = ReadJsonFile(SourcePath("examples/spare_room/constraints.json"));
  int n = Mutate(base, [&](const Json& j) { BindToScene(ParseConstraints(j, "mutated.json"), scene); }, "spare_room");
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
