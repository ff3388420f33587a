#pragma once
// Synthetic cases for benchmarks and tests: a room sized for N items (floor
// area 2.5-3x their total footprint; a rectangle or an L-shape), its doors,
// windows and heat sources, a random overlapping draft layout of N items
// drawn in functional groups (lounge, dining, work, sleep, storage, decor,
// wall pieces), and a constraint file of the same mix of kinds as the
// bundled examples (inside_room, no_overlap, door_swing_clear, paths from the
// door, clearance fronts, against_wall for storage, facing/near pairs, ...).
//
// Deterministic: the same options give the same bytes on every platform.
// Only std::mt19937's raw output is used (its sequence is fixed by the
// standard); every distribution is derived from it here, never through
// <random>'s distributions, whose algorithms are left to the library.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace f2s {

struct GenerateOptions {
  int items = 10;              // N, at least 1
  std::uint32_t seed = 1;
  std::string shape = "rect";  // "rect" or "L"
};

struct GeneratedCase {
  nlohmann::ordered_json scene;        // the scene file
  nlohmann::ordered_json constraints;  // the constraint file; "scene": "scene.json"
  double floor_area = 0;               // m2 of the floor polygon
  double footprint = 0;                // m2: floor items except rugs
};

// Throws std::invalid_argument for options out of range.
GeneratedCase GenerateRoom(const GenerateOptions& options);

// The two files as written: pretty-printed JSON with a final newline.
std::string SceneText(const GeneratedCase& c);
std::string ConstraintsText(const GeneratedCase& c);

// Writes dir/scene.json and dir/constraints.json (each atomically), creating
// `dir` if needed. Throws InputError when the files cannot be written.
void WriteGeneratedCase(const GeneratedCase& c, const std::string& dir);

}  // namespace f2s
