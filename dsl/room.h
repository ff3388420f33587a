#pragma once
// Geometry derived from a scene's room structure: the floor polygon from the
// walls' inner faces, the walls as segments, the openings each on its wall
// (doors with hinge and swing), heat sources. Built once per scene.
#include <algorithm>
#include <string>
#include <vector>

#include "dsl/scene.h"
#include "geometry/polygon.h"

namespace f2s {

struct WallInfo {
  std::string name;
  int element = -1;          // index into Scene::structure
  Vec2 start, end;           // inner face, from the -u end to the +u end
  Vec2 inner_center;         // wall centre moved to the inner face
  Vec2 normal;               // inward unit normal
  Vec2 u_axis;               // unit +u (the wall's local +X)
  double length = 0, thickness = 0, bottom = 0, top = 0;
  double facing = 0;
};

enum class OpeningKind { kDoor, kWindow, kOpening };

struct Opening {
  std::string name;
  OpeningKind kind = OpeningKind::kDoor;
  int wall = -1;             // index into RoomModel::walls
  double u = 0;              // centre along the wall, from the wall centre
  double width = 0, bottom = 0, top = 0;
  DoorSwing swing = DoorSwing::kIn;
  Hinge hinge = Hinge::kLeft;
  bool main = false;
  bool from_hole_only = false;  // synthesized from a wall hole with no entry

  double sill() const { return bottom; }
};

struct HeatSource {
  std::string name;
  bool vent = false;         // vents blow; radiators also obstruct low
  Box footprint;
  double bottom = 0, top = 0;
  // A radiator is solid: it overlaps, in height, an item spanning
  // [lo, hi] by more than `tol` (vents are openings, never in the way).
  bool SolidAcross(double lo, double hi, double tol = 1e-4) const {
    return !vent && std::min(hi, top) - std::max(lo, bottom) > tol;
  }
};

struct RoomModel {
  Polygon floor;
  std::vector<WallInfo> walls;
  std::vector<Opening> openings;
  std::vector<HeatSource> heat_sources;
  double ceiling_height = 2.4;
  std::string shape;  // "rectangle", "L-shape", "polygon"

  const Opening* FindOpening(const std::string& name) const;
  // The way people come in: the door or open threshold marked main, else
  // the first door, else the first threshold; null when the room has none.
  const Opening* Entry() const;
  // Geometry of an opening on the floor plane.
  Vec2 OpeningCenter(const Opening& o) const;                 // on the inner face
  Vec2 OpeningJamb(const Opening& o, bool plus_u) const;      // inner-face jamb point
  Vec2 ApproachPoint(const Opening& o, double depth = 0.5) const;
  // The box on the room side of an opening: `depth` deep, `width` wide,
  // centred on it and flush with the inner face.
  Box OpeningFrontBox(const Opening& o, double depth, double width) const;
  // The in-swinging leaf's quarter disc as a polygon (hinge first); empty
  // for doors that sweep nothing inside.
  std::vector<Vec2> SwingSector(const Opening& o, int arc_segments = 16) const;
  Vec2 HingePoint(const Opening& o) const;
  // Index of the wall nearest a floor point (by inner-face segment).
  int NearestWall(const Vec2& p, double* distance = nullptr) const;
  // How far a radiator on wall `w` stands out behind the back of `box`
  // (the side at back_sign -1 back, +1 front) where it meets the item's
  // height range [bottom, top]; 0 without one. Against such a radiator an
  // item is against the wall (docs/format.md, `against_wall`).
  double RadiatorSetback(const WallInfo& w, const Box& box, double back_sign, double bottom, double top) const;
};

// Throws InputError (with `file`) for structure that cannot make a room.
RoomModel BuildRoom(const Scene& scene, const std::string& file);
// Fills in placements that the file leaves out (bottom at 0 -> floor, ...).
void InferPlacements(Scene* scene, const RoomModel& room, const std::string& file);
// Parents of `on:` exist, items fit the room, states are sane.
void ValidateItemsAgainstRoom(const Scene& scene, const RoomModel& room, const std::string& file);

}  // namespace f2s
