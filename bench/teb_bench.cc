// One classic TEB plan, cold (fresh planner) and warm (the previous solution,
// start moved by one 0.1 s control step along it), on straight bands of about
// 20, 50, 100, 200 and 400 poses and on ../shared/bench/reference_A.json; and
// the solver choices measured against their alternatives (dt kept above dt_min
// by bounds instead of the manifold, dense QR instead of sparse Cholesky,
// ceres::Solve instead of the banded LM). Counters: poses of the returned band,
// Ceres iterations.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "admm/admm.h"
#include "bench/bench_problems.h"
#include "core/json_io.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

// A straight drive whose band settles at about `poses` poses (0.5 m/s, dt_ref
// 0.3 s).
Problem StraightProblem(int poses) {
  Problem p;
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 1.0;
  p.config.robot.acc_lim_x = 0.5;
  p.config.robot.acc_lim_theta = 1.0;
  p.config.trajectory.max_samples = 1000;
  const double length =
      0.5 * 0.3 * (poses - 1) * 0.93;  // ramps slow the band down a little
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(length, 0, 0);
  return p;
}

Problem ReferenceProblem(const char* name) {
  StatusOr<Problem> p =
      LoadProblemFile(bench::Shared("bench/") + name + ".json");
  return p.ok() ? *p : StraightProblem(56);
}

void Report(benchmark::State& state, const Result& r) {
  const Violations& v = r.violations;
  state.counters["limit_excess"] =
      std::max({v.velocity, v.angular_velocity, v.acceleration,
                v.angular_acceleration, v.turning_radius, v.clearance});
  state.counters["kinematics_excess"] = v.kinematics;
  state.counters["poses"] = r.stats.poses;
  state.counters["ceres_iterations"] = r.stats.ceres_iterations;
  state.counters["velocity_excess"] = r.violations.velocity;
  state.counters["acceleration_excess"] = r.violations.acceleration;
  state.counters["admm_iterations"] = r.stats.admm_iterations;
}

void Cold(benchmark::State& state, const Problem& p, SolverSettings settings) {
  Result last;
  for (auto _ : state) {
    // MakePlanner plans method teb exactly as Planner does, and teb_vs too.
    StatusOr<Result> r = MakePlanner(settings).Plan(p);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.duration);
  }
  Report(state, last);
}

// The receding-horizon case: the planner keeps its band; the robot has moved
// 0.1 s along it.
void Warm(benchmark::State& state, const Problem& p) {
  Planner planner;
  StatusOr<Result> first = planner.Plan(p);
  if (!first.ok()) {
    state.SkipWithError(first.status().message().c_str());
    return;
  }
  Result last;
  for (auto _ : state) {
    state.PauseTiming();
    Planner warm_planner;
    StatusOr<Result> again = warm_planner.Plan(p);
    Problem moved = p;
    // Pose 0.1 s along the plan (interpolated), with that segment's velocity.
    const auto& T = again->trajectory;
    size_t i = 0;
    while (i + 2 < T.size() && T[i + 1].t < 0.1) ++i;
    const double f = std::min(1.0, (0.1 - T[i].t) / (T[i + 1].t - T[i].t));
    moved.start.pose = Pose2(
        T[i].x + f * (T[i + 1].x - T[i].x), T[i].y + f * (T[i + 1].y - T[i].y),
        T[i].theta + f * std::remainder(T[i + 1].theta - T[i].theta, 2 * M_PI));
    moved.start.v = T[i].v;
    moved.start.omega = T[i].omega;
    state.ResumeTiming();
    StatusOr<Result> r = warm_planner.Plan(moved);
    last = std::move(r).value();
    benchmark::DoNotOptimize(last.duration);
  }
  Report(state, last);
}

void BM_PlanCold(benchmark::State& state) {
  Cold(state, StraightProblem(state.range(0)), SolverSettings());
}
void BM_PlanWarm(benchmark::State& state) {
  Warm(state, StraightProblem(state.range(0)));
}
void BM_PlanCold_DtBounds(benchmark::State& state) {
  SolverSettings s;
  s.dt_bound_with_manifold = false;
  Cold(state, StraightProblem(state.range(0)), s);
}
void BM_PlanCold_CeresSparse(benchmark::State& state) {
  SolverSettings s;
  s.banded_solver = false;
  Cold(state, StraightProblem(state.range(0)), s);
}
void BM_PlanCold_DenseQR(benchmark::State& state) {
  SolverSettings s;
  s.banded_solver = false;
  s.dense_linear_solver = true;
  Cold(state, StraightProblem(state.range(0)), s);
}
// TEB-VS (admm/) on the same problems, for the side-by-side ratio.
void ColdTebVs(benchmark::State& state, Problem p) {
  p.method = Method::kTebVs;
  Cold(state, p, SolverSettings());
}
void BM_ReferenceA_TebVs(benchmark::State& state) {
  ColdTebVs(state, ReferenceProblem("reference_A"));
}
void BM_PlanCold_TebVs(benchmark::State& state) {
  ColdTebVs(state, StraightProblem(state.range(0)));
}

void BM_ReferenceA_Cold(benchmark::State& state) {
  Cold(state, ReferenceProblem("reference_A"), SolverSettings());
}
void BM_ReferenceA_Warm(benchmark::State& state) {
  Warm(state, ReferenceProblem("reference_A"));
}
void BM_ReferenceA_Cold_CeresSparse(benchmark::State& state) {
  SolverSettings s;
  s.banded_solver = false;
  Cold(state, ReferenceProblem("reference_A"), s);
}
void BM_ReferenceA_Cold_DtBounds(benchmark::State& state) {
  SolverSettings s;
  s.dt_bound_with_manifold = false;
  Cold(state, ReferenceProblem("reference_A"), s);
}

BENCHMARK(BM_PlanCold)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanWarm)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCold_DtBounds)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCold_CeresSparse)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCold_DenseQR)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceA_Cold)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceA_TebVs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanCold_TebVs)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceA_Warm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceA_Cold_CeresSparse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReferenceA_Cold_DtBounds)->Unit(benchmark::kMillisecond);

// A plan with max_solve_time far below the solve time of a large problem
// (bench::LargeProblem): how long past the budget the planner returns.
// Counter overrun_ms = solve time - budget; time_limit = 1 when the status
// says so.
void BM_TimeBudget(benchmark::State& state) {
  Problem p = bench::LargeProblem();
  p.method = state.range(0) ? Method::kTebVs : Method::kTeb;
  const double budget = state.range(1) * 1e-3;
  p.config.optimization.max_solve_time = budget;
  Result last;
  double worst = 0.0;
  for (auto _ : state) {
    StatusOr<Result> r = MakePlanner().Plan(p);
    if (!r.ok()) {
      state.SkipWithError(r.status().message().c_str());
      return;
    }
    last = std::move(r).value();
    worst = std::max(worst, last.stats.solve_time_ms - budget * 1e3);
  }
  state.counters["overrun_ms"] = last.stats.solve_time_ms - budget * 1e3;
  state.counters["worst_overrun_ms"] = worst;
  state.counters["time_limit"] = last.status == PlanStatus::kTimeLimit;
  state.counters["poses"] = last.stats.poses;
}
BENCHMARK(BM_TimeBudget)
    ->Args({0, 5})
    ->Args({0, 20})
    ->Args({1, 5})
    ->Args({1, 20})
    ->Unit(benchmark::kMillisecond);

// Classic TEB and TEB-VS side by side (cold plans) on every example and a few
// BARN worlds: BM_Method/teb/NAME and BM_Method/teb_vs/NAME.
void RegisterMethodComparison() {
  std::vector<std::pair<std::string, Problem>> problems;
  for (const char* name : {"paper_case", "straight", "lateral_offset",
                           "goal_behind", "car_like_turn", "via_points", "omni",
                           "corridor_polygon_robot", "obstacles"}) {
    problems.emplace_back(name, bench::Example(name));
  }
  for (int k : {0, 24, 51, 99}) {
    problems.emplace_back("barn_" + std::to_string(k), bench::Barn(k));
  }
  for (const auto& [name, problem] : problems) {
    for (Method m : {Method::kTeb, Method::kTebVs}) {
      Problem p = problem;
      p.method = m;
      benchmark::RegisterBenchmark(
          ("BM_Method/" + std::string(MethodName(m)) + "/" + name).c_str(),
          [p](benchmark::State& state) { Cold(state, p, SolverSettings()); })
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace
}  // namespace tebvs

int main(int argc, char** argv) {
  tebvs::RegisterMethodComparison();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
