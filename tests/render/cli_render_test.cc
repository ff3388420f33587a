// `f2s render` end to end: exit codes, outputs by extension, nothing
// written on bad input; `f2s solve --html` is offered.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tests/render/render_test_support.h"

namespace {

using namespace f2s_render_test;

int RunF2s(const std::string& args, std::string* out = nullptr) {
  const char* bin = std::getenv("F2S_BINARY");
  if (!bin || !*bin) return -1;
  std::string log = ::testing::TempDir() + "/cli_render_test.log";
  int rc = std::system((std::string(bin) + " " + args + " >" + log + " 2>&1").c_str());
  if (out) {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    *out = ss.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

bool Exists(const std::string& p) {
  std::FILE* f = std::fopen(p.c_str(), "rb");
  if (f) std::fclose(f);
  return f != nullptr;
}

std::string Read(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CliRender : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("F2S_BINARY")) GTEST_SKIP() << "F2S_BINARY is not set (run through ctest)";
    scene_ = SourceDir() + "/tests/fixtures/small_room.scene.json";
    constraints_ = SourceDir() + "/tests/fixtures/small_room.constraints.json";
    dir_ = ::testing::TempDir();
  }
  std::string scene_, constraints_, dir_;
};

TEST_F(CliRender, SvgEveryModeAndPngOneMode) {
  std::string svg = dir_ + "/cli_plan.svg", png = dir_ + "/cli_plan.png";
  std::remove(svg.c_str());
  std::remove(png.c_str());
  std::string log;
  ASSERT_EQ(RunF2s("render " + scene_ + " " + constraints_ + " -o " + svg, &log), 0) << log;
  std::string text = Read(svg);
  XmlParser p(text);
  auto root = p.Parse();
  ASSERT_TRUE(root) << p.error();
  EXPECT_EQ(root->All("g", "mode-day").size(), 1u);
  EXPECT_EQ(root->All("g", "mode-night").size(), 1u);
  ASSERT_EQ(RunF2s("render " + scene_ + " " + constraints_ + " -o " + png + " --mode night --width 600", &log), 0) << log;
  Image im;
  ASSERT_TRUE(DecodePng(Read(png), &im));
  EXPECT_EQ(im.width, 600);
  // Without a constraint file: the scene alone.
  ASSERT_EQ(RunF2s("render " + scene_ + " -o " + svg + " -q", &log), 0) << log;
  EXPECT_TRUE(log.empty()) << log;
}

TEST_F(CliRender, BadInputWritesNothing) {
  std::string out = dir_ + "/cli_bad.svg";
  std::remove(out.c_str());
  std::string log;
  EXPECT_EQ(RunF2s("render " + scene_ + " " + constraints_ + " -o " + out + " --mode evening", &log), 2);
  EXPECT_NE(log.find("no mode \"evening\""), std::string::npos) << log;
  EXPECT_FALSE(Exists(out));
  EXPECT_EQ(RunF2s("render " + scene_ + " -o " + dir_ + "/cli_bad.pdf", &log), 2);
  EXPECT_NE(log.find(".svg or .png"), std::string::npos) << log;
  EXPECT_FALSE(Exists(dir_ + "/cli_bad.pdf"));
  EXPECT_EQ(RunF2s("render " + dir_ + "/no_such_scene.json -o " + out, &log), 2);
  EXPECT_FALSE(Exists(out));
}

TEST_F(CliRender, SolveOffersHtml) {
  std::string log;
  EXPECT_EQ(RunF2s("solve --help", &log), 0);
  EXPECT_NE(log.find("--html"), std::string::npos) << log;
}

}  // namespace
