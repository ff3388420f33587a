#pragma once
// solver/compare: the numeric solver against the paper's repair loop on the
// same inputs (`f2s compare`). Every case (a directory with scene.json and
// constraints.json) is run by the solver once per seed and by the scripted
// repair loop (and the llm policy when a chat backend is given) once per
// seed, every run's output is evaluated with the exact checks, and the
// results are tabulated: pass counts per tier before and after, the share of
// numeric constraints passed, T1 failures left, wall time, exact-check
// evaluations, LLM calls and tokens, and a lexicographic verdict per case
// from TierScore. The tables are made from the runs' own evaluations, and
// each run's output scene and report are written beside them.
#include <functional>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "solver/chat_transcript.h"
#include "solver/layout_solver.h"
#include "solver/llm_policy.h"
#include "solver/repair.h"

namespace f2s {

struct CompareCase {
  std::string name;  // the directory's last component
  std::string dir;
  Scene scene;
  RoomModel room;
  ConstraintSet set;
};

// DIR/scene.json and DIR/constraints.json, validated and bound. Throws InputError.
CompareCase LoadCompareCase(const std::string& dir);

struct MethodRun {
  std::string case_name, method;  // method: "solver", "repair", "repair-llm"
  unsigned seed = 1;
  Scene scene;                    // the method's output
  Evaluation before, after;
  double time_s = 0;
  int check_evaluations = -1;     // -1: not counted (SolveLayout does not count its checks)
  int actions = -1;               // repair proposals; -1 for the solver
  int llm_calls = 0;
  long long prompt_tokens = 0, completion_tokens = 0;
  bool timed_out = false;
  std::vector<TierRecord> tiers;       // the solver's
  std::vector<IterationRecord> trace;  // the solver's
  Json report;                         // the per-run report
};

// The solver against one repair method on one case, per seed and overall.
struct CaseVerdict {
  std::string case_name, other;  // other: "repair" or "repair-llm"
  int solver_better = 0, ties = 0, other_better = 0;
  std::vector<std::string> per_seed;  // "solver", "tie", other
  // "solver" / other when one is better on every seed, "tie" when all tie,
  // else "mixed".
  std::string verdict;
};

struct CompareOptions {
  int seeds = 1;                  // solver seeds 1..seeds (the repair loop runs once per seed too)
  SolveOptions solve;
  RepairOptions repair;
  ScriptedPolicyOptions scripted;
  ChatBackend* llm = nullptr;     // set: the llm policy runs as "repair-llm"
  LlmPolicyOptions llm_options;
  std::function<void(const std::string&)> progress;  // one line per run
};

struct CompareResult {
  int seeds = 1;
  std::vector<std::string> cases;
  std::vector<std::string> methods;
  std::vector<MethodRun> runs;
  std::vector<CaseVerdict> verdicts;
  CompareOptions options;
};

CompareResult RunCompare(const std::vector<CompareCase>& cases, const CompareOptions& options);

// The tables and plots.
std::string CompareMarkdown(const CompareResult& r);
std::string CompareCsv(const CompareResult& r);
Json CompareJson(const CompareResult& r);
std::string PassRateSvg(const CompareResult& r);  // pass rate per tier, per method (and the input)
std::string TimeSvg(const CompareResult& r);      // mean wall time per case, per method (log scale)

// Writes results.md, results.csv, results.json, pass_rate.svg, time.svg and
// runs/<case>/<method>-s<seed>.scene.json / .report.json into `dir`
// (created if needed), each file whole or not at all.
void WriteCompareResults(const CompareResult& r, const std::string& dir);

// The file stem of a run's outputs under runs/<case>/.
std::string RunStem(const MethodRun& run);

}  // namespace f2s
