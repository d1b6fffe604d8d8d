// The long closed-loop run of issue 7: a BARN world driven back and forth for
// 10^4 planning cycles per planner, resident and peak memory and the planning
// time recorded every 1000 cycles. Prints a table per planner and a verdict;
// exits 1 if memory grew after the warm-up (the first 2000 cycles) by more
// than --max_growth_mb.
//
//   build/bench/long_run [--world=K] [--cycles=N] [--planners=teb,teb_vs,dwa]
//                        [--max_solve_time=S] [--max_growth_mb=M]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench/bench_args.h"
#include "core/json_io.h"
#include "sim/local_planner.h"
#include "sim/memory.h"
#include "sim/scenario_json.h"
#include "sim/simulator.h"

using tebvs_bench::Arg;

int main(int argc, char** argv) {
  const std::string world = Arg(argc, argv, "world", "0");
  const int cycles = std::atoi(Arg(argc, argv, "cycles", "10000").c_str());
  const double budget =
      std::atof(Arg(argc, argv, "max_solve_time", "0").c_str());
  const double max_growth =
      std::atof(Arg(argc, argv, "max_growth_mb", "2").c_str());
  std::vector<std::string> planners;
  {
    std::string list = Arg(argc, argv, "planners", "teb,teb_vs");
    size_t at = 0;
    while (at <= list.size()) {
      const size_t comma = std::min(list.find(',', at), list.size());
      if (comma > at) planners.push_back(list.substr(at, comma - at));
      at = comma + 1;
    }
  }
  const std::string path =
      std::string(TEBVS_SHARED_DIR) + "/datasets/barn/barn_" + world + ".json";
  tebvs::StatusOr<tebvs::Scenario> sc = tebvs::LoadScenarioFile(path);
  if (!sc.ok()) {
    std::fprintf(stderr, "long_run: %s\n", sc.status().message().c_str());
    return 2;
  }
  sc->problem.config.optimization.max_solve_time = budget;
  bool grew = false;
  for (const std::string& name : planners) {
    auto made = tebvs::MakeLocalPlanner(name, sc->problem);
    if (!made.ok()) {
      std::fprintf(stderr, "long_run: %s\n", made.status().message().c_str());
      return 2;
    }
    std::printf(
        "\n%s on barn_%s, %d cycles%s\n", name.c_str(), world.c_str(), cycles,
        budget > 0
            ? (", max_solve_time " + std::to_string(budget) + " s").c_str()
            : "");
    std::printf(
        "| cycles | RSS [MB] | peak [MB] | plan mean [ms] | plan max [ms] | "
        "poses | "
        "iterations | collisions | failed plans |\n");
    std::printf(
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    double sum_ms = 0, max_ms = 0, sum_poses = 0, sum_it = 0;
    int legs = 0, collisions = 0, failed = 0;
    std::vector<double> rss, block_ms;
    bool in_collision = false;
    tebvs::Pose2 last_goal_side;
    auto on_cycle = [&](int cycle, const tebvs::TraceSample& s) {
      sum_ms += s.planning_ms;
      max_ms = std::max(max_ms, s.planning_ms);
      sum_poses += s.plan_poses;
      sum_it += s.plan_iterations;
      const bool c = s.clearance < 0;
      collisions += c && !in_collision;
      in_collision = c;
      failed += !s.plan_ok;
      if ((cycle + 1) % 1000 == 0) {
        const tebvs::MemoryUse m = tebvs::CurrentMemoryUse();
        rss.push_back(m.rss_mb);
        block_ms.push_back(sum_ms / 1000);
        std::printf(
            "| %d | %.1f | %.1f | %.3f | %.2f | %.1f | %.1f | %d | %d |\n",
            cycle + 1, m.rss_mb, m.peak_mb, sum_ms / 1000, max_ms,
            sum_poses / 1000, sum_it / 1000, collisions, failed);
        std::fflush(stdout);
        sum_ms = max_ms = sum_poses = sum_it = 0;
      }
    };
    tebvs::StatusOr<tebvs::LoopStats> stats =
        tebvs::SimulateLoop(*sc, made->get(), sc->seed, cycles, on_cycle);
    if (!stats.ok()) {
      std::fprintf(stderr, "long_run: %s\n", stats.status().message().c_str());
      return 1;
    }
    legs = stats->legs;
    if (rss.size() >= 3) {
      double after = 0;
      for (size_t i = 2; i < rss.size(); ++i) after = std::max(after, rss[i]);
      const double growth = after - rss[1];
      double late = 0;
      for (size_t i = block_ms.size() - 2; i < block_ms.size(); ++i)
        late += block_ms[i] / 2;
      std::printf(
          "\n%s: %d goals reached, %d collisions, %d failed plans; RSS after "
          "warm-up (cycle 2000) %.1f MB, largest later %.1f MB (growth %.2f "
          "MB); "
          "planning mean cycles 1001-2000 %.3f ms, last 2000 %.3f ms (ratio "
          "%.2f)\n",
          name.c_str(), legs, stats->collisions, stats->failed_plans, rss[1],
          after, growth, block_ms[1], late, late / block_ms[1]);
      if (growth > max_growth) grew = true;
    }
  }
  if (grew) {
    std::printf(
        "\nlong_run: memory grew by more than %.1f MB after the warm-up\n",
        max_growth);
    return 1;
  }
  return 0;
}
