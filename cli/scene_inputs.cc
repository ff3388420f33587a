#include "cli/scene_inputs.h"

#include <iostream>

#include "dsl/constraints_io.h"
#include "dsl/implicit_constraints.h"
#include "dsl/scene_io.h"

namespace f2s::cli {

Inputs LoadInputs(const std::string& scene_path, const std::string& constraints_path, bool implicit) {
  Inputs in;
  in.scene_path = scene_path;
  in.scene = LoadScene(scene_path);
  in.room = BuildRoom(in.scene, scene_path);
  if (!constraints_path.empty()) {
    in.constraints = LoadConstraints(constraints_path);
    for (const auto& w : in.constraints->warnings) std::cerr << "f2s: warning: " << w << "\n";
    BindToScene(&*in.constraints, in.scene);
    if (implicit) AddImplicitConstraints(&*in.constraints);
  }
  return in;
}

}  // namespace f2s::cli
