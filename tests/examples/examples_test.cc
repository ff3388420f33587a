// Every bundled example (examples/<case>/) loads, binds and evaluates: the
// scene and constraint files parse, every reference binds to the scene, and
// the full exact evaluation runs in every mode without throwing. The suite's
// shape (room types, coverage) is checked by scripts/example_coverage.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"

namespace f2s {
namespace {

namespace fs = std::filesystem;

std::string SourceDir() {
  const char* d = std::getenv("F2S_SOURCE_DIR");
  return d && *d ? std::string(d) : std::string(".");
}

std::vector<std::string> ExampleCases() {
  std::vector<std::string> out;
  fs::path root = fs::path(SourceDir()) / "examples";
  if (!fs::is_directory(root)) return out;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory() && fs::exists(e.path() / "constraints.json")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Examples, SuiteIsThere) {
  auto cases = ExampleCases();
  EXPECT_GE(cases.size(), 13u) << "spare_room and at least 12 more cases";
  EXPECT_NE(std::find(cases.begin(), cases.end(), "spare_room"), cases.end());
}

class ExampleCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleCase, LoadsBindsAndEvaluates) {
  fs::path dir = fs::path(SourceDir()) / "examples" / GetParam();
  ASSERT_TRUE(fs::exists(dir / "brief.md"));
  Scene scene;
  RoomModel room;
  ConstraintSet set;
  ASSERT_NO_THROW({
    scene = LoadScene((dir / "scene.json").string());
    room = BuildRoom(scene, (dir / "scene.json").string());
    set = LoadConstraints((dir / "constraints.json").string());
    BindToScene(&set, scene);
  });
  // The constraint file names its scene.
  ASSERT_TRUE(set.scene_path.has_value());
  EXPECT_EQ(fs::path(*set.scene_path).filename(), "scene.json");
  EXPECT_GE(scene.furniture.size(), 8u);
  EXPECT_LE(scene.furniture.size(), 25u);
  // Every rule carries its RULE and IF FAIL text.
  for (const auto& c : set.constraints) {
    EXPECT_FALSE(c.rule.empty()) << c.id;
    EXPECT_FALSE(c.if_fail.empty()) << c.id;
  }
  Evaluation e;
  ASSERT_NO_THROW(e = Evaluate(scene, room, set));
  // One result per constraint and mode it applies to.
  size_t expected = 0;
  for (const auto& m : set.modes)
    for (const auto& c : set.constraints) expected += c.InMode(m.id) ? 1 : 0;
  EXPECT_EQ(e.results.size(), expected);
  std::set<std::string> seen;
  for (const auto& r : e.results) seen.insert(r.id);
  EXPECT_EQ(seen.size(), set.constraints.size());
  // Judged kinds are skipped without an endpoint; every numeric check gives a verdict.
  for (const auto& r : e.results)
    if (r.kind != "llm_check" && r.kind != "vlm_check" && r.kind != "body_fit") {
      EXPECT_NE(r.status, CheckStatus::kSkipped) << r.id << " in " << r.mode;
    }
  // A solver candidate's evaluation (passing paths unmeasured) scores as the
  // full one: the same verdict and violation for every result, the measure
  // itself for every failure.
  EvaluateOptions quick;
  quick.want_paths = false;
  quick.measure_passes = false;
  Evaluation q = Evaluate(scene, room, set, quick);
  ASSERT_EQ(q.results.size(), e.results.size());
  int unmeasured = 0;
  for (size_t k = 0; k < e.results.size(); ++k) {
    const CheckResult &a = e.results[k], &b = q.results[k];
    EXPECT_EQ(a.status, b.status) << a.id << " in " << a.mode;
    EXPECT_DOUBLE_EQ(a.violation(), b.violation()) << a.id << " in " << a.mode;
    if (a.fail()) {
      EXPECT_DOUBLE_EQ(a.measured, b.measured) << a.id << " in " << a.mode;
    }
    unmeasured += b.kind == "path_clearance" && b.pass() && b.detail.find("not measured") != std::string::npos;
  }
  if (std::any_of(e.results.begin(), e.results.end(), [](const CheckResult& r) { return r.kind == "path_clearance" && r.pass(); })) {
    EXPECT_GT(unmeasured, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(All, ExampleCase, ::testing::ValuesIn(ExampleCases()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace f2s
