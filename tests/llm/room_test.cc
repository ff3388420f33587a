// Room description -> structure -> furniture draft: shape cues, the shell and
// opening geometry in C++, validation errors, the pause and resume, all LLM
// steps against the stand-in server.
#include "llm/room.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "tests/llm/fake_server.h"

namespace f2s::llm {
namespace {

using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::ReadText;
using f2s::testing::SourceDir;
using f2s::testing::TempDir;
using nlohmann::json;

std::string ExampleDir() { return SourceDir() + "/examples/spare_room"; }

ShellParams SpareShell() {
  ShellParams p;
  p.width_m = 5.0;
  p.depth_m = 4.0;
  p.height_m = 2.5;
  return p;
}

const json* FindEntry(const json& scene, const std::string& name) {
  for (const auto& e : scene["room_structure"])
    if (e["name"] == name) return &e;
  return nullptr;
}

void ExpectNear(const json& a, const json& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i].get<double>(), b[i].get<double>(), 1e-6) << what << "[" << i << "]";
}

std::vector<std::string> Place(const json& shell, const json& answer, json* structure) {
  std::vector<OpeningSpec> o;
  std::vector<FixtureSpec> f;
  auto errors = ParseOpeningSpecs(answer, &o, &f);
  if (!errors.empty()) return errors;
  return PlaceOpenings(shell, o, f, structure);
}

bool AnyContains(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& e : v)
    if (e.find(s) != std::string::npos) return true;
  return false;
}

TEST(RoomShape, PaperCues) {
  EXPECT_EQ(ClassifyRoomShape("A bedroom with a reading alcove by the window.").shape, RoomShape::kLShape);
  EXPECT_EQ(ClassifyRoomShape("a breakfast nook off the kitchen").cue, "nook");
  EXPECT_EQ(ClassifyRoomShape("The flat has a Missing Corner where the stairs are.").shape, RoomShape::kLShape);
  EXPECT_EQ(ClassifyRoomShape("An L-shaped living room.").shape, RoomShape::kLShape);
  EXPECT_EQ(ClassifyRoomShape("two rectangular zones meeting at right angles").shape, RoomShape::kLShape);
  EXPECT_EQ(ClassifyRoomShape("A 5 x 4 m spare room.").shape, RoomShape::kRectangle);
  EXPECT_EQ(ClassifyRoomShape("recessed lighting, a metal shape on the wall, a notebook").shape, RoomShape::kRectangle);
  EXPECT_EQ(ClassifyRoomShape(ReadText(ExampleDir() + "/brief.md")).shape, RoomShape::kRectangle);
}

// Every bundled example: the cue classifier names the shape its scene has,
// and the opening rules accept its hand-made structure.
TEST(RoomShape, AgreesWithEveryExample) {
  int n = 0;
  for (const auto& d : std::filesystem::directory_iterator(SourceDir() + "/examples")) {
    std::string dir = d.path().string();
    if (!std::filesystem::exists(dir + "/scene.json") || !std::filesystem::exists(dir + "/brief.md")) continue;
    Scene scene = LoadScene(dir + "/scene.json");
    std::string shape = BuildRoom(scene, dir).shape;
    ShapeCue cue = ClassifyRoomShape(ReadText(dir + "/brief.md"));
    EXPECT_EQ(ToString(cue.shape), shape) << dir << " (cue \"" << cue.cue << "\")";
    auto errors = ValidateOpeningGeometry(scene, dir);
    EXPECT_TRUE(errors.empty()) << errors.front();
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(RoomShell, RectangleMatchesTheSpareRoom) {
  json shell = BuildShell(SpareShell());
  json ex = ReadJsonFile(ExampleDir() + "/scene.json");
  for (const char* w : {"wall_n", "wall_e", "wall_s", "wall_w", "floor", "ceiling"}) {
    const json* a = FindEntry(shell, w);
    const json* b = FindEntry(ex, w);
    ASSERT_TRUE(a && b) << w;
    ExpectNear((*a)["location"], (*b)["location"], std::string(w) + ".location");
    ExpectNear((*a)["dimensions"], (*b)["dimensions"], std::string(w) + ".dimensions");
    if (b->contains("facing")) {
      EXPECT_EQ((*a)["facing"], (*b)["facing"]) << w;
    }
    if (a->contains("holes")) {
      EXPECT_TRUE((*a)["holes"].empty());
    }
  }
  EXPECT_TRUE(shell["furniture"].empty());
}

TEST(RoomShell, LShapesForEveryCorner) {
  for (const char* corner : {"ne", "nw", "se", "sw"}) {
    ShellParams p;
    p.shape = RoomShape::kLShape;
    p.width_m = 6;
    p.depth_m = 5;
    p.height_m = 2.6;
    p.cut_corner = corner;
    p.cut_width_m = 2.5;
    p.cut_depth_m = 2;
    json shell = BuildShell(p);
    Scene s = SceneFromJson(shell, "shell");
    RoomModel room = BuildRoom(s, "shell");
    EXPECT_EQ(room.shape, "L-shape") << corner;
    EXPECT_EQ(room.walls.size(), 6u) << corner;
    EXPECT_NEAR(room.floor.Area(), 6 * 5 - 2.5 * 2, 1e-9) << corner;
    std::string table = WallTable(s);
    EXPECT_NE(table.find(std::string("wall_") + corner[0] + "2"), std::string::npos) << table;
    EXPECT_NE(table.find(std::string("wall_") + corner[1] + "2"), std::string::npos) << table;
    EXPECT_NE(table.find("(the recess)"), std::string::npos);
  }
  ShellParams bad;
  bad.shape = RoomShape::kLShape;
  bad.width_m = 4;
  bad.depth_m = 4;
  bad.cut_corner = "north";
  bad.cut_width_m = 3.5;
  bad.cut_depth_m = 1;
  auto errors = ValidateShellParams(bad);
  EXPECT_TRUE(AnyContains(errors, "cut_corner"));
  EXPECT_TRUE(AnyContains(errors, "cut_width_m"));
  EXPECT_THROW(BuildShell(bad), InputError);
}

TEST(RoomOpenings, TheExampleReproducesTheSpareRoomStructure) {
  json structure;
  auto errors = Place(BuildShell(SpareShell()), SpareRoomOpeningsExample(), &structure);
  ASSERT_TRUE(errors.empty()) << errors[0];
  json ex = ReadJsonFile(ExampleDir() + "/scene.json");
  for (const char* name : {"door_main", "window_n", "window_w", "radiator_n"}) {
    const json* a = FindEntry(structure, name);
    const json* b = FindEntry(ex, name);
    ASSERT_TRUE(a && b) << name;
    ExpectNear((*a)["location"], (*b)["location"], std::string(name) + ".location");
    ExpectNear((*a)["dimensions"], (*b)["dimensions"], std::string(name) + ".dimensions");
    EXPECT_EQ((*a)["facing"], (*b)["facing"]) << name;
    for (const char* k : {"swing", "hinge", "main", "type"})
      if (b->contains(k)) {
        EXPECT_EQ((*a)[k], (*b)[k]) << name << "." << k;
      }
  }
  for (const char* wall : {"wall_n", "wall_e", "wall_s", "wall_w"}) {
    const json& ha = (*FindEntry(structure, wall))["holes"];
    const json& hb = (*FindEntry(ex, wall))["holes"];
    ASSERT_EQ(ha.size(), hb.size()) << wall;
    for (size_t i = 0; i < ha.size(); ++i) {
      ExpectNear(ha[i]["location"], hb[i]["location"], std::string(wall) + " hole");
      ExpectNear(ha[i]["dimensions"], hb[i]["dimensions"], std::string(wall) + " hole");
    }
  }
  // And the example scene passes the geometry rules itself.
  EXPECT_TRUE(ValidateOpeningGeometry(LoadScene(ExampleDir() + "/scene.json"), "scene").empty());
}

TEST(RoomOpenings, PresetsAndDefaults) {
  json shell = BuildShell(SpareShell());
  json structure;
  auto errors = Place(shell, json::parse(R"({"openings": [
      {"name": "door_a", "type": "door", "wall": "wall_s", "along": 0.5, "preset": "double"},
      {"name": "window_a", "type": "window", "wall": "wall_n", "along": 0},
      {"name": "window_b", "type": "window", "wall": "wall_e", "along": 0, "preset": "panoramic"}]})"),
                      &structure);
  ASSERT_TRUE(errors.empty()) << errors[0];
  EXPECT_EQ((*FindEntry(structure, "door_a"))["dimensions"][0], 1.5);
  EXPECT_EQ((*FindEntry(structure, "door_a"))["swing"], "in");
  const json& wa = *FindEntry(structure, "window_a");  // large by default, sill 0.9
  EXPECT_EQ(wa["dimensions"][0], 1.6);
  EXPECT_NEAR(wa["location"][1].get<double>() - 0.7, 0.9, 1e-9);
  const json& wb = *FindEntry(structure, "window_b");  // 1.8 m tall: the sill drops to keep the header
  EXPECT_NEAR(wb["location"][1].get<double>() + 0.9, 2.5 - kHeaderClearanceM, 1e-9);
  EXPECT_EQ(wb["facing"], 270);
}

TEST(RoomOpenings, GeometryErrors) {
  json shell = BuildShell(SpareShell());
  json s;
  auto beyond = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "door", "wall": "wall_s", "along": 0},
      {"name": "window_a", "type": "window", "wall": "wall_n", "along": 2.0, "preset": "wide"}]})"), &s);
  EXPECT_TRUE(AnyContains(beyond, "window \"window_a\" (2.00 m wide, centred at x = 2.00) does not fit wall \"wall_n\", whose inner face runs along x from -2.50 to 2.50"))
      << (beyond.empty() ? "" : beyond[0]);
  auto overlap = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "door", "wall": "wall_s", "along": 0},
      {"name": "window_a", "type": "window", "wall": "wall_n", "along": 0.0},
      {"name": "window_b", "type": "window", "wall": "wall_n", "along": 1.0}]})"), &s);
  EXPECT_TRUE(AnyContains(overlap, "overlap on wall \"wall_n\"")) << (overlap.empty() ? "" : overlap[0]);
  auto header = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "door", "wall": "wall_s", "along": 0},
      {"name": "window_a", "type": "window", "wall": "wall_n", "along": 0, "width_m": 1.2, "height_m": 1.2, "sill_m": 1.2}]})"), &s);
  EXPECT_TRUE(AnyContains(header, "at least 0.2 m of header is required")) << (header.empty() ? "" : header[0]);
  auto no_door = Place(shell, json::parse(R"({"openings": [{"name": "window_a", "type": "window", "wall": "wall_n", "along": 0}]})"), &s);
  EXPECT_TRUE(AnyContains(no_door, "the room has no door"));
  auto unknown = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "door", "wall": "wall_q", "along": 0},
      {"name": "window_a", "type": "window", "wall": "wall_n", "along": 0, "preset": "huge"}]})"), &s);
  EXPECT_TRUE(AnyContains(unknown, "unknown wall \"wall_q\"; walls: \"wall_n\""));
  EXPECT_TRUE(AnyContains(unknown, "unknown window preset \"huge\""));
  auto mains = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "door", "wall": "wall_s", "along": 0, "main": true},
      {"name": "door_b", "type": "door", "wall": "wall_e", "along": 0, "main": true}]})"), &s);
  EXPECT_TRUE(AnyContains(mains, "2 doors are marked \"main\""));
  auto bad_answer = Place(shell, json::parse(R"({"openings": [{"name": "door_a", "type": "portal", "wall": "wall_s", "along": 0}]})"), &s);
  EXPECT_TRUE(AnyContains(bad_answer, "/openings/0/type")) << (bad_answer.empty() ? "" : bad_answer[0]);
}

TEST(RoomOpenings, HandEditedStructureIsRechecked) {
  json structure;
  ASSERT_TRUE(Place(BuildShell(SpareShell()), SpareRoomOpeningsExample(), &structure).empty());
  // A reviewer lifts the door off the floor and forgets a window's hole.
  for (auto& e : structure["room_structure"]) {
    if (e["name"] == "door_main") e["location"][1] = 1.25;
    if (e["name"] == "wall_w") e["holes"] = json::array();
  }
  auto errors = ValidateOpeningGeometry(SceneFromJson(structure, "edited.json"), "edited.json");
  EXPECT_TRUE(AnyContains(errors, "door \"door_main\" must start at the floor")) << errors.size();
  EXPECT_TRUE(AnyContains(errors, "window \"window_w\" has no matching hole in wall \"wall_w\""));
}

// --- The LLM steps against the stand-in server.

LlmConfig ConfigFor(const FakeOpenAiServer& s) {
  LlmConfig c;
  c.base_url = s.base_url();
  c.model = "room-model";
  c.initial_backoff_s = 0.01;
  c.max_retries = 0;
  return c;
}

json SpareFurnitureAnswer() {
  json ex = ReadJsonFile(ExampleDir() + "/scene.json");
  return json{{"furniture", ex["furniture"]}};
}

TEST(RoomPipeline, PauseThenResume) {
  const std::string description = ReadText(ExampleDir() + "/brief.md");
  TempDir dir;
  RoomOptions o;
  o.output_path = dir / "scene.json";
  o.example_dir = ExampleDir();
  o.pause = true;
  {
    FakeOpenAiServer server(json::array({Answer("```json\n{\"width_m\": 5, \"depth_m\": 4, \"height_m\": 2.5}\n```"),
                                         Answer(SpareRoomOpeningsExample().dump())}));
    LlmClient client(ConfigFor(server));
    RoomResult r = RunRoomPipeline(client, description, o);
    EXPECT_TRUE(r.paused);
    EXPECT_EQ(r.shape.shape, RoomShape::kRectangle);
    EXPECT_EQ(r.shell_path, dir / "scene.shell.json");
    EXPECT_EQ(r.structure_path, dir / "scene.structure.json");
    EXPECT_FALSE(std::filesystem::exists(dir / "scene.json"));
    Scene shell = LoadScene(r.shell_path);
    for (const auto& e : shell.structure) EXPECT_TRUE(e.holes.empty()) << e.name;
    EXPECT_TRUE(ValidateOpeningGeometry(LoadScene(r.structure_path), r.structure_path).empty());

    auto reqs = server.Requests();
    ASSERT_EQ(reqs.size(), 2u);
    EXPECT_EQ(reqs[0]["body"]["response_format"]["json_schema"]["name"], "room_shell");
    EXPECT_NE(reqs[0]["body"]["messages"][0]["content"].get<std::string>().find("The room is a rectangle"), std::string::npos);
    EXPECT_EQ(reqs[1]["body"]["response_format"]["json_schema"]["name"], "room_openings");
    std::string user = reqs[1]["body"]["messages"].back()["content"];
    EXPECT_NE(user.find("- wall_s: bounds the south side of the room, facing 0; its inner face runs along x from -2.50 to 2.50 at z = 2.00"),
              std::string::npos) << user;
    std::string system = reqs[1]["body"]["messages"][0]["content"];
    EXPECT_NE(system.find("door double 1.50 x 2.10"), std::string::npos) << system;
  }
  // The reviewer moves the west window 0.2 m north, hole and all.
  json structure = ReadJsonFile(dir / "scene.structure.json");
  for (auto& e : structure["room_structure"]) {
    if (e["name"] == "window_w") e["location"][2] = 0.3;
    if (e["name"] == "wall_w") e["holes"][0]["location"][0] = -0.3;
  }
  f2s::testing::WriteText(dir / "reviewed.json", structure.dump());
  o.pause = false;
  o.resume_from = dir / "reviewed.json";
  o.constraints_path = ExampleDir() + "/constraints.json";
  FakeOpenAiServer server(json::array({Answer(SpareFurnitureAnswer().dump())}));
  LlmClient client(ConfigFor(server));
  RoomResult r = RunRoomPipeline(client, description, o);
  EXPECT_FALSE(r.paused);
  const size_t n = SpareFurnitureAnswer()["furniture"].size();
  EXPECT_EQ(r.furniture_items, int(n));
  Scene scene = LoadScene(dir / "scene.json");
  EXPECT_EQ(scene.furniture.size(), n);
  EXPECT_DOUBLE_EQ(scene.FindStructure("window_w")->location.z(), 0.3);  // the review survived
  ConstraintSet bound = LoadConstraints(ExampleDir() + "/constraints.json");
  BindToScene(&bound, scene);
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 1u);
  const json& msgs = reqs[0]["body"]["messages"];
  EXPECT_EQ(msgs.size(), 4u);  // task, one-shot pair, the room
  std::string user = msgs.back()["content"];
  EXPECT_NE(user.find("create each with exactly this name"), std::string::npos);
  EXPECT_NE(user.find("sofa_bed"), std::string::npos);
  EXPECT_NE(user.find("Item \"sofa_bed\" must declare the states: deployed"), std::string::npos);
  EXPECT_NE(msgs[0]["content"].get<std::string>().find("Zone checklists"), std::string::npos);
}

TEST(RoomPipeline, ResumeRejectsABrokenReview) {
  json structure;
  ASSERT_TRUE(Place(BuildShell(SpareShell()), SpareRoomOpeningsExample(), &structure).empty());
  for (auto& e : structure["room_structure"])
    if (e["name"] == "window_n") e["dimensions"][1] = 1.6;  // now reaches 2.3 + 0.2 = into the header
  TempDir dir;
  f2s::testing::WriteText(dir / "reviewed.json", structure.dump());
  FakeOpenAiServer server(json::array({Answer("{}")}));
  LlmClient client(ConfigFor(server));
  RoomOptions o;
  o.output_path = dir / "scene.json";
  o.resume_from = dir / "reviewed.json";
  try {
    RunRoomPipeline(client, "a room", o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("reviewed structure is invalid"), std::string::npos) << m;
  }
  EXPECT_TRUE(server.Requests().empty());
}

TEST(RoomPipeline, OpeningsRepairedAndLShape) {
  const std::string description =
      "An L-shaped studio, 6 by 5 m, the north-east corner taken by a 2.5 x 2 m bathroom. The entrance door is in the "
      "south wall; a big window looks west.";
  json overlapping = json::parse(R"({"openings": [{"name": "door_main", "type": "door", "wall": "wall_s", "along": 0.0, "main": true},
      {"name": "window_w1", "type": "window", "wall": "wall_w", "along": 0.0, "preset": "wide"},
      {"name": "window_w2", "type": "window", "wall": "wall_w", "along": 0.5, "preset": "wide"}]})");
  json fixed = json::parse(R"({"openings": [{"name": "door_main", "type": "door", "wall": "wall_s", "along": 0.0, "main": true},
      {"name": "window_w1", "type": "window", "wall": "wall_w", "along": 0.0, "preset": "panoramic"}]})");
  FakeOpenAiServer server(json::array({
      Answer(R"({"width_m": 6, "depth_m": 5, "height_m": 2.6, "cut_corner": "nw", "cut_width_m": 9, "cut_depth_m": 2})"),
      Answer(R"({"width_m": 6, "depth_m": 5, "height_m": 2.6, "cut_corner": "ne", "cut_width_m": 2.5, "cut_depth_m": 2})"),
      Answer(overlapping.dump()),
      Answer(fixed.dump()),
  }));
  LlmClient client(ConfigFor(server));
  TempDir dir;
  RoomOptions o;
  o.output_path = dir / "studio.json";
  o.example_dir = ExampleDir();
  o.pause = true;
  RoomResult r = RunRoomPipeline(client, description, o);
  EXPECT_EQ(r.shape.shape, RoomShape::kLShape);
  EXPECT_EQ(r.shape.cue, "l-shaped");
  EXPECT_EQ(r.shell.cut_corner, "ne");
  Scene s = LoadScene(r.structure_path);
  EXPECT_EQ(BuildRoom(s, "x").shape, "L-shape");
  EXPECT_NE(s.FindStructure("window_w1"), nullptr);
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 4u);
  EXPECT_NE(reqs[0]["body"]["messages"][0]["content"].get<std::string>().find("L-shaped"), std::string::npos);
  EXPECT_NE(reqs[0]["body"]["response_format"]["json_schema"]["schema"]["required"].dump().find("cut_corner"), std::string::npos);
  std::string fix_shell = reqs[1]["body"]["messages"].back()["content"];
  EXPECT_NE(fix_shell.find("cut_width_m must be at least 0.5 m"), std::string::npos) << fix_shell;
  std::string fix_openings = reqs[3]["body"]["messages"].back()["content"];
  EXPECT_NE(fix_openings.find("overlap on wall \"wall_w\""), std::string::npos) << fix_openings;
}

TEST(RoomPipeline, FurnitureNotRepairedFailsClearly) {
  json structure;
  ASSERT_TRUE(Place(BuildShell(SpareShell()), SpareRoomOpeningsExample(), &structure).empty());
  TempDir dir;
  f2s::testing::WriteText(dir / "structure.json", structure.dump());
  json missing = SpareFurnitureAnswer();
  missing["furniture"].erase(missing["furniture"].begin() + 5);  // the sofa bed
  FakeOpenAiServer server(json::array({Answer(missing.dump()), Answer(missing.dump())}));
  LlmClient client(ConfigFor(server));
  RoomOptions o;
  o.output_path = dir / "scene.json";
  o.resume_from = dir / "structure.json";
  o.constraints_path = ExampleDir() + "/constraints.json";
  o.example_dir = ExampleDir();
  try {
    RunRoomPipeline(client, "the spare room", o);
    FAIL() << "expected AnswerFailure";
  } catch (const AnswerFailure& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("furniture array is invalid after 2 answers"), std::string::npos) << m;
    EXPECT_NE(m.find("sofa_bed"), std::string::npos) << m;
    EXPECT_EQ(e.raw_answer_path(), dir / "scene.furniture.raw.txt");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "scene.json"));
  EXPECT_EQ(ReadText(dir / "scene.furniture.raw.txt"), missing.dump());
}

}  // namespace
}  // namespace f2s::llm
