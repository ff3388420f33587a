#include "solver/solve_report.h"

#include <sstream>

namespace f2s {

namespace {
// The hygiene goals' results, short: id, status, detail, offenders.
Json HygieneJson(const Evaluation& e) {
  Json out = Json::array();
  for (const auto& c : e.results)
    out.push_back({{"id", c.id}, {"mode", c.mode}, {"status", ToString(c.status)}, {"detail", c.detail},
                   {"offenders", c.offenders}});
  return out;
}
}  // namespace

Json SolveReportJson(const SolveResult& r, const std::string& scene, const std::string& constraints) {
  Json tiers = Json::array();
  for (const auto& t : r.tiers)
    tiers.push_back({{"tier", t.tier}, {"terms", t.terms}, {"iterations", t.iterations},
                     {"residual_evaluations", t.residual_evaluations}, {"cost_before", t.cost_before},
                     {"cost_after", t.cost_after}, {"time_s", t.time_s}, {"compile_s", t.build_s},
                     {"checks_s", t.check_s}, {"accepted", t.accepted}});
  Json excess = Json::array();
  for (const auto& e : r.floor_area_excess) excess.push_back(ToJson(e));
  return {{"format", "function2scene/report@1"}, {"scene", scene}, {"constraints", constraints},
          {"method", "solver"}, {"before", ToJson(r.before)}, {"after", ToJson(r.after)}, {"tiers", tiers},
          {"time_s", r.time_s}, {"restarts", r.restarts_used}, {"search_trials", r.search_trials},
          {"search_accepted", r.search_accepted}, {"timed_out", r.timed_out},
          {"starts", {{"run", r.starts_run}, {"chosen", r.start_chosen}}},
          {"hygiene", {{"before", HygieneJson(r.hygiene_before)}, {"after", HygieneJson(r.hygiene_after)},
                       {"accepted", r.hygiene_accepted}}},
          {"floor_area_excess", excess}};
}

std::string SolvedSceneDescription(const Evaluation& e, const ConstraintSet& set) {
  std::ostringstream s;
  s << "Solved by f2s: " << e.numeric_passed() << "/" << e.numeric_total() << " numeric checks pass";
  s << (e.t1_all_pass() ? "; every T1 constraint holds in every mode." : "; some T1 constraint still fails.");
  for (const auto& c : set.constraints) {
    bool all = true, any = false;
    for (const auto& r : e.results)
      if (r.id == c.id && r.status != CheckStatus::kSkipped) { any = true; all = all && r.pass(); }
    if (any && all && !c.rule.empty()) s << " " << c.criterion << " RULE: " << c.rule << ".";
  }
  return s.str();
}

}  // namespace f2s
