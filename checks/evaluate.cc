#include "checks/evaluate.h"

#include <algorithm>
#include <memory>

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
  // Results keep the mode-major order of the file (every report and
  // comparison indexes them so), but are computed tier by tier so that a
  // caller can stop after any tier; each mode keeps one context throughout,
  // its caches shared by all its checks as before.
  struct ModeChecks {
    ModeLayout layout;
    std::unique_ptr<CheckContext> ctx;
  };
  std::vector<ModeChecks> modes;
  struct Slot { size_t mode; const Constraint* c; };
  std::vector<Slot> slots;
  modes.reserve(set.modes.size());
  for (const auto& mode : set.modes) {
    if (!options.only_mode.empty() && mode.id != options.only_mode) continue;
    modes.push_back({BuildModeLayout(scene, mode), nullptr});
    ModeChecks& m = modes.back();
    m.ctx = std::make_unique<CheckContext>(scene, room, set, mode, m.layout);
    m.ctx->want_paths = options.want_paths;
    m.ctx->measure_passes = options.measure_passes;
    for (const auto& c : set.constraints)
      if (c.InMode(mode.id)) slots.push_back({modes.size() - 1, &c});
  }
  // Computed tier-major into e.results (what stop_after sees), put back in
  // slot order at the end.
  Evaluation e;
  std::vector<size_t> slot_of;
  slot_of.reserve(slots.size());
  e.results.reserve(slots.size());
  for (int tier = 1; tier <= 6; ++tier) {
    for (size_t k = 0; k < slots.size(); ++k) {
      const Constraint& c = *slots[k].c;
      if (std::clamp(c.tier, 1, 6) != tier) continue;  // (the loader keeps tiers in 1..6)
      const CheckContext& ctx = *modes[slots[k].mode].ctx;
      CheckFn fn = FindCheck(c.kind);
      CheckResult r;
      if (fn) {
        r = fn(c, ctx);
      } else {
        r = BeginResult(c, ctx);
        r.status = CheckStatus::kSkipped;
        r.detail = "judged by an LLM/VLM (no endpoint configured)";
      }
      auto& t = e.tiers[r.tier];
      if (r.pass()) t.passed++;
      else if (r.fail()) t.failed++;
      else t.skipped++;
      e.results.push_back(std::move(r));
      slot_of.push_back(k);
    }
    if (options.stop_after && tier < 6 && slot_of.size() < slots.size() && options.stop_after(tier, e)) {
      e.complete = false;
      return e;
    }
  }
  std::vector<CheckResult> in_order(slots.size());
  for (size_t i = 0; i < slot_of.size(); ++i) in_order[slot_of[i]] = std::move(e.results[i]);
  e.results = std::move(in_order);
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
