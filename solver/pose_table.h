#pragma once
// The solver's variables: one [x, z, yaw] block per movable item, one more
// per mode for items that mode `moves`, one per (zone, mode) for the
// auxiliary free rectangle of zone_free. `on:` items ride on their parent's
// block with a fixed relative transform; `fixed` items are held constant.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "costs/box_shape.h"
#include "dsl/constraints.h"
#include "dsl/scene.h"

namespace f2s {

struct PoseSlot {
  int item = -1;             // -1 for a zone rectangle
  std::string mode;          // "" for the pose shared by every mode
  std::string zone;          // zone rectangles
  std::array<double, 3> p{};  // x, z, yaw
  bool fixed = false;
  BoxShape zone_shape;       // zone rectangles
};

// Where every `on:` item sits on its support root (its local offset and yaw
// there), taken once from the input and mended by ArrangeOnTops
// (solver/top_arrangement.h): inside its parent's top, clear of the items
// beside it. Discrete moves and restarts move roots;
// ReattachChildren puts the children back where they belong.
std::vector<BoxShape> SupportRelatives(const Scene& scene);
void ReattachChildren(Scene* scene, const std::vector<BoxShape>& relatives);

class PoseTable {
 public:
  PoseTable(const Scene& scene, const ConstraintSet& set, const std::vector<BoxShape>* relatives = nullptr);

  // The block an item's footprint hangs off in `mode` (its parent's for on: items).
  int SlotOf(int item, const Mode& mode) const;
  // The footprint relative to that block, with the mode's state applied.
  BoxShape ShapeOf(int item, const Mode& mode) const;
  // Adds (or finds) the zone rectangle block for (zone, mode).
  int ZoneSlot(const std::string& zone, const std::string& mode, const Vec2& center, double yaw, double hw, double hd);

  // Writes every block back to the scene (poses, per-mode poses, on: children).
  void WriteBack(Scene* scene) const;
  // Reads the scene's current poses into the blocks (after a discrete move).
  void ReadFrom(const Scene& scene);

  std::vector<PoseSlot>& slots() { return slots_; }
  const std::vector<PoseSlot>& slots() const { return slots_; }
  int RootOf(int item) const { return root_[item]; }

 private:
  const Scene& scene_;
  std::vector<PoseSlot> slots_;
  std::vector<int> root_;                         // support root per item
  std::vector<int> base_slot_;                    // per root item
  std::map<std::pair<int, std::string>, int> mode_slot_;
  std::vector<BoxShape> relative_;                // on: items relative to their root
};

}  // namespace f2s
