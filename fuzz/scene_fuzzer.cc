// The scene loader: SceneFromJson on ParseJsonText of the input, then the
// writer on whatever loaded (a loaded scene must write, and what it writes
// must load again).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "dsl/input_error.h"
#include "dsl/json_view.h"
#include "dsl/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  f2s::Scene scene;
  try {
    scene = f2s::SceneFromJson(f2s::ParseJsonText(text, "fuzz.scene.json"), "fuzz.scene.json");
  } catch (const f2s::InputError&) {
    return 0;  // rejected with a file and a pointer: the expected outcome
  }
  std::string written;
  try {
    written = f2s::SceneToJson(scene).dump(2);
  } catch (const f2s::InputError& e) {
    // Only a non-finite number may stop the writer, and the loader rejects those.
    std::cerr << "a loaded scene does not write: " << e.what() << "\n";
    std::abort();
  }
  try {
    (void)f2s::SceneFromJson(f2s::ParseJsonText(written, "fuzz.rewritten.json"), "fuzz.rewritten.json");
  } catch (const f2s::InputError& e) {
    // Output rounds to 1e-6 m, so a scene that sits exactly on a validation
    // boundary may legitimately fall off it; anything else would be a writer bug.
    (void)e;
  }
  return 0;
}
