// llm_check / vlm_check judges: vocabularies, skipping, the calls.
#include "llm/judge.h"

#include <gtest/gtest.h>

#include "dsl/constraint_kinds.h"
#include "dsl/constraints_io.h"
#include "dsl/scene_io.h"
#include "tests/llm/fake_server.h"

namespace f2s::llm {
namespace {

using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::SourceDir;
using f2s::testing::TempDir;
using f2s::testing::WriteText;
using nlohmann::json;

struct Example {
  Scene scene;
  ConstraintSet set;
};

Example LoadExample() {
  Example e;
  e.set = LoadConstraints(SourceDir() + "/examples/spare_room/constraints.json");
  e.scene = LoadScene(*e.set.scene_path);
  return e;
}

const Constraint& ById(const ConstraintSet& s, const std::string& id) {
  for (const auto& c : s.constraints)
    if (c.id == id) return c;
  throw std::runtime_error("no constraint " + id);
}

LlmConfig ConfigFor(const FakeOpenAiServer& s) {
  LlmConfig c;
  c.base_url = s.base_url();
  c.model = "judge-model";
  c.initial_backoff_s = 0.01;
  c.max_retries = 0;
  return c;
}

TEST(JudgeTools, CoverTheLoaderAndThePaper) {
  // Every tool the loader accepts has a vocabulary.
  for (const char* kind : {"llm_check", "vlm_check"}) {
    for (const auto& p : FindKind(kind)->params) {
      if (p.name != "tool") continue;
      for (const auto& v : p.values) EXPECT_NE(FindJudgeTool(v), nullptr) << v;
    }
  }
  struct Case { const char* tool; const char* verdict; JudgeStatus want; };
  const Case cases[] = {
      {"size_check", "normal", JudgeStatus::kPass},           {"size_check", "big", JudgeStatus::kFail},
      {"size_check", "small", JudgeStatus::kFail},            {"reach_check", "reachable", JudgeStatus::kPass},
      {"reach_check", "too_high", JudgeStatus::kFail},        {"reach_check", "too_low", JudgeStatus::kFail},
      {"reach_check", "too_deep", JudgeStatus::kFail},        {"posture_check", "fits", JudgeStatus::kPass},
      {"posture_check", "too_tight", JudgeStatus::kFail},     {"posture_check", "poor_posture", JudgeStatus::kFail},
      {"object_in_zone", "correctly_placed", JudgeStatus::kPass}, {"object_in_zone", "misplaced", JudgeStatus::kFail},
      {"object_in_zone", "missing", JudgeStatus::kFail},      {"activity_support_check", "supported", JudgeStatus::kPass},
      {"activity_support_check", "unsupported", JudgeStatus::kFail},
      {"activity_support_check", "undersized", JudgeStatus::kFail},
      {"activity_support_check", "oversized", JudgeStatus::kFail},
      {"workflow_check", "optimal", JudgeStatus::kPass},      {"workflow_check", "suboptimal", JudgeStatus::kPass},
      {"workflow_check", "backtracking", JudgeStatus::kFail}, {"workflow_check", "cross_path", JudgeStatus::kFail},
      {"multi_activity_check", "compatible", JudgeStatus::kPass}, {"multi_activity_check", "conflict", JudgeStatus::kFail},
      {"glare_check", "no_risk", JudgeStatus::kPass},         {"glare_check", "glare_risk", JudgeStatus::kFail},
      {"acoustic_check", "separated", JudgeStatus::kPass},    {"acoustic_check", "acoustic_risk", JudgeStatus::kFail},
      {"visual_balance_check", "balanced", JudgeStatus::kPass}, {"visual_balance_check", "imbalanced", JudgeStatus::kFail},
      {"size_check", "fine", JudgeStatus::kError},            {"glare_check", "pass", JudgeStatus::kError},
  };
  for (const auto& c : cases) EXPECT_EQ(MapVerdict(*FindJudgeTool(c.tool), c.verdict), c.want) << c.tool << " " << c.verdict;
  EXPECT_TRUE(FindJudgeTool("visual_balance_check")->vision);
}

TEST(Judge, SkippedWithoutAnEndpointNeverPassed) {
  Example e = LoadExample();
  auto results = JudgeConstraints(nullptr, e.set, e.scene, std::nullopt);
  ASSERT_EQ(results.size(), 16u);
  for (const auto& r : results) {
    EXPECT_EQ(r.status, JudgeStatus::kSkipped) << r.id;
    EXPECT_NE(r.explanation.find("F2S_LLM_BASE_URL"), std::string::npos);
  }
  LlmClient unconfigured{LlmConfig{}};
  for (const auto& r : JudgeConstraints(&unconfigured, e.set, e.scene, std::nullopt)) EXPECT_EQ(r.status, JudgeStatus::kSkipped);
}

TEST(Judge, LlmCheckVerdicts) {
  json script = json::array({
      Answer(R"({"verdict": "big", "explanation": "The 2.0 m sofa bed overwhelms the 4.0 m east wall."})"),
      Answer("```json\n{\"verdict\": \"conflict\", \"explanation\": \"coffee table has nowhere to go\", \"conflicting_pair\": [\"movie_night\", \"overnight_guest\"]}\n```"),
      Answer(R"({"verdict": "looks fine", "explanation": "ok"})"),
      Answer("I think there is no glare."),
  });
  FakeOpenAiServer server(script);
  LlmClient client(ConfigFor(server));
  Example e = LoadExample();
  JudgeResult size = JudgeConstraint(&client, ById(e.set, "S4-sofa-length"), e.set, e.scene, std::nullopt);
  EXPECT_EQ(size.status, JudgeStatus::kFail);
  EXPECT_EQ(size.verdict, "big");
  EXPECT_EQ(size.tool, "size_check");
  EXPECT_NE(size.explanation.find("overwhelms"), std::string::npos);
  JudgeResult multi = JudgeConstraint(&client, ById(e.set, "A1-transition"), e.set, e.scene, std::nullopt);
  EXPECT_EQ(multi.status, JudgeStatus::kFail);
  EXPECT_EQ(multi.conflicting_pair, (std::vector<std::string>{"movie_night", "overnight_guest"}));
  JudgeResult odd = JudgeConstraint(&client, ById(e.set, "E3-storage-count"), e.set, e.scene, std::nullopt);
  EXPECT_EQ(odd.status, JudgeStatus::kError);
  EXPECT_NE(odd.explanation.find("looks fine"), std::string::npos);
  JudgeResult prose = JudgeConstraint(&client, ById(e.set, "N2-glare-llm"), e.set, e.scene, std::nullopt);
  EXPECT_EQ(prose.status, JudgeStatus::kError);
  EXPECT_EQ(prose.ToJson()["status"], "error");

  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 4u);
  const json& b = reqs[0]["body"];
  EXPECT_EQ(b["response_format"]["json_schema"]["name"], "size_check");
  EXPECT_EQ(b["response_format"]["json_schema"]["strict"], true);
  EXPECT_EQ(b["response_format"]["json_schema"]["schema"]["properties"]["verdict"]["enum"],
            json::array({"normal", "big", "small"}));
  std::string user = b["messages"][1]["content"];
  EXPECT_NE(user.find("\"sofa_bed\""), std::string::npos);
  EXPECT_NE(user.find("the sofa length is proportional"), std::string::npos);
  EXPECT_NE(user.find("\"targets\""), std::string::npos);
  EXPECT_NE(user.find("circulation_width_m"), std::string::npos);  // persona parameters resolved
  EXPECT_TRUE(reqs[1]["body"]["response_format"]["json_schema"]["schema"]["required"].dump().find("conflicting_pair") !=
              std::string::npos);
}

TEST(Judge, VlmCheckSendsThePlanAsADataUrl) {
  FakeOpenAiServer server(json::array(
      {Answer(R"({"verdict": "balanced", "assessment": "Weight is spread over all four quadrants.", "explanation": "sofa and desk counter each other"})")}));
  LlmClient client(ConfigFor(server));
  Example e = LoadExample();
  const Constraint& c = ById(e.set, "S5-balance-vlm");
  // Without a plan: skipped, and no call made.
  JudgeResult none = JudgeConstraint(&client, c, e.set, e.scene, std::nullopt);
  EXPECT_EQ(none.status, JudgeStatus::kSkipped);
  EXPECT_TRUE(server.Requests().empty());

  TempDir dir;
  std::string png("\x89PNG\r\n\x1a\n" "fake-png-body", 21);
  WriteText(dir / "plan.png", png);
  JudgeResult r = JudgeConstraint(&client, c, e.set, e.scene, ReadPng(dir / "plan.png"));
  EXPECT_EQ(r.status, JudgeStatus::kPass);
  EXPECT_NE(r.explanation.find("four quadrants"), std::string::npos);
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 1u);
  const json& content = reqs[0]["body"]["messages"][1]["content"];
  ASSERT_TRUE(content.is_array());
  EXPECT_EQ(content[1]["type"], "image_url");
  EXPECT_EQ(content[1]["image_url"]["url"], DataUrl(png, "image/png"));

  WriteText(dir / "not.png", "GIF89a");
  EXPECT_THROW(ReadPng(dir / "not.png"), InputError);
  EXPECT_THROW(ReadPng(dir / "missing.png"), InputError);
}

TEST(Judge, EndpointFailureIsAnErrorNotAPass) {
  FakeOpenAiServer server(json::array({{{"status", 503}, {"body", {{"error", "down"}}}}}));
  LlmClient client(ConfigFor(server));
  Example e = LoadExample();
  JudgeResult r = JudgeConstraint(&client, ById(e.set, "S4-sofa-length"), e.set, e.scene, std::nullopt);
  EXPECT_EQ(r.status, JudgeStatus::kError);
  EXPECT_NE(r.explanation.find("HTTP 503"), std::string::npos) << r.explanation;
}

}  // namespace
}  // namespace f2s::llm
