// Exact-check benchmarks (issue 3). Targets: a full check of the spare room
// under 20 ms, one path_clearance under 5 ms.
//
//   BM_EvaluateSpareRoom        Evaluate(examples/spare_room), every mode, as `f2s check` runs it
//   BM_EvaluateSpareRoom_MemoWarm  the same, geometry/free_space's memo kept between iterations
//                               (the others clear it: each iteration is a first check)
//   BM_EvaluateSpareRoomSolved  the same constraints on bench/data/spare_room.solved.scene.json
//                               (f2s solve --seed 1 output: its paths pass, so the widths are bisected)
//   BM_PathClearance/*          one path_clearance check: a fresh context (the exact clearance
//                               solver is built inside) or a warm one (solver cached, as Evaluate
//                               shares it between the path constraints of a mode)
//   BM_EvaluateGenerated100     a generated 12 x 10 m room with 100 boxes on a jittered grid,
//                               a door, path_clearance, no_overlap, inside_room, clearance_zone
//   BM_ClearanceLattice_Generated100  the clearance solver's nearest-site query at every point
//                               of a 5 cm lattice of that room (what pockets and navigability ask)
//   BM_ShortestPath_Generated100      its shortest 0.5 m path, door to the far wall (the path
//                               surrogate's question)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "checks/checks.h"
#include "checks/evaluate.h"
#include "checks/layout.h"
#include "dsl/constraints_io.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"
#include "geometry/clearance.h"
#include "geometry/free_space.h"

namespace f2s {
namespace {

std::string SourcePath(const std::string& rel) { return std::string(F2S_SOURCE_DIR) + "/" + rel; }

struct Inputs {
  Scene scene;
  RoomModel room;
  ConstraintSet set;
};

Inputs LoadFiles(const std::string& scene_path, const std::string& constraints_path) {
  Inputs in;
  in.scene = LoadScene(scene_path);
  in.room = BuildRoom(in.scene, scene_path);
  in.set = LoadConstraints(constraints_path);
  BindToScene(&in.set, in.scene);
  return in;
}

const Inputs& SpareRoom() {
  static const Inputs in = LoadFiles(SourcePath("examples/spare_room/scene.json"), SourcePath("examples/spare_room/constraints.json"));
  return in;
}
const Inputs& SpareRoomSolved() {
  static const Inputs in =
      LoadFiles(SourcePath("bench/data/spare_room.solved.scene.json"), SourcePath("examples/spare_room/constraints.json"));
  return in;
}

// ------------------------------------------------------------- the generator

// A deterministic 64-bit LCG (Knuth's MMIX constants): the same room on every
// platform, unlike the standard distributions.
struct Lcg {
  uint64_t s;
  double Uniform(double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

Json Wall(const std::string& name, double x, double z, double length, double facing) {
  return Json{{"name", name}, {"location", {x, 1.25, z}}, {"dimensions", {length, 2.5, 0.1}}, {"facing", facing}};
}

// 12 x 10 m (x in [-6, 6], z in [-5, 5]); 10 x 10 boxes about 0.5 x 0.4 m,
// facing south, on a 1.2 x 1.0 m grid jittered by up to 4 cm (sizes by 3 cm):
// north-south aisles at least 0.59 m wide, east-west ones 0.49 m. A door in
// the south wall opens on the aisle x = 0. Every constraint passes: paths at
// 0.5 m (door to the far wall) and 0.4 m (door to a west-column box's front),
// 0.2 m front clearances, inside_room and no_overlap over all 100.
Inputs Generated100() {
  Lcg rng{20260101};
  Json rs = Json::array({Wall("wall_n", 0, -5.05, 12, 180), Wall("wall_e", 6.05, 0, 10, 270), Wall("wall_s", 0, 5.05, 12, 0),
                         Wall("wall_w", -6.05, 0, 10, 90)});
  rs.push_back({{"name", "door_main"}, {"type", "door"}, {"location", {0, 1.05, 5.05}}, {"dimensions", {0.9, 2.1, 0.1}},
                {"facing", 0}, {"swing", "out"}});
  Json furniture = Json::array();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      double x = -5.4 + 1.2 * i + rng.Uniform(-0.04, 0.04), z = -4.5 + 1.0 * j + rng.Uniform(-0.04, 0.04);
      double w = 0.5 + rng.Uniform(-0.03, 0.03), d = 0.4 + rng.Uniform(-0.03, 0.03), h = 0.75 + rng.Uniform(-0.1, 0.1);
      furniture.push_back({{"name", "box_" + std::to_string(i) + "_" + std::to_string(j)},
                           {"orientation", "directional"},
                           {"location", {x, 0.5 * h, z}},
                           {"dimensions", {w, h, d}},
                           {"facing", 180},
                           {"placement", "floor"}});
    }
  Json constraints = Json::array({
      {{"id", "S1-inside"}, {"criterion", "S1"}, {"kind", "inside_room"}},
      {{"id", "S1-overlap"}, {"criterion", "S1"}, {"kind", "no_overlap"}},
      {{"id", "E1-door-north"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
       {"to", "point:[0, -4.0]"}, {"min_width_m", 0.5}},
      {{"id", "E1-door-west"}, {"criterion", "E1"}, {"kind", "path_clearance"}, {"from", "door:door_main"},
       {"to", "box_0_5"}, {"min_width_m", 0.40}},
      {{"id", "E2-fronts"}, {"criterion", "E2"}, {"kind", "clearance_zone"}, {"targets", "all"}, {"side", "front"},
       {"depth_m", 0.2}},
  });
  Inputs in;
  in.scene = SceneFromJson(Json{{"room_structure", rs}, {"furniture", furniture}}, "generated100");
  in.room = BuildRoom(in.scene, "generated100");
  in.set = ParseConstraints(Json{{"format", "function2scene/constraints@1"}, {"constraints", constraints}}, "generated100");
  BindToScene(&in.set, in.scene);
  return in;
}

const Inputs& Generated() {
  static const Inputs in = Generated100();
  return in;
}

// ------------------------------------------------------------------ benchmarks

// `memo`: keep geometry/free_space's memo between iterations. Off, each
// iteration computes its exact free areas as a first check of a layout does
// (one input repeated would otherwise time table lookups).
void RunEvaluate(benchmark::State& state, const Inputs& in, bool memo = false) {
  int failed = 0;
  for (auto _ : state) {
    if (!memo) ClearFreeSpaceMemo();
    Evaluation e = Evaluate(in.scene, in.room, in.set);
    failed = 0;
    for (const auto& r : e.results) failed += r.fail();
    benchmark::DoNotOptimize(e.results.data());
  }
  state.counters["failed"] = failed;
}

void BM_EvaluateSpareRoom(benchmark::State& state) { RunEvaluate(state, SpareRoom()); }
void BM_EvaluateSpareRoomSolved(benchmark::State& state) { RunEvaluate(state, SpareRoomSolved()); }
void BM_EvaluateSpareRoom_MemoWarm(benchmark::State& state) { RunEvaluate(state, SpareRoom(), true); }
void BM_EvaluateGenerated100(benchmark::State& state) {
  const Inputs& in = Generated();
  RunEvaluate(state, in);
  state.counters["items"] = double(in.scene.furniture.size());
}

const Constraint& FindConstraint(const ConstraintSet& set, const std::string& id) {
  for (const auto& c : set.constraints)
    if (c.id == id) return c;
  throw std::runtime_error("no constraint " + id);
}

// One path_clearance check in one mode. `warm`: the context (and its cached
// clearance solver) persists across iterations.
void RunPath(benchmark::State& state, const Inputs& in, const std::string& id, const std::string& mode, bool warm) {
  const Constraint& c = FindConstraint(in.set, id);
  const Mode* m = in.set.FindMode(mode);
  ModeLayout layout = BuildModeLayout(in.scene, *m);
  CheckContext shared(in.scene, in.room, in.set, *m, layout);
  CheckResult r;
  for (auto _ : state) {
    if (warm) {
      r = CheckPathClearance(c, shared);
    } else {
      CheckContext ctx(in.scene, in.room, in.set, *m, layout);
      r = CheckPathClearance(c, ctx);
    }
    benchmark::DoNotOptimize(r.measured);
  }
  state.counters["pass"] = r.pass();
  state.counters["max_width_m"] = r.data.value("max_width_m", 0.0);
}

void BM_PathClearance_SpareRoom_Cold(benchmark::State& s) { RunPath(s, SpareRoom(), "E1-door-desk", "office", false); }
void BM_PathClearance_SpareRoom_Warm(benchmark::State& s) { RunPath(s, SpareRoom(), "E1-door-desk", "office", true); }
void BM_PathClearance_SpareRoomSolved_Cold(benchmark::State& s) { RunPath(s, SpareRoomSolved(), "E1-door-desk", "office", false); }
void BM_PathClearance_SpareRoomSolved_Warm(benchmark::State& s) { RunPath(s, SpareRoomSolved(), "E1-door-desk", "office", true); }
void BM_PathClearance_Generated100_Cold(benchmark::State& s) { RunPath(s, Generated(), "E1-door-north", "default", false); }

// The solver of the generated room's default mode, built once.
const ClearanceSolver& GeneratedClearance() {
  static const Inputs& in = Generated();
  static const ModeLayout layout = BuildModeLayout(in.scene, *in.set.FindMode("default"));
  static const CheckContext ctx(in.scene, in.room, in.set, *in.set.FindMode("default"), layout);
  return ctx.Clearance();
}

void BM_ClearanceLattice_Generated100(benchmark::State& state) {
  const ClearanceSolver& cs = GeneratedClearance();
  double sum = 0;
  int points = 0;
  for (auto _ : state) {
    sum = 0;
    points = 0;
    for (double x = -5.975; x < 6.0; x += 0.05)
      for (double z = -4.975; z < 5.0; z += 0.05, ++points) sum += cs.Clearance(Vec2(x, z));
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points"] = points;
  state.counters["mean_clearance_m"] = sum / points;
}

void BM_ShortestPath_Generated100(benchmark::State& state) {
  const ClearanceSolver& cs = GeneratedClearance();
  std::vector<Vec2> path;
  for (auto _ : state) {
    path = cs.ShortestPath(PathEnd::Point(Vec2(0.0, 4.6)), PathEnd::Point(Vec2(0.0, -4.0)), 0.5);
    benchmark::DoNotOptimize(path.data());
  }
  state.counters["waypoints"] = double(path.size());
}

BENCHMARK(BM_EvaluateSpareRoom)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateSpareRoomSolved)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateSpareRoom_MemoWarm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathClearance_SpareRoom_Cold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathClearance_SpareRoom_Warm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathClearance_SpareRoomSolved_Cold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathClearance_SpareRoomSolved_Warm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PathClearance_Generated100_Cold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateGenerated100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ClearanceLattice_Generated100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShortestPath_Generated100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace f2s

BENCHMARK_MAIN();
