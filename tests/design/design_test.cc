// `f2s design` end to end: the real binary against the stand-in
// OpenAI-compatible server (tests/llm/fake_openai_server.py) on 127.0.0.1,
// scripted with the answers of a small room (shell, openings, furniture,
// constraints, judge verdicts). Nothing here touches the internet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "design/design.h"
#include "dsl/constraints_io.h"
#include "dsl/scene_io.h"
#include "llm/room.h"
#include "tests/llm/fake_server.h"

namespace f2s {
namespace {

namespace fs = std::filesystem;
using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::ReadText;
using f2s::testing::SourceDir;
using f2s::testing::TempDir;
using f2s::testing::WriteText;
using nlohmann::json;

std::string Binary() {
  if (const char* b = std::getenv("F2S_BINARY")) return b;
#ifdef F2S_TEST_BINARY
  return F2S_TEST_BINARY;
#else
  return "f2s";
#endif
}

std::string Data(const std::string& name) { return SourceDir() + "/tests/design/data/" + name; }
std::string Brief() { return Data("brief.md"); }

struct CmdResult {
  int exit_code = -1;
  std::string out, err;
};

CmdResult F2s(const TempDir& dir, const std::string& env, const std::string& args) {
  std::string cmd = "env -u F2S_LLM_BASE_URL -u F2S_LLM_MODEL -u F2S_LLM_API_KEY -u OPENAI_API_KEY " + env + " " +
                    Binary() + " " + args + " >" + (dir / "stdout") + " 2>" + (dir / "stderr");
  int status = std::system(cmd.c_str());
  CmdResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadText(dir / "stdout");
  r.err = ReadText(dir / "stderr");
  return r;
}

std::string Env(const FakeOpenAiServer& s, int retries = 0) {
  return "F2S_LLM_BASE_URL=" + s.base_url() + " F2S_LLM_MODEL=design-model F2S_LLM_MAX_RETRIES=" +
         std::to_string(retries);
}

// The scripted answers, one per step.
json ShellAnswer() { return Answer(R"({"width_m": 5, "depth_m": 4, "height_m": 2.5})", 100, 10); }
json OpeningsAnswer() { return Answer(llm::SpareRoomOpeningsExample().dump(), 200, 20); }
json FurnitureAnswer() { return Answer(ReadText(Data("furniture.json")), 300, 30); }
json ConstraintsJson() { return ReadJsonFile(Data("constraints.json")); }
json ConstraintsAnswer(const json& c) { return Answer("```json\n" + c.dump() + "\n```", 400, 40); }
json Verdict(const std::string& verdict, bool vision = false) {
  json a = {{"verdict", verdict}, {"explanation", "scripted verdict"}};
  if (vision) a["assessment"] = "scripted assessment";
  return Answer(a.dump(), 50, 5);
}
// The judges of constraints.json in file order: S4-bed-size (llm_check),
// then S5-balance-vlm once per mode (day, night).
json JudgeAnswers(const std::string& size = "normal") {
  return json::array({Verdict(size), Verdict("balanced", true), Verdict("balanced", true)});
}

json Concat(std::vector<json> parts) {
  json out = json::array();
  for (auto& p : parts)
    for (auto& e : p) out.push_back(e);
  return out;
}

std::string DesignArgs(const std::string& out, const std::string& extra = "") {
  return "design " + Brief() + " -o " + out + " --time-limit 5 -q" + (extra.empty() ? "" : " " + extra);
}

bool IsPng(const std::string& path) { return ReadText(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

int Lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

const json* FindJudge(const json& report, const std::string& id, const std::string& mode) {
  for (const auto& j : report["judges"])
    if (j["id"] == id && j.value("mode", "") == mode) return &j;
  return nullptr;
}

TEST(Design, WholePipelineWritesEveryFile) {
  // A 503 before the shell answer: retried once, and counted.
  json script = Concat({json::array({{{"status", 503}, {"body", {{"error", {{"message", "busy"}}}}}}}),
                        json::array({ShellAnswer(), OpeningsAnswer(), FurnitureAnswer(),
                                     ConstraintsAnswer(ConstraintsJson())}),
                        JudgeAnswers()});
  FakeOpenAiServer server(script);
  TempDir dir;
  const std::string out = dir / "out";  // created by the command
  CmdResult r = F2s(dir, Env(server, 1), DesignArgs(out, "--seed 3 --threads 2"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("every T1 constraint passes in every mode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("llm: 7 calls (8 HTTP requests, 1 retry), 1150 prompt + 115 completion tokens"),
            std::string::npos)
      << r.out;

  for (const char* f : {"shell.json", "structure.json", "draft.json", "constraints.json", "solved.json", "judges.json",
                        "report.json", "report.html", "plan.png", "plan.day.png", "plan.night.png"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".raw.txt"), std::string::npos) << e.path();

  // Every file loads with the engine's own loaders.
  json structure = ReadJsonFile(out + "/structure.json");
  EXPECT_TRUE(structure["furniture"].empty());
  Scene structure_scene = SceneFromJson(structure, out + "/structure.json");
  EXPECT_TRUE(llm::ValidateOpeningGeometry(structure_scene, "structure").empty());
  (void)SceneFromJson(ReadJsonFile(out + "/shell.json"), out + "/shell.json");
  Scene draft = LoadScene(out + "/draft.json");
  EXPECT_EQ(draft.furniture.size(), 5u);
  ConstraintSet set = LoadConstraints(out + "/constraints.json");
  ASSERT_TRUE(set.scene_path.has_value());
  EXPECT_TRUE(fs::equivalent(*set.scene_path, out + "/draft.json"));
  BindToScene(&set, draft);
  EXPECT_EQ(set.constraints.size(), ConstraintsJson()["constraints"].size());
  Scene solved = LoadScene(out + "/solved.json");
  BindToScene(&set, solved);
  EXPECT_EQ(solved.furniture.size(), 5u);
  EXPECT_NE(solved.description.value_or("").find("Solved by f2s"), std::string::npos);
  EXPECT_TRUE(IsPng(out + "/plan.png"));
  EXPECT_TRUE(IsPng(out + "/plan.day.png"));
  std::string html = ReadText(out + "/report.html");
  EXPECT_NE(html.find("Judged constraints"), std::string::npos);
  EXPECT_NE(html.find("S5-balance-vlm"), std::string::npos);
  EXPECT_NE(html.find("</html>"), std::string::npos);

  // The report: the solve report, the judges, the LLM usage.
  json report = ReadJsonFile(out + "/report.json");
  EXPECT_EQ(report["format"], "function2scene/report@1");
  EXPECT_EQ(report["scene"], "draft.json");
  EXPECT_EQ(report["constraints"], "constraints.json");
  // The draft's nightstand overlaps the bed; the solver moves it.
  EXPECT_FALSE(report["before"]["t1_all_pass"].get<bool>());
  EXPECT_TRUE(report["after"]["t1_all_pass"].get<bool>());
  EXPECT_TRUE(report["t1_all_pass"].get<bool>());
  EXPECT_EQ(report["exit_code"], 0);
  EXPECT_EQ(report["design"]["seed"], 3);
  EXPECT_EQ(report["design"]["threads"], 2);
  EXPECT_EQ(report["design"]["shape"], "rectangle");
  const json& llm = report["llm"];
  EXPECT_EQ(llm["calls"], 7);
  EXPECT_EQ(llm["http_requests"], 8);
  EXPECT_EQ(llm["retries"], 1);
  EXPECT_EQ(llm["prompt_tokens"], 1150);
  EXPECT_EQ(llm["completion_tokens"], 115);
  EXPECT_EQ(llm["model"], "design-model");
  std::map<std::string, int> calls_per_step;
  for (const auto& s : llm["steps"]) calls_per_step[s["step"]] = s["calls"];
  EXPECT_EQ(calls_per_step["room shell"], 1);
  EXPECT_EQ(calls_per_step["room structure"], 1);
  EXPECT_EQ(calls_per_step["furniture draft"], 1);
  EXPECT_EQ(calls_per_step["constraints"], 1);
  EXPECT_EQ(calls_per_step["solve"], 0);
  EXPECT_EQ(calls_per_step["judges"], 3);
  ASSERT_EQ(report["judges"].size(), 3u);
  const json* size = FindJudge(report, "S4-bed-size", "");
  ASSERT_NE(size, nullptr);
  EXPECT_EQ((*size)["status"], "pass");
  EXPECT_EQ((*size)["verdict"], "normal");
  for (const char* mode : {"day", "night"}) {
    const json* v = FindJudge(report, "S5-balance-vlm", mode);
    ASSERT_NE(v, nullptr) << mode;
    EXPECT_EQ((*v)["status"], "pass");
    EXPECT_EQ((*v)["verdict"], "balanced");
  }
  EXPECT_EQ(report["judges_summary"]["passed"], 3);
  EXPECT_EQ(ReadJsonFile(out + "/judges.json")["judges"], report["judges"]);

  // What the model was shown: the constraints step sees the draft's names,
  // the VLM sees each mode's plan.
  auto requests = server.Requests();
  ASSERT_EQ(requests.size(), 8u);
  const std::string parse_prompt = requests[4]["raw"];
  EXPECT_NE(parse_prompt.find("desk_chair"), std::string::npos);
  for (int i : {6, 7}) {
    const std::string raw = requests[i]["raw"];
    EXPECT_NE(raw.find("data:image/png;base64,"), std::string::npos) << i;
  }
  EXPECT_NE(requests[6]["raw"], requests[7]["raw"]);  // day and night plans differ (their titles at least)

  // The report carries every field `f2s solve --report` writes.
  CmdResult solve = F2s(dir, "", "solve " + out + "/draft.json " + out + "/constraints.json -o " + (dir / "s.json") +
                                     " --report " + (dir / "r.json") + " --time-limit 5 -q");
  ASSERT_LE(solve.exit_code, 1) << solve.err;
  // Held by name: items() of a temporary dangles (ASan found it).
  const json solve_report = ReadJsonFile(dir / "r.json");
  for (const auto& [key, value] : solve_report.items()) EXPECT_TRUE(report.contains(key)) << key;
}

TEST(Design, JudgedT1FailureExitsOne) {
  json c = ConstraintsJson();
  c["constraints"][4]["tier"] = 1;  // S4-bed-size as a T1 rule
  FakeOpenAiServer server(Concat({json::array({ShellAnswer(), OpeningsAnswer(), FurnitureAnswer(), ConstraintsAnswer(c)}),
                                  JudgeAnswers("big")}));
  TempDir dir;
  CmdResult r = F2s(dir, Env(server), DesignArgs(dir.path()));
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  json report = ReadJsonFile(dir / "report.json");
  EXPECT_TRUE(report["exact_t1_pass"].get<bool>());
  EXPECT_FALSE(report["judged_t1_pass"].get<bool>());
  EXPECT_FALSE(report["t1_all_pass"].get<bool>());
  EXPECT_EQ(report["exit_code"], 1);
  EXPECT_EQ((*FindJudge(report, "S4-bed-size", ""))["status"], "fail");
}

TEST(Design, PauseThenResumeFromTheEditedStructure) {
  TempDir dir;
  const std::string out = dir / "out";
  fs::create_directories(out);
  WriteText(out + "/solved.json", "{}");  // a stale file of an earlier run: removed
  FakeOpenAiServer s1(json::array({ShellAnswer(), OpeningsAnswer()}));
  CmdResult r = F2s(dir, Env(s1), DesignArgs(out, "--pause"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("paused for review"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--resume " + out + "/structure.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("llm: 2 calls"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out + "/shell.json"));
  EXPECT_TRUE(fs::exists(out + "/structure.json"));
  for (const char* f : {"draft.json", "constraints.json", "solved.json", "report.json"})
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;

  // The reviewer recolours the main door.
  json structure = ReadJsonFile(out + "/structure.json");
  for (auto& e : structure["room_structure"]) {
    if (e["name"] == "door_main") e["color"] = "#112233";
  }
  WriteText(out + "/structure.json", structure.dump(1));

  // A broken edit is refused before any call.
  json broken = structure;
  for (auto& e : broken["room_structure"])
    if (e["name"] == "door_main") e["location"][0] = 9.0;  // off its wall
  WriteText(dir / "broken.json", broken.dump());
  FakeOpenAiServer s0(json::array({FurnitureAnswer()}));
  CmdResult bad = F2s(dir, Env(s0), DesignArgs(out, "--resume " + (dir / "broken.json")));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("design step \"room structure\" failed"), std::string::npos) << bad.err;
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_TRUE(s0.Requests().empty());

  FakeOpenAiServer s2(Concat({json::array({FurnitureAnswer(), ConstraintsAnswer(ConstraintsJson())}), JudgeAnswers()}));
  CmdResult r2 = F2s(dir, Env(s2), DesignArgs(out, "--resume " + out + "/structure.json"));
  ASSERT_EQ(r2.exit_code, 0) << r2.out << r2.err;
  EXPECT_EQ(s2.Requests().size(), 5u);
  // The furniture step was shown the edited structure, and it is kept.
  EXPECT_NE(std::string(s2.Requests()[0]["raw"]).find("#112233"), std::string::npos);
  EXPECT_EQ(ReadJsonFile(out + "/structure.json"), structure);
  Scene draft = LoadScene(out + "/draft.json");
  bool found = false;
  for (const auto& e : draft.structure)
    if (e.name == "door_main") found = e.color == std::optional<std::string>("#112233");
  EXPECT_TRUE(found);
  json report = ReadJsonFile(out + "/report.json");
  EXPECT_EQ(report["llm"]["calls"], 5);
  EXPECT_EQ(report["design"]["resumed_from"], out + "/structure.json");
  ConstraintSet bound = LoadConstraints(out + "/constraints.json");
  BindToScene(&bound, LoadScene(out + "/solved.json"));
}

TEST(Design, SeparateRoomDescription) {
  TempDir dir;
  WriteText(dir / "room.md", "A plain 5 by 4 metre room, ceiling 2.5 m, the door on the south wall (marker: quince).\n");
  FakeOpenAiServer server(json::array({ShellAnswer(), OpeningsAnswer()}));
  CmdResult r = F2s(dir, Env(server), DesignArgs(dir / "out", "--room " + (dir / "room.md") + " --pause"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto requests = server.Requests();
  ASSERT_EQ(requests.size(), 2u);
  for (const auto& q : requests) {
    EXPECT_NE(std::string(q["raw"]).find("quince"), std::string::npos);
    EXPECT_EQ(std::string(q["raw"]).find("nightstand"), std::string::npos);  // the brief is not the room description
  }
  EXPECT_NE(r.out.find("--room " + (dir / "room.md") + " --resume"), std::string::npos) << r.out;
}

TEST(Design, ConstraintsFailureKeepsTheEarlierFilesAndExitsTwo) {
  json bad = ConstraintsJson();
  bad["constraints"][0]["kind"] = "levitate";
  FakeOpenAiServer server(json::array({ShellAnswer(), OpeningsAnswer(), FurnitureAnswer(), ConstraintsAnswer(bad),
                                       ConstraintsAnswer(bad)}));
  TempDir dir;
  CmdResult r = F2s(dir, Env(server), DesignArgs(dir.path()));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err.rfind("f2s: error: design step \"constraints\" failed: ", 0), 0u) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("levitate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("kept shell.json, structure.json, draft.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("llm: 5 calls"), std::string::npos) << r.err;
  (void)SceneFromJson(ReadJsonFile(dir / "structure.json"), "structure.json");
  EXPECT_EQ(LoadScene(dir / "draft.json").furniture.size(), 5u);
  EXPECT_TRUE(fs::exists(dir / "constraints.json.raw.txt"));
  for (const char* f : {"constraints.json", "solved.json", "judges.json", "report.json", "report.html", "plan.png"})
    EXPECT_FALSE(fs::exists(dir / f)) << f;
}

TEST(Design, EndpointFailureInTheConstraintsStepExitsTwo) {
  FakeOpenAiServer server(json::array({ShellAnswer(), OpeningsAnswer(), FurnitureAnswer(),
                                       {{"status", 500}, {"body", {{"error", {{"message", "model crashed"}}}}}}}));
  TempDir dir;
  CmdResult r = F2s(dir, Env(server), DesignArgs(dir.path()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("f2s: error: design step \"constraints\" failed: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("HTTP 500"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_TRUE(fs::exists(dir / "draft.json"));
  EXPECT_FALSE(fs::exists(dir / "constraints.json"));
}

TEST(Design, JudgeEndpointFailureWritesTheReportsAndExitsTwo) {
  json judges = JudgeAnswers();
  judges[2] = {{"status", 500}, {"body", {{"error", {{"message", "vision model down"}}}}}};
  FakeOpenAiServer server(Concat({json::array({ShellAnswer(), OpeningsAnswer(), FurnitureAnswer(),
                                               ConstraintsAnswer(ConstraintsJson())}),
                                  judges}));
  TempDir dir;
  CmdResult r = F2s(dir, Env(server), DesignArgs(dir.path()));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err.rfind("f2s: error: design step \"judges\" failed: 1 of 3 judge calls failed", 0), 0u) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  json report = ReadJsonFile(dir / "report.json");
  EXPECT_EQ(report["exit_code"], 2);
  EXPECT_EQ(report["judges_summary"]["errors"], 1);
  EXPECT_EQ((*FindJudge(report, "S5-balance-vlm", "night"))["status"], "error");
  EXPECT_EQ(report["llm"]["failed_calls"], 1);
}

TEST(Design, BadInputFailsBeforeAnyCall) {
  FakeOpenAiServer server(json::array({ShellAnswer()}));
  TempDir dir;
  CmdResult none = F2s(dir, "", DesignArgs(dir / "o1"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("F2S_LLM_BASE_URL"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir / "o1"));
  CmdResult missing = F2s(dir, Env(server), "design " + (dir / "nope.md") + " -o " + (dir / "o2"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.md"), std::string::npos) << missing.err;
  WriteText(dir / "file", "x");
  CmdResult notdir = F2s(dir, Env(server), DesignArgs(dir / "file"));
  EXPECT_EQ(notdir.exit_code, 2);
  EXPECT_NE(notdir.err.find("not a directory"), std::string::npos) << notdir.err;
  CmdResult both = F2s(dir, Env(server), DesignArgs(dir / "o3", "--pause --resume x.json"));
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
  EXPECT_TRUE(server.Requests().empty());
}

// The library names the failed step and tells LLM failures from bad input.
TEST(DesignLibrary, ErrorsNameTheStep) {
  FakeOpenAiServer server(json::array({ShellAnswer(), Answer("no JSON here"), Answer("still none")}));
  TempDir dir;
  llm::LlmConfig config;
  config.base_url = server.base_url();
  config.model = "m";
  config.max_retries = 0;
  llm::LlmClient client(config);
  design::DesignOptions o;
  o.brief_path = Brief();
  o.out_dir = dir.path();
  try {
    design::RunDesign(client, o);
    FAIL() << "expected a DesignError";
  } catch (const design::DesignError& e) {
    EXPECT_EQ(e.step(), design::kStepStructure);
    EXPECT_TRUE(e.llm_failure());
    EXPECT_NE(std::string(e.what()).find("kept shell.json"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir / "shell.json"));
  EXPECT_TRUE(fs::exists(dir / "structure.json.raw.txt"));
  EXPECT_FALSE(fs::exists(dir / "structure.json"));
  o.brief_path = dir / "missing.md";
  try {
    design::RunDesign(client, o);
    FAIL() << "expected a DesignError";
  } catch (const design::DesignError& e) {
    EXPECT_FALSE(e.llm_failure());
    EXPECT_NE(std::string(e.what()).find("missing.md"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace f2s
