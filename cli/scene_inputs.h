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

// `constraints_path` may be empty. A scene path that ends in
// "constraints.json"-style content is not guessed: the first positional
// argument is always the scene.
// With `implicit`, T1 constraints the file leaves out are added
// (dsl/implicit_constraints.h).
Inputs LoadInputs(const std::string& scene_path, const std::string& constraints_path, bool implicit = true);

}  // namespace f2s::cli
