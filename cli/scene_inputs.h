#pragma once
// Loading the (scene, constraints) pair every command takes: the scene from
// the command line or from the constraint file's "scene" key, both
// validated and bound together.
#include <optional>
#include <string>

#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"

namespace f2s::cli {

struct Inputs {
  std::string scene_path;
  Scene scene;
  RoomModel room;
  std::optional<ConstraintSet> constraints;
};

// The command line's two positionals, SCENE [CONSTRAINTS]. A lone first
// argument that is a constraint file (its "format" is
// function2scene/constraints@…, or it holds "constraints" and no
// "room_structure") stands for both: the spec lets the file name its scene,
// and `f2s check constraints.json` should not answer "missing
// room_structure". Both paths are rewritten to what was loaded, so reports
// name the real files. With `require_constraints`, no constraint file at
// all is an error.
// With `implicit`, T1 constraints the file leaves out are added
// (dsl/implicit_constraints.h).
Inputs LoadInputs(std::string& scene_path, std::string& constraints_path, bool implicit = true,
                  bool require_constraints = false);

}  // namespace f2s::cli
