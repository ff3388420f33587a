// `f2s parse` and `f2s room` end to end: the real binary against the stand-in server.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "dsl/constraints_io.h"
#include "dsl/scene_io.h"
#include "llm/room.h"
#include "tests/llm/fake_server.h"

namespace f2s {
namespace {

using f2s::testing::Answer;
using f2s::testing::FakeOpenAiServer;
using f2s::testing::ReadText;
using f2s::testing::SourceDir;
using f2s::testing::TempDir;
using f2s::testing::WriteText;
using nlohmann::json;

const char* kKey = "sk-cli-7op-5ecret-value";

std::string Binary() {
  if (const char* b = std::getenv("F2S_BINARY")) return b;
#ifdef F2S_TEST_BINARY
  return F2S_TEST_BINARY;
#else
  return "f2s";
#endif
}

struct CmdResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs f2s with a clean LLM environment plus `env` (NAME=value words).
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

std::string Env(const FakeOpenAiServer& s) {
  return "F2S_LLM_BASE_URL=" + s.base_url() + " F2S_LLM_MODEL=cli-model F2S_LLM_API_KEY=" + kKey +
         " F2S_LLM_MAX_RETRIES=0";
}

json ExampleConstraints() {
  json j = ReadJsonFile(SourceDir() + "/examples/spare_room/constraints.json");
  j.erase("scene");
  return j;
}

TEST(CliParse, WritesAValidBoundFile) {
  FakeOpenAiServer server(json::array({Answer("```json\n" + ExampleConstraints().dump() + "\n```", 1234, 567)}));
  TempDir dir;
  std::string out = dir / "constraints.json";
  std::string scene = SourceDir() + "/examples/spare_room/scene.json";
  CmdResult r = F2s(dir, Env(server), "parse " + SourceDir() + "/examples/spare_room/brief.md -o " + out + " --scene " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("llm: 1 call (1 HTTP request), 1234 prompt + 567 completion tokens"), std::string::npos) << r.out;
  ConstraintSet set = LoadConstraints(out);
  ASSERT_TRUE(set.scene_path.has_value());
  EXPECT_TRUE(std::filesystem::equivalent(*set.scene_path, scene));
  BindToScene(&set, LoadScene(*set.scene_path));
  EXPECT_EQ(set.constraints.size(), ExampleConstraints()["constraints"].size());
  EXPECT_EQ(server.Requests()[0]["body"]["model"], "cli-model");
  // --model overrides the environment.
  FakeOpenAiServer server2(json::array({Answer(ExampleConstraints().dump())}));
  CmdResult r2 = F2s(dir, Env(server2), "parse " + SourceDir() + "/examples/spare_room/brief.md -o " + out + " --model other");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(server2.Requests()[0]["body"]["model"], "other");
}

TEST(CliParse, InvalidTwiceFailsWithOneLineAndSavesTheRawAnswer) {
  json bad = ExampleConstraints();
  bad["constraints"][0]["kind"] = "levitate";
  FakeOpenAiServer server(json::array({Answer(bad.dump()), Answer("still: " + bad.dump())}));
  TempDir dir;
  std::string out = dir / "c.json";
  CmdResult r = F2s(dir, Env(server), "parse " + SourceDir() + "/examples/spare_room/brief.md -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("f2s: error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("levitate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("raw answer saved to " + out + ".raw.txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 calls"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(ReadText(out + ".raw.txt"), "still: " + bad.dump());
  EXPECT_EQ(server.Requests().size(), 2u);
}

TEST(CliParse, KeyNeverPrinted) {
  json script = json::array({{{"status", 401},
                              {"body", {{"error", {{"message", std::string("Incorrect API key provided: ") + kKey}}}}}}});
  FakeOpenAiServer server(script);
  TempDir dir;
  CmdResult r = F2s(dir, Env(server), "parse " + SourceDir() + "/examples/spare_room/brief.md -o " + (dir / "c.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("HTTP 401"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(kKey), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find(kKey), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliParse, BadInputFailsBeforeAnyCall) {
  FakeOpenAiServer server(json::array({Answer("{}")}));
  TempDir dir;
  std::string brief = SourceDir() + "/examples/spare_room/brief.md";
  CmdResult none = F2s(dir, "", "parse " + brief + " -o " + (dir / "c.json"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("F2S_LLM_BASE_URL"), std::string::npos) << none.err;
  CmdResult missing = F2s(dir, Env(server), "parse " + (dir / "nope.md") + " -o " + (dir / "c.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.md"), std::string::npos) << missing.err;
  CmdResult nodir = F2s(dir, Env(server), "parse " + brief + " -o " + (dir / "no/such/dir/c.json"));
  EXPECT_EQ(nodir.exit_code, 2);
  EXPECT_NE(nodir.err.find("output directory"), std::string::npos) << nodir.err;
  WriteText(dir / "bad_scene.json", "{\"room_structure\": []}");
  CmdResult badscene = F2s(dir, Env(server), "parse " + brief + " -o " + (dir / "c.json") + " --scene " + (dir / "bad_scene.json"));
  EXPECT_EQ(badscene.exit_code, 2);
  EXPECT_NE(badscene.err.find("bad_scene.json"), std::string::npos) << badscene.err;
  EXPECT_TRUE(server.Requests().empty());
}

TEST(CliRoom, PauseThenResume) {
  TempDir dir;
  std::string desc = SourceDir() + "/examples/spare_room/brief.md";
  std::string out = dir / "scene.json";
  FakeOpenAiServer s1(json::array({Answer(R"({"width_m": 5, "depth_m": 4, "height_m": 2.5})", 100, 20),
                                   Answer(llm::SpareRoomOpeningsExample().dump(), 200, 80)}));
  CmdResult r = F2s(dir, Env(s1), "room " + desc + " -o " + out + " --pause");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("room: rectangle, 5 x 4 m, ceiling 2.5 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--resume " + dir / "scene.structure.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("llm: 2 calls (2 HTTP requests), 300 prompt + 100 completion tokens"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.shell.json"));
  EXPECT_FALSE(std::filesystem::exists(out));

  json furniture = {{"furniture", ReadJsonFile(SourceDir() + "/examples/spare_room/scene.json")["furniture"]}};
  FakeOpenAiServer s2(json::array({Answer(furniture.dump())}));
  std::string constraints = SourceDir() + "/examples/spare_room/constraints.json";
  CmdResult r2 = F2s(dir, Env(s2), "room " + desc + " -o " + out + " --resume " + (dir / "scene.structure.json") +
                                      " --constraints " + constraints);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_NE(r2.out.find("wrote " + out + ": 16 furniture items"), std::string::npos) << r2.out;
  ConstraintSet bound = LoadConstraints(constraints);
  BindToScene(&bound, LoadScene(out));

  CmdResult both = F2s(dir, Env(s2), "room " + desc + " -o " + out + " --pause --resume x.json");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace f2s
