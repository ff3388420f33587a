#include "cli/scene_inputs.h"

#include <iostream>

#include "dsl/constraints_io.h"
#include "dsl/implicit_constraints.h"
#include "dsl/input_error.h"
#include "dsl/json_view.h"
#include "dsl/scene_io.h"

namespace f2s::cli {

namespace {

// What a constraint file has and a scene lacks.
bool IsConstraintJson(const Json& j) {
  if (!j.is_object()) return false;
  if (j.contains("format") && j["format"].is_string())
    return j["format"].get<std::string>().rfind("function2scene/constraints", 0) == 0;
  return j.contains("constraints") && !j.contains("room_structure");
}

}  // namespace

Inputs LoadInputs(std::string& scene_path, std::string& constraints_path, bool implicit, bool require_constraints) {
  // The first file is read once: as the scene, or as a lone constraint file.
  std::optional<Json> first = ReadJsonFile(scene_path);
  std::optional<ConstraintSet> constraints;
  if (constraints_path.empty() && IsConstraintJson(*first)) {
    constraints = ParseConstraints(*first, scene_path);
    if (!constraints->scene_path)
      throw InputError(scene_path, "/scene",
                       "this constraint file names no \"scene\": give the scene first (SCENE CONSTRAINTS), or add "
                       "\"scene\": \"<path relative to this file>\"");
    constraints_path = scene_path;
    scene_path = *constraints->scene_path;
    first.reset();
  }
  if (require_constraints && constraints_path.empty())
    throw InputError(scene_path, "", "no constraint file: give one after the scene (SCENE CONSTRAINTS), or give "
                                     "alone a constraint file that names its scene");
  Inputs in;
  in.scene_path = scene_path;
  in.scene = first ? SceneFromJson(*first, scene_path) : LoadScene(scene_path);
  in.room = BuildRoom(in.scene, scene_path);
  if (!constraints_path.empty()) {
    in.constraints = constraints ? std::move(constraints) : LoadConstraints(constraints_path);
    for (const auto& w : in.constraints->warnings) std::cerr << "f2s: warning: " << w << "\n";
    BindToScene(&*in.constraints, in.scene);
    if (implicit) AddImplicitConstraints(&*in.constraints);
  }
  return in;
}

}  // namespace f2s::cli
