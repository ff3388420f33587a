// f2s metrics SCENE [CONSTRAINTS] [--mode M] [--agent-width W] [--json out.json]:
// layout metrics that need no constraint file (metrics/layout_metrics.h).
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "cli/scene_inputs.h"
#include "dsl/input_error.h"
#include "dsl/scene_io.h"
#include "metrics/layout_metrics.h"

namespace f2s::cli {

void RegisterMetrics(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "metrics", "Layout metrics without constraints: collisions, out-of-bounds, door swings, navigability, access; "
                 "exit 0 when nothing collides, leaves the room or blocks a door swing");
  struct Args {
    std::string scene, constraints, mode, json;
    double agent_width = 0.5, cell = 0.02;
    bool no_widths = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("scene", a->scene, "scene file")->required();
  cmd->add_option("constraints", a->constraints, "constraint file (only for --mode)");
  cmd->add_option("--mode", a->mode, "measure one mode's geometry (states, per-mode poses) instead of the base");
  cmd->add_option("--agent-width", a->agent_width, "diameter of the walking disc in metres (default 0.5)")
      ->check(CLI::Range(0.1, 2.0));
  cmd->add_option("--cell", a->cell, "raster cell for navigability in metres (default 0.02)")->check(CLI::Range(0.005, 0.2));
  cmd->add_flag("--no-widths", a->no_widths, "skip the widest access path per item");
  cmd->add_option("--json", a->json, "write the metrics as JSON");
  cmd->callback([a, exit_code]() {
    Inputs in = LoadInputs(a->scene, a->constraints, false);
    if (!a->mode.empty() && !in.constraints) throw InputError("", "", "--mode needs the constraint file");
    LayoutMetricsOptions o;
    o.agent_width = a->agent_width;
    o.cell = a->cell;
    o.widths = !a->no_widths;
    if (!a->mode.empty()) {
      o.mode = in.constraints->FindMode(a->mode);
      if (!o.mode) throw InputError(a->constraints, "/modes", "no mode \"" + a->mode + "\"");
    }
    LayoutMetrics m = ComputeLayoutMetrics(in.scene, in.room, o);
    auto& out = std::cout;
    out << std::fixed << std::setprecision(3);
    out << "items: " << m.items << " (" << m.floor_items << " on the floor)\n";
    out << "collisions: " << m.collisions.size() << "\n";
    for (const auto& c : m.collisions) out << "  " << c.a << " / " << c.b << ": " << c.depth_m << " m\n";
    out << "out of bounds: " << m.out_of_bounds.size() << "\n";
    for (const auto& b : m.out_of_bounds) out << "  " << b.item << ": " << b.depth_m << " m\n";
    out << "door swings blocked: " << m.door_swings_blocked.size() << "\n";
    for (const auto& s : m.door_swings_blocked) out << "  " << s.door << " by " << s.item << ": " << s.depth_m << " m\n";
    out << "navigability at " << o.agent_width << " m: " << m.navigability << " (reachable " << m.reachable_area_m2
        << " of " << m.standable_area_m2 << " m2 where the agent fits; free floor " << m.free_area_m2 << " m2"
        << (m.entry.empty() ? "; no door: the largest region" : "; from " + m.entry) << ")\n";
    out << "front accessibility: " << m.accessible << "/" << m.access.size() << "\n";
    for (const auto& it : m.access)
      if (!it.reachable) out << "  unreachable: " << it.item << "\n";
    if (o.widths && !m.access.empty()) out << "narrowest access path: " << m.min_access_width_m << " m\n";
    for (const auto& d : m.doors_unreachable) out << "door unreachable from " << m.entry << ": " << d << "\n";
    if (!a->json.empty())
      WriteFileAtomically(a->json, ToJson(m, o).dump(1) + "\n");
    bool clean = m.collisions.empty() && m.out_of_bounds.empty() && m.door_swings_blocked.empty();
    *exit_code = clean ? kExitOk : kExitUnmet;
  });
}

}  // namespace f2s::cli
