#include "solver/layout_solver.h"

#include <ceres/ceres.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "checks/layout.h"
#include "costs/relation_costs.h"
#include "dsl/scene_io.h"
#include "solver/constructive_start.h"
#include "solver/hygiene.h"
#include "solver/lexicographic.h"
#include "solver/move_util.h"
#include "solver/moves.h"
#include "solver/pose_table.h"
#include "solver/term_builder.h"

namespace f2s {

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Layout a against layout b, each scored on the file and on the hygiene
// goals: by the hygiene stage's order at `rank` when both have the goals'
// scores, else by the file's tiers.
bool StageOrderBetter(const TierScore& file_a, const TierScore& hyg_a, const TierScore& file_b,
                      const TierScore& hyg_b, bool with_hygiene, int rank) {
  if (!with_hygiene) return file_a.BetterThan(file_b);
  return HygieneOrderBetter(file_a, hyg_a, file_b, hyg_b, std::clamp(rank, 0, 6), kHygieneCirculationTiers,
                            kHygieneTiers);
}

// The solver's exact evaluations: no shortest paths, and passing paths'
// widest passage measured only for a report (a candidate's score needs
// neither).
EvaluateOptions SolverEvaluation(bool for_report = false) {
  EvaluateOptions eo;
  eo.want_paths = false;
  eo.measure_passes = for_report;
  return eo;
}

// F2S_DEBUG_SOLVE's line for a candidate: failures per tier, then every
// failing T1 check with its detail and offenders.
std::string FailureSummary(const TierScore& sc, const Evaluation& e) {
  std::string f;
  for (int t = 1; t <= 6; ++t) f += " " + std::to_string(sc.failures[t]);
  for (const auto& r : e.results)
    if (r.tier == 1 && r.fail()) {
      f += " [" + r.id + " " + r.detail;
      for (const auto& o : r.offenders) f += " " + o;
      f += "]";
    }
  return f;
}

// run(0..n-1) on up to `threads` threads, candidate k always on worker
// k % threads; each writes only its own slot, so results never depend on
// the thread count.
template <typename Fn>
void RunCandidates(size_t n, int threads, const Fn& run) {
  threads = std::max(1, std::min<int>(threads, int(n)));
  if (threads == 1) {
    for (size_t k = 0; k < n; ++k) run(k);
    return;
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < threads; ++w)
    pool.emplace_back([&, w] {
      for (size_t k = w; k < n; k += threads) run(k);
    });
  for (auto& th : pool) th.join();
}

class TraceCallback : public ceres::IterationCallback {
 public:
  TraceCallback(std::vector<IterationRecord>* out, int tier, int outer) : out_(out), tier_(tier), outer_(outer) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    out_->push_back({tier_, outer_, s.iteration, s.cost, s.cumulative_time_in_seconds});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<IterationRecord>* out_;
  int tier_, outer_;
};

struct Solver {
  const RoomModel& room;
  const ConstraintSet& set;
  const SolveOptions& opt;
  Clock::time_point start = Clock::now();
  SolveResult* result;
  std::vector<BoxShape> relatives;  // on: items on their support roots
  // Penalty multiplier per (constraint, mode) of earlier tiers.
  std::map<std::pair<std::string, std::string>, double> rho;
  // Whether solves hold square items' yaws (SolveOptions::hold_square_yaw);
  // off while a jammed T1 needs rotation to come free. Set between solves,
  // never while candidates run on threads.
  bool hold_yaw = opt.hold_square_yaw;

  bool OutOfTime() const {
    return (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) || Seconds(start) > opt.time_limit_s;
  }

  using Multipliers = std::map<std::pair<std::string, std::string>, double>;

  TierRecord SolveOnce(Scene* scene, int tier, int outer, int max_iterations) {
    return SolveWith(scene, tier, outer, max_iterations, &rho, &result->trace);
  }

  // One Ceres solve of the terms of tiers 1..tier on `scene`, in place. Owns
  // its own ceres::Problem; safe to run on several threads with separate
  // multipliers and traces.
  // `extra` (solver/hygiene) adds every term of another set at `extra_weight`,
  // below the lexicographic weights of the file's tiers.
  // `free_items` (per item, when given): only those items' blocks vary.
  TierRecord SolveWith(Scene* scene, int tier, int outer, int max_iterations, Multipliers* rho,
                       std::vector<IterationRecord>* trace, const ConstraintSet* extra = nullptr,
                       double extra_weight = 1.0, const std::vector<char>* free_items = nullptr) const {
    auto t_build = Clock::now();
    ReattachChildren(scene, relatives);
    PoseTable poses(*scene, set, &relatives);
    // Held items are fixed for the term builder too: it drops every term
    // among them only (they would be constant residuals).
    if (free_items)
      for (auto& sl : poses.slots())
        if (sl.item >= 0 && !(*free_items)[sl.item]) sl.fixed = true;
    TermOptions to;
    to.max_tier = tier;
    std::vector<Term> terms = BuildTerms(*scene, room, set, &poses, to);
    size_t own_terms = terms.size();
    if (extra) {
      TermOptions eo;
      eo.max_tier = 6;
      for (auto& t : BuildTerms(*scene, room, *extra, &poses, eo)) terms.push_back(std::move(t));
    }
    double build_s = Seconds(t_build);
    ceres::Problem::Options po;
    ceres::Problem problem(po);
    auto& slots = poses.slots();
    for (auto& s : slots) problem.AddParameterBlock(s.p.data(), 3);
    for (size_t k = 0; k < terms.size(); ++k) {
      const Term& t = terms[k];
      if (k >= own_terms) {
        std::vector<double*> blocks;
        for (int sl : t.slots) blocks.push_back(slots[sl].p.data());
        problem.AddResidualBlock(t.cost, new ceres::ScaledLoss(nullptr, t.weight * extra_weight, ceres::TAKE_OWNERSHIP),
                                 blocks);
        continue;
      }
      // Lexicographic weights: every earlier tier two orders of magnitude
      // above the next, T1 never below 1e4, and a multiplier (at most 10x)
      // on earlier terms the exact checks found violated. Earlier tiers stay
      // held without the ever larger weights that would ill-condition LM.
      double w = t.weight;
      if (t.tier < tier || t.tier == 1) {
        double base = std::pow(100.0, std::min(3, tier - t.tier));
        if (t.tier == 1) base = std::max(base, 1e4);
        w *= base * rho->emplace(std::make_pair(t.constraint, t.mode), 1.0).first->second;
      }
      std::vector<double*> blocks;
      for (int s : t.slots) blocks.push_back(slots[s].p.data());
      problem.AddResidualBlock(t.cost, new ceres::ScaledLoss(nullptr, w, ceres::TAKE_OWNERSHIP), blocks);
    }
    // Keep unconstrained items where they are and facings near the room's axes.
    double ref = room.walls.empty() ? 0.0 : FacingToYaw(room.walls[0].facing);
    for (auto& s : slots) {
      if (s.item >= 0) {
        problem.AddResidualBlock(StayCost::Create(s.p.data(), 0.02, 0.02), nullptr, s.p.data());
        problem.AddResidualBlock(SnapYawCost::Create(ref, 0.05), nullptr, s.p.data());
      }
      if (s.fixed) problem.SetParameterBlockConstant(s.p.data());
      else if (s.item < 0) problem.SetManifold(s.p.data(), new ceres::SubsetManifold(3, {2}));  // zone yaw held
      else if (hold_yaw && SnapToRoomAxis(&s.p[2]))
        // Square to the walls: turned only by discrete moves from here on.
        // LM otherwise resolves a squeeze by rotating a bed or a wardrobe a
        // few degrees, and the askew item wastes the floor around it.
        problem.SetManifold(s.p.data(), new ceres::SubsetManifold(3, {2}));
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.max_num_iterations = max_iterations;
    // The time limit holds inside Ceres too, not only between solves.
    so.max_solver_time_in_seconds = std::max(0.05, opt.time_limit_s - Seconds(start));
    so.function_tolerance = 1e-5;
    so.use_nonmonotonic_steps = tier == 1;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    TraceCallback cb(trace, tier, outer);
    so.callbacks.push_back(&cb);
    so.update_state_every_iteration = false;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (getenv("F2S_DEBUG_CERES")) std::cerr << "ceres tier " << tier << ": " << summary.BriefReport() << "\n";
    bool nonfinite = summary.termination_type == ceres::FAILURE && summary.message.find("finite") != std::string::npos;
    // Ceres rejects steps with non-finite costs, but never write a NaN pose:
    // a solve that produced one is discarded whole.
    for (const auto& sl : slots)
      for (double v : sl.p) nonfinite = nonfinite || !std::isfinite(v);
    if (nonfinite) poses.ReadFrom(*scene);
    poses.WriteBack(scene);
    // Zone rectangles found by the solver are recorded in the scene.
    Json zones = Json::array();
    for (const auto& s : slots)
      if (s.item < 0 && std::isfinite(s.p[0]) && std::isfinite(s.p[1]) && std::isfinite(s.p[2]))
        zones.push_back({{"id", s.zone.substr(0, s.zone.find('#'))}, {"mode", s.mode},
                         {"center", {s.p[0], s.p[1]}}, {"size_m", {2 * s.zone_shape.hw, 2 * s.zone_shape.hd}},
                         {"facing", YawToFacing(s.p[2])}});
    if (!zones.empty()) scene->zones = zones;
    TierRecord rec;
    rec.tier = tier;
    rec.iterations = int(summary.iterations.size());
    rec.residual_evaluations = summary.num_residual_evaluations;
    rec.terms = int(terms.size());
    rec.cost_before = summary.initial_cost;
    rec.cost_after = summary.final_cost;
    rec.time_s = summary.total_time_in_seconds;
    rec.build_s = build_s;
    return rec;
  }

  // Snaps *yaw onto its nearest room axis when within 0.25 deg of it; false
  // when it is askew.
  bool SnapToRoomAxis(double* yaw) const {
    double axis = NearestRoomAxis(room, *yaw);
    if (std::fabs(axis - *yaw) > DegToRad(0.25)) return false;
    *yaw = axis;
    return true;
  }

  // Turns every movable floor item within max_deg of a room axis onto it;
  // false when none needed turning.
  bool SquareUp(Scene* scene, double max_deg) const {
    bool any = false;
    for (auto& it : scene->furniture) {
      if (it.fixed || it.placement.kind != PlacementKind::kFloor) continue;
      auto square = [&](double* facing) {
        double yaw = FacingToYaw(*facing), off = std::fabs(NearestRoomAxis(room, yaw) - yaw);
        if (off > DegToRad(0.25) && off <= DegToRad(max_deg)) {
          *facing = YawToFacing(NearestRoomAxis(room, yaw));
          any = true;
        }
      };
      square(&it.facing);
      for (auto& [m, pose] : it.poses) square(&pose.facing);
    }
    if (any) ReattachChildren(scene, relatives);
    return any;
  }

  mutable double check_s = 0;
  mutable double last_check_s = 0;  // what the latest check took: the cost of one here
  // Passing paths measured only for the report (the input's "before").
  Evaluation Eval(const Scene& s, bool for_report = false) const {
    auto t0 = Clock::now();
    Evaluation e = Evaluate(s, room, set, SolverEvaluation(for_report));
    last_check_s = Seconds(t0);
    check_s += last_check_s;
    return e;
  }

  // Raise the multiplier of every earlier-tier term that the exact checks fail.
  void UpdateMultipliers(const Evaluation& e, int tier) {
    for (const auto& r : e.results)
      if (r.tier < tier && r.fail()) rho[{r.id, r.mode}] = std::min(10.0, rho[{r.id, r.mode}] * 3.0);
  }

  bool HasNumericTier(int tier) const {
    for (const auto& c : set.constraints)
      if (c.tier == tier && c.kind != "llm_check" && c.kind != "vlm_check") return true;
    return false;
  }

  // Teleports the items that break T1 to random free-ish spots and re-solves.
  bool JitterRestart(Scene* scene, const Evaluation& e, std::mt19937* rng) {
    std::set<std::string> offenders;
    for (const auto& r : e.results)
      if (r.tier == 1 && r.fail())
        for (const auto& o : r.offenders) offenders.insert(o);
    if (offenders.empty()) return false;
    Vec2 lo, hi;
    room.floor.BoundingBox(&lo, &hi);
    std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uz(lo.y(), hi.y());
    std::uniform_int_distribution<int> turn(0, 3);
    std::bernoulli_distribution coin(0.5);
    for (auto& it : scene->furniture) {
      if (!offenders.count(it.name) || it.fixed || it.placement.kind == PlacementKind::kOn) continue;
      if (coin(*rng)) {
        Vec2 p;
        for (int tries = 0; tries < 50; ++tries) {
          p = Vec2(ux(*rng), uz(*rng));
          if (room.floor.Contains(p) && room.floor.BoundaryDistance(p) > 0.3) break;
        }
        it.location.x() = p.x();
        it.location.z() = p.y();
      } else {
        it.location.x() += std::normal_distribution<double>(0, 0.4)(*rng);
        it.location.z() += std::normal_distribution<double>(0, 0.4)(*rng);
      }
      if (it.placement.kind == PlacementKind::kFloor) it.facing = NormalizeBearing(it.facing + 90.0 * turn(*rng));
      for (auto& [mode, pose] : it.poses) {
        pose.location.x() = it.location.x() + std::normal_distribution<double>(0, 0.3)(*rng);
        pose.location.z() = it.location.z() + std::normal_distribution<double>(0, 0.3)(*rng);
      }
    }
    return true;
  }

  // Round facings to whole degrees (the file format's integers) and re-polish T1.
  void Finalize(Scene* scene) {
    for (auto& it : scene->furniture) {
      it.facing = NormalizeBearing(std::round(it.facing));
      for (auto& [m, p] : it.poses) p.facing = NormalizeBearing(std::round(p.facing));
    }
  }
};

}  // namespace

namespace {

// One start: the tiers, the search and the hygiene stage from `from` (the
// input, or a layout built from it), against the time limit counted from
// `start`. The result is never worse than the input.
SolveResult SolveOneStart(const Scene& input, const Scene& from, const RoomModel& room, const ConstraintSet& set,
                          const SolveOptions& opt, Clock::time_point start) {
  SolveResult result;
  Solver s{room, set, opt, start, &result, SupportRelatives(input), {}};
  std::mt19937 rng(opt.seed);
  result.before = s.Eval(input, /*for_report=*/true);
  Scene best = from;
  Evaluation best_eval = &from == &input ? result.before : s.Eval(from);
  TierScore best_score = TierScore::Of(best_eval);
  auto log = [&](const std::string& msg) {
    if (opt.verbose) std::cerr << "f2s solve: " << msg << "\n";
  };
  // Every floor item rests on the floor, every on: item on its parent: heights are set, not solved.
  for (auto& it : best.furniture) {
    if (it.placement.kind == PlacementKind::kFloor) it.location.y() = 0.5 * it.dimensions.y();
  }
  for (auto& it : best.furniture) {
    if (it.placement.kind != PlacementKind::kOn) continue;
    const Item* p = best.FindItem(it.placement.parent);
    if (p && p->placement.kind != PlacementKind::kOn) it.location.y() = p->top() + 0.5 * it.dimensions.y();
  }
  for (auto& it : best.furniture)
    if (it.placement.kind == PlacementKind::kOn)
      if (const Item* p = best.FindItem(it.placement.parent)) it.location.y() = p->top() + 0.5 * it.dimensions.y();
  {
    Evaluation e = s.Eval(best);
    if (TierScore::Of(e).BetterThan(best_score) || !best_score.BetterThan(TierScore::Of(e))) {
      best_eval = e;
      best_score = TierScore::Of(e);
    }
  }

  for (int tier = 1; tier <= 6 && !s.OutOfTime(); ++tier) {
    if (!s.HasNumericTier(tier) && tier != 1) continue;
    Scene cur = best;
    Evaluation cur_eval = best_eval;
    TierRecord total;
    total.tier = tier;
    int stalled = 0;
    // The best pass of the stage, not the last: a later pass can trade an
    // earlier tier back (a path re-planned through a gap that closes).
    Scene stage_best = best;
    Evaluation stage_best_eval = best_eval;
    auto keep_if_better = [&] {
      TierScore a = TierScore::Of(cur_eval), b = TierScore::Of(stage_best_eval);
      if (a.BetterThan(b, tier) || (!b.BetterThan(a, tier) && a.BetterThan(b))) {
        stage_best = cur;
        stage_best_eval = cur_eval;
      }
    };
    for (int outer = 0; outer < opt.outer_iterations && !s.OutOfTime(); ++outer) {
      TierRecord rec = s.SolveOnce(&cur, tier, outer, tier == 1 ? 200 : 100);
      // Soft terms may have bent T1 by millimetres: restore it with a T1-only
      // solve anchored at the new layout (it moves items as little as it can).
      if (tier > 1) s.SolveOnce(&cur, 1, outer, 100);
      if (outer == 0) total.cost_before = rec.cost_before;
      total.cost_after = rec.cost_after;
      total.iterations += rec.iterations;
      total.residual_evaluations += rec.residual_evaluations;
      total.time_s += rec.time_s;
      total.build_s += rec.build_s;
      total.terms = rec.terms;
      TierScore before_outer = TierScore::Of(cur_eval);
      cur_eval = s.Eval(cur);
      if (opt.verbose) {
        std::string f;
        for (int t = 1; t <= tier; ++t) f += " T" + std::to_string(t) + " fails " + std::to_string(cur_eval.tiers[t].failed);
        log("  tier " + std::to_string(tier) + " pass " + std::to_string(outer) + ":" + f);
        if (getenv("F2S_DEBUG_SOLVE") && tier == 1)
          for (const auto& r : cur_eval.results)
            if (r.tier == 1 && r.fail()) log("    T1 fails: " + r.id + " " + r.detail);
        if (getenv("F2S_DEBUG_SOLVE"))
          for (size_t k = 0; k < cur_eval.results.size() && k < best_eval.results.size(); ++k)
            if (cur_eval.results[k].fail() != best_eval.results[k].fail())
              log("    " + std::string(cur_eval.results[k].fail() ? "now fails: " : "now passes: ") + cur_eval.results[k].id + " (" +
                  cur_eval.results[k].mode + ") " + cur_eval.results[k].detail);
      }
      keep_if_better();
      bool done = true;
      for (int t = 1; t <= tier; ++t) done = done && cur_eval.tiers[t].failed == 0;
      if (done) break;
      // Re-planning stopped paying twice in a row: leave the rest to the search.
      stalled = TierScore::Of(cur_eval).BetterThan(before_outer, tier) ? 0 : stalled + 1;
      if (stalled >= 2) break;
      s.UpdateMultipliers(cur_eval, tier + 1);
      if (tier == 1) s.hold_yaw = false;  // jammed: the next passes may turn items
    }
    cur = stage_best;
    cur_eval = stage_best_eval;
    // T1 that is still broken: jittered restarts of its offenders, with
    // every yaw free (a wardrobe wedged between a door swing and a wall
    // comes out turning).
    if (tier == 1 && cur_eval.tiers[1].failed > 0) s.hold_yaw = false;
    if (tier == 1) {
      for (int k = 0; k < opt.restarts && cur_eval.tiers[1].failed > 0 && !s.OutOfTime(); ++k) {
        Scene trial = TierScore::Of(cur_eval).BetterThan(best_score, 1) ? cur : best;
        Evaluation base = s.Eval(trial);
        if (!s.JitterRestart(&trial, base, &rng)) break;
        for (int outer = 0; outer < 2; ++outer) s.SolveOnce(&trial, 1, outer, 200);
        Evaluation te = s.Eval(trial);
        result.restarts_used++;
        if (TierScore::Of(te).BetterThan(TierScore::Of(cur_eval), 1)) {
          cur = trial;
          cur_eval = te;
        }
      }
    }
    // What the free-yaw passes left askew is squared to the walls where T1
    // allows; the later tiers hold it there.
    if (tier == 1 && !s.hold_yaw && opt.hold_square_yaw) {
      s.hold_yaw = true;
      Scene squared = cur;
      if (s.SquareUp(&squared, 20.0)) {
        for (int outer = 0; outer < 2; ++outer) s.SolveOnce(&squared, 1, outer, 200);
        Evaluation se = s.Eval(squared);
        if (!TierScore::Of(cur_eval).BetterThan(TierScore::Of(se), 1)) {
          cur = squared;
          cur_eval = se;
        }
      }
    }
    TierScore cs = TierScore::Of(cur_eval);
    // Accept when tiers 1..tier are lexicographically no worse than before.
    total.accepted = !best_score.BetterThan(cs, tier);
    if (!total.accepted && opt.verbose) {
      for (size_t k = 0; k < cur_eval.results.size() && k < best_eval.results.size(); ++k) {
        const auto& a = best_eval.results[k];
        const auto& b = cur_eval.results[k];
        if (a.tier < tier && a.pass() && b.fail())
          std::cerr << "f2s solve:   tier " << tier << " broke " << b.id << " (" << b.mode << "): " << b.detail << "\n";
      }
    }
    if (total.accepted) {
      best = cur;
      best_eval = cur_eval;
      best_score = cs;
    }
    total.failures_after = best_eval.failures_by_tier();
    total.check_s = s.check_s;
    s.check_s = 0;
    result.tiers.push_back(total);
    log("tier " + std::to_string(tier) + ": " + std::to_string(total.terms) + " terms, " +
        std::to_string(total.iterations) + " iterations (ceres " + std::to_string(total.time_s).substr(0, 5) +
        " s, compile " + std::to_string(total.build_s).substr(0, 5) + " s, checks " + std::to_string(total.check_s).substr(0, 5) +
        " s), T" + std::to_string(tier) + " passes " +
        std::to_string(best_eval.tiers[tier].passed) + "/" +
        std::to_string(best_eval.tiers[tier].passed + best_eval.tiers[tier].failed) +
        (total.accepted ? "" : " (rolled back: an earlier tier got worse)"));
  }
  // solver/search: discrete moves for the items of the lowest failing tier,
  // each followed by a short solve of every tier; a batch of candidates is
  // solved on threads (one ceres::Problem each) and the best by the
  // lexicographic tier vector, ties to the lower index, is kept, so the
  // result does not depend on the thread count.
  int batch = std::max(1, opt.search_batch);
  // Rounds continue while they pay: up to search_rounds without an accepted
  // move in a row, and never past 70% of the time that is left (the rest is
  // for the hygiene stage, rounding, the last polish and the final report's
  // checks); a round is not begun when the last one would not fit before then.
  double search_deadline = Seconds(s.start) + 0.7 * std::max(0.0, opt.time_limit_s - Seconds(s.start));
  double round_s = 0;
  // The moves aim at the lowest failing tier from `focus` on. A T1 failure
  // no move mends (a counter through the wall, its neighbours in the way)
  // must not keep the other tiers from the search: after a third of the
  // idle rounds aimed at T1 without an accepted move, the moves aim below
  // it (and the candidates are solved for every tier) until one is
  // accepted. Lower tiers keep the aim: moving on from a stalled tier 2
  // gained tiers 3 and 4 over the examples but cost tier 2 seven passes.
  int focus = 1, focus_idle = 0;
  const int focus_rounds = std::max(1, opt.search_rounds / 3);
  for (int round = 0, idle = 0; idle < opt.search_rounds && round < 10 * opt.search_rounds && !s.OutOfTime() &&
                                Seconds(s.start) + round_s < search_deadline;
       ++round) {
    auto round_start = Clock::now();
    int aimed_at = 0;
    auto moves = ProposeMoves(best, room, set, best_eval, &rng, batch, focus, &aimed_at);
    if (moves.empty() && focus > 1) {  // past the last tier with a move: from the top again
      focus = 1;
      moves = ProposeMoves(best, room, set, best_eval, &rng, batch, focus, &aimed_at);
    }
    if (moves.empty()) break;
    std::vector<Scene> trials(moves.size());
    std::vector<Evaluation> evals(moves.size());
    // While the moves aim at a failing T1 it decides every comparison:
    // candidates are solved for T1 alone (the soft tiers' pull broke T1
    // further in crowded rooms).
    const bool t1_only = best_eval.tiers[1].failed > 0 && aimed_at == 1;
    auto run = [&](size_t k) {
      // A candidate begun past the time limit is the incumbent (never better):
      // one of a large room's rounds could otherwise run far past it.
      if (s.OutOfTime()) {
        trials[k] = best;
        evals[k] = best_eval;
        return;
      }
      Scene t = moves[k].scene;
      Solver::Multipliers local = s.rho;
      std::vector<IterationRecord> trace;
      std::vector<char> near = ItemsNearMove(best, t, opt.search_radius_m);
      const std::vector<char>* free_items = opt.search_radius_m >= 0 ? &near : nullptr;
      for (int outer = 0; outer < 2; ++outer)
        s.SolveWith(&t, t1_only ? 1 : 6, outer, 80, &local, &trace, nullptr, 1.0, free_items);
      s.SolveWith(&t, 1, 2, 100, &local, &trace, nullptr, 1.0, free_items);
      // Only a candidate better than the incumbent is kept: its evaluation
      // stops at the first tier that shows it worse.
      EvaluateOptions eo = SolverEvaluation();
      eo.stop_after = [&best_score](int tier, const Evaluation& e) {
        return best_score.BetterThan(TierScore::Of(e), tier);
      };
      evals[k] = Evaluate(t, room, set, eo);
      // A candidate that breaks T1 loses to the incumbent whatever else it
      // gains: the move is tried once more as made, solved for T1 alone.
      if (!t1_only && TierScore::Of(evals[k]).failures[1] > best_score.failures[1] && !s.OutOfTime()) {
        Scene u = moves[k].scene;
        for (int outer = 0; outer < 2; ++outer)
          s.SolveWith(&u, 1, outer, 100, &local, &trace, nullptr, 1.0, free_items);
        Evaluation ue = Evaluate(u, room, set, eo);
        // Still jammed against a held item: once more with every item free
        // (as the hygiene stage's solved candidates).
        if (free_items && ue.tiers[1].failed > 0 && !s.OutOfTime()) {
          s.SolveWith(&u, 1, 1, 60, &local, &trace);
          ue = Evaluate(u, room, set, eo);
        }
        // (An evaluation is cut short only when already worse than the
        // incumbent on T1, and T1 alone then decides between the two.)
        if (TierScore::Of(ue).BetterThan(TierScore::Of(evals[k]))) {
          t = std::move(u);
          evals[k] = std::move(ue);
        }
      }
      trials[k] = std::move(t);
    };
    RunCandidates(moves.size(), opt.threads, run);
    int pick = -1;
    TierScore pick_score = best_score;
    for (size_t k = 0; k < moves.size(); ++k) {
      TierScore sc = TierScore::Of(evals[k]);
      if (opt.verbose && getenv("F2S_DEBUG_SOLVE"))
        log("  candidate " + moves[k].description + ": failures per tier" + FailureSummary(sc, evals[k]));
      if (sc.BetterThan(pick_score)) { pick = int(k); pick_score = sc; }
    }
    result.search_trials += int(moves.size());
    idle = pick >= 0 ? 0 : idle + 1;
    focus_idle = pick >= 0 || aimed_at != 1 ? 0 : focus_idle + 1;
    if (focus_idle >= focus_rounds) {
      focus = 2;
      focus_idle = 0;
    }
    if (pick >= 0) {
      focus = 1;
      best = trials[pick];
      best_eval = evals[pick];
      best_score = pick_score;
      result.search_accepted++;
      log("search: " + moves[pick].description + " accepted; numeric passes " + std::to_string(best_eval.numeric_passed()) +
          "/" + std::to_string(best_eval.numeric_total()));
    }
    round_s = Seconds(round_start);
  }

  log("search: " + std::to_string(result.search_accepted) + " of " + std::to_string(result.search_trials) +
      " candidates accepted, at " + std::to_string(Seconds(s.start)).substr(0, 5) + " s");

  // solver/hygiene: items cut off from the entry, tucks, a door's approach
  // taken: moves aimed at them, kept by the order below (and only while the
  // input stays beaten).
  const ConstraintSet hygiene = HygieneConstraints(room, set);
  // Candidates' passing paths unmeasured; the report's before and after measured.
  auto hygiene_eval = [&](const Scene& sc, bool for_report = false) {
    return Evaluate(sc, room, hygiene, SolverEvaluation(for_report));
  };
  double hygiene_deadline = Seconds(s.start) + 0.85 * std::max(0.0, opt.time_limit_s - Seconds(s.start));
  // The last check of the file tells what checks cost here: the stage (and
  // its own first check) is skipped when two of them would pass its
  // deadline — a 1,000-item room would otherwise spend a minute past a
  // short limit.
  double check_cost = s.last_check_s;
  const bool hygiene_on = !s.OutOfTime() && Seconds(s.start) + 2 * check_cost < hygiene_deadline;
  auto hygiene_start = Clock::now();
  Evaluation best_hyg = hygiene_on ? hygiene_eval(best, true) : Evaluation{};
  // A first round checks every candidate twice over (the file and hygiene):
  // not begun when that alone would pass the deadline (large rooms).
  double first_round_s = (2 * batch + 1) * (check_cost + Seconds(hygiene_start));
  result.hygiene_before = best_hyg;
  const TierScore input_score = TierScore::Of(result.before);
  // The circulation goals (overlaps, items cut off, tucks) rank below the
  // file's tiers 1..rank (pass counts) and above the rest (rank 1, the
  // default: right after the hard tier); the other goals below every tier
  // of the file. Two phases when the circulation goals outrank some of the
  // file's tiers: first below every tier, then at the rank. What is free
  // is taken first: a stage that may trade a pass keeps the first trade it
  // finds, where a later round might have reached the same item at no cost.
  const int rank = std::clamp(opt.hygiene_rank, 0, 6);
  std::vector<int> phase_ranks = {6};
  if (rank < 6) phase_ranks.push_back(rank);
  int phase_rank = 6;
  auto hygiene_better = [&](const TierScore& cand, const TierScore& cand_hyg, const TierScore& cur,
                            const TierScore& cur_hyg) {
    return !input_score.BetterThan(cand) &&
           HygieneOrderBetter(cand, cand_hyg, cur, cur_hyg, phase_rank, kHygieneCirculationTiers, kHygieneTiers);
  };
  round_s = first_round_s;
  const double window_start = Seconds(s.start);
  for (size_t phase = 0; phase < phase_ranks.size(); ++phase) {
    // With every circulation goal met, the second order accepts a subset of
    // what the first did (it differs only on candidates that break one): the
    // first phase has already stopped finding any.
    const TierScore h = TierScore::HygieneOf(best_hyg);
    if (phase > 0 && std::all_of(&h.failures[1], &h.failures[kHygieneCirculationTiers + 1], [](int n) { return n == 0; }))
      break;
    phase_rank = phase_ranks[phase];
    // The first of two phases gets a third of the stage's time: at half, a
    // crowded room's second phase ran out of time (docs/benchmarks.md).
    const double phase_deadline = phase + 1 < phase_ranks.size()
                                      ? window_start + (hygiene_deadline - window_start) / 3
                                      : hygiene_deadline;
    for (int round = 0, idle = 0; hygiene_on && idle < opt.search_rounds && round < 10 * opt.search_rounds && !s.OutOfTime() &&
                                  Seconds(s.start) + round_s < phase_deadline;
         ++round) {
      auto round_start = Clock::now();
      const ConstraintSet hygiene_terms = GoalsThroughFirstFailing(hygiene, best_hyg);
      auto moves = ProposeMoves(best, room, hygiene, best_hyg, &rng, batch);
      // Moves for the file's failures too, under the same order: what a
      // hygiene move cost a tier ranked below it may be won back.
      for (auto& m : ProposeMoves(best, room, set, best_eval, &rng, std::max(1, batch / 2))) moves.push_back(std::move(m));
      if (moves.empty()) break;
      // Every move twice: as made (T1 polished only if it broke), and then
      // solved with the file's terms and the hygiene terms — the solve can
      // trade a pass the move alone keeps. The first round also tries the
      // hygiene terms alone, with no move.
      std::vector<Move> variants;
      std::vector<bool> solve;
      if (round == 0 && phase == 0) {
        variants.push_back(Move{"hygiene terms alone", best});
        solve.push_back(true);
      }
      for (auto& m : moves) {
        variants.push_back(Move{m.description + " (as moved)", m.scene});
        solve.push_back(false);
        variants.push_back(Move{m.description + " (solved)", std::move(m.scene)});
        solve.push_back(true);
      }
      moves = std::move(variants);
      std::vector<Scene> trials(moves.size());
      std::vector<Evaluation> evals(moves.size()), hyg(moves.size());
      std::vector<char> unmeasured(moves.size(), 0);
      auto run = [&](size_t k) {
        if (s.OutOfTime()) {  // the incumbent, as in the search
          trials[k] = best;
          evals[k] = best_eval;
          hyg[k] = best_hyg;
          return;
        }
        Scene t = moves[k].scene;
        Solver::Multipliers local = s.rho;
        std::vector<IterationRecord> trace;
        const EvaluateOptions eo = SolverEvaluation();
        if (!solve[k]) {
          ReattachChildren(&t, s.relatives);
          evals[k] = Evaluate(t, room, set, eo);
          if (evals[k].tiers[1].failed > 0) {
            s.SolveWith(&t, 1, 1, 60, &local, &trace);
            evals[k] = Evaluate(t, room, set, eo);
          }
        } else {
          // Local like the search's candidates; the first round's "hygiene
          // terms alone" moved nothing and frees every item.
          std::vector<char> near = ItemsNearMove(best, t, opt.search_radius_m);
          bool moved = std::find(near.begin(), near.end(), char(1)) != near.end();
          const std::vector<char>* free_items = opt.search_radius_m >= 0 && moved ? &near : nullptr;
          s.SolveWith(&t, 6, 0, 80, &local, &trace, &hygiene_terms, 1.0, free_items);
          s.SolveWith(&t, 1, 1, 60, &local, &trace, nullptr, 1.0, free_items);
          evals[k] = Evaluate(t, room, set, eo);
          // A local polish can jam a freed item against a held one (a bed 1 mm
          // into a nightstand outside the radius): polish once more with
          // every item free before the candidate is judged.
          if (free_items && evals[k].tiers[1].failed > 0) {
            s.SolveWith(&t, 1, 1, 60, &local, &trace);
            evals[k] = Evaluate(t, room, set, eo);
          }
        }
        // The goals rank after the file's tiers 1..phase_rank: a candidate
        // the incumbent beats there (or the input beats on the file) loses
        // whatever they say, and they go unmeasured (the pick beats the
        // incumbent, so it is no worse there either).
        const TierScore u = TierScore::Of(evals[k]);
        if (input_score.BetterThan(u) || CountsWorse(u, best_score, phase_rank))
          unmeasured[k] = 1;
        else
          hyg[k] = hygiene_eval(t);
        trials[k] = std::move(t);
      };
      RunCandidates(moves.size(), opt.threads, run);
      int pick = -1;
      TierScore pick_hyg = TierScore::HygieneOf(best_hyg), pick_score = best_score;
      for (size_t k = 0; k < moves.size(); ++k) {
        if (unmeasured[k]) continue;
        TierScore h = TierScore::HygieneOf(hyg[k]), u = TierScore::Of(evals[k]);
        if (opt.verbose && getenv("F2S_DEBUG_SOLVE")) {
          std::string g;
          for (int t = 1; t <= kHygieneTiers; ++t) g += " " + std::to_string(h.failures[t]);
          log("  hygiene candidate " + moves[k].description + ": hygiene fails" + g + ", tiers" + FailureSummary(u, evals[k]));
        }
        if (hygiene_better(u, h, pick_score, pick_hyg)) {
          pick = int(k);
          pick_hyg = h;
          pick_score = u;
        }
      }
      result.search_trials += int(moves.size());
      idle = pick >= 0 ? 0 : idle + 1;
      if (pick >= 0) {
        best = trials[pick];
        best_eval = evals[pick];
        best_score = TierScore::Of(best_eval);
        best_hyg = hyg[pick];
        result.hygiene_accepted++;
        std::string g;
        for (int t = 1; t <= kHygieneTiers; ++t) g += " " + std::to_string(pick_hyg.failures[t]);
        log("hygiene: " + moves[pick].description + " accepted; hygiene failures" + g);
      }
      round_s = Seconds(round_start);
    }
    if (hygiene_on)
      log("hygiene: " + std::string(phase_rank == 6 ? "below every tier" : "after tier " + std::to_string(phase_rank)) +
          ": " + std::to_string(result.hygiene_accepted) + " moves accepted so far, at " +
          std::to_string(Seconds(s.start)).substr(0, 5) + " s");
  }

  if (hygiene_on)
    log("hygiene: " + std::to_string(result.hygiene_accepted) + " moves accepted, at " +
        std::to_string(Seconds(s.start)).substr(0, 5) + " s");
  // Whole-degree facings always (the format's facings are integers; a
  // solved scene with 179.567 is not a file every reader takes). A rounding
  // that costs anything gets a short polish of T1 alone, of every tier, and
  // (after the hygiene stage) of every tier with the hygiene goals' terms,
  // each rounded again; the best is kept, by the hygiene stage's order when
  // it ran (a polish of the file's terms alone pulled a chair the stage had
  // drawn out back under its desk), unless even that is worse than the
  // input, which is then returned as it came.
  ReattachChildren(&best, s.relatives);
  auto final_score = [&](const Scene& sc, const Evaluation& e) {
    return std::make_pair(TierScore::Of(e), hygiene_on ? TierScore::HygieneOf(hygiene_eval(sc)) : TierScore{});
  };
  auto final_better = [&](const std::pair<TierScore, TierScore>& a, const std::pair<TierScore, TierScore>& b) {
    return StageOrderBetter(a.first, a.second, b.first, b.second, hygiene_on, rank);
  };
  Scene rounded = best;
  s.Finalize(&rounded);
  Evaluation re = s.Eval(rounded);
  auto rs_pair = final_score(rounded, re);
  const auto best_pair = std::make_pair(best_score, hygiene_on ? TierScore::HygieneOf(best_hyg) : TierScore{});
  const bool rounding_cost = final_better(best_pair, rs_pair);
  const ConstraintSet final_hygiene_terms =
      hygiene_on && rounding_cost ? GoalsThroughFirstFailing(hygiene, best_hyg) : ConstraintSet{};
  if (rounding_cost)
    for (int variant = 0; variant < (hygiene_on ? 3 : 2); ++variant) {
      Scene polished = rounded;
      s.SolveWith(&polished, variant == 0 ? 1 : 6, 0, 50, &s.rho, &result.trace, variant == 2 ? &final_hygiene_terms : nullptr);
      ReattachChildren(&polished, s.relatives);
      s.Finalize(&polished);
      Evaluation pe = s.Eval(polished);
      auto ps_pair = final_score(polished, pe);
      if (final_better(ps_pair, rs_pair)) {
        rounded = std::move(polished);
        re = std::move(pe);
        rs_pair = ps_pair;
      }
    }
  const TierScore rs = rs_pair.first;
  if (TierScore::Of(result.before).BetterThan(rs)) {
    best = input;
    best_eval = result.before;
  } else {
    best = std::move(rounded);
    best_eval = std::move(re);
  }
  // The goals after the stage (and the rounding); skipped with the stage,
  // or taken from its last accepted state when the time is already up.
  if (hygiene_on) result.hygiene_after = s.OutOfTime() ? best_hyg : hygiene_eval(best, true);
  result.timed_out = s.OutOfTime();
  result.scene = best;
  result.after = Evaluate(best, room, set);  // with paths, for the report
  result.time_s = Seconds(s.start);
  return result;
}

// Nothing left to win: every numeric constraint and every hygiene goal met.
bool Flawless(const SolveResult& r) {
  auto clean = [](const Evaluation& e) {
    for (int t = 1; t <= 6; ++t)
      if (e.tiers[t].failed > 0) return false;
    return true;
  };
  return clean(r.after) && (r.hygiene_after.results.empty() || clean(r.hygiene_after));
}

// Start a against start b: by the hygiene stage's order where both ran it.
bool StartBetter(const SolveResult& a, const SolveResult& b, int rank) {
  return StageOrderBetter(TierScore::Of(a.after), TierScore::HygieneOf(a.hygiene_after), TierScore::Of(b.after),
                          TierScore::HygieneOf(b.hygiene_after),
                          !a.hygiene_after.results.empty() && !b.hygiene_after.results.empty(), rank);
}

}  // namespace

// The share of the first start's time a later one needs left to begin.
constexpr double kLaterStartShare = 0.5;
// The start (0-based) that solves a layout built afresh.
constexpr int kBuiltStart = 2;

SolveResult SolveLayout(const Scene& input, const RoomModel& room, const ConstraintSet& set, const SolveOptions& opt) {
  const Clock::time_point start = Clock::now();
  const std::vector<FloorAreaExcess> excess = FloorAreaExcesses(input, room, set);
  if (opt.verbose)
    for (const auto& e : excess) std::cerr << "f2s solve: no layout can meet T1 here: " << Describe(e) << "\n";
  SolveResult best = SolveOneStart(input, input, room, set, opt, start);
  const double first_s = best.time_s;
  int starts = 1, trials = best.search_trials, accepted = best.search_accepted, restarts = best.restarts_used;
  bool timed_out = best.timed_out;
  for (int k = 1; k < opt.starts && !Flawless(best); ++k) {
    // Another start only where it can run most of its course: with at
    // least half the first one's time left (always, under a limit that does
    // not bind, so the result still does not depend on the thread count).
    // One cut short still ends whole and can only be kept if better; a
    // start that took over half the limit would otherwise leave the rest of
    // it unused (the U-shaped studio of outside_rooms_4: 15.5 of 30 s).
    if ((opt.cancel && opt.cancel->load()) || opt.time_limit_s - Seconds(start) < kLaterStartShare * first_s) break;
    SolveOptions o = opt;
    o.seed = opt.seed + unsigned(k);
    // The third start builds its layout afresh (solver/constructive_start):
    // the others solve from the input, each with its own seed. Two from the
    // input come first: the input is what its author meant, and on the
    // suites a built start was about as good as another seed (a basin no
    // seed reaches, not a better method; docs/benchmarks.md, session 12).
    const bool build = k == kBuiltStart;
    std::mt19937 build_rng(o.seed);
    const Scene built = build ? ConstructiveLayout(input, room, set, &build_rng) : Scene{};
    if (build && getenv("F2S_DUMP_BUILT")) WriteScene(built, getenv("F2S_DUMP_BUILT"));
    SolveResult r = SolveOneStart(input, build ? built : input, room, set, o, start);
    ++starts;
    trials += r.search_trials;
    accepted += r.search_accepted;
    restarts += r.restarts_used;
    timed_out = timed_out || r.timed_out;
    const bool better = StartBetter(r, best, opt.hygiene_rank);
    if (opt.verbose)
      std::cerr << "f2s solve: start " << k + 1 << " (seed " << o.seed << (build ? ", built afresh" : "")
                << "): numeric passes " << r.after.numeric_passed()
                << (better ? ", the best so far" : ", kept the earlier") << "\n";
    if (better) {
      best = std::move(r);
      best.start_chosen = k;
    }
  }
  best.starts_run = starts;
  best.search_trials = trials;
  best.search_accepted = accepted;
  best.restarts_used = restarts;
  best.timed_out = timed_out;
  best.time_s = Seconds(start);
  best.floor_area_excess = excess;
  return best;
}

int DefaultSolverThreads() {
  unsigned n = std::thread::hardware_concurrency();
  return int(std::clamp(n == 0 ? 1u : n, 1u, 4u));
}

}  // namespace f2s
