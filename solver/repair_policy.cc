#include "solver/repair_policy.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "checks/check_util.h"
#include "checks/layout.h"

namespace f2s {

const char* ToString(AttemptOutcome o) {
  switch (o) {
    case AttemptOutcome::kRepaired: return "repaired";
    case AttemptOutcome::kKept: return "kept";
    case AttemptOutcome::kWorse: return "undone_worse";
    case AttemptOutcome::kBroke: return "undone_broke_higher_priority";
    case AttemptOutcome::kRejected: return "rejected";
  }
  return "?";
}

Json ToJson(const RepairMove& m) {
  Json j = {{"item", m.item}, {"dx", m.dx}, {"dz", m.dz}, {"rotate_deg", m.rotate_deg}};
  if (m.dy != 0) j["dy"] = m.dy;
  if (!m.group.empty()) j["group"] = m.group;
  if (!m.mode.empty()) j["mode"] = m.mode;
  if (!m.description.empty()) j["description"] = m.description;
  if (!m.invalid.empty()) j["invalid"] = m.invalid;
  return j;
}

namespace {

bool Finite(double v) { return std::isfinite(v); }

// Which pose of item `i` a move in `mode` edits: its own pose in that mode
// when the mode moves it (and the pose exists), else the shared one.
bool UsesModePose(const Item& it, const Mode* mode) {
  return mode && ModeMovesItem(*mode, it.name) && it.poses.count(mode->id);
}

struct PoseRef {
  Eigen::Vector3d* location;
  double* facing;
};
PoseRef Ref(Item* it, const Mode* mode) {
  if (UsesModePose(*it, mode)) {
    ModePose& p = it->poses.at(mode->id);
    return {&p.location, &p.facing};
  }
  return {&it->location, &it->facing};
}

void MarkChanged(const Item& it, const Mode* mode, const ConstraintSet& set, std::set<std::string>* changed) {
  if (UsesModePose(it, mode)) {
    changed->insert(mode->id);
    return;
  }
  // The shared pose shows in every mode that does not give the item its own.
  for (const auto& m : set.modes)
    if (!(ModeMovesItem(m, it.name) && it.poses.count(m.id))) changed->insert(m.id);
}

// Moves the on: children of `parent` (recursively) with it, from the old
// pose to the new one.
void CarryChildren(Scene* scene, const ConstraintSet& set, const Mode* mode, const std::string& parent,
                   const Pose2<double>& before, const Pose2<double>& after, double dy, double dfacing,
                   std::set<std::string>* changed, int depth = 0) {
  if (depth > 16) return;
  for (auto& child : scene->furniture) {
    if (child.placement.kind != PlacementKind::kOn || child.placement.parent != parent) continue;
    PoseRef r = Ref(&child, mode);
    Pose2<double> cb = PoseFromFacing(r.location->x(), r.location->z(), *r.facing);
    Vec2 local = before.ToLocal(Vec2(r.location->x(), r.location->z()));
    Vec2 c = after.ToWorld(local.x(), local.y());
    r.location->x() = c.x();
    r.location->z() = c.y();
    r.location->y() += dy;
    *r.facing = NormalizeBearing(*r.facing + dfacing);
    Pose2<double> ca = PoseFromFacing(r.location->x(), r.location->z(), *r.facing);
    MarkChanged(child, mode, set, changed);
    CarryChildren(scene, set, mode, child.name, cb, ca, dy, dfacing, changed, depth + 1);
  }
}

void MoveOne(Scene* scene, const ConstraintSet& set, const Mode* mode, int index, double dx, double dy, double dz,
             double rotate, std::set<std::string>* changed) {
  Item& it = scene->furniture[index];
  PoseRef r = Ref(&it, mode);
  Pose2<double> before = PoseFromFacing(r.location->x(), r.location->z(), *r.facing);
  r.location->x() += dx;
  r.location->y() += dy;
  r.location->z() += dz;
  // Facings are written as whole degrees; keep sub-degree turns exact in memory.
  *r.facing = NormalizeBearing(*r.facing + rotate);
  Pose2<double> after = PoseFromFacing(r.location->x(), r.location->z(), *r.facing);
  MarkChanged(it, mode, set, changed);
  CarryChildren(scene, set, mode, it.name, before, after, dy, rotate, changed);
}

}  // namespace

std::string ValidateMove(const RepairMove& move, const Scene& scene, const ConstraintSet& set, const MoveLimits& limits) {
  if (!move.invalid.empty()) return move.invalid;
  if (move.item.empty()) return "the move names no item";
  const Item* it = scene.FindItem(move.item);
  if (!it) return "unknown item '" + move.item + "'";
  if (it->fixed) return "item '" + move.item + "' is fixed";
  for (double v : {move.dx, move.dy, move.dz, move.rotate_deg})
    if (!Finite(v)) return "a non-finite number in the move of '" + move.item + "'";
  double step = std::max({std::fabs(move.dx), std::fabs(move.dy), std::fabs(move.dz)});
  if (step > limits.max_step_m + 1e-9)
    return "a step of " + Fmt(step, 3) + " m exceeds the bound of " + Fmt(limits.max_step_m, 3) + " m";
  if (std::fabs(move.rotate_deg) > limits.max_rotate_deg + 1e-9)
    return "a turn of " + Fmt(move.rotate_deg, 1) + " deg exceeds the bound of " + Fmt(limits.max_rotate_deg, 1) + " deg";
  if (step < 1e-6 && std::fabs(move.rotate_deg) < 1e-6) return "the move changes nothing";
  for (const auto& g : move.group) {
    const Item* gi = scene.FindItem(g);
    if (!gi) return "unknown group item '" + g + "'";
    if (gi->fixed) return "group item '" + g + "' is fixed";
  }
  if (!move.mode.empty() && !set.FindMode(move.mode)) return "unknown mode '" + move.mode + "'";
  return "";
}

std::vector<std::string> ApplyMove(const RepairMove& move, Scene* scene, const ConstraintSet& set) {
  const Mode* mode = move.mode.empty() ? nullptr : set.FindMode(move.mode);
  std::set<std::string> changed;
  int i = scene->ItemIndex(move.item);
  if (i < 0) return {};
  MoveOne(scene, set, mode, i, move.dx, move.dy, move.dz, move.rotate_deg, &changed);
  for (const auto& g : move.group) {
    int j = scene->ItemIndex(g);
    if (j < 0 || j == i) continue;
    // A group member standing on another moved item already rode along.
    const Item& gj = scene->furniture[j];
    if (gj.placement.kind == PlacementKind::kOn) continue;
    MoveOne(scene, set, mode, j, move.dx, 0.0, move.dz, 0.0, &changed);
  }
  std::vector<std::string> out;
  for (const auto& m : set.modes)
    if (changed.count(m.id)) out.push_back(m.id);
  return out;
}

std::string DesignStandardsText(const DesignStandards& s) {
  std::ostringstream o;
  o << "Design standards (Panero & Zelnik, as the Function2Scene paper uses them): a primary circulation path at least "
    << Fmt(s.circulation_m, 3) << " m (36 in) wide; door swings kept clear; beside a bed " << Fmt(s.bed_side_min_m, 2)
    << "-" << Fmt(s.bed_side_max_m, 2) << " m (2 ft 0 in - 3 ft 0 in) of side clearance; at least "
    << Fmt(s.behind_diners_m, 3) << " m (3 ft 4 in) behind seated diners; conversation groups within "
    << Fmt(s.conversation_max_m, 3) << " m (8 ft) of each other.";
  return o.str();
}

}  // namespace f2s
