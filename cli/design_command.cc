// f2s design BRIEF -o OUTDIR: brief -> room structure -> furniture draft ->
// constraints -> solved layout -> judges -> reports, every intermediate file
// kept in OUTDIR (design/design.h). With --pause it stops after writing the
// room structure for review; --resume continues from the reviewed file.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/llm_options.h"
#include "design/design.h"
#include "solver/layout_solver.h"
#include "dsl/input_error.h"

namespace f2s::cli {

void RegisterDesign(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "design", "Brief to judged layout: room, furniture draft, constraints, solve, judges, reports (LLM + solver)");
  struct Args {
    std::string brief, output, room, resume, shape, example;
    bool pause = false, quiet = false;
    int repair_rounds = 1;
    unsigned seed = 1;
    int threads = DefaultSolverThreads();
    double time_limit = 30;
    llm::LlmOverrides llm;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("brief", a->brief, "the design brief (text or Markdown); also the room description unless --room")
      ->required();
  cmd->add_option("-o,--output", a->output, "output directory (created if missing); every step's file goes there")
      ->required();
  cmd->add_option("--room", a->room, "a separate room description (default: the brief)");
  cmd->add_flag("--pause", a->pause, "stop after writing OUTDIR/structure.json, for review");
  cmd->add_option("--resume", a->resume, "continue from a reviewed structure file (skips the shell and openings)");
  cmd->add_option("--shape", a->shape, "rectangle or l-shape (default: from the description's cues)")
      ->check(CLI::IsMember({"rectangle", "l-shape"}));
  cmd->add_option("--example", a->example, "one-shot example directory (default: examples/spare_room)");
  cmd->add_option("--repair-rounds", a->repair_rounds, "round trips that send validation errors back (default 1)")
      ->check(CLI::Range(0, 5));
  cmd->add_option("--seed", a->seed, "solver seed (same seed, same layout)");
  cmd->add_option("--threads", a->threads, "solver threads (default: the machine's cores, at most 4; the result does not depend on it)")->check(CLI::Range(1, 64));
  cmd->add_option("--time-limit", a->time_limit, "solver seconds (default 30)")->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", a->quiet, "no solver progress on stderr");
  AddLlmOptions(cmd, &a->llm);
  cmd->callback([a, exit_code]() {
    if (a->pause && !a->resume.empty()) throw InputError("", "", "--pause and --resume exclude each other");
    std::error_code ec;
    if (std::filesystem::exists(a->output, ec) && !std::filesystem::is_directory(a->output, ec))
      throw InputError(a->output, "", "the output exists and is not a directory");
    llm::LlmConfig config = llm::ApplyOverrides(llm::ConfigFromEnvironment(), a->llm);
    if (!config.Configured()) throw llm::LlmError("f2s design needs an LLM: " + config.Problem());
    if (!std::filesystem::exists(a->brief, ec)) throw InputError(a->brief, "", "cannot read the brief");
    std::filesystem::create_directories(a->output, ec);
    if (ec) throw InputError(a->output, "", "cannot create the output directory: " + ec.message());

    llm::LlmClient client(config);
    design::DesignOptions o;
    o.brief_path = a->brief;
    o.room_path = a->room;
    o.out_dir = a->output;
    o.pause = a->pause;
    o.resume_from = a->resume;
    o.example_dir = a->example;
    o.repair_rounds = a->repair_rounds;
    o.seed = a->seed;
    o.threads = a->threads;
    o.time_limit_s = a->time_limit;
    o.solver_progress = !a->quiet;
    o.log = &std::cout;
    if (a->shape == "rectangle") o.shape = llm::RoomShape::kRectangle;
    if (a->shape == "l-shape") o.shape = llm::RoomShape::kLShape;
    design::DesignResult r = design::RunDesign(client, o);
    if (r.paused) {
      std::cout << "paused for review: check " << r.files.structure << ", edit it if needed, then run\n  f2s design "
                << a->brief << " -o " << a->output << (a->room.empty() ? "" : " --room " + a->room) << " --resume "
                << r.files.structure << "\n";
    } else {
      std::cout << (r.exit_code == kExitOk ? "every T1 constraint passes in every mode"
                                           : r.exit_code == kExitUnmet ? "some T1 constraint fails (see " + r.files.report + ")"
                                                                       : "a judge call failed (see " + r.files.report + ")")
                << "\n";
    }
    std::cout << "llm: " << client.usage().Summary() << " [" << client.config().model << " at "
              << client.EndpointForDisplay() << "]\n";
    if (!r.error.empty()) std::cerr << "f2s: error: " << r.error << "\n";
    *exit_code = r.paused ? kExitOk : r.exit_code;
  });
}

}  // namespace f2s::cli
