// Planning with obstacles: one classic TEB plan (reference_A's manoeuvre) among
// 10, 100 and 1000 random point obstacles kept 0.6 m off the straight line,
// reference_B and reference_C, a BARN world with its global path, an MRPB map
// (map_server YAML, straight band across the office); one exact signed-distance
// query per footprint type; building a map scene; a BARN world without its
// global path (the detour search, teb/detour.h) and the search alone.
#include <benchmark/benchmark.h>

#include <random>

#include "bench/bench_problems.h"
#include "collision/occupancy_map.h"
#include "collision/scene.h"
#include "core/json_io.h"
#include "teb/detour.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

using bench::Barn;
using bench::Reference;
using bench::Shared;

Problem WithPointObstacles(int count) {
  Problem p = Reference("reference_A");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  while (static_cast<int>(p.obstacles.size()) < count) {
    Obstacle o;
    o.position = {u(rng), u(rng)};
    if (std::abs(o.position.y - 5.0) < 0.6) continue;
    p.obstacles.push_back(o);
  }
  return p;
}

Problem Mrpb() {
  const std::string text = R"({"start": {"x": -5.0, "y": -5.5, "theta": 0.0},
    "goal": {"x": 0.0, "y": -5.5, "theta": 0.0},
    "robot": {"footprint": {"type": "circle", "radius": 0.2}, "max_vel_x": 0.5, "max_vel_theta": 1.0,
              "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
    "map": {"yaml": "mrpb_office01add/map.yaml"},
    "obstacle_options": {"min_obstacle_dist": 0.2, "inflation_dist": 0.3}})";
  StatusOr<Problem> p = ParseProblem(text, Shared("datasets/maps"));
  // Read once, as a loader does: a plan reads no files.
  if (!p.ok() || !LoadMapFiles(&*p).ok()) return Problem();
  return *p;
}

void Plan(benchmark::State& state, const Problem& p) {
  Result last;
  for (auto _ : state) {
    StatusOr<Result> r = Planner().Plan(p);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.duration);
  }
  state.counters["poses"] = last.stats.poses;
  state.counters["obstacles"] = static_cast<double>(p.obstacles.size());
  state.counters["min_clearance"] = last.min_clearance.value_or(-1);
  state.counters["velocity_excess"] = last.violations.velocity;
  state.counters["acceleration_excess"] = last.violations.acceleration;
  state.counters["feasible"] = last.feasible;
}

void BM_PlanPointObstacles(benchmark::State& state) {
  Plan(state, WithPointObstacles(static_cast<int>(state.range(0))));
}
void BM_ReferenceB(benchmark::State& state) {
  Plan(state, Reference("reference_B"));
}
void BM_ReferenceC(benchmark::State& state) {
  Plan(state, Reference("reference_C"));
}
void BM_Barn0(benchmark::State& state) { Plan(state, Barn(0)); }
void BM_MrpbOffice(benchmark::State& state) { Plan(state, Mrpb()); }
void BM_Barn0_NoGlobalPath(benchmark::State& state) {
  Problem p = Barn(0);
  p.initial_path.clear();
  Plan(state, p);
}

// The detour search alone on BARN world 0 (its straight line crosses the
// field) at a resolution of range(0) mm.
void BM_DetourSearch_Barn0(benchmark::State& state) {
  const Problem p = Barn(0);
  StatusOr<std::shared_ptr<const CollisionScene>> scene =
      CollisionScene::Build(p);
  if (!scene.ok()) return state.SkipWithError("no scene");
  const Footprint fp = Footprint::From(p.config.robot.footprint);
  DetourOptions o;
  o.resolution = 1e-3 * static_cast<double>(state.range(0));
  o.blocked = InscribedRadius(fp);
  o.wanted = fp.bounding_radius + p.config.obstacles.min_obstacle_dist;
  DetourResult r;
  for (auto _ : state) {
    r = SearchDetour(**scene, p.start.pose.position(), p.goal.pose.position(),
                     o);
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["waypoints"] = static_cast<double>(r.path.size());
  state.counters["cells"] = r.cells_evaluated;
}

// A control loop's case: the planner (and its scene) is kept, the problem
// planned again.
void BM_MrpbOffice_Replan(benchmark::State& state) {
  const Problem p = Mrpb();
  Planner planner;
  if (!planner.Plan(p).ok()) return state.SkipWithError("plan failed");
  for (auto _ : state) {
    planner.Reset();  // same cold band each time; only the scene is reused
    benchmark::DoNotOptimize(planner.Plan(p).ok());
  }
}

void BM_SceneBuild_MrpbOffice(benchmark::State& state) {
  const Problem p = Mrpb();
  for (auto _ : state) benchmark::DoNotOptimize(CollisionScene::Build(p).ok());
}

void BM_DistanceQuery(benchmark::State& state) {
  FootprintSpec f;
  f.type = static_cast<FootprintSpec::Type>(state.range(0));
  f.radius = 0.2;
  f.front_offset = 0.2;
  f.front_radius = 0.2;
  f.rear_offset = -0.2;
  f.rear_radius = 0.2;
  f.line_start = {-0.3, 0};
  f.line_end = {0.3, 0};
  f.vertices = {{-0.3, -0.2}, {0.3, -0.2}, {0.3, 0.2}, {-0.3, 0.2}};
  const Footprint fp = Footprint::From(f);
  const ConvexShape obstacle{{{1, -0.3}, {1.5, -0.3}, {1.5, 0.4}, {1, 0.4}}, 0};
  Pose2 pose(0, 0, 0.3);
  for (auto _ : state) {
    pose.theta() += 1e-9;
    benchmark::DoNotOptimize(fp.SignedDistanceTo(pose.data(), obstacle));
  }
  state.SetLabel(FootprintTypeName(f.type) + std::string(" vs box"));
}

BENCHMARK(BM_PlanPointObstacles)
    ->Arg(0)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceB)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceC)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Barn0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrpbOffice)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Barn0_NoGlobalPath)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetourSearch_Barn0)
    ->Arg(50)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MrpbOffice_Replan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SceneBuild_MrpbOffice)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DistanceQuery)->DenseRange(0, 4)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace tebvs

BENCHMARK_MAIN();
