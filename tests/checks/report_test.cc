// `f2s check --json`: the report has exactly the fields docs/report.md lists,
// every kind's data keys are documented, the counts add up, and the exit
// codes are 0 (T1 passes in every mode), 1 (some T1 fails), 2 (bad input).
// Runs the binary named by F2S_BINARY (set by f2s_test).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "dsl/constraint_kinds.h"
#include "dsl/implicit_constraints.h"
#include "tests/checks/check_support.h"

namespace f2s {
namespace {

using namespace f2s_test;
namespace fs = std::filesystem;

std::string Binary() {
  const char* b = std::getenv("F2S_BINARY");
  if (b && *b) return b;
#ifdef F2S_TEST_BINARY
  return F2S_TEST_BINARY;
#else
  return "";
#endif
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (Binary().empty()) GTEST_SKIP() << "F2S_BINARY not set";
    dir_ = fs::temp_directory_path() / ("f2s_report_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  // Runs `f2s <args>`; returns the exit code, keeps stdout and stderr.
  int F2s(const std::string& args) {
    std::string cmd = "cd '" + SourceDir() + "' && '" + Binary() + "' " + args + " > '" + Path("stdout") + "' 2> '" +
                      Path("stderr") + "'";
    int rc = std::system(cmd.c_str());
    out_ = Slurp(Path("stdout"));
    err_ = Slurp(Path("stderr"));
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  std::string out_, err_;
};

const std::string kSpareScene = "examples/spare_room/scene.json";
const std::string kSpareConstraints = "examples/spare_room/constraints.json";

// docs/report.md: the `results[]` field table and the per-kind data keys.
struct Documented {
  std::set<std::string> result_fields;
  std::map<std::string, std::set<std::string>> data_keys;  // kind -> every backticked word of its data cell
};

Documented ReadDoc() {
  Documented d;
  std::istringstream in(Slurp(SourcePath("docs/report.md")));
  std::string line, section;
  const std::regex tick("`([^`]+)`");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) section = line;
    if (line.rfind("| `", 0) != 0) continue;
    // Cells: | first | ... | last |
    std::vector<std::string> cells;
    std::string cell;
    for (size_t k = 1; k < line.size(); ++k) {
      if (line[k] == '|' && line[k - 1] != '\\') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += line[k];
      }
    }
    if (cells.empty()) continue;
    std::smatch m;
    std::string first = cells.front();
    if (!std::regex_search(first, m, tick)) continue;
    if (section == "## `results[]`") d.result_fields.insert(m[1]);
    if (section.rfind("## Per kind", 0) == 0) {
      auto& keys = d.data_keys[m[1]];
      const std::string& last = cells.back();
      for (auto it = std::sregex_iterator(last.begin(), last.end(), tick); it != std::sregex_iterator(); ++it)
        keys.insert((*it)[1]);
    }
  }
  return d;
}

void ExpectKeysDocumented(const Json& v, const std::set<std::string>& keys, const std::string& where) {
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      EXPECT_TRUE(keys.count(it.key())) << where << ": data key \"" << it.key() << "\" is not in docs/report.md";
      ExpectKeysDocumented(it.value(), keys, where + "/" + it.key());
    }
  } else if (v.is_array()) {
    for (const auto& e : v) ExpectKeysDocumented(e, keys, where + "[]");
  }
}

TEST_F(ReportTest, SpareRoomReportHasTheDocumentedSchema) {
  // The draft spare room breaks T1 (the bookshelf pokes through a wall, the
  // sofa bed overlaps the floor lamp): exit 1, and the report is written.
  // (Asserted below against the report's own t1_all_pass, so a repaired
  // draft changes the code, not the agreement.)
  int rc = F2s("check " + kSpareScene + " " + kSpareConstraints + " --json '" + Path("report.json") + "'");
  ASSERT_TRUE(rc == 0 || rc == 1) << rc << " " << err_;
  EXPECT_NE(out_.find("summary:"), std::string::npos);
  Json report = ReadJsonFile(Path("report.json"));
  EXPECT_EQ(report["format"], "function2scene/report@1");
  EXPECT_EQ(report["scene"], kSpareScene);
  EXPECT_EQ(report["constraints"], kSpareConstraints);
  std::set<std::string> top;
  for (auto it = report.begin(); it != report.end(); ++it) top.insert(it.key());
  EXPECT_EQ(top, (std::set<std::string>{"format", "scene", "constraints", "evaluation", "floor_area_excess"}));
  const Json& e = report["evaluation"];
  std::set<std::string> ekeys;
  for (auto it = e.begin(); it != e.end(); ++it) ekeys.insert(it.key());
  EXPECT_EQ(ekeys, (std::set<std::string>{"results", "tiers", "t1_all_pass", "numeric_passed", "numeric_total"}));

  Documented doc = ReadDoc();
  ASSERT_FALSE(doc.result_fields.empty());
  EXPECT_EQ(doc.result_fields, (std::set<std::string>{"id", "kind", "criterion", "tier", "mode", "status", "measured", "threshold",
                                                       "threshold_hi", "relation", "unit", "margin", "offenders", "detail", "data"}));
  // The doc's per-kind table covers exactly the numeric kinds.
  std::set<std::string> numeric;
  for (const auto& k : ConstraintKinds())
    if (k.cls != KindClass::kJudged) numeric.insert(k.name);
  std::set<std::string> documented_kinds;
  for (const auto& [k, keys] : doc.data_keys) documented_kinds.insert(k);
  EXPECT_EQ(documented_kinds, numeric);

  // Every result: the documented fields, threshold_hi only with "in", data only when non-empty.
  int tier_counts[7][3] = {};
  int numeric_total = 0, numeric_passed = 0;
  std::set<std::string> kinds_seen;
  const std::set<std::string> statuses = {"pass", "fail", "skipped"}, relations = {"<=", ">=", "in", "min"},
                               units = {"m", "deg", "%", "ratio", "found", "items"};
  for (const auto& r : e["results"]) {
    std::string where = r["id"].get<std::string>() + "@" + r["mode"].get<std::string>();
    std::set<std::string> keys;
    for (auto it = r.begin(); it != r.end(); ++it) keys.insert(it.key());
    std::set<std::string> want = doc.result_fields;
    if (r["relation"] != "in") want.erase("threshold_hi");
    if (!r.contains("data")) want.erase("data");
    EXPECT_EQ(keys, want) << where;
    if (r.contains("data")) {
      EXPECT_FALSE(r["data"].empty()) << where;
    }
    EXPECT_TRUE(statuses.count(r["status"])) << where;
    EXPECT_TRUE(relations.count(r["relation"])) << where;
    EXPECT_TRUE(units.count(r["unit"])) << where;
    EXPECT_TRUE(r["offenders"].is_array()) << where;
    int tier = r["tier"].get<int>();
    ASSERT_TRUE(tier >= 1 && tier <= 6) << where;
    std::string st = r["status"];
    tier_counts[tier][st == "pass" ? 0 : st == "fail" ? 1 : 2]++;
    numeric_total += st != "skipped";
    numeric_passed += st == "pass";
    std::string kind = r["kind"];
    if (kind == "llm_check" || kind == "vlm_check") {
      EXPECT_EQ(st, "skipped") << where;
      continue;
    }
    kinds_seen.insert(kind);
    if (r.contains("data")) ExpectKeysDocumented(r["data"], doc.data_keys[kind], where);
    if (kind == "path_clearance") {
      const Json& d = r["data"];
      for (const char* k : {"max_width_m", "bottleneck", "path", "path_length_m"}) EXPECT_TRUE(d.contains(k)) << where << " " << k;
      EXPECT_EQ(d["bottleneck"].size(), 2u) << where;
      EXPECT_TRUE(d["path"].is_array()) << where;
      if (st == "fail") {
        EXPECT_TRUE(d["path"].empty()) << where;
      }
    }
  }
  // The spare room uses every numeric kind of the spec, so the data check
  // above covers them all; the extension kinds `reachable` and `navigable`
  // (not in the paper's case) have their data keys checked in
  // checks/reachable_test.cc and checks/navigable_test.cc.
  numeric.erase("reachable");
  numeric.erase("navigable");
  EXPECT_EQ(kinds_seen, numeric) << "examples/spare_room/constraints.json no longer uses every numeric kind; "
                                    "the per-kind data check needs another scene for the missing ones";
  for (int t = 1; t <= 6; ++t) {
    const Json& s = e["tiers"]["T" + std::to_string(t)];
    EXPECT_EQ(s["passed"].get<int>(), tier_counts[t][0]) << "T" << t;
    EXPECT_EQ(s["failed"].get<int>(), tier_counts[t][1]) << "T" << t;
    EXPECT_EQ(s["skipped"].get<int>(), tier_counts[t][2]) << "T" << t;
  }
  EXPECT_EQ(e["numeric_total"].get<int>(), numeric_total);
  EXPECT_EQ(e["numeric_passed"].get<int>(), numeric_passed);
  EXPECT_EQ(e["t1_all_pass"].get<bool>(), tier_counts[1][1] == 0);
  EXPECT_EQ(rc, e["t1_all_pass"].get<bool>() ? 0 : 1);

  // The same evaluation in process, result for result.
  Scene scene = LoadScene(SourcePath(kSpareScene));
  RoomModel room = BuildRoom(scene, kSpareScene);
  ConstraintSet set = LoadConstraints(SourcePath(kSpareConstraints));
  BindToScene(&set, scene);
  AddImplicitConstraints(&set);  // as f2s check does (none for this file)
  Evaluation ev = Evaluate(scene, room, set);
  ASSERT_EQ(ev.results.size(), e["results"].size());
  for (size_t k = 0; k < ev.results.size(); ++k) {
    const Json& r = e["results"][k];
    EXPECT_EQ(r["id"], ev.results[k].id);
    EXPECT_EQ(r["mode"], ev.results[k].mode);
    EXPECT_EQ(r["status"], ToString(ev.results[k].status)) << ev.results[k].id;
    EXPECT_DOUBLE_EQ(r["measured"].get<double>(), ev.results[k].measured) << ev.results[k].id;
  }
}

TEST_F(ReportTest, ExitZeroWhenEveryT1Passes) {
  // sofa_bed: T1 holds in both modes while E1-route fails at night (T2).
  const std::string s = "tests/fixtures/checks/sofa_bed.scene.json", c = "tests/fixtures/checks/sofa_bed.constraints.json";
  ASSERT_EQ(F2s("check " + s + " " + c + " --json '" + Path("r.json") + "'"), 0) << err_;
  Json e = ReadJsonFile(Path("r.json"))["evaluation"];
  EXPECT_TRUE(e["t1_all_pass"].get<bool>());
  EXPECT_EQ(e["tiers"]["T2"]["failed"].get<int>(), 2);
  bool found = false;
  for (const auto& r : e["results"])
    if (r["id"] == "E1-route" && r["mode"] == "night") {
      found = true;
      EXPECT_EQ(r["status"], "fail");
      EXPECT_NEAR(r["data"]["max_width_m"].get<double>(), 0.70, 2e-3);
      EXPECT_NEAR(r["data"]["bottleneck"][1].get<double>(), 0.45, 1e-6);
      EXPECT_EQ(r["offenders"], Json::array({"sofa_bed", "wardrobe"}));
    }
  EXPECT_TRUE(found);
  // One mode: only its results.
  ASSERT_EQ(F2s("check " + s + " " + c + " --mode day --json '" + Path("day.json") + "'"), 0) << err_;
  // Held by name: a range-for over a member of a temporary dangles (ASan found it).
  const Json day = ReadJsonFile(Path("day.json"));
  for (const auto& r : day["evaluation"]["results"]) EXPECT_EQ(r["mode"], "day");
  // Without --json nothing is written; the exit code is the same.
  EXPECT_EQ(F2s("check " + s + " " + c), 0);
}

TEST_F(ReportTest, ExitOneWhenAT1ConstraintFails) {
  const std::string s = "tests/fixtures/checks/sofa_bed.scene.json", c = "tests/fixtures/checks/overlap.constraints.json";
  ASSERT_EQ(F2s("check " + s + " " + c + " --json '" + Path("r.json") + "'"), 1) << err_;
  Json e = ReadJsonFile(Path("r.json"))["evaluation"];
  EXPECT_FALSE(e["t1_all_pass"].get<bool>());
  EXPECT_EQ(e["tiers"]["T1"]["failed"].get<int>(), 1);
  // --failures lists only the failing row.
  ASSERT_EQ(F2s("check " + s + " " + c + " --failures"), 1);
  EXPECT_NE(out_.find("S1-overlap"), std::string::npos);
  EXPECT_EQ(out_.find("pass "), std::string::npos) << out_;
}

TEST_F(ReportTest, OverFurnishedRoomIsNamedUnsolvable) {
  // 13.66 m2 of floor footprints on an 8.96 m2 floor: no layout meets T1,
  // and the check says so on stderr and in the report's floor_area_excess.
  const std::string d = "bench/data/outside_rooms_7/07_overfurnished/";
  ASSERT_EQ(F2s("check " + d + "scene.json " + d + "constraints.json --json '" + Path("r.json") + "'"), 1) << err_;
  EXPECT_NE(err_.find("no layout can meet T1 here: mode default: the 14 floor items"), std::string::npos) << err_;
  const Json x = ReadJsonFile(Path("r.json"))["floor_area_excess"];
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0]["mode"], "default");
  EXPECT_EQ(x[0]["items"].get<int>(), 14);
  EXPECT_GT(x[0]["footprints_m2"].get<double>(), x[0]["floor_m2"].get<double>());
  // A room whose floor suffices: nothing said, an empty list.
  ASSERT_EQ(F2s("check " + kSpareScene + " " + kSpareConstraints + " --json '" + Path("s.json") + "'"), 1);
  EXPECT_EQ(err_.find("no layout can meet T1"), std::string::npos) << err_;
  EXPECT_TRUE(ReadJsonFile(Path("s.json"))["floor_area_excess"].empty());
}

TEST_F(ReportTest, ExitTwoForBadInput) {
  const std::string s = "tests/fixtures/checks/sofa_bed.scene.json";
  // An unknown kind: the message names the file, the pointer and the kind; no report.
  EXPECT_EQ(F2s("check " + s + " tests/fixtures/checks/unknown_kind.constraints.json --json '" + Path("r.json") + "'"), 2);
  EXPECT_NE(err_.find("/constraints/0/kind"), std::string::npos) << err_;
  EXPECT_NE(err_.find("inside_the_room"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("r.json")));
  // A missing file, a file that is not JSON, an unknown mode, a missing argument.
  EXPECT_EQ(F2s("check tests/fixtures/checks/no_such.scene.json tests/fixtures/checks/sofa_bed.constraints.json"), 2);
  { std::ofstream(Path("broken.json")) << "{\"format\": "; }
  EXPECT_EQ(F2s("check " + s + " '" + Path("broken.json") + "'"), 2);
  EXPECT_EQ(F2s("check " + s + " tests/fixtures/checks/sofa_bed.constraints.json --mode nope --json '" + Path("r.json") + "'"), 2);
  EXPECT_NE(err_.find("nope"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(Path("r.json")));
  EXPECT_EQ(F2s("check " + s), 2);
}

}  // namespace
}  // namespace f2s
