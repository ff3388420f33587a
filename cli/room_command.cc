// f2s room DESCRIPTION -o scene.json: a room description turned into a room
// structure (shell, doors, windows) and a first furniture draft by an LLM
// (llm/room.h), with the paper's human-verification pause:
//   f2s room room.md -o scene.json --pause          writes scene.shell.json and scene.structure.json, stops
//   f2s room room.md -o scene.json --resume scene.structure.json   after review: the furniture draft
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "cli/llm_options.h"
#include "dsl/constraints_io.h"
#include "dsl/input_error.h"
#include "llm/room.h"

namespace f2s::cli {

void RegisterRoom(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("room", "Generate a room structure and a first furniture draft from a description with an LLM");
  struct Args {
    std::string description, output, constraints, resume, shape, example;
    bool pause = false;
    int repair_rounds = 1;
    llm::LlmOverrides llm;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("description", a->description, "the room description (text or Markdown; a brief works)")->required();
  cmd->add_option("-o,--output", a->output, "scene file to write; the shell and structure go beside it")->required();
  cmd->add_option("--constraints", a->constraints, "constraint file whose item names the furniture must use");
  cmd->add_option("--shape", a->shape, "rectangle or l-shape (default: from the description's cues)")
      ->check(CLI::IsMember({"rectangle", "l-shape"}));
  cmd->add_flag("--pause", a->pause, "stop after writing the structure, for review");
  cmd->add_option("--resume", a->resume, "continue from a reviewed structure file (skips shell and openings)");
  cmd->add_option("--example", a->example, "one-shot example directory (default: examples/spare_room)");
  cmd->add_option("--repair-rounds", a->repair_rounds, "round trips that send validation errors back (default 1)")
      ->check(CLI::Range(0, 5));
  AddLlmOptions(cmd, &a->llm);
  cmd->callback([a, exit_code]() {
    if (a->pause && !a->resume.empty()) throw InputError("", "", "--pause and --resume exclude each other");
    std::ifstream in(a->description, std::ios::binary);
    if (!in) throw InputError(a->description, "", "cannot read the room description");
    std::stringstream ss;
    ss << in.rdbuf();
    // Fail before paying for calls.
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::path(a->output).parent_path();
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
      throw InputError(a->output, "", "the output directory does not exist");
    if (!a->constraints.empty()) (void)LoadConstraints(a->constraints);

    llm::LlmConfig config = llm::ApplyOverrides(llm::ConfigFromEnvironment(), a->llm);
    if (!config.Configured()) throw llm::LlmError("f2s room needs an LLM: " + config.Problem());
    llm::LlmClient client(config);
    llm::RoomOptions o;
    o.output_path = a->output;
    o.pause = a->pause;
    o.resume_from = a->resume;
    o.constraints_path = a->constraints;
    o.example_dir = a->example;
    o.repair_rounds = a->repair_rounds;
    if (a->shape == "rectangle") o.shape = llm::RoomShape::kRectangle;
    if (a->shape == "l-shape") o.shape = llm::RoomShape::kLShape;
    llm::RoomResult r;
    try {
      r = llm::RunRoomPipeline(client, ss.str(), o);
    } catch (const llm::AnswerFailure& e) {
      throw llm::AnswerFailure(std::string(e.what()) + " (llm: " + client.usage().Summary() + ")", e.raw_answer_path());
    }
    if (a->resume.empty()) {
      std::cout << "room: " << llm::ToString(r.shape.shape)
                << (r.shape.cue.empty() ? "" : " (cue: \"" + r.shape.cue + "\")") << ", " << r.shell.width_m << " x "
                << r.shell.depth_m << " m, ceiling " << r.shell.height_m << " m\n";
      std::cout << "wrote " << r.shell_path << " (shell) and " << r.structure_path << " (doors, windows)\n";
    }
    if (r.paused) {
      std::cout << "paused for review: check " << r.structure_path << ", edit it if needed, then run\n  f2s room "
                << a->description << " -o " << a->output << " --resume " << r.structure_path
                << (a->constraints.empty() ? "" : " --constraints " + a->constraints) << "\n";
    } else {
      std::cout << "wrote " << r.scene_path << ": " << r.furniture_items << " furniture items (a first draft for the solver)\n";
    }
    std::cout << "llm: " << client.usage().Summary() << " [" << client.config().model << " at " << client.EndpointForDisplay() << "]\n";
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
