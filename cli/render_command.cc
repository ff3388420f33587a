// f2s render SCENE [CONSTRAINTS] -o plan.svg|plan.png [--mode M] [--width PX]
// A plan view per mode (every mode, stacked, unless --mode picks one); with
// a constraint file the checks are run and their paths, clearance boxes,
// zones and failures are drawn.
#include <algorithm>
#include <cctype>
#include <iostream>

#include "cli/commands.h"
#include "cli/scene_inputs.h"
#include "dsl/input_error.h"
#include "render/plan.h"

namespace f2s::cli {

namespace {
std::string LowerExtension(const std::string& path) {
  size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}
}  // namespace

void RegisterRender(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("render", "Draw the plan view of a scene (per mode) as SVG or PNG");
  struct Opts {
    std::string scene, constraints, out, mode;
    int width = 1000;
    bool quiet = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("scene", o->scene, "scene file")->required();
  cmd->add_option("constraints", o->constraints, "constraint file (draws paths, clearances, zones and failures)");
  cmd->add_option("-o,--output", o->out, "plan file: .svg or .png")->required();
  cmd->add_option("--mode", o->mode, "draw this mode only (default: every mode, one plan below the other)");
  cmd->add_option("--width", o->width, "image width in pixels")->check(CLI::Range(240, 8000));
  cmd->add_flag("-q,--quiet", o->quiet, "print nothing on success");
  cmd->callback([=]() {
    std::string ext = LowerExtension(o->out);
    if (ext != "svg" && ext != "png")
      throw InputError(o->out, "", "the output must end in .svg or .png");
    Inputs in = LoadInputs(o->scene, o->constraints);
    const ConstraintSet* set = in.constraints ? &*in.constraints : nullptr;
    if (!o->mode.empty()) {
      if (set && !set->FindMode(o->mode)) throw InputError(o->constraints, "/modes", "no mode \"" + o->mode + "\"");
      if (!set && o->mode != "default")
        throw InputError(o->scene, "", "no mode \"" + o->mode + "\": without a constraint file the only mode is \"default\"");
    }
    render::PlanOptions po;
    po.width_px = o->width;
    render::WritePlanFile(o->out, render::PlanInput{&in.scene, &in.room, set, nullptr}, o->mode, po);
    if (!o->quiet) {
      size_t n = render::PlanModes(set, o->mode).size();
      std::cerr << "wrote " << o->out << " (" << n << (n == 1 ? " plan)" : " plans, one per mode)") << "\n";
    }
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
