// The llm repair policy against the local stand-in server
// (tests/llm/fake_openai_server.py): what it sends, how its answers are
// validated, and that a recorded transcript replays to the same output
// without any server, in the library and through `f2s repair`.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

#include "solver/chat_transcript.h"
#include "solver/llm_policy.h"
#include "tests/llm/fake_server.h"
#include "tests/repair/repair_support.h"

namespace f2s {
namespace {

using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::FindOutcome;
using f2s::testing::MakeRepairCase;
using f2s::testing::ReadText;
using f2s::testing::ScopedEnv;
using f2s::testing::TempDir;
using f2s::testing::WriteText;
using nlohmann::json;

Json OverlapOnly() {
  return Json::array({{{"id", "overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"},
                       {"rule", "no two floor-placed objects overlap each other"},
                       {"if_fail", "translate the lower-priority object away along the axis of greatest overlap"}}});
}

std::vector<testing::ItemSpec> OverlapItems(double small_x = 0.5) {
  return {{"big", 0.0, 0.0, 1.2, 1.0, 180}, {"small", small_x, 0.0, 0.4, 0.4, 180}};
}

llm::LlmConfig ConfigFor(const FakeOpenAiServer& s) {
  llm::LlmConfig c;
  c.base_url = s.base_url();
  c.model = "repair-model";
  c.max_retries = 0;
  c.initial_backoff_s = 0.01;
  return c;
}

std::string MoveAnswer(const std::string& item, double dx, double dz, double rot = 0) {
  return json{{"item", item}, {"dx", dx}, {"dz", dz}, {"rotate_deg", rot}, {"reason", "clear the overlap"}}.dump();
}

std::string UserText(const json& request) { return request["body"]["messages"][1]["content"].get<std::string>(); }

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(Sha256Hex(std::string(1000, 'a')), "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

TEST(LlmPolicy, RecordsATranscriptAndReplaysItWithoutAServer) {
  auto c = MakeRepairCase(4.0, 3.0, OverlapItems(), OverlapOnly());
  TempDir dir;
  const std::string transcript = dir / "session.jsonl";
  std::string recorded_scene;
  RepairResult a;
  {
    FakeOpenAiServer server(json::array({Answer(MoveAnswer("small", 0.35, 0.0), 812, 41)}));
    llm::LlmClient client(ConfigFor(server));
    LiveChat live(client);
    RecordingChat rec(live);
    auto policy = MakeLlmPolicy(rec);
    a = RepairLayout(c.scene, c.room, c.set, *policy);
    rec.Write(transcript);
    recorded_scene = SceneToJson(a.scene).dump();

    auto reqs = server.Requests();
    ASSERT_EQ(reqs.size(), 1u);
    const json& body = reqs[0]["body"];
    EXPECT_EQ(body["model"], "repair-model");
    ASSERT_TRUE(body.contains("response_format"));
    EXPECT_EQ(body["response_format"]["type"], "json_schema");
    EXPECT_EQ(body["response_format"]["json_schema"]["name"], "repair_move");
    const std::string user = UserText(reqs[0]);
    for (const char* needle : {"no two floor-placed objects overlap each other", "axis of greatest overlap",
                               "\"measurement\"", "\"pairs\"", "\"depth_m\"", "\"items\"", "\"small\"", "\"tier\": 1"})
      EXPECT_NE(user.find(needle), std::string::npos) << needle;
    const std::string system = body["messages"][0]["content"].get<std::string>();
    EXPECT_NE(system.find("36 in"), std::string::npos) << "the paper's design standards are stated";
    EXPECT_NE(system.find("3 ft 4 in"), std::string::npos);
  }
  EXPECT_EQ(FindOutcome(a, "overlap")->status, "repaired");
  EXPECT_EQ(a.llm_calls, 1);
  EXPECT_EQ(a.prompt_tokens, 812);
  EXPECT_EQ(a.completion_tokens, 41);
  EXPECT_NEAR(a.scene.FindItem("small")->location.x(), 0.85, 1e-12);

  // The transcript: one whole record per call.
  std::istringstream lines(ReadText(transcript));
  std::string line;
  std::vector<json> records;
  while (std::getline(lines, line))
    if (!line.empty()) records.push_back(json::parse(line));
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["format"], "function2scene/llm-transcript@1");
  EXPECT_EQ(records[0]["seq"], 1);
  EXPECT_EQ(records[0]["digest"].get<std::string>().rfind("sha256:", 0), 0u);
  EXPECT_EQ(records[0]["context"]["constraint"], "overlap");
  EXPECT_EQ(records[0]["answer"], MoveAnswer("small", 0.35, 0.0));

  // Replay: the server is gone; same output, same accounting.
  ReplayChat replay(transcript);
  auto policy = MakeLlmPolicy(replay);
  RepairResult b = RepairLayout(c.scene, c.room, c.set, *policy);
  EXPECT_EQ(SceneToJson(b.scene).dump(), recorded_scene);
  EXPECT_EQ(b.llm_calls, 1);
  EXPECT_EQ(b.prompt_tokens, 812);
  EXPECT_EQ(replay.used(), 1);
  EXPECT_EQ(RepairReport(b, "s", "c")["steps"], RepairReport(a, "s", "c")["steps"]);

  // A different layout asks a different question: the transcript has no answer for it.
  auto moved = MakeRepairCase(4.0, 3.0, OverlapItems(0.45), OverlapOnly());
  ReplayChat replay2(transcript);
  auto policy2 = MakeLlmPolicy(replay2);
  EXPECT_THROW(RepairLayout(moved.scene, moved.room, moved.set, *policy2), ReplayMiss);
}

TEST(LlmPolicy, InvalidMovesAreRejectedAndReportedBack) {
  auto c = MakeRepairCase(4.0, 3.0, OverlapItems(), OverlapOnly());
  FakeOpenAiServer server(json::array({
      Answer(MoveAnswer("sofa", 0.3, 0.0)),                                                     // unknown item
      Answer("{\"item\": \"small\", \"dx\": NaN, \"dz\": 0, \"rotate_deg\": 0, \"reason\": \"x\"}"),  // not JSON
      Answer(MoveAnswer("small", 25.0, 0.0)),                                                   // huge step
      Answer("{\"item\": \"small\", \"dx\": \"0.35\", \"dz\": 0, \"rotate_deg\": 0, \"reason\": \"x\"}"),  // a string
      Answer(MoveAnswer("small", 0.35, 0.0)),                                                   // valid
  }));
  llm::LlmClient client(ConfigFor(server));
  LiveChat live(client);
  auto policy = MakeLlmPolicy(live);
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  ASSERT_EQ(r.steps.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(r.steps[k].attempt.outcome, AttemptOutcome::kRejected) << k;
  EXPECT_NE(r.steps[0].attempt.note.find("unknown item 'sofa'"), std::string::npos) << r.steps[0].attempt.note;
  EXPECT_NE(r.steps[1].attempt.note.find("not a JSON move"), std::string::npos) << r.steps[1].attempt.note;
  EXPECT_NE(r.steps[2].attempt.note.find("exceeds the bound"), std::string::npos) << r.steps[2].attempt.note;
  EXPECT_NE(r.steps[3].attempt.note.find("not a number"), std::string::npos) << r.steps[3].attempt.note;
  EXPECT_EQ(r.steps[4].attempt.outcome, AttemptOutcome::kRepaired);
  EXPECT_EQ(r.rejected, 4);
  EXPECT_EQ(r.llm_calls, 5);
  // Nothing rejected was applied: the only change is the valid move.
  EXPECT_NEAR(r.scene.FindItem("small")->location.x(), 0.85, 1e-12);
  EXPECT_NEAR(r.scene.FindItem("big")->location.x(), 0.0, 1e-12);
  // The model hears why: each later request lists the earlier attempts.
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 5u);
  std::string last = UserText(reqs[4]);
  EXPECT_NE(last.find("unknown item 'sofa'"), std::string::npos);
  EXPECT_NE(last.find("exceeds the bound"), std::string::npos);
  json user = json::parse(last.substr(last.find('{')));
  EXPECT_EQ(user["previous_attempts"].size(), 4u);
}

TEST(LlmPolicy, AnEmptyItemMeansNoLocalMove) {
  auto c = MakeRepairCase(4.0, 3.0, OverlapItems(), OverlapOnly());
  FakeOpenAiServer server(json::array(
      {Answer(json{{"item", ""}, {"dx", 0}, {"dz", 0}, {"rotate_deg", 0}, {"reason", "replace with a smaller unit"}}.dump())}));
  llm::LlmClient client(ConfigFor(server));
  LiveChat live(client);
  auto policy = MakeLlmPolicy(live);
  RepairResult r = RepairLayout(c.scene, c.room, c.set, *policy);
  EXPECT_EQ(FindOutcome(r, "overlap")->status, "no_action");
  EXPECT_NE(FindOutcome(r, "overlap")->note.find("replace with a smaller unit"), std::string::npos);
  EXPECT_FALSE(r.t1_recheck_pass);
  EXPECT_EQ(r.llm_calls, 1);
}

int RunCommand(const std::string& cmd) {
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Binary() {
  const char* b = std::getenv("F2S_BINARY");
  return b ? b : "f2s";
}

TEST(RepairCommand, RecordThenReplayGivesTheSameFiles) {
  TempDir dir;
  WriteText(dir / "scene.json", testing::SceneJson(4.0, 3.0, OverlapItems()).dump());
  WriteText(dir / "constraints.json", testing::ConstraintsJson(OverlapOnly()).dump());
  const std::string in = " " + (dir / "scene.json") + " " + (dir / "constraints.json");
  {
    FakeOpenAiServer server(json::array({Answer(MoveAnswer("small", 0.35, 0.0))}));
    ScopedEnv url("F2S_LLM_BASE_URL", server.base_url().c_str()), model("F2S_LLM_MODEL", "repair-model");
    EXPECT_EQ(RunCommand(Binary() + " repair" + in + " -q --policy llm --record " + (dir / "t.jsonl") + " -o " +
                  (dir / "live.json") + " --report " + (dir / "live.report.json") + " --retries 0"),
              0);
    EXPECT_EQ(server.Requests().size(), 1u);
  }
  {
    ScopedEnv url("F2S_LLM_BASE_URL", nullptr), model("F2S_LLM_MODEL", nullptr);
    EXPECT_EQ(RunCommand(Binary() + " repair" + in + " -q --policy llm --replay " + (dir / "t.jsonl") + " -o " +
                  (dir / "replayed.json") + " --report " + (dir / "replayed.report.json")),
              0);
    EXPECT_EQ(ReadText(dir / "live.json"), ReadText(dir / "replayed.json"));
    json a = json::parse(ReadText(dir / "live.report.json")), b = json::parse(ReadText(dir / "replayed.report.json"));
    EXPECT_EQ(a["steps"], b["steps"]);
    EXPECT_EQ(a["llm"]["calls"], 1);
    EXPECT_EQ(b["llm"]["calls"], 1);
    // Without an endpoint or a transcript: bad input, nothing written.
    EXPECT_EQ(RunCommand(Binary() + " repair" + in + " -q --policy llm -o " + (dir / "none.json") + " 2>/dev/null"), 2);
    EXPECT_FALSE(std::filesystem::exists(dir / "none.json"));
    // --replay goes with the llm policy.
    EXPECT_EQ(RunCommand(Binary() + " repair" + in + " -q --replay " + (dir / "t.jsonl") + " -o " + (dir / "none.json") +
                  " 2>/dev/null"),
              2);
    // A transcript that does not match the inputs: exit 2, nothing written.
    WriteText(dir / "scene2.json", testing::SceneJson(4.0, 3.0, OverlapItems(0.45)).dump());
    EXPECT_EQ(RunCommand(Binary() + " repair " + (dir / "scene2.json") + " " + (dir / "constraints.json") +
                  " -q --policy llm --replay " + (dir / "t.jsonl") + " -o " + (dir / "none.json") + " 2>/dev/null"),
              2);
    EXPECT_FALSE(std::filesystem::exists(dir / "none.json"));
  }
}

TEST(RepairCommand, ExitCodes) {
  TempDir dir;
  WriteText(dir / "scene.json", testing::SceneJson(4.0, 3.0, OverlapItems()).dump());
  WriteText(dir / "constraints.json", testing::ConstraintsJson(OverlapOnly()).dump());
  // A size constraint the scripted policy cannot act on, in T1: exit 1.
  Json t1_size = OverlapOnly();
  t1_size.push_back({{"id", "size"}, {"criterion", "S4"}, {"tier", 1}, {"kind", "size_ratio"}, {"targets", "big"}, {"max_percent", 1}});
  WriteText(dir / "hard.json", testing::ConstraintsJson(t1_size).dump());
  const std::string scene = " " + (dir / "scene.json") + " ";
  EXPECT_EQ(RunCommand(Binary() + " repair" + scene + (dir / "constraints.json") + " -q -o " + (dir / "ok.json")), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "ok.json"));
  EXPECT_EQ(RunCommand(Binary() + " repair" + scene + (dir / "hard.json") + " -q -o " + (dir / "unmet.json") + " --report " +
                (dir / "unmet.report.json")),
            1);
  json rep = json::parse(ReadText(dir / "unmet.report.json"));
  EXPECT_FALSE(rep["t1_recheck"]["pass"].get<bool>());
  EXPECT_EQ(RunCommand(Binary() + " repair" + scene + (dir / "missing.json") + " -q -o " + (dir / "bad.json") + " 2>/dev/null"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.json"));
}

}  // namespace
}  // namespace f2s
