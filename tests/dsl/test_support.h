#pragma once
// Shared helpers of the dsl tests: where the fixtures are, and small rooms
// written as JSON so each test states its geometry next to its numbers.
#include <cstdlib>
#include <string>

#include "dsl/json_view.h"

namespace f2s_test {

using f2s::Json;

// The project root: F2S_SOURCE_DIR (set by f2s_test), else the working
// directory (which f2s_test also sets to the root).
inline std::string SourceDir() {
  const char* d = std::getenv("F2S_SOURCE_DIR");
  return d && *d ? std::string(d) : std::string(".");
}
inline std::string SourcePath(const std::string& rel) { return SourceDir() + "/" + rel; }
inline std::string FixturePath(const std::string& rel) { return SourcePath("tests/fixtures/" + rel); }

// A wall entry: centre (x, z), length, thickness, facing (inward normal).
inline Json Wall(const std::string& name, double x, double z, double length, double thickness, double facing,
                 double height = 2.5) {
  return Json{{"name", name},
              {"location", {x, 0.5 * height, z}},
              {"dimensions", {length, height, thickness}},
              {"facing", facing}};
}

// A rectangular room whose inner faces are x = +-w/2, z = +-d/2, walls of
// thickness t drawn `extra` longer (negative: shorter) than the inner faces.
inline Json RectRoomStructure(double w, double d, double t, double extra = 0.0, double height = 2.5) {
  Json rs = Json::array();
  rs.push_back(Wall("wall_n", 0, -0.5 * d - 0.5 * t, w + extra, t, 180, height));
  rs.push_back(Wall("wall_e", 0.5 * w + 0.5 * t, 0, d + extra, t, 270, height));
  rs.push_back(Wall("wall_s", 0, 0.5 * d + 0.5 * t, w + extra, t, 0, height));
  rs.push_back(Wall("wall_w", -0.5 * w - 0.5 * t, 0, d + extra, t, 90, height));
  return rs;
}

inline Json SceneJson(const Json& structure, const Json& furniture = Json::array()) {
  return Json{{"room_structure", structure}, {"furniture", furniture}};
}

inline Json Item(const std::string& name, double x, double y, double z, double w, double h, double d,
                 double facing = 180) {
  return Json{{"name", name}, {"orientation", "directional"}, {"location", {x, y, z}},
              {"dimensions", {w, h, d}}, {"facing", facing}};
}

// The L-shaped room of the tests: the 4 x 4 square [-2, 2]^2 without its
// south-east quadrant [0, 2]^2, walls 0.1 m thick, one wall per inner edge.
// Floor corners (x, z): (-2,-2) (2,-2) (2,0) (0,0) (0,2) (-2,2); (0,0) is
// the reflex corner; area 16 - 4 = 12.
inline Json LRoomStructure() {
  const double t = 0.1;
  Json rs = Json::array();
  rs.push_back(Wall("wall_n", 0, -2 - 0.5 * t, 4, t, 180));        // z = -2, room to the south
  rs.push_back(Wall("wall_e_upper", 2 + 0.5 * t, -1, 2, t, 270));  // x = 2, z in [-2, 0]
  rs.push_back(Wall("wall_notch_s", 1, 0 + 0.5 * t, 2, t, 0));     // z = 0, x in [0, 2], room to the north
  rs.push_back(Wall("wall_notch_e", 0 + 0.5 * t, 1, 2, t, 270));   // x = 0, z in [0, 2], room to the west
  rs.push_back(Wall("wall_s", -1, 2 + 0.5 * t, 2, t, 0));          // z = 2, x in [-2, 0]
  rs.push_back(Wall("wall_w", -2 - 0.5 * t, 0, 4, t, 90));         // x = -2
  return rs;
}

}  // namespace f2s_test
