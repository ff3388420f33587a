// f2s solve SCENE CONSTRAINTS -o solved.json [--report r.json] [--seed N]
//   [--threads N] [--time-limit S] [--hygiene-rank N] [--search-rounds N] [--search-radius M] [--starts N] [--free-yaw] [--trace trace.csv] [--on-interrupt save|discard]
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <sstream>

#include "checks/check_util.h"
#include "cli/commands.h"
#include "cli/report_table.h"
#include "cli/scene_inputs.h"
#include "dsl/scene_io.h"
#include "render/html_report.h"
#include "solver/layout_solver.h"
#include "solver/solve_report.h"

namespace f2s::cli {

namespace {

std::string TraceCsv(const SolveResult& r) {
  std::ostringstream s;
  s << "tier,outer,iteration,cost,time_s\n";
  for (const auto& t : r.trace) s << t.tier << "," << t.outer << "," << t.iteration << "," << t.cost << "," << t.time_s << "\n";
  return s.str();
}

// Ctrl-C and SIGTERM during a solve: the first asks the solver to stop at
// its next time-limit check (SolveOptions::cancel); a second one, for a user
// who will not wait, ends the process at once (nothing is written).
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void OnInterrupt(int) {
  if (g_interrupted.exchange(true)) _exit(130);
  static const char kMsg[] = "\nf2s solve: interrupted; stopping at the next check (again to quit now)\n";
  ssize_t ignored = write(STDERR_FILENO, kMsg, sizeof(kMsg) - 1);
  (void)ignored;
}

// Installs OnInterrupt for SIGINT and SIGTERM for its lifetime.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted = false;
    struct sigaction sa {};
    sa.sa_handler = OnInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~InterruptScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

constexpr int kExitInterrupted = 130;  // 128 + SIGINT, the shell's code for Ctrl-C

}  // namespace

void RegisterSolve(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("solve", "Optimize a layout tier by tier (Ceres) and verify it with exact checks");
  struct Opts {
    std::string scene, constraints, out, report, trace, html;
    unsigned seed = 1;
    int threads = DefaultSolverThreads();
    int hygiene_rank = 1;
    double time_limit = 30;
    bool quiet = false;
    bool no_implicit = false;
    std::string on_interrupt = "discard";
    bool free_yaw = false;
    int search_rounds = SolveOptions{}.search_rounds;
    int starts = kCommandStarts;
    double search_radius = SolveOptions{}.search_radius_m;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("scene", o->scene, "scene file, or a constraint file that names its scene")->required();
  cmd->add_option("constraints", o->constraints, "constraint file (may be left out when it names its scene: give it alone)");
  cmd->add_option("-o,--output", o->out, "solved scene file")->required();
  cmd->add_option("--report", o->report, "before/after report (JSON)");
  cmd->add_option("--seed", o->seed, "random seed for restarts (same seed, same output)");
  cmd->add_option("--threads", o->threads, "worker threads (default: the machine's cores, at most 4; the result does not depend on it)")->check(CLI::Range(1, 64));
  cmd->add_option("--time-limit", o->time_limit, "seconds")->check(CLI::PositiveNumber);
  cmd->add_option("--hygiene-rank", o->hygiene_rank,
                  "rank layouts with every item reachable and no overlap, tucks included (docs/solver.md \"Hygiene\"), "
                  "below the file's tiers 1..N and above the rest; 1 (default): right after the hard tier, "
                  "6: never at the cost of a pass, 0: above every tier")
      ->check(CLI::Range(0, 6));
  cmd->add_option("--search-rounds", o->search_rounds,
                  "search (and hygiene) rounds without an accepted move before the stage stops")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--starts", o->starts,
                  "independent starts, seeds N, N+1, ..., from the input but the third, which solves a layout built "
                  "afresh (docs/solver.md \"Starts\"); the best is kept (default 3; a start after the first begins "
                  "only with half the first one's time still left)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--search-radius", o->search_radius,
                  "a search candidate's solve frees the moved items and those within this many metres of them "
                  "(default 1.0; negative: every item)");
  cmd->add_flag("--free-yaw", o->free_yaw,
               "let Ceres turn items that are square to the walls (default: only discrete moves turn them)");
  cmd->add_option("--trace", o->trace, "per-iteration convergence trace (CSV)");
  cmd->add_option("--html", o->html, "self-contained HTML report: plans before/after, constraints by tier, convergence");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->add_flag("--no-implicit", o->no_implicit, "do not add the T1 constraints a file leaves out");
  cmd->add_option("--on-interrupt", o->on_interrupt,
                  "on SIGINT/SIGTERM: save the best layout so far (exit 0, or 1 if T1 is not met) or discard it "
                  "(nothing written, exit 130); default discard")
      ->check(CLI::IsMember({"save", "discard"}));
  cmd->callback([=]() {
    Inputs in = LoadInputs(o->scene, o->constraints, !o->no_implicit, /*require_constraints=*/true);
    SolveOptions so;
    so.seed = o->seed;
    so.time_limit_s = o->time_limit;
    so.verbose = !o->quiet;
    so.threads = o->threads;
    so.hygiene_rank = o->hygiene_rank;
    so.hold_square_yaw = !o->free_yaw;
    so.search_rounds = o->search_rounds;
    so.starts = o->starts;
    so.search_radius_m = o->search_radius;
    so.cancel = &g_interrupted;
    // Loading is not interruptible (the default action ends it); the solve
    // and the writes are. A second signal during the writes ends the process
    // between or inside them: each file is then whole or absent.
    InterruptScope scope;
    if (!o->quiet)
      std::cerr << "f2s solve: " << in.scene.furniture.size() << " items, " << in.constraints->constraints.size()
                << " constraints, at most " << Fmt(o->time_limit, 1) << " s (Ctrl-C stops"
                << (o->on_interrupt == "save" ? " and saves the best layout so far)" : "; nothing is written)") << "\n";
    SolveResult r = SolveLayout(in.scene, in.room, *in.constraints, so);
    const bool interrupted = g_interrupted.load();
    if (interrupted && o->on_interrupt == "discard") {
      std::cerr << "f2s solve: interrupted after " << Fmt(r.time_s, 3)
                << " s; nothing written (--on-interrupt save keeps the best layout so far)\n";
      *exit_code = kExitInterrupted;
      return;
    }
    r.scene.description = SolvedSceneDescription(r.after, *in.constraints);
    WriteScene(r.scene, o->out);
    if (!o->report.empty()) WriteFileAtomically(o->report, SolveReportJson(r, o->scene, o->constraints).dump(1) + "\n");
    if (!o->trace.empty()) WriteFileAtomically(o->trace, TraceCsv(r));
    if (!o->html.empty()) render::WriteSolveReportHtml(o->html, in.scene, in.room, *in.constraints, r, {"", o->scene, o->constraints});
    if (!o->quiet) {
      PrintEvaluation(r.after, std::cerr, true);
      std::cerr << "before ";
      PrintTierSummary(r.before, std::cerr);
      std::cerr << "after  ";
      PrintTierSummary(r.after, std::cerr);
      std::cerr << "solved in " << Fmt(r.time_s, 3) << " s (" << r.starts_run << (r.starts_run == 1 ? " start" : " starts")
                << ", the kept one seed " << o->seed + unsigned(r.start_chosen) << "; " << r.restarts_used << " restarts)"
                << (interrupted ? ", interrupted: best layout so far saved" : r.timed_out ? ", time limit reached" : "") << "\n";
      for (const auto& e : r.floor_area_excess) std::cerr << "f2s solve: T1 is out of reach, not missed: " << Describe(e) << "\n";
    }
    *exit_code = r.after.t1_all_pass() ? kExitOk : kExitUnmet;
  });
}

}  // namespace f2s::cli
