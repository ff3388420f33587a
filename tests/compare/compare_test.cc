// f2s compare's tables come from real runs: compare runs on two small cases,
// and every figure of results.csv / results.json / results.md is checked
// against the per-run reports and against a fresh exact evaluation of the
// output scene each run wrote.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <sys/wait.h>

#include "checks/evaluate.h"
#include "solver/compare.h"
#include "solver/lexicographic.h"
#include "tests/llm/fake_server.h"
#include "tests/repair/repair_support.h"

namespace f2s {
namespace {

namespace fs = std::filesystem;
using f2s::testing::ReadText;
using f2s::testing::TempDir;
using f2s::testing::WriteText;

void WriteCase(const std::string& dir, const Json& scene, const Json& constraints) {
  fs::create_directories(dir);
  WriteText(dir + "/scene.json", scene.dump(1));
  WriteText(dir + "/constraints.json", constraints.dump(1));
}

// Two small flawed drafts: overlaps, an item in the door swing, a blocked
// path, a far chair, a wrong facing.
void WriteCases(const TempDir& dir) {
  WriteCase(dir / "office",
            testing::SceneJson(4.0, 3.5,
                               {{"desk", -1.0, -1.3, 1.4, 0.7, 180}, {"chair", -0.2, 0.8, 0.5, 0.5, 90},
                                {"cabinet", 0.1, 1.3, 0.8, 0.5, 0}, {"shelf", -0.5, -1.2, 0.8, 0.4, 180}}),
            testing::ConstraintsJson(Json::array({
                {{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}},
                {{"id", "path"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
                 {"to", "desk"}, {"min_width_m", 0.9}},
                {{"id", "chair-desk"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "chair"}, {"b", "desk"}, {"max_m", 0.4}},
                {{"id", "chair-faces"}, {"criterion", "S3"}, {"kind", "facing"}, {"a", "chair"}, {"b", "desk"}},
                {{"id", "front"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "cabinet"},
                 {"side", "front"}, {"depth_m", 0.5}},
            })));
  WriteCase(dir / "lounge",
            testing::SceneJson(5.0, 4.0,
                               {{"sofa", 0.0, -1.5, 2.0, 0.9, 180}, {"table", 0.2, -0.9, 1.0, 0.5, 180},
                                {"tv", 2.4, 1.0, 1.2, 0.4, 0}, {"armchair", -2.4, 1.8, 0.8, 0.8, 90}}, 1.5),
            testing::ConstraintsJson(Json::array({
                {{"id", "in"}, {"criterion", "S1"}, {"kind", "inside_room"}},
                {{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
                {{"id", "swing"}, {"criterion", "S2"}, {"kind", "door_swing_clear"}},
                {{"id", "sofa-tv"}, {"criterion", "S3"}, {"kind", "facing"}, {"a", "sofa"}, {"b", "tv"}},
                {{"id", "table-sofa"}, {"criterion", "S3"}, {"kind", "near"}, {"a", "table"}, {"b", "sofa"},
                 {"min_m", 0.3}, {"max_m", 0.6}},
                {{"id", "sofa-front"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "sofa"},
                 {"side", "front"}, {"depth_m", 0.3}},
                {{"id", "balance"}, {"criterion", "S5"}, {"kind", "visual_balance"}, {"max_offset_ratio", 0.3}},
            })));
}

// results.csv as rows of column -> text.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::string& path) {
  std::istringstream in(ReadText(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : l) {
      if (c == ',') { out.push_back(cur); cur.clear(); }
      else cur += c;
    }
    out.push_back(cur);
    return out;
  };
  std::getline(in, line);
  header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto f = split(line);
    EXPECT_EQ(f.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < f.size(); ++k) row[header[k]] = f[k];
    rows.push_back(row);
  }
  return rows;
}

int I(const std::map<std::string, std::string>& row, const std::string& key) { return std::stoi(row.at(key)); }

TEST(Compare, TablesAreMadeFromTheRunsThemselves) {
  TempDir dir;
  WriteCases(dir);
  std::vector<CompareCase> cases = {LoadCompareCase(dir / "office"), LoadCompareCase(dir / "lounge")};
  CompareOptions opt;
  opt.seeds = 2;
  opt.solve.time_limit_s = 6;
  opt.solve.search_rounds = 2;
  CompareResult r = RunCompare(cases, opt);
  ASSERT_EQ(r.runs.size(), 8u) << "2 cases x 2 seeds x (solver, repair)";
  const std::string out = dir / "results";
  WriteCompareResults(r, out);
  for (const char* f : {"results.md", "results.csv", "results.json", "pass_rate.svg", "time.svg"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;

  auto rows = ReadCsv(out + "/results.csv");
  ASSERT_EQ(rows.size(), 8u);
  std::map<std::string, const CompareCase*> by_name = {{"office", &cases[0]}, {"lounge", &cases[1]}};
  std::map<std::string, double> time_sum;
  std::map<std::pair<std::string, int>, TierScore> scores;  // (case, seed) per method below
  std::map<std::string, std::map<int, TierScore>> solver_scores, repair_scores;
  for (const auto& row : rows) {
    const CompareCase& c = *by_name.at(row.at("case"));
    int seed = I(row, "seed");
    std::string stem = out + "/runs/" + row.at("case") + "/" + row.at("method") + "-s" + std::to_string(seed);
    // The report the run wrote.
    Json report = Json::parse(ReadText(stem + ".report.json"));
    EXPECT_EQ(report["method"], row.at("method") == "solver" ? "solver" : "repair");
    // A fresh exact evaluation of the scene the run wrote, and of the input.
    Scene written = LoadScene(stem + ".scene.json");
    Evaluation fresh = Evaluate(written, c.room, c.set);
    Evaluation input = Evaluate(c.scene, c.room, c.set);
    for (int t = 1; t <= 6; ++t) {
      std::string T = "t" + std::to_string(t);
      std::string key = "T" + std::to_string(t);
      EXPECT_EQ(I(row, T + "_passed_after"), report["after"]["tiers"][key]["passed"].get<int>()) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_failed_after"), report["after"]["tiers"][key]["failed"].get<int>()) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_passed_before"), report["before"]["tiers"][key]["passed"].get<int>()) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_passed_after"), fresh.tiers[t].passed) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_failed_after"), fresh.tiers[t].failed) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_passed_before"), input.tiers[t].passed) << stem << " " << key;
      EXPECT_EQ(I(row, T + "_failed_before"), input.tiers[t].failed) << stem << " " << key;
    }
    EXPECT_EQ(I(row, "numeric_passed"), report["after"]["numeric_passed"].get<int>());
    EXPECT_EQ(I(row, "numeric_passed"), fresh.numeric_passed());
    EXPECT_EQ(I(row, "numeric_total"), fresh.numeric_total());
    EXPECT_EQ(I(row, "t1_failures_left"), fresh.tiers[1].failed);
    EXPECT_NEAR(std::stod(row.at("time_s")), report["time_s"].get<double>(), 1e-3);
    if (row.at("method") == "repair") {
      EXPECT_EQ(I(row, "check_evaluations"), report["check_evaluations"].get<int>());
      EXPECT_GT(I(row, "check_evaluations"), 0);
      EXPECT_EQ(I(row, "actions"), int(report["steps"].size()));
      repair_scores[row.at("case")][seed] = TierScore::Of(fresh);
    } else {
      EXPECT_EQ(I(row, "check_evaluations"), -1) << "the solver does not count its checks";
      solver_scores[row.at("case")][seed] = TierScore::Of(fresh);
    }
    time_sum[row.at("method")] += report["time_s"].get<double>();
  }

  // The verdicts follow from the runs' tier vectors.
  Json results = Json::parse(ReadText(out + "/results.json"));
  ASSERT_EQ(results["verdicts"].size(), 2u);
  for (const auto& v : results["verdicts"]) {
    std::string name = v["case"];
    int sb = 0, rb = 0, ties = 0;
    for (int seed = 1; seed <= 2; ++seed) {
      const TierScore &s = solver_scores[name][seed], &q = repair_scores[name][seed];
      std::string want = s.BetterThan(q) ? "solver" : q.BetterThan(s) ? "repair" : "tie";
      EXPECT_EQ(v["per_seed"][seed - 1], want) << name << " seed " << seed;
      sb += want == "solver";
      rb += want == "repair";
      ties += want == "tie";
    }
    EXPECT_EQ(v["solver_better"], sb);
    EXPECT_EQ(v["other_better"], rb);
    EXPECT_EQ(v["ties"], ties);
  }
  EXPECT_EQ(results["runs"].size(), 8u);

  // The Markdown's totals are those of the CSV.
  std::string md = ReadText(out + "/results.md");
  if (std::getenv("F2S_TEST_VERBOSE")) std::cerr << md;
  for (const char* c : {"| office | 1 | solver |", "| office | 2 | repair |", "| lounge | 1 | repair |", "| lounge | repair |"})
    EXPECT_NE(md.find(c), std::string::npos) << c;
  int t1_repair_passed = 0, t1_repair_total = 0;
  for (const auto& row : rows)
    if (row.at("method") == "repair") {
      t1_repair_passed += I(row, "t1_passed_after");
      t1_repair_total += I(row, "t1_passed_after") + I(row, "t1_failed_after");
    }
  std::string repair_row = "| repair | 4 | " + std::to_string(t1_repair_passed) + "/" + std::to_string(t1_repair_total) + " |";
  EXPECT_NE(md.find(repair_row), std::string::npos) << repair_row << "\n" << md;
  std::ostringstream ratio;
  ratio.setf(std::ios::fixed);
  ratio.precision(2);
  ratio << time_sum["solver"] << " s / " << time_sum["repair"] << " s";
  EXPECT_NE(md.find(ratio.str()), std::string::npos) << ratio.str() << "\n" << md;

  for (const char* f : {"pass_rate.svg", "time.svg"}) {
    std::string svg = ReadText(out + "/" + f);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("solver"), std::string::npos);
    EXPECT_NE(svg.find("repair"), std::string::npos);
  }
}

TEST(Compare, LlmPolicyRunsTooAndItsCallsAreCountedAndReplayable) {
  TempDir dir;
  WriteCases(dir);
  std::vector<CompareCase> cases = {LoadCompareCase(dir / "office")};
  // Every failing constraint gets one answer: "no local move".
  nlohmann::json script = nlohmann::json::array();
  for (int k = 0; k < 200; ++k)
    script.push_back(f2s::testing::Answer(
        Json{{"item", ""}, {"dx", 0}, {"dz", 0}, {"rotate_deg", 0}, {"reason", "not a local move"}}.dump(), 100, 10));
  CompareOptions opt;
  opt.solve.time_limit_s = 4;
  opt.solve.search_rounds = 1;
  CompareResult live;
  const std::string transcript = dir / "t.jsonl";
  size_t requests = 0;
  {
    f2s::testing::FakeOpenAiServer server(script);
    llm::LlmConfig config;
    config.base_url = server.base_url();
    config.model = "m";
    config.max_retries = 0;
    llm::LlmClient client(config);
    LiveChat chat(client);
    RecordingChat rec(chat);
    opt.llm = &rec;
    live = RunCompare(cases, opt);
    rec.Write(transcript);
    requests = server.Requests().size();
  }
  ASSERT_EQ(live.methods, (std::vector<std::string>{"solver", "repair", "repair-llm"}));
  const MethodRun* llm_run = nullptr;
  for (const auto& run : live.runs)
    if (run.method == "repair-llm") llm_run = &run;
  ASSERT_NE(llm_run, nullptr);
  EXPECT_GT(requests, 0u);
  EXPECT_EQ(size_t(llm_run->llm_calls), requests);
  EXPECT_EQ(llm_run->prompt_tokens, 100 * (long long)requests);
  EXPECT_EQ(llm_run->completion_tokens, 10 * (long long)requests);
  EXPECT_EQ(live.verdicts.size(), 2u) << "solver vs repair and solver vs repair-llm";
  // No endpoint: the transcript answers the same calls.
  ReplayChat replay(transcript);
  opt.llm = &replay;
  CompareResult again = RunCompare(cases, opt);
  for (const auto& run : again.runs)
    if (run.method == "repair-llm") {
      EXPECT_EQ(run.llm_calls, llm_run->llm_calls);
      EXPECT_EQ(SceneToJson(run.scene).dump(), SceneToJson(llm_run->scene).dump());
    }
  EXPECT_EQ(replay.used(), int(requests));
}

int RunCommand(const std::string& cmd) {
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CompareCommand, WritesEveryOutputAndRejectsBadCases) {
  TempDir dir;
  WriteCases(dir);
  const char* bin = std::getenv("F2S_BINARY");
  std::string f2s = bin ? bin : "f2s";
  const std::string out = dir / "out";
  EXPECT_EQ(RunCommand(f2s + " compare " + (dir / "office") + " " + (dir / "lounge") + " -o " + out +
                       " --time-limit 4 -q"),
            0);
  for (const char* f : {"results.md", "results.csv", "results.json", "pass_rate.svg", "time.svg", "report.html",
                        "runs/office/solver-s1.scene.json", "runs/lounge/repair-s1.report.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  // The solver runs as f2s solve does: three starts unless --starts says otherwise.
  Json results = Json::parse(ReadText(out + "/results.json"));
  EXPECT_EQ(results["options"]["solver_starts"], 3);
  Json solver_report = Json::parse(ReadText(out + "/runs/office/solver-s1.report.json"));
  EXPECT_GE(solver_report["starts"]["run"].get<int>(), 1);
  EXPECT_LE(solver_report["starts"]["run"].get<int>(), 3);
  std::string html = ReadText(out + "/report.html");
  EXPECT_NE(html.find("office"), std::string::npos);
  EXPECT_NE(html.find("repair"), std::string::npos);
  // A directory without the two files: exit 2, nothing written.
  fs::create_directories(dir / "empty");
  EXPECT_EQ(RunCommand(f2s + " compare " + (dir / "office") + " " + (dir / "empty") + " -o " + (dir / "bad") + " -q 2>/dev/null"), 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  // --record without an llm policy is a usage error.
  EXPECT_EQ(RunCommand(f2s + " compare " + (dir / "office") + " --record " + (dir / "t.jsonl") + " -o " + (dir / "bad") +
                       " -q 2>/dev/null"),
            2);
}

}  // namespace
}  // namespace f2s
