#pragma once
// The plan view of a scene, one per mode, drawn on any Canvas: walls with
// their thickness, doors with their swing arcs, windows, open thresholds,
// radiators and vents, every item with a front mark and a label, zones (the
// hulls of their clusters and the free rectangles the solver or the check
// found), clearance boxes, circulation paths with the bottleneck's clear
// width, the offenders of every failing constraint in a warning colour, a
// legend with the failing constraints, and a scale bar. North (-Z) is up;
// +X east is to the right.
//
// The same PlanView feeds SVG (our own writer), PNG (cairo), the HTML
// report and the VLM judge, so what a person sees is what the judge sees.
#include <memory>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints.h"
#include "dsl/room.h"
#include "dsl/scene.h"
#include "render/canvas.h"

namespace f2s::render {

struct PlanOptions {
  int width_px = 1000;
  std::string title;     // default: the mode, or "Plan" for a file without modes
  bool legend = true;    // the legend, the failing-constraint list and the scale bar
  int max_failures_listed = 12;
};

// What a plan reads. `constraints` and `evaluation` may be null: without
// constraints the scene is drawn alone (in one implicit mode); with
// constraints and no evaluation the exact checks are run for the plan.
struct PlanInput {
  const Scene* scene = nullptr;
  const RoomModel* room = nullptr;
  const ConstraintSet* constraints = nullptr;
  const Evaluation* evaluation = nullptr;
};

// One mode's plan: laid out on construction (so its size is known before a
// canvas exists), drawn with Draw at the canvas origin.
class PlanView {
 public:
  // `mode` must name a mode of the constraint file ("default" or empty
  // without one); throws std::invalid_argument otherwise.
  PlanView(const PlanInput& input, const std::string& mode, const PlanOptions& options = {});
  ~PlanView();
  PlanView(PlanView&&) noexcept;
  PlanView& operator=(PlanView&&) noexcept;

  int width() const;
  int height() const;
  const std::string& mode() const;
  void Draw(Canvas* canvas) const;

 private:
  struct Data;
  std::unique_ptr<Data> d_;
};

// The modes a request draws: `mode` alone, or every mode of the file when
// it is empty ({"default"} without a file). Throws std::invalid_argument
// for a mode the file does not declare.
std::vector<std::string> PlanModes(const ConstraintSet* constraints, const std::string& mode);

// The plans of `mode` (empty: every mode, stacked top to bottom) as one
// image. Checks are evaluated once when `input.evaluation` is null.
std::string RenderPlanSvg(const PlanInput& input, const std::string& mode, const PlanOptions& options = {},
                          bool standalone = true);
std::string RenderPlanPng(const PlanInput& input, const std::string& mode, const PlanOptions& options = {});

// The PNG bytes of one mode's plan (empty: every mode), `width_px` wide:
// what llm/judge sends to a VLM.
std::string RenderPlanPng(const Scene& scene, const RoomModel& room, const ConstraintSet* constraints,
                          const std::string& mode, int width_px);
std::string RenderPlanSvg(const Scene& scene, const RoomModel& room, const ConstraintSet* constraints,
                          const std::string& mode, int width_px);

// Writes SVG or PNG by the file's extension (.svg, .png; case-insensitive),
// whole or not at all. Throws std::invalid_argument for another extension.
void WritePlanFile(const std::string& path, const PlanInput& input, const std::string& mode,
                   const PlanOptions& options = {});

}  // namespace f2s::render
