// f2s compare DIR... [--seeds K] [-o results/] [--policy-llm] [--replay t.jsonl]
//   [--record t.jsonl] [--time-limit S] [--threads N] [--starts N] [--max-per-constraint N]
//   [--max-iterations N] [--no-html]
//
// The solver against the paper's repair loop on every case directory
// (scene.json + constraints.json), tabulated by solver/compare.h; the
// side-by-side HTML report comes from render/html_report.h.
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "checks/check_util.h"
#include "cli/commands.h"
#include "solver/layout_solver.h"
#include "cli/llm_options.h"
#include "dsl/input_error.h"
#include "render/html_report.h"
#include "solver/compare.h"

namespace f2s::cli {

void RegisterCompare(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("compare", "Run the solver and the paper's repair loop on cases and tabulate them");
  struct Opts {
    std::vector<std::string> dirs;
    std::string out = "results", replay, record;
    int seeds = 1, threads = DefaultSolverThreads(), starts = kCommandStarts, per_constraint = 12, max_iterations = 2000;
    double time_limit = 30;
    bool policy_llm = false, no_html = false, quiet = false;
    llm::LlmOverrides llm;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("dirs", o->dirs, "case directories, each with scene.json and constraints.json")->required();
  cmd->add_option("--seeds", o->seeds, "solver seeds 1..K per case (default 1)")->check(CLI::Range(1, 100));
  cmd->add_option("-o,--output", o->out, "results directory (default results/)");
  cmd->add_option("--time-limit", o->time_limit, "solver seconds per run (default 30)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "solver worker threads (default: the machine's cores, at most 4; the result does not depend on it)")->check(CLI::Range(1, 64));
  // The solver runs as `f2s solve` does, so its rows are what a user of solve gets.
  cmd->add_option("--starts", o->starts, "solver starts per run, as f2s solve --starts (default 3)")->check(CLI::Range(1, 100));
  cmd->add_option("--max-per-constraint", o->per_constraint, "repair actions per (constraint, mode) (default 12)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--max-iterations", o->max_iterations, "repair actions per run (default 2000)")->check(CLI::Range(0, 1000000));
  cmd->add_flag("--policy-llm", o->policy_llm, "also run the llm repair policy (needs an endpoint or --replay)");
  cmd->add_option("--replay", o->replay, "answer the llm policy from a recorded transcript (implies --policy-llm)");
  cmd->add_option("--record", o->record, "write the llm session as a JSONL transcript");
  cmd->add_flag("--no-html", o->no_html, "do not write report.html");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  AddLlmOptions(cmd, &o->llm);
  cmd->callback([=]() {
    std::vector<CompareCase> cases;
    std::set<std::string> names;
    for (const auto& d : o->dirs) {
      CompareCase c = LoadCompareCase(d);
      std::string base = c.name;
      for (int k = 2; names.count(c.name); ++k) c.name = base + "-" + std::to_string(k);
      names.insert(c.name);
      cases.push_back(std::move(c));
    }
    CompareOptions co;
    co.seeds = o->seeds;
    co.solve.time_limit_s = o->time_limit;
    co.solve.threads = o->threads;
    co.solve.starts = o->starts;
    co.repair.max_actions_per_constraint = o->per_constraint;
    co.repair.max_total_actions = o->max_iterations;
    if (!o->quiet) co.progress = [](const std::string& line) { std::cerr << "f2s compare: " << line << "\n"; };

    std::unique_ptr<llm::LlmClient> client;
    std::unique_ptr<ChatBackend> backend;
    std::unique_ptr<RecordingChat> recorder;
    bool llm = o->policy_llm || !o->replay.empty();
    if (!llm && !o->record.empty()) throw InputError("", "", "--record goes with --policy-llm or --replay");
    if (llm) {
      if (!o->replay.empty()) {
        backend = std::make_unique<ReplayChat>(o->replay);
      } else {
        llm::LlmConfig config = llm::ApplyOverrides(llm::ConfigFromEnvironment(), o->llm);
        if (!config.Configured()) throw llm::LlmError("f2s compare --policy-llm needs an LLM endpoint or --replay: " + config.Problem());
        client = std::make_unique<llm::LlmClient>(config);
        backend = std::make_unique<LiveChat>(*client);
      }
      co.llm = backend.get();
      if (!o->record.empty()) {
        recorder = std::make_unique<RecordingChat>(*backend);
        co.llm = recorder.get();
      }
    }

    CompareResult r;
    try {
      r = RunCompare(cases, co);
    } catch (const std::exception& e) {
      if (recorder && !recorder->records().empty()) {
        recorder->Write(o->record);
        throw std::runtime_error(std::string(e.what()) + " (the " + std::to_string(recorder->records().size()) +
                                 " answered calls are in " + o->record + ")");
      }
      throw;
    }
    WriteCompareResults(r, o->out);
    if (recorder) recorder->Write(o->record);
    if (!o->no_html) {
      // Seed 1 of every case, the methods side by side.
      std::vector<render::ComparisonCase> html;
      for (const auto& c : cases) {
        render::ComparisonCase hc;
        hc.name = c.name;
        hc.input = &c.scene;
        hc.room = &c.room;
        hc.constraints = &c.set;
        for (const auto& run : r.runs) {
          if (run.case_name != c.name || run.seed != 1) continue;
          render::MethodResult m;
          m.method = run.method;
          m.scene = run.scene;
          m.evaluation = run.after;
          m.time_s = run.time_s;
          m.tiers = run.tiers;
          m.trace = run.trace;
          if (run.check_evaluations >= 0) m.stats.push_back({"exact checks", std::to_string(run.check_evaluations)});
          if (run.actions >= 0) m.stats.push_back({"repair actions", std::to_string(run.actions)});
          if (run.llm_calls) {
            m.stats.push_back({"LLM calls", std::to_string(run.llm_calls)});
            m.stats.push_back({"tokens", std::to_string(run.prompt_tokens + run.completion_tokens)});
          }
          hc.methods.push_back(std::move(m));
        }
        html.push_back(std::move(hc));
      }
      render::WriteComparisonReportHtml((std::filesystem::path(o->out) / "report.html").string(), html,
                                        {"Solver vs repair loop", "", ""});
    }
    if (!o->quiet) {
      for (const auto& v : r.verdicts)
        std::cerr << "f2s compare: " << v.case_name << ": solver vs " << v.other << ": " << v.verdict << " (solver better "
                  << v.solver_better << ", tie " << v.ties << ", " << v.other << " better " << v.other_better << ")\n";
      std::cerr << "f2s compare: wrote " << o->out << "/results.{md,csv,json}, pass_rate.svg, time.svg"
                << (o->no_html ? "" : ", report.html") << " and runs/\n";
    }
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
