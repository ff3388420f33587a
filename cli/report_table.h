#pragma once
// The text table of exact-check results, grouped by tier, shared by
// `check`, `solve` and `repair`.
#include <ostream>

#include "checks/evaluate.h"

namespace f2s::cli {

void PrintEvaluation(const Evaluation& e, std::ostream& out, bool only_failures = false);
void PrintTierSummary(const Evaluation& e, std::ostream& out);

}  // namespace f2s::cli
