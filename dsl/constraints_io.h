#pragma once
// Loading constraint files. ParseConstraints checks the file on its own
// (structure, kinds, parameters, personas, internal references);
// BindToScene checks every reference into a scene (items, states, selectors
// that must match something).
#include <string>

#include "dsl/constraints.h"
#include "dsl/scene.h"

namespace f2s {

ConstraintSet ParseConstraints(const Json& j, const std::string& file);
ConstraintSet LoadConstraints(const std::string& path);
// Also resolves a bare name that is a door, threshold or window of the scene
// (not an item) to that opening where one can stand (docs/format.md §5).
void BindToScene(ConstraintSet* set, const Scene& scene);

// Resolves "persona:<id>.<param>" (or "persona:*.<param>", over `activity`'s
// personas or all of them); a range parameter may take ".min" or ".max".
// Returns an error message, empty on success.
std::string ResolvePersonaRef(const ConstraintSet& set, const std::string& ref, const std::string& activity,
                              ParamValue* out);

}  // namespace f2s
