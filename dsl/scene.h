#pragma once
// The scene file: the paper's layout DSL (`room_structure` + `furniture`)
// with the optional additions of ../shared/spec/scene.md. Types only; see
// scene_io.h to read and write them and room.h for the derived geometry.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace f2s {

enum class StructureKind { kWall, kFloor, kCeiling, kDoor, kWindow, kOpening, kVent, kRadiator };
enum class DoorSwing { kIn, kOut, kSliding, kNone };
enum class Hinge { kLeft, kRight };
enum class Orientation { kDirectional, kAxial, kSymmetric };
enum class PlacementKind { kFloor, kWall, kCeiling, kOn };

const char* ToString(StructureKind k);
const char* ToString(DoorSwing s);
const char* ToString(Hinge h);
const char* ToString(Orientation o);

// A hole in a wall, in the wall's surface frame: centre (u, v) relative to
// the wall centre (+u to the right of a person inside facing the wall, +v up).
struct WallHole {
  double u = 0, v = 0, width = 0, height = 0;
  nlohmann::json extra = nlohmann::json::object();  // unknown keys, kept for round trips
};

struct StructureElement {
  std::string name;
  StructureKind kind = StructureKind::kWall;
  bool kind_explicit = false;  // `type` was given (written back only then)
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  Eigen::Vector3d dimensions = Eigen::Vector3d::Zero();
  std::optional<double> facing;  // bearing; walls: inward normal
  std::optional<std::string> color;
  std::vector<WallHole> holes;
  bool has_holes_key = false;
  // A floor or ceiling's location and dimensions are optional; written back
  // when the file gave them (a reader of the paper's files expects them).
  bool has_location_key = false, has_dimensions_key = false;
  // Doors.
  std::optional<DoorSwing> swing;
  std::optional<Hinge> hinge;
  std::optional<bool> main;
  // Floor.
  std::optional<std::vector<Eigen::Vector2d>> polygon;
  nlohmann::json extra = nlohmann::json::object();

  DoorSwing EffectiveSwing() const { return swing.value_or(DoorSwing::kIn); }
  Hinge EffectiveHinge() const { return hinge.value_or(Hinge::kLeft); }
};

struct Placement {
  PlacementKind kind = PlacementKind::kFloor;
  std::string parent;  // for kOn
  std::string ToString() const;
};

// Alternative geometry of an item in a named state (a deployed sofa bed).
struct ItemState {
  std::optional<Eigen::Vector3d> dimensions;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // item-local frame
  bool has_offset_key = false;  // written back when given, zero or not
  nlohmann::json extra = nlohmann::json::object();
};

// A pose of its own for an item in one mode (items a mode `moves`).
struct ModePose {
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  double facing = 180;
};

struct Item {
  std::string name;
  Orientation orientation = Orientation::kDirectional;
  bool orientation_given = false;
  Eigen::Vector3d location = Eigen::Vector3d::Zero();
  Eigen::Vector3d dimensions = Eigen::Vector3d::Ones();  // width, height, depth
  double facing = 180;
  std::optional<std::string> color;
  std::string category;  // given or inferred from the name
  bool category_given = false;
  Placement placement;
  bool placement_given = false;
  bool fixed = false;
  std::map<std::string, ItemState> states;
  std::map<std::string, ModePose> poses;
  nlohmann::json extra = nlohmann::json::object();

  double bottom() const { return location.y() - 0.5 * dimensions.y(); }
  double top() const { return location.y() + 0.5 * dimensions.y(); }
};

struct Scene {
  std::optional<std::string> description;
  std::vector<StructureElement> structure;
  std::vector<Item> furniture;
  nlohmann::json zones;                              // solved zone rectangles, if any
  nlohmann::json extra = nlohmann::json::object();   // e.g. the paper's `_convention`

  const Item* FindItem(const std::string& name) const;
  Item* FindItem(const std::string& name);
  int ItemIndex(const std::string& name) const;  // -1 when absent
  const StructureElement* FindStructure(const std::string& name) const;
};

// Category from a name: `office_chair` -> `chair`, `sofa_bed` -> `sofa`.
std::string InferCategory(const std::string& name);

}  // namespace f2s
