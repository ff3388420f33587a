// f2s repair SCENE CONSTRAINTS -o repaired.json [--policy scripted|llm]
//   [--replay transcript.jsonl] [--record transcript.jsonl] [--report r.json]
//   [--max-iterations N] [--max-per-constraint N] [--time-limit S] [--protect tier|order]
//
// The paper's check-and-repair loop (solver/repair.h), the baseline that
// `f2s solve` is compared against. Exit 0 when every T1 constraint passes in
// every mode at the final re-check, 1 otherwise, 2 on bad input.
#include <iostream>
#include <memory>
#include <sstream>

#include "checks/check_util.h"
#include "cli/commands.h"
#include "cli/llm_options.h"
#include "cli/report_table.h"
#include "cli/scene_inputs.h"
#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "solver/chat_transcript.h"
#include "solver/llm_policy.h"
#include "solver/repair.h"

namespace f2s::cli {

namespace {

std::string RepairDescription(const RepairResult& r, const ConstraintSet& set) {
  std::ostringstream s;
  s << "Repaired by f2s (the paper's check-and-repair loop, " << r.policy << " policy): " << r.after.numeric_passed() << "/"
    << r.after.numeric_total() << " numeric checks pass";
  s << (r.t1_recheck_pass ? "; every T1 constraint holds in every mode." : "; some T1 constraint still fails.");
  for (const auto& c : set.constraints) {
    bool all = true, any = false;
    for (const auto& e : r.after.results)
      if (e.id == c.id && e.status != CheckStatus::kSkipped) { any = true; all = all && e.pass(); }
    if (any && all && !c.rule.empty()) s << " " << c.criterion << " RULE: " << c.rule << ".";
  }
  return s.str();
}

}  // namespace

void RegisterRepair(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("repair", "Repair a layout constraint by constraint (the paper's loop, the baseline)");
  struct Opts {
    std::string scene, constraints, out, report, policy = "scripted", replay, record, protect = "tier";
    int max_iterations = 2000, per_constraint = 12;
    double time_limit = 300, max_step = 1.0;
    bool quiet = false;
    llm::LlmOverrides llm;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("scene", o->scene, "scene file, or a constraint file that names its scene")->required();
  cmd->add_option("constraints", o->constraints, "constraint file (may be left out when it names its scene: give it alone)");
  cmd->add_option("-o,--output", o->out, "repaired scene file")->required();
  cmd->add_option("--policy", o->policy, "refinement actions: scripted (the appendix's IF FAIL moves) or llm")
      ->check(CLI::IsMember({"scripted", "llm"}));
  cmd->add_option("--replay", o->replay, "answer the llm policy from a recorded transcript (no endpoint needed)");
  cmd->add_option("--record", o->record, "write the llm session as a JSONL transcript");
  cmd->add_option("--report", o->report, "report: before/after, every action and its outcome, the final T1 re-check (JSON)");
  cmd->add_option("--max-iterations", o->max_iterations, "actions in the whole run (default 2000)")->check(CLI::Range(0, 1000000));
  cmd->add_option("--max-per-constraint", o->per_constraint, "actions per (constraint, mode) (default 12)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--time-limit", o->time_limit, "seconds (default 300)")->check(CLI::PositiveNumber);
  cmd->add_option("--max-step", o->max_step, "largest translation of one action in metres (default 1.0)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--protect", o->protect,
                  "what a move may not break: tier (satisfied constraints of lower tier numbers, the paper) or order "
                  "(every satisfied constraint processed earlier)")
      ->check(CLI::IsMember({"tier", "order"}));
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  AddLlmOptions(cmd, &o->llm);
  cmd->callback([=]() {
    if (o->policy != "llm" && (!o->replay.empty() || !o->record.empty()))
      throw InputError("", "", "--replay and --record go with --policy llm");
    Inputs in = LoadInputs(o->scene, o->constraints, true, /*require_constraints=*/true);
    RepairOptions ro;
    ro.max_total_actions = o->max_iterations;
    ro.max_actions_per_constraint = o->per_constraint;
    ro.time_limit_s = o->time_limit;
    ro.limits.max_step_m = o->max_step;
    ro.protect = o->protect == "order" ? RepairProtect::kEarlier : RepairProtect::kLowerTier;
    ro.verbose = !o->quiet;

    std::unique_ptr<llm::LlmClient> client;
    std::unique_ptr<ChatBackend> backend;
    std::unique_ptr<RecordingChat> recorder;
    std::unique_ptr<RepairPolicy> policy;
    if (o->policy == "scripted") {
      ScriptedPolicyOptions so;
      so.max_step_m = std::min(so.max_step_m, o->max_step);
      policy = MakeScriptedPolicy(so);
    } else {
      if (!o->replay.empty()) {
        backend = std::make_unique<ReplayChat>(o->replay);
      } else {
        llm::LlmConfig config = llm::ApplyOverrides(llm::ConfigFromEnvironment(), o->llm);
        if (!config.Configured())
          throw llm::LlmError("f2s repair --policy llm needs an LLM endpoint or --replay: " + config.Problem());
        client = std::make_unique<llm::LlmClient>(config);
        backend = std::make_unique<LiveChat>(*client);
      }
      ChatBackend* chat = backend.get();
      if (!o->record.empty()) {
        recorder = std::make_unique<RecordingChat>(*backend);
        chat = recorder.get();
      }
      LlmPolicyOptions lo;
      lo.limits = ro.limits;
      if (o->llm.max_tokens) lo.max_tokens = o->llm.max_tokens;
      policy = MakeLlmPolicy(*chat, lo);
    }

    RepairResult r;
    try {
      r = RepairLayout(in.scene, in.room, *in.constraints, *policy, ro);
    } catch (const std::exception& e) {
      // The calls that were answered are kept (every line a whole record); nothing else is written.
      if (recorder && !recorder->records().empty()) {
        recorder->Write(o->record);
        throw std::runtime_error(std::string(e.what()) + " (the " + std::to_string(recorder->records().size()) +
                                 " answered calls are in " + o->record + ")");
      }
      throw;
    }
    r.scene.description = RepairDescription(r, *in.constraints);
    std::string report = o->report.empty() ? "" : RepairReport(r, o->scene, o->constraints).dump(1) + "\n";
    WriteScene(r.scene, o->out);
    if (!o->report.empty()) WriteFileAtomically(o->report, report);
    if (recorder) recorder->Write(o->record);
    if (!o->quiet) {
      PrintEvaluation(r.after, std::cerr, true);
      std::cerr << "before ";
      PrintTierSummary(r.before, std::cerr);
      std::cerr << "after  ";
      PrintTierSummary(r.after, std::cerr);
      std::map<std::string, int> counts;
      for (const auto& oc : r.outcomes) counts[oc.status]++;
      std::cerr << "constraints:";
      for (const auto& [k, v] : counts) std::cerr << " " << k << " " << v;
      std::cerr << "\nactions: " << r.actions << " proposed, " << r.kept << " kept, " << r.undone << " undone, "
                << r.rejected << " rejected; " << r.check_evaluations << " exact checks";
      if (r.llm_calls) std::cerr << "; llm: " << r.llm_calls << " calls, " << r.prompt_tokens << " prompt + "
                                 << r.completion_tokens << " completion tokens";
      std::cerr << "\nfinal T1 re-check: " << (r.t1_recheck_pass ? "every T1 constraint passes in every mode" : "T1 fails")
                << "; " << Fmt(r.time_s, 3) << " s" << (r.hit_total_cap ? ", action cap reached" : "")
                << (r.timed_out ? ", time limit reached" : "") << "\n";
    }
    *exit_code = r.t1_recheck_pass ? kExitOk : kExitUnmet;
  });
}

}  // namespace f2s::cli
