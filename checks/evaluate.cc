#include "checks/evaluate.h"

#include "checks/check_util.h"
#include "checks/checks.h"
#include "checks/layout.h"

namespace f2s {

int Evaluation::numeric_total() const {
  int n = 0;
  for (const auto& r : results) n += r.status != CheckStatus::kSkipped;
  return n;
}
int Evaluation::numeric_passed() const {
  int n = 0;
  for (const auto& r : results) n += r.pass();
  return n;
}
std::array<double, 7> Evaluation::violation_by_tier() const {
  std::array<double, 7> v{};
  for (const auto& r : results) v[r.tier] += r.weight * r.violation();
  return v;
}
std::array<int, 7> Evaluation::failures_by_tier() const {
  std::array<int, 7> v{};
  for (const auto& r : results) v[r.tier] += r.fail();
  return v;
}

Evaluation Evaluate(const Scene& scene, const RoomModel& room, const ConstraintSet& set, const EvaluateOptions& options) {
  Evaluation e;
  for (const auto& mode : set.modes) {
    if (!options.only_mode.empty() && mode.id != options.only_mode) continue;
    ModeLayout layout = BuildModeLayout(scene, mode);
    CheckContext ctx(scene, room, set, mode, layout);
    ctx.want_paths = options.want_paths;
    ctx.measure_passes = options.measure_passes;
    for (const auto& c : set.constraints) {
      if (!c.InMode(mode.id)) continue;
      CheckFn fn = FindCheck(c.kind);
      CheckResult r;
      if (fn) {
        r = fn(c, ctx);
      } else {
        r = BeginResult(c, ctx);
        r.status = CheckStatus::kSkipped;
        r.detail = "judged by an LLM/VLM (no endpoint configured)";
      }
      e.results.push_back(r);
      auto& t = e.tiers[r.tier];
      if (r.pass()) t.passed++;
      else if (r.fail()) t.failed++;
      else t.skipped++;
    }
  }
  return e;
}

Json ToJson(const Evaluation& e) {
  Json results = Json::array();
  for (const auto& r : e.results) results.push_back(ToJson(r));
  Json tiers = Json::object();
  for (int t = 1; t <= 6; ++t)
    tiers["T" + std::to_string(t)] = {{"passed", e.tiers[t].passed}, {"failed", e.tiers[t].failed}, {"skipped", e.tiers[t].skipped}};
  return {{"results", results},
          {"tiers", tiers},
          {"t1_all_pass", e.t1_all_pass()},
          {"numeric_passed", e.numeric_passed()},
          {"numeric_total", e.numeric_total()}};
}

}  // namespace f2s
