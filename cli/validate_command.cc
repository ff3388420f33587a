// f2s validate SCENE [CONSTRAINTS]: loads both, reports every error or a
// summary of what was understood.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/commands.h"
#include "cli/scene_inputs.h"
#include "dsl/constraint_kinds.h"

namespace f2s::cli {

namespace {

std::string Fmt(double v, int prec = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(prec) << v;
  return s.str();
}

void PrintSummary(const Inputs& in, std::ostream& out) {
  const RoomModel& room = in.room;
  Vec2 lo, hi;
  room.floor.BoundingBox(&lo, &hi);
  out << "scene " << in.scene_path << "\n";
  out << "  floor: " << room.shape << ", " << room.floor.size() << " vertices, area " << Fmt(room.floor.Area())
      << " m2, bounding box " << Fmt(hi.x() - lo.x()) << " x " << Fmt(hi.y() - lo.y()) << " m, ceiling "
      << Fmt(room.ceiling_height) << " m\n";
  out << "  walls: " << room.walls.size() << "; openings:";
  if (room.openings.empty()) out << " none";
  for (const auto& o : room.openings) {
    out << " " << o.name << " (" << (o.kind == OpeningKind::kDoor ? "door" : o.kind == OpeningKind::kWindow ? "window" : "opening")
        << " on " << room.walls[o.wall].name << ", " << Fmt(o.width) << " m";
    if (o.kind == OpeningKind::kDoor) out << ", swing " << ToString(o.swing) << ", hinge " << ToString(o.hinge);
    if (o.main) out << ", main entry";
    if (o.kind == OpeningKind::kWindow) out << ", sill " << Fmt(o.sill());
    out << ")";
  }
  out << "\n";
  if (!room.heat_sources.empty()) {
    out << "  heat sources:";
    for (const auto& h : room.heat_sources) out << " " << h.name << (h.vent ? " (vent)" : " (radiator)");
    out << "\n";
  }
  std::map<std::string, std::vector<std::string>> by_placement;
  for (const auto& it : in.scene.furniture)
    by_placement[it.placement.kind == PlacementKind::kOn ? "on" : it.placement.ToString()].push_back(
        it.name + (it.fixed ? " [fixed]" : "") + (it.placement.kind == PlacementKind::kOn ? " on " + it.placement.parent : ""));
  out << "  items: " << in.scene.furniture.size() << "\n";
  for (const auto& [p, names] : by_placement) {
    out << "    " << p << " (" << names.size() << "):";
    for (const auto& n : names) out << " " << n;
    out << "\n";
  }
  if (!in.constraints) return;
  const ConstraintSet& cs = *in.constraints;
  out << "constraints " << cs.file << "\n";
  out << "  personas: " << (cs.personas.empty() ? "none (the default adult applies)" : "") << "\n";
  for (const auto& p : cs.personas) {
    out << "    " << p.id << " (" << p.body << ", mobility " << p.mobility;
    if (p.height_m > 0) out << ", " << Fmt(p.height_m) << " m";
    out << "):";
    for (const auto& info : PersonaParameters()) {
      const ParamValue& v = p.params.at(info.name);
      out << " " << info.name << "=" << (v.is_range ? "[" + Fmt(v.lo, 3) + ", " + Fmt(v.hi, 3) + "]" : Fmt(v.lo, 3));
    }
    out << "\n";
  }
  out << "  modes:";
  for (const auto& m : cs.modes) {
    out << " " << m.id;
    if (m.implicit) out << " (implicit)";
    if (!m.states.empty() || !m.moves.empty()) {
      out << " (";
      bool first = true;
      for (const auto& [item, st] : m.states) { out << (first ? "" : ", ") << item << "=" << st; first = false; }
      for (const auto& mv : m.moves) { out << (first ? "" : ", ") << "moves " << mv; first = false; }
      out << ")";
    }
  }
  out << "\n  activities: " << cs.activities.size() << ", clusters: " << cs.clusters.size() << ", zones: " << cs.zones.size()
      << "\n";
  std::map<int, int> per_tier;
  std::map<std::string, int> per_criterion;
  std::map<std::string, int> per_class;
  for (const auto& c : cs.constraints) {
    per_tier[c.tier]++;
    per_criterion[c.criterion]++;
    const KindSpec* k = FindKind(c.kind);
    per_class[k->cls == KindClass::kNumeric ? "numeric" : k->cls == KindClass::kCheckOnly ? "check-only" : "judged"]++;
  }
  out << "  constraints: " << cs.constraints.size() << " (";
  bool first = true;
  for (const auto& [k, n] : per_class) { out << (first ? "" : ", ") << n << " " << k; first = false; }
  out << ")\n  per tier:";
  for (int t = 1; t <= 6; ++t) out << " T" << t << "=" << (per_tier.count(t) ? per_tier[t] : 0);
  out << "\n  per criterion:";
  for (const auto& c : Criteria())
    if (per_criterion.count(c)) out << " " << c << "=" << per_criterion[c];
  out << "\n";
}

}  // namespace

void RegisterValidate(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("validate", "Load a scene (and constraints) and print a summary or the errors");
  auto scene = std::make_shared<std::string>();
  auto constraints = std::make_shared<std::string>();
  cmd->add_option("scene", *scene, "scene file (the layout DSL), or a constraint file that names its scene")->required();
  cmd->add_option("constraints", *constraints, "constraint file (function2scene/constraints@1)");
  cmd->callback([=]() {
    Inputs in = LoadInputs(*scene, *constraints, /*implicit=*/false);
    PrintSummary(in, std::cout);
    std::cout << "ok\n";
    *exit_code = kExitOk;
  });
}

}  // namespace f2s::cli
