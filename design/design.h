#pragma once
// `f2s design`: the whole pipeline of the paper, brief to judged layout, with
// every intermediate file kept in one output directory:
//
//   step              writes (in OUTDIR)        by
//   room shell        shell.json                llm/room GenerateShellParams + BuildShell
//   room structure    structure.json            llm/room GenerateStructure (doors, windows)
//   (--pause stops here for review; --resume FILE continues from the reviewed structure)
//   furniture draft   draft.json                llm/room DraftFurniture
//   constraints       constraints.json          llm/parse ParseBrief, bound to draft.json
//   solve             solved.json               solver SolveLayout (implicit T1 constraints added)
//   judges            judges.json, plan.<mode>.png   llm/judge, one call per llm_check, one per
//                                               vlm_check and mode (the VLM sees that mode's plan)
//   reports           report.json, report.html, plan.png
//
// Each file is written whole (WriteFileAtomically) before the next step
// starts, so a failure leaves the earlier steps' files and nothing half
// written; a step whose answers stay invalid also saves the last raw answer
// as <file>.raw.txt. A failure is a DesignError naming the step.
//
// This module sits above llm, solver and render (f2s_llm depends on dsl
// only, f2s_render on f2s_solver), so none of them depends on it.
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "llm/client.h"
#include "llm/judge.h"
#include "llm/room.h"
#include "solver/layout_solver.h"

namespace f2s::design {

// Step names, as they appear in errors and in report.json's per-step usage.
constexpr const char* kStepShell = "room shell";
constexpr const char* kStepStructure = "room structure";
constexpr const char* kStepFurniture = "furniture draft";
constexpr const char* kStepConstraints = "constraints";
constexpr const char* kStepSolve = "solve";
constexpr const char* kStepJudges = "judges";
constexpr const char* kStepReports = "reports";

// A failed step. One line: the step, the cause, the LLM usage so far, and
// the files the earlier steps left. `llm_failure` tells an endpoint or
// answer failure from bad input (both exit 2 on the command line).
class DesignError : public std::runtime_error {
 public:
  DesignError(const std::string& what, std::string step, bool llm_failure)
      : std::runtime_error(what), step_(std::move(step)), llm_failure_(llm_failure) {}
  const std::string& step() const { return step_; }
  bool llm_failure() const { return llm_failure_; }

 private:
  std::string step_;
  bool llm_failure_;
};

struct DesignOptions {
  std::string brief_path;   // the design brief (required)
  std::string room_path;    // the room description; empty: the brief is the room description
  std::string out_dir;      // must exist
  bool pause = false;       // stop after writing structure.json
  std::string resume_from;  // a reviewed structure file: skip the shell and structure steps
  std::optional<llm::RoomShape> shape;  // default: the description's cues
  std::string example_dir;  // one-shot example (default: examples/spare_room)
  int repair_rounds = 1;
  // Solver.
  unsigned seed = 1;
  double time_limit_s = 30;
  int threads = 1;
  bool solver_progress = false;  // the solver's progress on stderr
  int plan_width_px = 1000;      // plan.png and the VLM's plans
  std::ostream* log = nullptr;   // one progress line per step; null: quiet
};

// The fixed file names inside OUTDIR.
struct DesignFiles {
  std::string shell, structure, draft, constraints, solved, judges, report, html, plan;
  std::vector<std::string> mode_plans;  // plan.<mode>.png shown to the VLM
  static DesignFiles In(const std::string& out_dir);
};

// A judge's verdict; `mode` is set for a vlm_check (judged once per mode on
// that mode's plan), empty for an llm_check (which sees every mode's poses).
struct DesignJudgement {
  llm::JudgeResult result;
  std::string mode;
  Json ToJson() const;
};

struct StepUsage {
  std::string step;
  llm::Usage usage;
};

struct DesignResult {
  DesignFiles files;
  bool paused = false;
  llm::ShapeCue shape;
  llm::ShellParams shell;        // when the shell step ran
  int furniture_items = 0;
  int constraints = 0;           // in constraints.json (implicit T1 ones not counted)
  std::optional<SolveResult> solve;
  std::vector<DesignJudgement> judges;
  bool exact_t1_pass = false;    // every numeric T1 check in every mode
  bool judged_t1_pass = false;   // every judged T1 constraint passed (in every mode)
  int judge_errors = 0;          // endpoint failures or answers outside the vocabulary
  std::vector<StepUsage> step_usage;
  Json report;                   // what report.json holds
  // 0: every T1 passes in every mode; 1: some T1 fails; 2: a judge call failed
  // (the reports are written and record it; `error` says which, one line).
  int exit_code = 0;
  std::string error;
};

// The solve report (the fields `f2s solve --report` writes), then
// "judges", "judges_summary", "llm" (usage total, per step, model, endpoint),
// "design" (inputs, options, files) and "t1_all_pass", "exit_code".
Json DesignReport(const DesignResult& r, const llm::LlmClient& client, const DesignOptions& options);



// Runs the pipeline; `client` must be configured. Throws DesignError when a
// step fails (judge failures excepted: see `exit_code`).
DesignResult RunDesign(llm::LlmClient& client, const DesignOptions& options);

}  // namespace f2s::design
