// The constraint loader: ParseConstraints on the input, then BindToScene
// against the spare room scene (examples/spare_room/scene.json).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "dsl/constraints_io.h"
#include "dsl/input_error.h"
#include "dsl/json_view.h"
#include "dsl/scene_io.h"

namespace {

const f2s::Scene& SpareRoom() {
  static const f2s::Scene scene = [] {
    const char* env = std::getenv("F2S_FUZZ_SPARE_ROOM");
    std::string path = env && *env ? env : F2S_FUZZ_SPARE_ROOM;
    try {
      return f2s::LoadScene(path);
    } catch (const std::exception& e) {
      std::cerr << "fuzz_constraints: cannot load the spare room scene: " << e.what() << "\n";
      std::abort();
    }
  }();
  return scene;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)SpareRoom();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // The file name sits where the spare room's constraints do, so a
    // relative "scene" key resolves the same way.
    f2s::ConstraintSet set = f2s::ParseConstraints(f2s::ParseJsonText(text, "examples/spare_room/constraints.json"),
                                                   "examples/spare_room/constraints.json");
    f2s::BindToScene(&set, SpareRoom());
  } catch (const f2s::InputError&) {
  }
  return 0;
}
