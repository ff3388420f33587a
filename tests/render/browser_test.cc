// The solve report in a real browser: headless Chromium (Debian's
// /usr/bin/chromium) loads report.html from a file, the DOM holds every
// plan, the console stays silent, and a 1200 x 900 screenshot shows a plan
// that is not blank. Skipped when Chromium is not installed.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "tests/render/render_test_support.h"

namespace {

using namespace f2s_render_test;

const char* kChromium = "/usr/bin/chromium";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

class Browser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (access(kChromium, X_OK) != 0) GTEST_SKIP() << kChromium << " is not installed";
    std::string tmpl = ::testing::TempDir() + "/f2s_browser_XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    ASSERT_TRUE(mkdtemp(buf.data())) << "mkdtemp";
    dir_ = buf.data();
  }
  void TearDown() override {
    if (!dir_.empty() && !::testing::Test::HasFailure()) std::system(("rm -rf " + Quote(dir_)).c_str());
  }

  // Runs Chromium headless on `file` with `args` (a fresh profile each
  // run, nothing from the network); stdout and stderr to the given files.
  int RunChromium(const std::string& file, const std::string& args, const std::string& out, const std::string& err) {
    static int run = 0;
    std::string profile = dir_ + "/profile" + std::to_string(run++);
    std::string cmd = "HOME=" + Quote(dir_) + " timeout 120 " + kChromium +
                      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                      " --disable-background-networking --disable-component-update --disable-sync"
                      " --user-data-dir=" + Quote(profile) + " --enable-logging=stderr --v=0 " + args + " " +
                      Quote("file://" + file) + " >" + Quote(out) + " 2>" + Quote(err);
    return std::system(cmd.c_str());
  }

  // Console output from the page: with no scripts in the report, any is a fault.
  static std::vector<std::string> ConsoleLines(const std::string& log) {
    std::vector<std::string> bad;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);)
      if (line.find(":CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos) bad.push_back(line);
    return bad;
  }

  std::string dir_;
};

TEST_F(Browser, SolveReportLoadsAndShowsPlans) {
  const char* bin = std::getenv("F2S_BINARY");
  ASSERT_TRUE(bin && *bin) << "F2S_BINARY is not set (run through ctest)";
  std::string src = SourceDir();
  std::string report = dir_ + "/report.html";
  std::string solve = std::string(Quote(bin)) + " solve " + Quote(src + "/tests/fixtures/small_room.scene.json") + " " +
                      Quote(src + "/tests/fixtures/small_room.constraints.json") + " -o " + Quote(dir_ + "/solved.json") +
                      " --html " + Quote(report) + " --time-limit 20 -q";
  int rc = std::system(solve.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && (WEXITSTATUS(rc) == 0 || WEXITSTATUS(rc) == 1)) << solve;
  ASSERT_NE(ReadFile(report).find("</html>"), std::string::npos);

  // The DOM as Chromium built it: every plan (2 modes, before and after)
  // and every section made it in; the console said nothing.
  ASSERT_EQ(RunChromium(report, "--dump-dom", dir_ + "/dom.html", dir_ + "/dom.log"), 0) << ReadFile(dir_ + "/dom.log");
  std::string dom = ReadFile(dir_ + "/dom.html");
  size_t plans = 0;
  for (size_t p = dom.find("class=\"f2s-plan\""); p != std::string::npos; p = dom.find("class=\"f2s-plan\"", p + 1)) ++plans;
  EXPECT_EQ(plans, 4u);
  EXPECT_NE(dom.find("Constraints by tier"), std::string::npos);
  EXPECT_NE(dom.find("class=\"f2s-chart\""), std::string::npos);
  EXPECT_NE(dom.find("class=\"door-arc\""), std::string::npos);
  auto console = ConsoleLines(ReadFile(dir_ + "/dom.log"));
  EXPECT_TRUE(console.empty()) << console.front();

  // The first screen: the summary and the top of the first plans.
  std::string shot = dir_ + "/shot.png";
  ASSERT_EQ(RunChromium(report, "--screenshot=" + Quote(shot) + " --window-size=1200,900 --hide-scrollbars",
                        dir_ + "/shot.out", dir_ + "/shot.log"),
            0)
      << ReadFile(dir_ + "/shot.log");
  Image im;
  ASSERT_TRUE(DecodePng(ReadFile(shot), &im)) << "screenshot is not a PNG";
  EXPECT_EQ(im.width, 1200);
  EXPECT_EQ(im.height, 900);
  // The plans start below the summary; in the lower half of the screen a
  // real share of pixels is ink, and the walls' dark grey is among them.
  size_t ink = InkPixels(im, 0, 450, 1200, 900);
  EXPECT_GT(ink, size_t(1200 * 450 / 20)) << "plan area looks blank";
  size_t dark = 0;
  for (int y = 450; y < 900; ++y)
    for (int x = 0; x < 1200; ++x) {
      uint32_t p = im.At(x, y);
      if (std::abs(R(p) - 0x3b) < 12 && std::abs(G(p) - 0x3b) < 12 && std::abs(B(p) - 0x3b) < 12) ++dark;
    }
  EXPECT_GT(dark, 2000u) << "no wall pixels in the plan area";
  auto console2 = ConsoleLines(ReadFile(dir_ + "/shot.log"));
  EXPECT_TRUE(console2.empty()) << console2.front();
}

// The console check is not vacuous: a page with a script error is caught.
TEST_F(Browser, ConsoleErrorsAreDetected) {
  std::string page = dir_ + "/broken.html";
  std::ofstream(page) << "<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>\n";
  ASSERT_EQ(RunChromium(page, "--dump-dom", dir_ + "/b.html", dir_ + "/b.log"), 0);
  auto console = ConsoleLines(ReadFile(dir_ + "/b.log"));
  ASSERT_FALSE(console.empty());
  EXPECT_NE(console.front().find("Uncaught"), std::string::npos);
}

}  // namespace
