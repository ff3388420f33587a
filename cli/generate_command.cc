// f2s generate --items N --seed S --shape rect|L -o DIR
// Writes DIR/scene.json and DIR/constraints.json: a room sized for N items,
// a random draft layout and a constraint set (generate/room_generator.h).
// The files are loaded back and bound before the command succeeds.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "cli/scene_inputs.h"
#include "generate/room_generator.h"

namespace f2s::cli {

void RegisterGenerate(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("generate", "Write a synthetic case: a room sized for N items, a draft layout, constraints");
  struct Opts {
    int items = 10;
    std::uint32_t seed = 1;
    std::string shape = "rect";
    std::string out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("--items", o->items, "number of items N")->check(CLI::Range(1, 5000));
  cmd->add_option("--seed", o->seed, "random seed (same seed, same files)");
  cmd->add_option("--shape", o->shape, "room shape")->check(CLI::IsMember({"rect", "L"}));
  cmd->add_option("-o,--output", o->out, "output directory (created if missing)")->required();
  cmd->callback([=]() {
    GenerateOptions go;
    go.items = o->items;
    go.seed = o->seed;
    go.shape = o->shape;
    GeneratedCase c = GenerateRoom(go);
    WriteGeneratedCase(c, o->out);
    std::string scene = (std::filesystem::path(o->out) / "scene.json").string();
    std::string constraints = (std::filesystem::path(o->out) / "constraints.json").string();
    Inputs in = LoadInputs(scene, constraints);  // what was written must load and bind
    std::cout << "wrote " << scene << " (" << in.scene.furniture.size() << " items, " << in.room.shape << ", floor "
              << std::fixed << std::setprecision(2) << in.room.floor.Area() << " m2 = " << std::setprecision(2)
              << in.room.floor.Area() / std::max(1e-9, c.footprint) << "x the footprint) and " << constraints << " ("
              << in.constraints->constraints.size() << " constraints)\n";
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
