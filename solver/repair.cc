#include "solver/repair.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>

#include "checks/check_util.h"
#include "checks/checks.h"
#include "checks/layout.h"

namespace f2s {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// One scene state with its per-mode layouts and check contexts built on
// demand (the exact clearance solver is shared by the checks of a mode).
class SceneView {
 public:
  SceneView(std::unique_ptr<Scene> scene, const RoomModel& room, const ConstraintSet& set, int* counter)
      : scene_(std::move(scene)), room_(room), set_(set), counter_(counter) {}

  const Scene& scene() const { return *scene_; }
  std::unique_ptr<Scene> Copy() const { return std::make_unique<Scene>(*scene_); }

  const CheckContext& Context(const Mode& mode) {
    auto it = modes_.find(mode.id);
    if (it == modes_.end()) {
      auto v = std::make_unique<View>();
      v->layout = BuildModeLayout(*scene_, mode);
      v->ctx = std::make_unique<CheckContext>(*scene_, room_, set_, mode, v->layout);
      v->ctx->want_paths = false;  // pass/fail and bottlenecks never need the shortest path
      it = modes_.emplace(mode.id, std::move(v)).first;
    }
    return *it->second->ctx;
  }

  CheckResult Check(const Constraint& c, const Mode& mode) {
    CheckFn fn = FindCheck(c.kind);
    ++*counter_;
    return fn(c, Context(mode));
  }

 private:
  struct View {
    ModeLayout layout;
    std::unique_ptr<CheckContext> ctx;
  };
  std::unique_ptr<Scene> scene_;
  const RoomModel& room_;
  const ConstraintSet& set_;
  int* counter_;
  std::map<std::string, std::unique_ptr<View>> modes_;
};

}  // namespace

RepairResult RepairLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, RepairPolicy& policy,
                          const RepairOptions& opt) {
  auto start = Clock::now();
  RepairResult res;
  res.policy = policy.name();
  res.before = Evaluate(input, room, set);
  auto log = [&](const std::string& msg) {
    if (opt.verbose) std::cerr << "f2s repair: " << msg << "\n";
  };

  // Tier order, file order within a tier.
  std::vector<int> order(set.constraints.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = int(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return set.constraints[a].tier < set.constraints[b].tier; });

  auto view = std::make_unique<SceneView>(std::make_unique<Scene>(input), room, set, &res.check_evaluations);
  struct Satisfied {
    int constraint;
    const Mode* mode;
    int rank;  // position in the processing order
  };
  std::vector<Satisfied> satisfied;
  int rank = 0;

  for (int ci : order) {
    const Constraint& c = set.constraints[ci];
    ++rank;
    if (!FindCheck(c.kind)) {
      ConstraintOutcome o;
      o.id = c.id;
      o.kind = c.kind;
      o.tier = c.tier;
      o.status = "not_checked";
      o.note = "judged kind: no exact check";
      res.outcomes.push_back(o);
      continue;
    }
    for (const auto& mode : set.modes) {
      if (!c.InMode(mode.id)) continue;
      ConstraintOutcome o;
      o.id = c.id;
      o.kind = c.kind;
      o.mode = mode.id;
      o.tier = c.tier;
      if (Seconds(start) > opt.time_limit_s || res.actions >= opt.max_total_actions) {
        o.status = "not_reached";
        res.timed_out = res.timed_out || Seconds(start) > opt.time_limit_s;
        res.hit_total_cap = res.hit_total_cap || res.actions >= opt.max_total_actions;
        res.outcomes.push_back(o);
        continue;
      }
      CheckResult r = view->Check(c, mode);
      o.violation_before = o.violation_after = r.violation();
      if (r.status == CheckStatus::kSkipped) {
        o.status = "not_checked";
        o.note = r.detail;
        res.outcomes.push_back(o);
        continue;
      }
      if (r.pass()) {
        o.status = "passed";
        satisfied.push_back({ci, &mode, rank});
        res.outcomes.push_back(o);
        continue;
      }
      o.status = "failed";
      std::vector<RepairAttempt> history;
      while (true) {
        if (int(history.size()) >= opt.max_actions_per_constraint) {
          o.note = "action cap reached (" + std::to_string(opt.max_actions_per_constraint) + ")";
          break;
        }
        if (res.actions >= opt.max_total_actions) {
          res.hit_total_cap = true;
          o.note = "total action cap reached";
          break;
        }
        if (Seconds(start) > opt.time_limit_s) {
          res.timed_out = true;
          o.note = "time limit reached";
          break;
        }
        std::string why;
        std::optional<RepairMove> move;
        {
          const CheckContext& ctx = view->Context(mode);
          RepairRequest req{ctx, c, r, history};
          move = policy.Propose(req, &why);
        }
        if (!move) {
          if (history.empty()) o.status = "no_action";
          o.note = why;
          break;
        }
        if (move->mode.empty()) move->mode = mode.id;
        ++res.actions;
        ++o.actions;
        RepairAttempt a;
        a.move = *move;
        a.violation_before = r.violation();
        std::string bad = ValidateMove(*move, view->scene(), set, opt.limits);
        if (!bad.empty()) {
          a.outcome = AttemptOutcome::kRejected;
          a.note = bad;
          a.violation_after = a.violation_before;
          ++res.rejected;
        } else {
          auto trial_scene = view->Copy();
          std::vector<std::string> changed = ApplyMove(*move, trial_scene.get(), set);
          auto trial = std::make_unique<SceneView>(std::move(trial_scene), room, set, &res.check_evaluations);
          CheckResult r2 = trial->Check(c, mode);
          a.violation_after = r2.violation();
          // Already satisfied higher-priority constraints, in the modes the move changed.
          // A violation counts only when this move introduces it: one that an
          // earlier kept move of the same tier already caused (unprotected
          // under kLowerTier) is no longer "satisfied" and leaves the list.
          std::string broke;
          for (size_t k = 0; k < satisfied.size();) {
            const Satisfied& s = satisfied[k];
            const Constraint& sc = set.constraints[s.constraint];
            // The constraint itself in its other modes counts too: a move
            // that trades one mode for another does not resolve it.
            bool higher = sc.id == c.id || (opt.protect == RepairProtect::kEarlier ? s.rank < rank : sc.tier < c.tier);
            if (!higher || std::find(changed.begin(), changed.end(), s.mode->id) == changed.end()) {
              ++k;
              continue;
            }
            CheckResult rr = trial->Check(sc, *s.mode);
            if (rr.fail() && view->Check(sc, *s.mode).fail()) {
              satisfied.erase(satisfied.begin() + k);
              continue;
            }
            if (rr.fail()) {
              broke = "T" + std::to_string(sc.tier) + " " + sc.id + " (" + s.mode->id + ")";
              break;
            }
            ++k;
          }
          if (!broke.empty()) {
            a.outcome = AttemptOutcome::kBroke;
            a.note = "would break " + broke;
            ++res.undone;
          } else if (r2.pass()) {
            a.outcome = AttemptOutcome::kRepaired;
            ++res.kept;
          } else if (r2.violation() > r.violation() + 1e-9) {
            a.outcome = AttemptOutcome::kWorse;
            a.note = "violation " + Fmt(r.violation(), 4) + " -> " + Fmt(r2.violation(), 4);
            ++res.undone;
          } else {
            a.outcome = AttemptOutcome::kKept;
            ++res.kept;
          }
          if (a.outcome == AttemptOutcome::kRepaired || a.outcome == AttemptOutcome::kKept) {
            view = std::move(trial);
            r = r2;
          }
        }
        log(c.id + " (" + mode.id + "): " + move->description + " [" + ToJson(*move).dump() + "] -> " + ToString(a.outcome) +
            (a.note.empty() ? "" : ": " + a.note));
        history.push_back(a);
        res.steps.push_back({c.id, mode.id, c.tier, a});
        if (a.outcome == AttemptOutcome::kRepaired) {
          o.status = "repaired";
          satisfied.push_back({ci, &mode, rank});
          break;
        }
        if (a.outcome == AttemptOutcome::kBroke) {
          o.status = "skipped";
          o.note = a.note;
          break;
        }
      }
      o.violation_after = r.violation();
      res.outcomes.push_back(o);
    }
  }

  // Termination: re-check T1 in every mode.
  res.t1_recheck_pass = true;
  for (const auto& mode : set.modes)
    for (const auto& c : set.constraints) {
      if (c.tier != 1 || !c.InMode(mode.id) || !FindCheck(c.kind)) continue;
      CheckResult r = view->Check(c, mode);
      res.t1_recheck_pass = res.t1_recheck_pass && !r.fail();
      res.t1_recheck.push_back(r);
    }
  res.scene = view->scene();
  res.after = Evaluate(res.scene, room, set);
  res.llm_calls = policy.calls();
  res.prompt_tokens = policy.prompt_tokens();
  res.completion_tokens = policy.completion_tokens();
  res.time_s = Seconds(start);
  return res;
}

Json RepairReport(const RepairResult& r, const std::string& scene, const std::string& constraints) {
  Json outcomes = Json::array();
  for (const auto& o : r.outcomes) {
    Json j = {{"id", o.id}, {"kind", o.kind}, {"tier", o.tier}, {"mode", o.mode}, {"status", o.status},
              {"actions", o.actions}, {"violation_before", o.violation_before}, {"violation_after", o.violation_after}};
    if (!o.note.empty()) j["note"] = o.note;
    outcomes.push_back(j);
  }
  Json steps = Json::array();
  for (const auto& s : r.steps) {
    Json j = {{"constraint", s.constraint}, {"mode", s.mode}, {"tier", s.tier}, {"move", ToJson(s.attempt.move)},
              {"outcome", ToString(s.attempt.outcome)}, {"violation_before", s.attempt.violation_before},
              {"violation_after", s.attempt.violation_after}};
    if (!s.attempt.note.empty()) j["note"] = s.attempt.note;
    steps.push_back(j);
  }
  Json t1 = Json::array();
  for (const auto& c : r.t1_recheck) t1.push_back(ToJson(c));
  std::map<std::string, int> counts;
  for (const auto& o : r.outcomes) counts[o.status]++;
  return {{"format", "function2scene/report@1"},
          {"scene", scene},
          {"constraints", constraints},
          {"method", "repair"},
          {"policy", r.policy},
          {"before", ToJson(r.before)},
          {"after", ToJson(r.after)},
          {"t1_recheck", {{"pass", r.t1_recheck_pass}, {"results", t1}}},
          {"outcome_counts", counts},
          {"outcomes", outcomes},
          {"steps", steps},
          {"check_evaluations", r.check_evaluations},
          {"actions", {{"proposed", r.actions}, {"kept", r.kept}, {"undone", r.undone}, {"rejected", r.rejected}}},
          {"llm", {{"calls", r.llm_calls}, {"prompt_tokens", r.prompt_tokens}, {"completion_tokens", r.completion_tokens}}},
          {"time_s", r.time_s},
          {"hit_total_cap", r.hit_total_cap},
          {"timed_out", r.timed_out}};
}

}  // namespace f2s
