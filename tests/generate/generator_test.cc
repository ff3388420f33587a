// f2s generate: deterministic (same options, same bytes, in process and
// through the CLI), sized as promised, and its output loads and binds for
// N in {10, 50, 200} and both shapes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>
#include <string>

#include "checks/evaluate.h"
#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "generate/room_generator.h"

namespace f2s {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("f2s_generate_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

GenerateOptions Options(int n, std::uint32_t seed, const std::string& shape) {
  GenerateOptions o;
  o.items = n;
  o.seed = seed;
  o.shape = shape;
  return o;
}

TEST(Generate, SameOptionsSameText) {
  for (const char* shape : {"rect", "L"}) {
    GeneratedCase a = GenerateRoom(Options(50, 42, shape)), b = GenerateRoom(Options(50, 42, shape));
    EXPECT_EQ(SceneText(a), SceneText(b)) << shape;
    EXPECT_EQ(ConstraintsText(a), ConstraintsText(b)) << shape;
  }
}

TEST(Generate, DifferentSeedsDiffer) {
  EXPECT_NE(SceneText(GenerateRoom(Options(20, 1, "rect"))), SceneText(GenerateRoom(Options(20, 2, "rect"))));
}

TEST(Generate, TwoWritesAreByteIdentical) {
  GenerateOptions o = Options(30, 9, "L");
  fs::path d1 = TempDir("w1"), d2 = TempDir("w2");
  WriteGeneratedCase(GenerateRoom(o), d1.string());
  WriteGeneratedCase(GenerateRoom(o), d2.string());
  for (const char* f : {"scene.json", "constraints.json"}) {
    std::string a = ReadAll(d1 / f), b = ReadAll(d2 / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << f;
  }
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST(Generate, CliRunsAreByteIdentical) {
  const char* bin = std::getenv("F2S_BINARY");
  if (!bin || !*bin) GTEST_SKIP() << "F2S_BINARY not set";
  fs::path d1 = TempDir("cli1"), d2 = TempDir("cli2");
  for (const fs::path& d : {d1, d2}) {
    std::string cmd = std::string(bin) + " generate --items 50 --seed 5 --shape L -o " + d.string() + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  for (const char* f : {"scene.json", "constraints.json"}) EXPECT_EQ(ReadAll(d1 / f), ReadAll(d2 / f)) << f;
  // The CLI writes what the library generates.
  GeneratedCase c = GenerateRoom(Options(50, 5, "L"));
  EXPECT_EQ(ReadAll(d1 / "scene.json"), SceneText(c));
  EXPECT_EQ(ReadAll(d1 / "constraints.json"), ConstraintsText(c));
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST(Generate, RejectsBadOptions) {
  EXPECT_THROW(GenerateRoom(Options(0, 1, "rect")), std::invalid_argument);
  EXPECT_THROW(GenerateRoom(Options(10, 1, "round")), std::invalid_argument);
}

struct Case {
  int n;
  const char* shape;
};

class GeneratedOutput : public ::testing::TestWithParam<Case> {};

TEST_P(GeneratedOutput, LoadsAndBinds) {
  const Case& p = GetParam();
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    fs::path dir = TempDir(std::to_string(p.n) + p.shape + std::to_string(seed));
    GeneratedCase c = GenerateRoom(Options(p.n, seed, p.shape));
    WriteGeneratedCase(c, dir.string());
    Scene scene;
    RoomModel room;
    ConstraintSet set;
    ASSERT_NO_THROW({
      scene = LoadScene((dir / "scene.json").string());
      room = BuildRoom(scene, (dir / "scene.json").string());
      set = LoadConstraints((dir / "constraints.json").string());
      BindToScene(&set, scene);
    }) << "n=" << p.n << " shape=" << p.shape << " seed=" << seed;
    EXPECT_EQ(int(scene.furniture.size()), p.n);
    EXPECT_EQ(room.shape, std::string(p.shape) == "L" ? "L-shape" : "rectangle");
    // Floor area roughly 2.5-3x the footprint (small rooms have a floor of their own).
    double ratio = room.floor.Area() / c.footprint;
    EXPECT_NEAR(room.floor.Area(), c.floor_area, 1e-4 * c.floor_area);  // walls are written to 0.1 mm
    EXPECT_GE(ratio, 2.45) << "seed " << seed;
    if (p.n >= 50) {
      EXPECT_LE(ratio, 3.1) << "seed " << seed;
    }
    // Doors, windows and the mix of kinds.
    bool main_door = false, window = false;
    for (const auto& o : room.openings) {
      main_door = main_door || (o.main && o.kind == OpeningKind::kDoor);
      window = window || o.kind == OpeningKind::kWindow;
    }
    EXPECT_TRUE(main_door);
    EXPECT_TRUE(window);
    std::set<std::string> kinds;
    for (const auto& k : set.constraints) kinds.insert(k.kind);
    for (const char* k : {"inside_room", "no_overlap", "supported", "door_swing_clear", "door_approach_clear", "window_clear",
                          "path_clearance", "clearance_zone", "against_wall", "facing", "near", "cluster_coherent", "zone_free"})
      EXPECT_TRUE(kinds.count(k)) << k << " missing for n=" << p.n;
    if (p.n == 10) {
      Evaluation e;
      EXPECT_NO_THROW(e = Evaluate(scene, room, set));
      EXPECT_FALSE(e.results.empty());
    }
    fs::remove_all(dir);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, GeneratedOutput,
                         ::testing::Values(Case{10, "rect"}, Case{10, "L"}, Case{50, "rect"}, Case{50, "L"},
                                           Case{200, "rect"}, Case{200, "L"}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::to_string(p.param.n) + "_" + p.param.shape;
                         });

}  // namespace
}  // namespace f2s
