#pragma once
// Self-contained HTML reports: one file, no scripts, no external resources,
// every plan and chart an inline SVG.
//
// The solve report (`f2s solve --html`): before and after plans per mode,
// the constraints grouped by tier with measured values and pass/fail before
// and after, a convergence plot per tier from the solver's trace, and the
// solve statistics.
//
// The comparison report (for `f2s compare`): per case, the plans of every
// method side by side per mode, a per-tier table of failures and time per
// method, and the constraints with each method's outcome in its own column.
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "solver/layout_solver.h"

namespace f2s::render {

// Where the inputs came from, shown in the report's header.
struct ReportSources {
  std::string title;  // default: "Solve report" / "Comparison report"
  std::string scene, constraints;
};

std::string SolveReportHtml(const Scene& input, const RoomModel& room, const ConstraintSet& constraints,
                            const SolveResult& result, const ReportSources& sources = {});
// Whole or not at all.
void WriteSolveReportHtml(const std::string& path, const Scene& input, const RoomModel& room,
                          const ConstraintSet& constraints, const SolveResult& result,
                          const ReportSources& sources = {});

// One method's outcome on one case. Held by value so that a caller can
// build it from any method's own result type.
struct MethodResult {
  std::string method;  // "solver", "repair", "repair+llm", ...
  Scene scene;         // the method's output scene
  Evaluation evaluation;
  double time_s = 0;
  std::vector<TierRecord> tiers;        // optional (shown when present)
  std::vector<IterationRecord> trace;   // optional (a convergence plot when present)
  std::vector<std::pair<std::string, std::string>> stats;  // further figures: ("LLM calls", "14"), ...
};

// The solver's result as a MethodResult (copies the scene and evaluation).
MethodResult MethodResultFromSolve(const std::string& method, const SolveResult& result);

struct ComparisonCase {
  std::string name;                  // e.g. the example's directory
  const Scene* input = nullptr;      // the common input scene
  const RoomModel* room = nullptr;
  const ConstraintSet* constraints = nullptr;
  const Evaluation* input_evaluation = nullptr;  // optional: evaluated when null
  std::vector<MethodResult> methods;  // usually two, drawn side by side
};

std::string ComparisonReportHtml(const std::vector<ComparisonCase>& cases, const ReportSources& sources = {});
void WriteComparisonReportHtml(const std::string& path, const std::vector<ComparisonCase>& cases,
                               const ReportSources& sources = {});

// Shared pieces, exposed for tests and other reports.
// HTML-escapes text (&, <, >, ", ').
std::string HtmlEscape(const std::string& s);
// The convergence plot of one tier from a trace: cost against the tier's
// cumulative iteration, one line per solve, outer iterations marked.
std::string ConvergenceChartSvg(const std::vector<IterationRecord>& trace, int tier, int width = 460,
                                int height = 240);

}  // namespace f2s::render
