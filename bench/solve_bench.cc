// Solver and repair-loop benchmarks (issue 6).
//
//   BM_Solve/<example>            SolveLayout on examples/<example> (seed 1, one thread,
//                                 time limit F2S_BENCH_TIME_LIMIT, default 30 s), one
//                                 iteration; counters: per-tier time (Ceres + term
//                                 compilation + exact checks, from SolveResult::tiers) and
//                                 iterations, T1 failures left, numeric checks passed
//   BM_Repair/<example>           the scripted repair loop on the same input; counters:
//                                 exact-check evaluations, actions, T1 failures left, numeric
//                                 checks passed
//   BM_SolveGenerated/N           generate/room_generator.h rooms, N = 10, 25, 50, 100, 200
//   BM_RepairGenerated/N          (seed 1, rectangular), solved and repaired
//   BM_BuildStart/<example>       solver/constructive_start's layout for the third start
//   BM_BuildStartGenerated/N      (seed 2), on the examples and the generated rooms up to
//                                 kMaxConstructiveItems movable floor items
//
// Run (Release build):
//   build/bench/bench_solve --benchmark_counters_tabular=true
// Filter with --benchmark_filter=BM_Repair/ etc.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "checks/evaluate.h"
#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "generate/room_generator.h"
#include "solver/constructive_start.h"
#include "solver/layout_solver.h"
#include "solver/repair.h"

namespace f2s {
namespace {

struct Inputs {
  Scene scene;
  RoomModel room;
  ConstraintSet set;
};

double TimeLimit() {
  const char* v = std::getenv("F2S_BENCH_TIME_LIMIT");
  return v ? std::atof(v) : 30.0;
}

Inputs LoadDir(const std::string& dir) {
  Inputs in;
  in.scene = LoadScene(dir + "/scene.json");
  in.room = BuildRoom(in.scene, dir + "/scene.json");
  in.set = LoadConstraints(dir + "/constraints.json");
  BindToScene(&in.set, in.scene);
  return in;
}

Inputs Generated(int n) {
  GenerateOptions g;
  g.items = n;
  g.seed = 1;
  GeneratedCase c = GenerateRoom(g);
  Inputs in;
  in.scene = SceneFromJson(Json::parse(SceneText(c)), "generated.scene.json");
  in.room = BuildRoom(in.scene, "generated.scene.json");
  in.set = ParseConstraints(Json::parse(ConstraintsText(c)), "generated.constraints.json");
  BindToScene(&in.set, in.scene);
  return in;
}

void SolveCounters(benchmark::State& state, const SolveResult& r) {
  std::map<int, double> tier_s;
  std::map<int, int> tier_it;
  for (const auto& t : r.tiers) {
    tier_s[t.tier] += t.time_s + t.build_s + t.check_s;
    tier_it[t.tier] += t.iterations;
  }
  for (int k = 1; k <= 6; ++k) {
    state.counters["T" + std::to_string(k) + "_s"] = tier_s[k];
    state.counters["T" + std::to_string(k) + "_it"] = tier_it[k];
  }
  state.counters["solve_s"] = r.time_s;
  state.counters["T1_fail"] = r.after.tiers[1].failed;
  state.counters["passed"] = r.after.numeric_passed();
  state.counters["numeric"] = r.after.numeric_total();
  state.counters["timed_out"] = r.timed_out;
}

void RepairCounters(benchmark::State& state, const RepairResult& r) {
  state.counters["checks"] = r.check_evaluations;
  state.counters["actions"] = r.actions;
  state.counters["repair_s"] = r.time_s;
  state.counters["T1_fail"] = r.after.tiers[1].failed;
  state.counters["passed"] = r.after.numeric_passed();
  state.counters["numeric"] = r.after.numeric_total();
}

void RunSolve(benchmark::State& state, const Inputs& in) {
  SolveOptions o;
  o.time_limit_s = TimeLimit();
  SolveResult last;
  for (auto _ : state) {
    last = SolveLayout(in.scene, in.room, in.set, o);
    benchmark::DoNotOptimize(last.after.numeric_passed());
  }
  SolveCounters(state, last);
}

void RunBuild(benchmark::State& state, const Inputs& in) {
  for (auto _ : state) {
    std::mt19937 rng(2);
    Scene built = ConstructiveLayout(in.scene, in.room, in.set, &rng);
    benchmark::DoNotOptimize(built.furniture.data());
  }
}

void RunRepair(benchmark::State& state, const Inputs& in) {
  RepairResult last;
  for (auto _ : state) {
    auto policy = MakeScriptedPolicy();
    last = RepairLayout(in.scene, in.room, in.set, *policy);
    benchmark::DoNotOptimize(last.after.numeric_passed());
  }
  RepairCounters(state, last);
}

std::vector<std::string> ExampleDirs() {
  std::vector<std::string> out;
  std::filesystem::path root = std::filesystem::path(F2S_SOURCE_DIR) / "examples";
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (e.is_directory() && std::filesystem::exists(e.path() / "scene.json") &&
        std::filesystem::exists(e.path() / "constraints.json"))
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace
}  // namespace f2s

int main(int argc, char** argv) {
  using namespace f2s;
  static std::map<std::string, Inputs> cases;  // loaded once, outlive the benchmarks
  for (const auto& dir : ExampleDirs()) {
    std::string name = std::filesystem::path(dir).filename().string();
    cases.emplace(name, LoadDir(dir));
  }
  for (const auto& [name, in] : cases) {
    const Inputs* p = &in;
    benchmark::RegisterBenchmark(("BM_Solve/" + name).c_str(), [p](benchmark::State& s) { RunSolve(s, *p); })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const auto& [name, in] : cases) {
    const Inputs* p = &in;
    benchmark::RegisterBenchmark(("BM_Repair/" + name).c_str(), [p](benchmark::State& s) { RunRepair(s, *p); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5)
        ->UseRealTime();
  }
  static std::map<int, Inputs> generated;
  for (int n : {10, 25, 50, 100, 200}) generated.emplace(n, Generated(n));
  for (const auto& [n, in] : generated) {
    const Inputs* p = &in;
    benchmark::RegisterBenchmark(("BM_SolveGenerated/" + std::to_string(n)).c_str(), [p](benchmark::State& s) { RunSolve(s, *p); })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const auto& [n, in] : generated) {
    const Inputs* p = &in;
    benchmark::RegisterBenchmark(("BM_RepairGenerated/" + std::to_string(n)).c_str(), [p](benchmark::State& s) { RunRepair(s, *p); })
        ->Iterations(n >= 100 ? 1 : 3)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const auto& [name, in] : cases) {
    const Inputs* p = &in;
    benchmark::RegisterBenchmark(("BM_BuildStart/" + name).c_str(), [p](benchmark::State& s) { RunBuild(s, *p); })
        ->Unit(benchmark::kMillisecond);
  }
  for (int n : {25, 50}) {
    const Inputs* p = &generated.at(n);
    benchmark::RegisterBenchmark(("BM_BuildStartGenerated/" + std::to_string(n)).c_str(),
                                 [p](benchmark::State& s) { RunBuild(s, *p); })
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
