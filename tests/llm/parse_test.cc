// Brief -> constraint file against the stand-in server: the prompt, the
// validation, the repair round, the failure with the raw answer saved.
#include "llm/parse.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "dsl/constraint_kinds.h"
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

json ExampleConstraints() {
  json j = ReadJsonFile(ExampleDir() + "/constraints.json");
  j.erase("scene");
  return j;
}

LlmConfig ConfigFor(const FakeOpenAiServer& s) {
  LlmConfig c;
  c.base_url = s.base_url();
  c.model = "parse-model";
  c.api_key = "sk-parse-test-key";
  c.initial_backoff_s = 0.01;
  c.timeout_s = 20;
  return c;
}

const char* kBrief = "A home office for one adult who uses a wheelchair; a desk, a chair for visitors, shelves.";

TEST(ParsePrompt, GeneratedFromTheTables) {
  std::string kinds = KindReference();
  for (const auto& k : ConstraintKinds()) {
    EXPECT_NE(kinds.find("- " + k.name + " ["), std::string::npos) << k.name;
    for (const auto& p : k.params) EXPECT_NE(kinds.find("    " + p.name + ": "), std::string::npos) << k.name << "." << p.name;
  }
  EXPECT_NE(kinds.find("min_width_m: number or persona ref (required)"), std::string::npos);
  EXPECT_NE(kinds.find("size_check|reach_check|posture_check"), std::string::npos);
  std::string crit = CriteriaReference();
  EXPECT_NE(crit.find("- S1 Geometry validity: default tier T1"), std::string::npos);
  EXPECT_NE(crit.find("- N4 Ventilation & thermal: default tier T6"), std::string::npos);
  EXPECT_EQ(std::count(crit.begin(), crit.end(), '\n'), 17);
  EXPECT_NE(PersonaReference().find("circulation_width_m"), std::string::npos);
  json schema = ConstraintFileSchema();
  EXPECT_EQ(schema["properties"]["constraints"]["items"]["properties"]["kind"]["enum"].size(), ConstraintKinds().size());
  EXPECT_EQ(schema["properties"]["constraints"]["items"]["properties"]["criterion"]["enum"].size(), 17u);
}

TEST(ParsePrompt, OneShotMessages) {
  OneShotExample ex = LoadOneShotExample(ExampleDir());
  EXPECT_FALSE(ex.constraints.contains("scene"));
  ASSERT_TRUE(ex.scene.has_value());
  auto m = BuildParseMessages(kBrief, ex, std::nullopt);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].role, "system");
  EXPECT_EQ(m[1].role, "user");
  EXPECT_EQ(m[2].role, "assistant");
  EXPECT_EQ(m[3].role, "user");
  EXPECT_NE(m[1].parts[0].text.find("Spare room: office, cinema and guest room"), std::string::npos);
  EXPECT_EQ(m[1].parts[0].text.find("room_structure"), std::string::npos);  // no scene: none in the example either
  EXPECT_EQ(ParseJsonText(m[2].parts[0].text, "example"), ex.constraints);
  EXPECT_NE(m[3].parts[0].text.find(kBrief), std::string::npos);
  // With a scene, the example turn carries its scene too.
  auto ms = BuildParseMessages(kBrief, ex, ex.scene);
  EXPECT_NE(ms[1].parts[0].text.find("room_structure"), std::string::npos);
}

TEST(ParseValidate, CollectsOneErrorPerConstraint) {
  json j = ExampleConstraints();
  j["constraints"][2]["kind"] = "teleport";
  j["constraints"][5].erase("min_width_m");
  j["constraints"][5]["kind"] = "path_clearance";
  Scene scene = LoadScene(ExampleDir() + "/scene.json");
  ConstraintSet set;
  auto errors = ValidateConstraintJson(j, "out.json", &scene, 20, &set);
  ASSERT_GE(errors.size(), 2u);
  EXPECT_NE(errors[0].find("/constraints/2/kind"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("teleport"), std::string::npos);
  bool found5 = false;
  for (const auto& e : errors) found5 = found5 || e.find("at /constraints/5") != std::string::npos;
  EXPECT_TRUE(found5) << errors.size();
  EXPECT_TRUE(ValidateConstraintJson(ExampleConstraints(), "ok.json", &scene, 20, &set).empty());
  EXPECT_GT(set.constraints.size(), 50u);
}

TEST(ParseBrief, ValidAnswerInProseAndFence) {
  std::string content = "Here is the constraint file you asked for:\n```json\n" + ExampleConstraints().dump(2) + "\n```\nLet me know!";
  FakeOpenAiServer server(json::array({Answer(content, 9000, 6000)}));
  LlmClient client(ConfigFor(server));
  TempDir out;
  ParseOptions o;
  o.example_dir = ExampleDir();
  o.scene_path = ExampleDir() + "/scene.json";
  o.output_path = out / "constraints.json";
  ParseResult r = ParseBrief(client, kBrief, o);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_EQ(r.constraints["format"], "function2scene/constraints@1");
  // "scene" is written relative to where the file will be.
  std::string scene_rel = r.constraints["scene"];
  EXPECT_TRUE(std::filesystem::equivalent(std::filesystem::path(out.path()) / scene_rel, ExampleDir() + "/scene.json"))
      << scene_rel;
  EXPECT_EQ(r.set.constraints.size(), ExampleConstraints()["constraints"].size());

  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 1u);
  const json& b = reqs[0]["body"];
  EXPECT_EQ(b["model"], "parse-model");
  EXPECT_EQ(b["response_format"]["type"], "json_schema");
  EXPECT_EQ(b["response_format"]["json_schema"]["name"], "function2scene_constraints");
  EXPECT_EQ(b["response_format"]["json_schema"]["schema"], ConstraintFileSchema());
  ASSERT_EQ(b["messages"].size(), 4u);
  std::string system = b["messages"][0]["content"];
  for (const auto& k : KindNames()) EXPECT_NE(system.find(k), std::string::npos) << k;
  std::string user = b["messages"][3]["content"];
  EXPECT_NE(user.find(kBrief), std::string::npos);
  EXPECT_NE(user.find("\"sofa_bed\""), std::string::npos);  // the scene is shown
  EXPECT_EQ(client.usage().prompt_tokens, 9000);
  EXPECT_EQ(client.usage().completion_tokens, 6000);
}

TEST(ParseBrief, RepairedOnTheSecondRound) {
  json bad = ExampleConstraints();
  bad["constraints"][0]["kind"] = "teleport";
  bad["constraints"][3]["targets"] = "piano";  // not an item of the scene
  FakeOpenAiServer server(json::array({Answer(bad.dump()), Answer(ExampleConstraints().dump())}));
  LlmClient client(ConfigFor(server));
  TempDir out;
  ParseOptions o;
  o.example_dir = ExampleDir();
  o.scene_path = ExampleDir() + "/scene.json";
  o.output_path = out / "c.json";
  ParseResult r = ParseBrief(client, kBrief, o);
  EXPECT_EQ(r.rounds, 2);
  ASSERT_GE(r.repaired.size(), 2u);
  auto reqs = server.Requests();
  ASSERT_EQ(reqs.size(), 2u);
  const json& msgs = reqs[1]["body"]["messages"];
  ASSERT_EQ(msgs.size(), 6u);
  EXPECT_EQ(msgs[4]["role"], "assistant");
  EXPECT_EQ(ParseJsonText(msgs[4]["content"].get<std::string>(), "x"), bad);
  std::string fix = msgs[5]["content"];
  EXPECT_NE(fix.find("teleport"), std::string::npos) << fix;
  EXPECT_NE(fix.find("/constraints/0/kind"), std::string::npos) << fix;
  EXPECT_NE(fix.find("piano"), std::string::npos) << fix;
  EXPECT_FALSE(std::filesystem::exists(out / "c.json.raw.txt"));
  EXPECT_EQ(client.usage().calls, 2);
}

TEST(ParseBrief, MalformedJsonIsRepaired) {
  FakeOpenAiServer server(json::array({Answer("Sure! {\"format\": \"function2scene/constraints@1\", \"constraints\": [ {"),
                                       Answer(ExampleConstraints().dump())}));
  LlmClient client(ConfigFor(server));
  ParseOptions o;
  o.example_dir = ExampleDir();
  ParseResult r = ParseBrief(client, kBrief, o);
  EXPECT_EQ(r.rounds, 2);
  ASSERT_FALSE(r.repaired.empty());
  EXPECT_NE(r.repaired[0].find("not a JSON object"), std::string::npos) << r.repaired[0];
  EXPECT_FALSE(r.constraints.contains("scene"));
}

TEST(ParseBrief, NotRepairedFailsClearlyAndSavesTheRawAnswer) {
  json bad = ExampleConstraints();
  bad["constraints"][1]["criterion"] = "Z9";
  std::string second = "I fixed it:\n" + bad.dump();
  FakeOpenAiServer server(json::array({Answer(bad.dump()), Answer(second)}));
  LlmClient client(ConfigFor(server));
  TempDir out;
  ParseOptions o;
  o.example_dir = ExampleDir();
  o.output_path = out / "constraints.json";
  try {
    ParseBrief(client, kBrief, o);
    FAIL() << "expected ParseFailure";
  } catch (const ParseFailure& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("invalid after 2 answers"), std::string::npos) << m;
    EXPECT_NE(m.find("Z9"), std::string::npos) << m;
    EXPECT_NE(m.find("constraints.json.raw.txt"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(e.raw_answer_path(), out / "constraints.json.raw.txt");
  }
  EXPECT_EQ(ReadText(out / "constraints.json.raw.txt"), second);
  EXPECT_FALSE(std::filesystem::exists(out / "constraints.json"));
}

TEST(ParseBrief, EndpointFailureInTheRepairRound) {
  json bad = ExampleConstraints();
  bad["constraints"][1]["criterion"] = "Z9";
  // The script runs out: the second request gets HTTP 418.
  FakeOpenAiServer server(json::array({Answer(bad.dump())}));
  LlmClient client(ConfigFor(server));
  TempDir out;
  ParseOptions o;
  o.example_dir = ExampleDir();
  o.output_path = out / "c.json";
  try {
    ParseBrief(client, kBrief, o);
    FAIL() << "expected ParseFailure";
  } catch (const ParseFailure& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("HTTP 418"), std::string::npos) << m;
    EXPECT_NE(m.find("c.json.raw.txt"), std::string::npos) << m;
    EXPECT_EQ(m.find("sk-parse-test-key"), std::string::npos) << m;
  }
  EXPECT_EQ(ReadText(out / "c.json.raw.txt"), bad.dump());
}

TEST(ParseBrief, NoEndpointConfigured) {
  LlmClient client(LlmConfig{});
  ParseOptions o;
  o.example_dir = ExampleDir();
  EXPECT_THROW(ParseBrief(client, kBrief, o), ParseFailure);
  EXPECT_THROW(ParseBrief(client, "  \n", o), InputError);
}

}  // namespace
}  // namespace f2s::llm
