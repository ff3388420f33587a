#pragma once
// Reading and writing scene files. Loading parses and checks every field
// (errors carry the file and JSON pointer), derives the room geometry and
// infers what the file leaves out (kinds, categories, placements).
#include <string>

#include "dsl/json_view.h"
#include "dsl/scene.h"

namespace f2s {

Scene SceneFromJson(const Json& j, const std::string& file);
Json SceneToJson(const Scene& scene);
Scene LoadScene(const std::string& path);
// Whole or nothing: written to a temporary file beside `path`, then renamed.
// SceneToJson and WriteScene refuse a NaN or an infinity anywhere in the
// scene (InputError naming the item and the JSON pointer; WriteScene also
// the file), so no reader ever meets a `null` coordinate.
void WriteScene(const Scene& scene, const std::string& path);

// Shared with every writer of output files.
void WriteFileAtomically(const std::string& path, const std::string& contents);
// Rounds to 1e-6 m so written files carry no float noise.
double RoundForOutput(double v);
// Bearing to [0, 360), mapping 359.9999999 to 0.
double NormalizeBearingForOutput(double facing);

}  // namespace f2s
