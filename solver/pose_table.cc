#include "solver/pose_table.h"

#include <algorithm>
#include <cmath>

#include "solver/top_arrangement.h"

namespace f2s {

namespace {
int Root(const Scene& scene, int item) {
  int cur = item;
  for (int guard = 0; guard < 16; ++guard) {
    const Item& it = scene.furniture[cur];
    if (it.placement.kind != PlacementKind::kOn) return cur;
    int p = scene.ItemIndex(it.placement.parent);
    if (p < 0 || p == cur) return cur;
    cur = p;
  }
  return cur;
}
std::array<double, 3> PoseOf(const Item& it) { return {it.location.x(), it.location.z(), FacingToYaw(it.facing)}; }
}  // namespace

std::vector<BoxShape> SupportRelatives(const Scene& scene) {
  std::vector<BoxShape> rel(scene.furniture.size());
  std::vector<int> root(scene.furniture.size());
  for (size_t i = 0; i < scene.furniture.size(); ++i) {
    const Item& it = scene.furniture[i];
    BoxShape s;
    s.hw = 0.5 * it.dimensions.x();
    s.hd = 0.5 * it.dimensions.z();
    int r = Root(scene, int(i));
    if (r != int(i)) {
      const Item& root = scene.furniture[r];
      Pose2<double> rp = PoseFromFacing(root.location.x(), root.location.z(), root.facing);
      Vec2 local = rp.ToLocal(Vec2(it.location.x(), it.location.z()));
      s.ox = local.x();
      s.oz = local.y();
      s.dyaw = FacingToYaw(it.facing) - rp.phi;
    }
    rel[i] = s;
    root[i] = r;
  }
  ArrangeOnTops(scene, root, &rel);
  return rel;
}

void ReattachChildren(Scene* scene, const std::vector<BoxShape>& relatives) {
  for (size_t i = 0; i < scene->furniture.size() && i < relatives.size(); ++i) {
    int r = Root(*scene, int(i));
    if (r == int(i)) continue;
    const Item& root = scene->furniture[r];
    Pose2<double> rp = PoseFromFacing(root.location.x(), root.location.z(), root.facing);
    Vec2 c = rp.ToWorld(relatives[i].ox, relatives[i].oz);
    Item& it = scene->furniture[i];
    it.location.x() = c.x();
    it.location.z() = c.y();
    it.facing = YawToFacing(rp.phi + relatives[i].dyaw);
  }
}

PoseTable::PoseTable(const Scene& scene, const ConstraintSet& set, const std::vector<BoxShape>* relatives)
    : scene_(scene) {
  size_t n = scene.furniture.size();
  root_.resize(n);
  base_slot_.assign(n, -1);
  relative_.resize(n);
  for (size_t i = 0; i < n; ++i) root_[i] = Root(scene, int(i));
  for (size_t i = 0; i < n; ++i) {
    if (root_[i] != int(i)) continue;
    PoseSlot s;
    s.item = int(i);
    s.p = PoseOf(scene.furniture[i]);
    s.fixed = scene.furniture[i].fixed;
    base_slot_[i] = int(slots_.size());
    slots_.push_back(s);
  }
  for (const auto& m : set.modes)
    for (const auto& name : m.moves) {
      int i = scene.ItemIndex(name);
      if (i < 0 || root_[i] != i) continue;
      PoseSlot s;
      s.item = i;
      s.mode = m.id;
      auto p = scene.furniture[i].poses.find(m.id);
      s.p = p != scene.furniture[i].poses.end()
                ? std::array<double, 3>{p->second.location.x(), p->second.location.z(), FacingToYaw(p->second.facing)}
                : PoseOf(scene.furniture[i]);
      s.fixed = scene.furniture[i].fixed;
      mode_slot_[{i, m.id}] = int(slots_.size());
      slots_.push_back(s);
    }
  // on: children keep their pose relative to their support root.
  if (relatives && relatives->size() == n) {
    relative_ = *relatives;
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    const Item& it = scene.furniture[i];
    BoxShape s;
    s.hw = 0.5 * it.dimensions.x();
    s.hd = 0.5 * it.dimensions.z();
    if (root_[i] != int(i)) {
      const Item& r = scene.furniture[root_[i]];
      Pose2<double> rp = PoseFromFacing(r.location.x(), r.location.z(), r.facing);
      Vec2 local = rp.ToLocal(Vec2(it.location.x(), it.location.z()));
      s.ox = local.x();
      s.oz = local.y();
      s.dyaw = FacingToYaw(it.facing) - rp.phi;
    }
    relative_[i] = s;
  }
}

int PoseTable::SlotOf(int item, const Mode& mode) const {
  int r = root_[item];
  auto it = mode_slot_.find({r, mode.id});
  return it != mode_slot_.end() ? it->second : base_slot_[r];
}

BoxShape PoseTable::ShapeOf(int item, const Mode& mode) const {
  BoxShape s = relative_[item];
  const Item& it = scene_.furniture[item];
  auto st = mode.states.find(it.name);
  if (st != mode.states.end()) {
    auto def = it.states.find(st->second);
    if (def != it.states.end()) {
      if (def->second.dimensions) {
        s.hw = 0.5 * def->second.dimensions->x();
        s.hd = 0.5 * def->second.dimensions->z();
      }
      // The state's offset is in the item's own frame.
      double c = std::cos(s.dyaw), sn = std::sin(s.dyaw);
      double ox = def->second.offset.x(), oz = def->second.offset.z();
      s.ox += ox * c + oz * sn;
      s.oz += -ox * sn + oz * c;
    }
  }
  return s;
}

int PoseTable::ZoneSlot(const std::string& zone, const std::string& mode, const Vec2& center, double yaw, double hw,
                        double hd) {
  for (size_t k = 0; k < slots_.size(); ++k)
    if (slots_[k].zone == zone && slots_[k].mode == mode) return int(k);
  PoseSlot s;
  s.zone = zone;
  s.mode = mode;
  s.p = {center.x(), center.y(), yaw};
  s.zone_shape.hw = hw;
  s.zone_shape.hd = hd;
  slots_.push_back(s);
  return int(slots_.size()) - 1;
}

void PoseTable::WriteBack(Scene* scene) const {
  for (const auto& s : slots_) {
    if (s.item < 0) continue;
    Item& it = scene->furniture[s.item];
    double facing = YawToFacing(s.p[2]);
    if (s.mode.empty()) {
      it.location.x() = s.p[0];
      it.location.z() = s.p[1];
      it.facing = facing;
    } else {
      ModePose mp;
      mp.location = Eigen::Vector3d(s.p[0], it.location.y(), s.p[1]);
      mp.facing = facing;
      it.poses[s.mode] = mp;
    }
  }
  for (size_t i = 0; i < scene->furniture.size(); ++i) {
    if (root_[i] == int(i)) continue;
    const Item& r = scene->furniture[root_[i]];
    Pose2<double> rp = PoseFromFacing(r.location.x(), r.location.z(), r.facing);
    Vec2 c = rp.ToWorld(relative_[i].ox, relative_[i].oz);
    Item& it = scene->furniture[i];
    it.location.x() = c.x();
    it.location.z() = c.y();
    it.facing = YawToFacing(rp.phi + relative_[i].dyaw);
  }
}

void PoseTable::ReadFrom(const Scene& scene) {
  for (auto& s : slots_) {
    if (s.item < 0) continue;
    const Item& it = scene.furniture[s.item];
    if (s.mode.empty()) {
      s.p = PoseOf(it);
    } else {
      auto p = it.poses.find(s.mode);
      if (p != it.poses.end()) s.p = {p->second.location.x(), p->second.location.z(), FacingToYaw(p->second.facing)};
    }
  }
}

}  // namespace f2s
