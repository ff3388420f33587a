#pragma once
// Room description -> room structure -> first furniture draft, after the
// paper's initialization (appendix "Implementation Details"):
//
//  1. Shape: rectangle, or L-shape when the description has a recess cue
//     ("alcove", "nook", "missing corner", "L-shaped", two zones at right
//     angles); decided here in C++ from those phrases, not by the model.
//  2. Shell: the model reads the dimensions (and, for an L, which corner is
//     missing and how big it is); C++ builds the walls (4 or 6, inner faces
//     on the floor outline, holes empty), floor and ceiling. Coordinates are
//     computed, never asked for: models get wall frames wrong, and the shell
//     is fully determined by a few numbers.
//  3. Openings: the model chooses doors, windows (and radiators, vents): which
//     wall, where along it (a world coordinate), a size preset or a size;
//     C++ writes each entry and its matching wall hole in the wall's frame,
//     then validates the geometry (within the wall's inner face, no overlaps,
//     the 0.2 m header clearance, doors from the floor) and sends the errors
//     back for one repair round.
//  4. Human verification: the shell and the structure are written as
//     separate files; with `pause` the pipeline stops there, and resumes from
//     the (possibly edited, re-validated) structure file.
//  5. Furniture draft: the model adds a `furniture` array to the verified
//     structure (which it may not change), one-shot with the spare room and
//     with zone checklists; with a constraint file, its item names must all
//     exist (BindToScene). The draft is a starting point for the solver.
#include <optional>
#include <string>
#include <vector>

#include "dsl/constraints.h"
#include "dsl/scene.h"
#include "llm/ask.h"
#include "llm/client.h"

namespace f2s::llm {

enum class RoomShape { kRectangle, kLShape };
const char* ToString(RoomShape s);

struct ShapeCue {
  RoomShape shape = RoomShape::kRectangle;
  std::string cue;  // the phrase that decided it; empty for the default
};
ShapeCue ClassifyRoomShape(const std::string& description);

struct ShellParams {
  RoomShape shape = RoomShape::kRectangle;
  double width_m = 0;   // east-west extent (X) of the bounding box, inner faces
  double depth_m = 0;   // north-south extent (Z)
  double height_m = 2.5;
  double wall_thickness_m = 0.1;
  // L-shape: the corner of the bounding box that is missing ("ne", "nw",
  // "se", "sw") and the size of the missing rectangle.
  std::string cut_corner;
  double cut_width_m = 0, cut_depth_m = 0;
};
std::vector<std::string> ValidateShellParams(const ShellParams& p);
// The shell as a scene (room_structure, empty furniture). Walls are named
// wall_n, wall_e, wall_s, wall_w after the side of the room they bound; an
// L's two recess walls are wall_<side>2. Throws InputError for bad params.
Json BuildShell(const ShellParams& p);

struct OpeningPreset {
  std::string name;
  std::string kind;  // door, window
  double width_m, height_m;
};
// Doors: single 0.9 x 2.1, double 1.5 x 2.1. Windows: standard 1.2 x 1.2,
// large 1.6 x 1.4, wide 2.0 x 1.5, panoramic 3.0 x 1.8 (larger by default,
// as the paper prefers, to avoid a cramped feel).
const std::vector<OpeningPreset>& OpeningPresets();
const OpeningPreset* FindPreset(const std::string& kind, const std::string& name);
constexpr double kHeaderClearanceM = 0.2;
constexpr double kDefaultSillM = 0.9;

struct OpeningSpec {
  std::string name;
  std::string type = "door";  // door, window, opening (a threshold without a leaf)
  std::string wall;
  double along = 0;             // world X on north/south walls, Z on east/west walls
  std::string preset;           // empty: width/height must be given
  double width_m = 0, height_m = 0;
  std::optional<double> sill_m; // windows; default 0.9 m, lowered to keep the header
  std::string swing, hinge;     // doors
  bool main = false;
};
struct FixtureSpec {
  std::string name;
  std::string type = "radiator";  // radiator, vent
  std::string wall;
  double along = 0;
  double width_m = 1.0, height_m = 0.6;
  double bottom_m = 0.1;
};
// Parses the openings step's answer ({"openings": [...], "fixtures": [...]});
// errors name the entry.
std::vector<std::string> ParseOpeningSpecs(const Json& j, std::vector<OpeningSpec>* openings,
                                           std::vector<FixtureSpec>* fixtures);
// Writes the entries and their holes into a copy of `shell`. Returns errors
// (unknown wall, unknown preset, geometry); empty when `*structure` is set.
std::vector<std::string> PlaceOpenings(const Json& shell, const std::vector<OpeningSpec>& openings,
                                       const std::vector<FixtureSpec>& fixtures, Json* structure);

// Geometry rules for openings, for generated and for hand-edited structures:
// each door, window and hole lies within its wall's inner face (between the
// room's corners), openings on a wall do not overlap, every opening keeps
// kHeaderClearanceM below the wall top (the paper states it for windows; a
// door needs its lintel too), doors and thresholds start at the floor,
// windows above it, every door/window entry has its matching hole, and the
// room has a door. Empty when valid.
std::vector<std::string> ValidateOpeningGeometry(const Scene& scene, const std::string& label);

// The openings step's one-shot answer: the spare room's doors, windows and
// radiator (examples/spare_room/scene.json), in the answer format.
Json SpareRoomOpeningsExample();

// The walls as the openings prompt describes them.
std::string WallTable(const Scene& shell);

struct RoomOptions {
  std::optional<RoomShape> shape;  // default: ClassifyRoomShape
  // The scene to write; the shell and the structure go beside it as
  // <stem>.shell.json and <stem>.structure.json.
  std::string output_path;
  bool pause = false;         // stop after writing the structure
  std::string resume_from;    // a reviewed structure file: skip steps 1-3
  std::string constraints_path;  // optional: item names (and the parsed description)
  std::string example_dir;    // one-shot example (default examples/spare_room)
  int repair_rounds = 1;
};

struct RoomResult {
  ShapeCue shape;
  ShellParams shell;
  std::string shell_path, structure_path, scene_path;  // files written
  bool paused = false;
  Json scene;  // the structure when paused, else the scene with furniture
  int furniture_items = 0;
};

// The LLM steps, one call each (plus repair rounds). Raw answers of failed
// steps are saved to `raw_answer_path` when given.
ShellParams GenerateShellParams(LlmClient& client, const std::string& description, RoomShape shape,
                                const std::string& raw_answer_path = "", int repair_rounds = 1);
Json GenerateStructure(LlmClient& client, const std::string& description, const Json& shell,
                       const std::string& raw_answer_path = "", int repair_rounds = 1, const std::string& example_dir = "");
// Returns the scene: `structure` unchanged plus the drafted furniture.
Json DraftFurniture(LlmClient& client, const std::string& description, const Json& structure,
                    const ConstraintSet* constraints, const std::string& example_dir,
                    const std::string& raw_answer_path = "", int repair_rounds = 1);

// The whole step with the verification pause; files are written whole or not at all.
RoomResult RunRoomPipeline(LlmClient& client, const std::string& description, const RoomOptions& options);

}  // namespace f2s::llm
