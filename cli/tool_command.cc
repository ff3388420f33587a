// f2s tool NAME SCENE [CONSTRAINTS] --args '{"obj": "desk"}' [--mode M]:
// one of the paper's evaluation tools, JSON out (checks/paper_tools.h).
#include <iostream>

#include "checks/layout.h"
#include "checks/paper_tools.h"
#include "cli/commands.h"
#include "cli/scene_inputs.h"

namespace f2s::cli {

void RegisterTool(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("tool", "Run one of the paper's evaluation tools (boundary_check, bbox_collision, "
                                         "pathfinding, path_width, ...) and print its JSON result");
  auto name = std::make_shared<std::string>();
  auto scene = std::make_shared<std::string>();
  auto constraints = std::make_shared<std::string>();
  auto args = std::make_shared<std::string>("{}");
  auto mode = std::make_shared<std::string>();
  auto list = std::make_shared<bool>(false);
  cmd->add_option("name", *name, "tool name (--list for all)");
  cmd->add_option("scene", *scene, "scene file");
  cmd->add_option("constraints", *constraints, "constraint file (zones, clusters, personas, modes)");
  cmd->add_option("--args", *args, "the tool's arguments as a JSON object");
  cmd->add_option("--mode", *mode, "mode to evaluate in (default: the first)");
  cmd->add_flag("--list", *list, "list the tools");
  cmd->callback([=]() {
    if (*list) {
      for (const auto& t : PaperToolNames()) std::cout << t << "\n";
      *exit_code = kExitOk;
      return;
    }
    if (name->empty() || scene->empty()) throw InputError("", "", "usage: f2s tool NAME SCENE [CONSTRAINTS] --args JSON");
    Inputs in = LoadInputs(*scene, *constraints, false);
    ConstraintSet empty;
    if (!in.constraints) {
      Mode m;
      m.id = "default";
      m.implicit = true;
      empty.modes.push_back(m);
    }
    const ConstraintSet& set = in.constraints ? *in.constraints : empty;
    const Mode* m = mode->empty() ? &set.modes.front() : set.FindMode(*mode);
    if (!m) throw InputError(*constraints, "/modes", "no mode \"" + *mode + "\"");
    ModeLayout layout = BuildModeLayout(in.scene, *m);
    CheckContext ctx(in.scene, in.room, set, *m, layout);
    Json result = RunPaperTool(*name, ParseJsonText(*args, "--args"), ctx);
    std::cout << result.dump(2) << "\n";
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
