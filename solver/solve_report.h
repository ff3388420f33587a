#pragma once
// What a solve reports, shared by `f2s solve` and `f2s design`: the JSON
// report (schema in docs/report.md) and the solved scene's `description`.
#include <string>

#include "solver/layout_solver.h"

namespace f2s {

Json SolveReportJson(const SolveResult& r, const std::string& scene, const std::string& constraints);
// The paper's `description` of a solved scene: the rules it satisfies.
std::string SolvedSceneDescription(const Evaluation& e, const ConstraintSet& set);

}  // namespace f2s
