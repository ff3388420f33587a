// Hostile but valid (or almost valid) inputs through the f2s binary: each
// ends with a clear error (exit 2, one line naming the file) or a finished
// solve within its --time-limit (wall time under 3x the limit plus the load
// time), never a crash, a hang, or a NaN in the output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsl/json_view.h"
#include "dsl/scene_io.h"
#include "tests/hardening/hardening_support.h"

namespace f2s_hardening {
namespace {

constexpr double kTimeLimit = 5;  // seconds given to every solve below

// Exit 2 with exactly one line on stderr that names `file` (and, when given,
// contains `detail`); nothing on stdout; no output written.
void ExpectCleanError(const RunResult& r, const std::string& file, const std::string& detail = "") {
  ASSERT_TRUE(r.finished) << "hang: killed after " << r.wall_s << " s";
  ASSERT_TRUE(r.exited) << "crash: signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 2) << r.err;
  auto lines = Lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find(file), std::string::npos) << lines[0];
  EXPECT_EQ(lines[0].rfind("f2s: error: ", 0), 0u) << lines[0];
  if (!detail.empty()) { EXPECT_NE(lines[0].find(detail), std::string::npos) << lines[0]; }
}

// Seconds `f2s check` takes: loading and binding the inputs plus one exact
// evaluation of the input layout, which a solve cannot skip (it reports the
// before and after). This is the load time the wall-time bound allows for.
double LoadTime(const TempDir& dir, const std::string& scene, const std::string& constraints) {
  RunResult v = RunF2s({"check", scene, constraints}, dir, 600, "check");
  EXPECT_TRUE(v.finished && v.exited && (v.exit_code == 0 || v.exit_code == 1)) << v.err;
  return v.wall_s;
}

// Wall-time bounds hold for optimized builds; under ASan/UBSan everything
// runs several times slower than the time limit assumes, so only the hang
// cap applies there.
#if defined(__SANITIZE_ADDRESS__)  // gcc, and clang >= 16
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// A finished solve: exit 0 or 1, within 3x the limit plus the load time, an
// output file that loads and holds only finite numbers.
void ExpectFinishedSolve(const TempDir& dir, const std::string& scene, const std::string& constraints,
                         double time_limit = kTimeLimit) {
  double load_s = LoadTime(dir, scene, constraints);
  std::string out = dir / "solved.json";
  RunResult r = RunF2s({"solve", scene, constraints, "-o", out, "-q", "--time-limit", std::to_string(time_limit)}, dir,
                    20 * time_limit + 10 * load_s + 60, "solve");
  ASSERT_TRUE(r.finished) << "hang: killed after " << r.wall_s << " s";
  ASSERT_TRUE(r.exited) << "crash: signal " << r.signal << "\n" << r.err;
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << "exit " << r.exit_code << "\n" << r.err;
  if (!kSanitized) {
    EXPECT_LT(r.wall_s, 3 * time_limit + load_s) << "--time-limit " << time_limit << ", load " << load_s << " s";
  }
  std::string text = ReadText(out);
  ASSERT_FALSE(text.empty());
  // nlohmann writes a NaN as null: no null and no non-finite number anywhere.
  Json j = Json::parse(text);
  EXPECT_EQ(FirstBadNumber(j), "");
  EXPECT_NO_THROW(f2s::LoadScene(out));
  std::cerr << "[ solve    ] " << scene << ": exit " << r.exit_code << ", " << r.wall_s << " s (load " << load_s
            << " s, limit " << time_limit << " s)\n";
}

// 1,000 items get 10 s, not 5: a solve evaluates every constraint exactly
// four or five times whatever its limit (input, input on the floor, rounded
// result, polished result, final report with paths), about 3 s of CPU each
// here, so a 5 s limit ends after 14-16 s with nothing solved (reported in
// docs/hardening.md for the solver).
TEST(Hostile, ThousandItems) {
  TempDir dir;
  RunResult g = RunF2s({"generate", "--items", "1000", "--seed", "9", "-o", dir.path()}, dir, 600, "generate");
  ASSERT_TRUE(g.finished && g.exited && g.exit_code == 0) << g.err;
  Json scene = f2s::ReadJsonFile(dir / "scene.json");
  ASSERT_EQ(scene["furniture"].size(), 1000u);
  ExpectFinishedSolve(dir, dir / "scene.json", dir / "constraints.json", 10);
}

// A floor given as a 200-vertex star (every other vertex pulled in), no walls.
TEST(Hostile, TwoHundredVertexFloor) {
  TempDir dir;
  Json poly = Json::array();
  for (int k = 0; k < 200; ++k) {
    double a = 2 * M_PI * k / 200, r = k % 2 ? 4.6 : 5.0;
    poly.push_back({r * std::cos(a), r * std::sin(a)});
  }
  Json scene{{"room_structure", Json::array({Json{{"name", "floor"}, {"polygon", poly}}})}, {"furniture", Json::array()}};
  for (int i = 0; i < 12; ++i) scene["furniture"].push_back(Box("box_" + std::to_string(i), 0.3 * i - 1.5, 0.2 * i - 1, 0.8, 0.6, 0.5));
  WriteJson(dir / "scene.json", scene);
  Json cons = BasicConstraints();
  cons["constraints"].push_back({{"id", "walk"}, {"criterion", "E1"}, {"kind", "path_clearance"},
                                 {"from", "point:[-3.5, 0]"}, {"to", "point:[3.5, 0]"}, {"min_width_m", 0.8}});
  WriteJson(dir / "constraints.json", cons);
  ExpectFinishedSolve(dir, dir / "scene.json", dir / "constraints.json");
}

TEST(Hostile, ItemLargerThanTheRoom) {
  TempDir dir;
  Json scene = RectRoom(4, 3);
  scene["furniture"].push_back(Box("hangar_door", 0, 0, 6, 1, 0.5));
  WriteJson(dir / "scene.json", scene);
  WriteJson(dir / "constraints.json", BasicConstraints());
  ExpectCleanError(RunF2s({"solve", dir / "scene.json", dir / "constraints.json", "-o", dir / "out.json"}, dir),
                   dir / "scene.json", "/furniture/0/dimensions");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

TEST(Hostile, ZeroWidthDoorIsRejected) {
  TempDir dir;
  Json scene = RectRoom(4, 3);
  scene["room_structure"][4]["dimensions"] = {0, 2.1, 0.05};
  WriteJson(dir / "scene.json", scene);
  WriteJson(dir / "constraints.json", BasicConstraints());
  ExpectCleanError(RunF2s({"solve", dir / "scene.json", dir / "constraints.json", "-o", dir / "out.json"}, dir),
                   dir / "scene.json", "/room_structure/4/dimensions/0");
  // A zero-width hole in a wall, the other way to draw a door.
  scene = RectRoom(4, 3);
  scene["room_structure"][0]["holes"] = Json::array({{{"location", {0, -0.2}}, {"dimensions", {0, 2.1}}}});
  WriteJson(dir / "scene.json", scene);
  ExpectCleanError(RunF2s({"validate", dir / "scene.json"}, dir), dir / "scene.json", "/room_structure/0/holes/0/dimensions/0");
}

// The spec lets a constraint file name its scene, so the file alone stands
// for both; without a "scene" it gets an error that says so, not the scene
// loader's "missing room_structure".
TEST(Hostile, AConstraintFileAloneStandsForBoth) {
  TempDir dir;
  Json scene = RectRoom(4, 3);
  scene["furniture"].push_back(Box("desk", 0.9, 1.2, 1.2, 0.75, 0.6));
  WriteJson(dir / "scene.json", scene);
  Json cons = BasicConstraints();
  cons["scene"] = "scene.json";  // relative to the constraint file
  WriteJson(dir / "constraints.json", cons);
  RunResult v = RunF2s({"validate", dir / "constraints.json"}, dir);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("scene " + std::string(dir / "scene.json")), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("constraints " + std::string(dir / "constraints.json")), std::string::npos) << v.out;
  RunResult c = RunF2s({"check", dir / "constraints.json"}, dir);
  EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 1) << c.err;  // 1: the draft's desk is in the door's swing
  EXPECT_NE(c.out.find("summary:"), std::string::npos) << c.out;
  RunResult s = RunF2s({"solve", dir / "constraints.json", "-o", dir / "out.json", "--time-limit", "5", "-q"}, dir);
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(fs::exists(dir / "out.json"));
  // A scene alone where a command needs constraints.
  ExpectCleanError(RunF2s({"check", dir / "scene.json"}, dir), dir / "scene.json", "no constraint file");
  // A constraint file that names no scene.
  WriteJson(dir / "unnamed.json", BasicConstraints());
  ExpectCleanError(RunF2s({"validate", dir / "unnamed.json"}, dir), dir / "unnamed.json", "names no \"scene\"");
  ExpectCleanError(RunF2s({"solve", dir / "unnamed.json", "-o", dir / "out2.json"}, dir), dir / "unnamed.json", "/scene");
  EXPECT_FALSE(fs::exists(dir / "out2.json"));
}

// A door a millimetre wide is valid: its swing and approach are degenerate
// but must not divide by zero.
TEST(Hostile, HairlineDoorSolves) {
  TempDir dir;
  Json scene = RectRoom(4, 3);
  scene["room_structure"][4]["dimensions"] = {0.001, 2.1, 0.05};
  scene["furniture"].push_back(Box("desk", 0.9, 1.2, 1.2, 0.75, 0.6));
  scene["furniture"].push_back(Box("chair", 0.9, 1.0, 0.5, 0.9, 0.5));
  WriteJson(dir / "scene.json", scene);
  Json cons = BasicConstraints();
  cons["constraints"].push_back({{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}});
  cons["constraints"].push_back({{"id", "approach"}, {"criterion", "S2"}, {"kind", "door_approach_clear"}});
  cons["constraints"].push_back({{"id", "in"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                                 {"to", "desk"}, {"min_width_m", 0.8}});
  WriteJson(dir / "constraints.json", cons);
  ExpectFinishedSolve(dir, dir / "scene.json", dir / "constraints.json");
}

// Twenty identical boxes at the same spot: the separating axes are all
// degenerate and every overlap has the same depth.
TEST(Hostile, CoincidentItems) {
  TempDir dir;
  Json scene = RectRoom(6, 5);
  for (int i = 0; i < 20; ++i) scene["furniture"].push_back(Box("crate_" + std::to_string(i), 0, 0, 0.6, 0.5, 0.6));
  WriteJson(dir / "scene.json", scene);
  WriteJson(dir / "constraints.json", BasicConstraints());
  ExpectFinishedSolve(dir, dir / "scene.json", dir / "constraints.json");
}

// Paths no layout can give: to a point outside the room, to a point inside a
// wall, and (as T1, so the exit code says so) to a point beyond the far wall.
TEST(Hostile, ContradictoryPaths) {
  TempDir dir;
  Json scene = RectRoom(4, 3);
  scene["furniture"].push_back(Box("bed", -0.8, -0.5, 1.6, 0.5, 2.0));
  scene["furniture"].push_back(Box("desk", 1.2, -1.1, 1.2, 0.75, 0.6));
  WriteJson(dir / "scene.json", scene);
  Json cons = BasicConstraints();
  cons["constraints"].push_back({{"id", "to_outside"}, {"criterion", "E1"}, {"kind", "path_clearance"},
                                 {"from", "door:door_main"}, {"to", "point:[50, 50]"}, {"min_width_m", 0.8}});
  cons["constraints"].push_back({{"id", "into_wall"}, {"criterion", "E1"}, {"kind", "path_clearance"},
                                 {"from", "door:door_main"}, {"to", "point:[2.05, 0]"}, {"min_width_m", 0.8}});
  cons["constraints"].push_back({{"id", "through_wall"}, {"criterion", "E1"}, {"tier", 1}, {"kind", "path_clearance"},
                                 {"from", "bed"}, {"to", "point:[-1, -3]"}, {"min_width_m", 0.8}});
  cons["constraints"].push_back({{"id", "too_wide"}, {"criterion", "E1"}, {"kind", "path_clearance"},
                                 {"from", "door:door_main"}, {"to", "desk"}, {"min_width_m", 5}});
  WriteJson(dir / "constraints.json", cons);
  ExpectFinishedSolve(dir, dir / "scene.json", dir / "constraints.json");
  // The T1 path cannot exist: the run reports it (exit 1) rather than pretending.
  RunResult r = RunF2s({"check", dir / "solved.json", dir / "constraints.json"}, dir, 300, "check");
  ASSERT_TRUE(r.finished && r.exited) << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
}

TEST(Hostile, NaNAndHugeNumbers) {
  TempDir dir;
  Json good = RectRoom(4, 3);
  good["furniture"].push_back(Box("desk", 0, 0, 1.2, 0.75, 0.6));
  WriteJson(dir / "constraints.json", BasicConstraints());
  std::string scene = dir / "scene.json";
  // NaN is not JSON; nor are Infinity and 1e400 (a double overflow).
  for (const char* literal : {"NaN", "-Infinity", "1e400"}) {
    std::string text = good.dump();
    auto at = text.find("1.2");
    text.replace(at, 3, literal);
    WriteText(scene, text);
    ExpectCleanError(RunF2s({"solve", scene, dir / "constraints.json", "-o", dir / "out.json"}, dir), scene);
  }
  // 1e300 parses, and is refused with its pointer.
  Json huge = good;
  huge["furniture"][0]["location"][0] = 1e300;
  WriteJson(scene, huge);
  ExpectCleanError(RunF2s({"solve", scene, dir / "constraints.json", "-o", dir / "out.json"}, dir), scene,
                   "/furniture/0/location/0");
  huge = good;
  huge["furniture"][0]["facing"] = -1e300;
  WriteJson(scene, huge);
  ExpectCleanError(RunF2s({"solve", scene, dir / "constraints.json", "-o", dir / "out.json"}, dir), scene, "/furniture/0/facing");
  // In the constraint file.
  WriteJson(scene, good);
  Json cons = BasicConstraints();
  cons["constraints"][0]["margin_m"] = 1e300;
  WriteJson(dir / "constraints.json", cons);
  ExpectCleanError(RunF2s({"solve", scene, dir / "constraints.json", "-o", dir / "out.json"}, dir), dir / "constraints.json",
                   "/constraints/0/margin_m");
  std::string text = BasicConstraints().dump();
  text.insert(text.find("\"kind\""), "\"margin_m\": NaN, ");
  WriteText(dir / "constraints.json", text);
  ExpectCleanError(RunF2s({"solve", scene, dir / "constraints.json", "-o", dir / "out.json"}, dir), dir / "constraints.json");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

TEST(Hostile, DeeplyNestedJson) {
  TempDir dir;
  std::string scene = dir / "scene.json";
  // A million brackets: the nesting check refuses them before the parser recurses.
  WriteText(scene, std::string(1000000, '[') + std::string(1000000, ']'));
  ExpectCleanError(RunF2s({"validate", scene}, dir), scene, "nested");
  // Nesting inside an otherwise valid scene, in a comment key.
  // 5000 objects, each holding the next.
  Json good = RectRoom(4, 3);
  good["furniture"].push_back(Box("desk", 0, 0, 1.2, 0.75, 0.6));
  std::string nested = "\"_note\": ";
  for (int i = 0; i < 5000; ++i) nested += "{\"k\": ";
  nested += "1";
  for (int i = 0; i < 5000; ++i) nested += "}";
  std::string text = good.dump();
  text.insert(1, nested + ", ");
  WriteText(scene, text);
  ExpectCleanError(RunF2s({"validate", scene}, dir), scene, "nested");
  // Deep but within the limit: loads (and survives a round trip through solve).
  nested = "\"_note\": ";
  for (int i = 0; i < 50; ++i) nested += "[";
  for (int i = 0; i < 50; ++i) nested += "]";
  text = good.dump();
  text.insert(1, nested + ", ");
  WriteText(scene, text);
  WriteJson(dir / "constraints.json", BasicConstraints());
  ExpectFinishedSolve(dir, scene, dir / "constraints.json");
  // And in a constraint file.
  WriteText(dir / "constraints.json", std::string(100000, '{'));
  ExpectCleanError(RunF2s({"validate", scene, dir / "constraints.json"}, dir), dir / "constraints.json", "nested");
}

// A 100 MB file (generated here, never committed) is refused by its size,
// before it is read, for a scene and for a constraint file.
TEST(Hostile, HundredMegabyteFile) {
  TempDir dir;
  std::string big = dir / "big.json";
  {
    std::ofstream out(big, std::ios::binary);
    Json good = RectRoom(4, 3);
    std::string text = good.dump();
    out << "{\"_padding\": \"";
    std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 100; ++i) out << chunk;
    out << "\", " << text.substr(1);
  }
  ASSERT_GE(fs::file_size(big), 100u * 1000 * 1000);
  WriteJson(dir / "constraints.json", BasicConstraints());
  RunResult r = RunF2s({"solve", big, dir / "constraints.json", "-o", dir / "out.json"}, dir);
  ExpectCleanError(r, big, "MiB");
  EXPECT_LT(r.wall_s, 10) << "the size check should not read the file";
  WriteJson(dir / "scene.json", RectRoom(4, 3));
  r = RunF2s({"solve", dir / "scene.json", big, "-o", dir / "out.json"}, dir);
  ExpectCleanError(r, big, "MiB");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

}  // namespace
}  // namespace f2s_hardening
