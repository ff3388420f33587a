// Ctrl-C during `f2s solve`: SIGINT (or SIGTERM) sent to a running solve of
// a generated 200-item room with a long time limit. With
// --on-interrupt discard (the default) nothing is written and the exit code
// is 130; with save the best layout so far is written whole, exit 1 when T1
// is not met, else 0. Either way the process stops within seconds.
#include <gtest/gtest.h>

#include "dsl/scene_io.h"
#include "tests/hardening/hardening_support.h"

namespace f2s_hardening {
namespace {

constexpr double kLongLimit = 600;   // the solve would run for ten minutes
constexpr double kStopWithin = 60;   // seconds from the signal to the exit, at most

struct Case {
  TempDir dir;
  std::string scene, constraints;
  Case() {
    RunResult g = RunF2s({"generate", "--items", "200", "--seed", "4", "-o", dir.path()}, dir, 600, "generate");
    EXPECT_TRUE(g.finished && g.exited && g.exit_code == 0) << g.err;
    scene = dir / "scene.json";
    constraints = dir / "constraints.json";
  }
};

struct Interrupted {
  bool stopped = false;  // ended (by itself) within kStopWithin of the signal
  bool exited = false;
  int exit_code = -1, signal = 0;
  double after_signal_s = 0;
  std::string err;
};

// Starts the solve, waits until it is solving (its first progress line),
// lets it run `run_s` more seconds, sends `sig` and waits for the exit.
Interrupted SolveAndInterrupt(const Case& c, const std::vector<std::string>& extra, int sig, double run_s = 2) {
  std::vector<std::string> args{"solve", c.scene, c.constraints, "-o", c.dir / "solved.json",
                                "--report", c.dir / "report.json", "--time-limit", std::to_string(kLongLimit)};
  args.insert(args.end(), extra.begin(), extra.end());
  Process p(args, c.dir, "solve");
  Interrupted r;
  EXPECT_TRUE(p.started());
  // Loading a 200-item case takes a moment; the solve announces itself.
  bool solving = p.WaitForStderr("f2s solve: 200 items", 300);
  EXPECT_TRUE(solving) << p.Stderr();
  if (!solving) return r;
  std::this_thread::sleep_for(std::chrono::duration<double>(run_s));
  EXPECT_FALSE(p.done()) << "the solve ended before the signal: " << p.Stderr();
  double t0 = p.Elapsed();
  kill(p.pid(), sig);
  r.stopped = p.Wait(t0 + kStopWithin);
  r.after_signal_s = p.wall_s() - t0;
  r.exited = p.exited();
  r.exit_code = p.exit_code();
  r.signal = p.signal();
  r.err = p.Stderr();
  std::cerr << "[ signal   ] " << sig << " after " << t0 << " s; exit " << r.exit_code << " " << r.after_signal_s
            << " s later\n";
  return r;
}

// No temporary file (WriteFileAtomically's "<path>.tmp.<pid>") is left behind.
void ExpectNoTemporaries(const TempDir& dir) {
  for (const auto& name : dir.Entries()) EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST(Interrupt, DiscardByDefaultWritesNothingAndExits130) {
  Case c;
  Interrupted r = SolveAndInterrupt(c, {}, SIGINT);
  ASSERT_TRUE(r.stopped) << "still running " << kStopWithin << " s after SIGINT";
  ASSERT_TRUE(r.exited) << "ended by signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(c.dir / "solved.json"));
  EXPECT_FALSE(fs::exists(c.dir / "report.json"));
  ExpectNoTemporaries(c.dir);
}

TEST(Interrupt, SigtermDiscardsToo) {
  Case c;
  Interrupted r = SolveAndInterrupt(c, {"--on-interrupt", "discard"}, SIGTERM, 1);
  ASSERT_TRUE(r.stopped && r.exited) << r.err;
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_FALSE(fs::exists(c.dir / "solved.json"));
  ExpectNoTemporaries(c.dir);
}

TEST(Interrupt, SaveWritesTheBestLayoutSoFar) {
  Case c;
  Interrupted r = SolveAndInterrupt(c, {"--on-interrupt", "save"}, SIGINT);
  ASSERT_TRUE(r.stopped) << "still running " << kStopWithin << " s after SIGINT";
  ASSERT_TRUE(r.exited) << "ended by signal " << r.signal << "\n" << r.err;
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  // Whole: it parses, loads as a scene with every item, and binds.
  std::string text = ReadText(c.dir / "solved.json");
  ASSERT_FALSE(text.empty());
  Json j = Json::parse(text);
  EXPECT_EQ(FirstBadNumber(j), "");
  f2s::Scene solved = f2s::LoadScene(c.dir / "solved.json");
  EXPECT_EQ(solved.furniture.size(), 200u);
  Json report = Json::parse(ReadText(c.dir / "report.json"));
  EXPECT_EQ(report["timed_out"], true);  // stopped early, as at a time limit
  // The exit code is T1's verdict on what was written.
  RunResult check = RunF2s({"check", c.dir / "solved.json", c.constraints}, c.dir, 300, "check");
  ASSERT_TRUE(check.finished && check.exited) << check.err;
  EXPECT_EQ(check.exit_code, r.exit_code) << check.out;
  ExpectNoTemporaries(c.dir);
}

// A second Ctrl-C does not wait for the solver: the process ends at once.
TEST(Interrupt, SecondSignalQuitsAtOnce) {
  Case c;
  std::vector<std::string> args{"solve", c.scene, c.constraints, "-o", c.dir / "solved.json",
                                "--time-limit", std::to_string(kLongLimit), "--on-interrupt", "save"};
  Process p(args, c.dir, "solve");
  ASSERT_TRUE(p.WaitForStderr("f2s solve: 200 items", 300)) << p.Stderr();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  kill(p.pid(), SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  double t0 = p.Elapsed();
  if (!p.done()) kill(p.pid(), SIGINT);
  ASSERT_TRUE(p.Wait(t0 + kStopWithin));
  ASSERT_TRUE(p.exited()) << "signal " << p.signal();
  // Either the first signal's save finished in those 50 ms (0 or 1), or the
  // second one ended the process (130, nothing or a whole file written).
  EXPECT_TRUE(p.exit_code() == 130 || p.exit_code() == 0 || p.exit_code() == 1) << p.exit_code();
  if (p.exit_code() == 130) { EXPECT_LT(p.wall_s() - t0, 5.0); }
  if (fs::exists(c.dir / "solved.json")) { EXPECT_NO_THROW(f2s::LoadScene(c.dir / "solved.json")); }
}

}  // namespace
}  // namespace f2s_hardening
