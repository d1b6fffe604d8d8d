// Issue 7's long runs: 10^4 closed-loop cycles with flat memory and no drift,
// and closed loop under a time budget below the typical solve time.
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/local_planner.h"
#include "sim/memory.h"
#include "sim/scenario_json.h"
#include "sim/simulator.h"

namespace tebvs {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;  // quarantine and shadow memory grow RSS
#else
constexpr bool kSanitized = false;
#endif

Scenario Barn(int k) {
  return LoadScenarioFile(std::string(TEBVS_SHARED_DIR) +
                          "/datasets/barn/barn_" + std::to_string(k) + ".json")
      .value();
}

class LongRunTest : public ::testing::TestWithParam<const char*> {};

// BARN world 0 back and forth for 10^4 cycles (1000 s of driving). The
// resident set is sampled every 1000 cycles; after the warm-up (2000 cycles)
// it must stay within 1 MB of its value then. Planning time is not asserted
// (wall clock; bench/long_run prints it): its causes are, the band size and
// the solver iterations per cycle, which must not drift upward.
TEST_P(LongRunTest, MemoryStaysFlatAndTheWorkPerCycleDoesNotDrift) {
  if (kSanitized) GTEST_SKIP() << "memory figures are meaningless here";
  const Scenario sc = Barn(0);
  auto planner = MakeLocalPlanner(GetParam(), sc.problem).value();
  std::vector<double> rss, poses, iterations;
  double sum_poses = 0, sum_it = 0;
  auto on_cycle = [&](int cycle, const TraceSample& s) {
    sum_poses += s.plan_poses;
    sum_it += s.plan_iterations;
    if ((cycle + 1) % 1000 == 0) {
      rss.push_back(CurrentMemoryUse().rss_mb);
      poses.push_back(sum_poses / 1000);
      iterations.push_back(sum_it / 1000);
      sum_poses = sum_it = 0;
    }
  };
  const LoopStats stats =
      SimulateLoop(sc, planner.get(), sc.seed, 10000, on_cycle).value();
  ASSERT_EQ(rss.size(), 10u);
  std::printf("%s: RSS [MB]", GetParam());
  for (double r : rss) std::printf(" %.2f", r);
  std::printf("\n%s: %d goals, poses %.1f -> %.1f, iterations %.1f -> %.1f\n",
              GetParam(), stats.legs, poses[1], poses.back(), iterations[1],
              iterations.back());
  EXPECT_GT(rss[1], 1.0);  // the figures are real
  // A leak grows with the cycles; a band that once grows a few poses longer
  // steps the allocator's pages once (TEB-VS: 13.5 -> 14.5 MB at 3000 cycles,
  // flat after). Flat within 1.5 MB overall and 0.5 MB over the second half.
  for (size_t i = 2; i < rss.size(); ++i)
    EXPECT_LE(rss[i], rss[1] + 1.5) << "after " << (i + 1) * 1000 << " cycles";
  for (size_t i = 6; i < rss.size(); ++i)
    EXPECT_LE(rss[i], rss[5] + 0.5) << "after " << (i + 1) * 1000 << " cycles";
  // Back and forth: every block of 1000 cycles holds several legs.
  EXPECT_GE(stats.legs, 30);
  EXPECT_EQ(stats.collisions, 0);
  // TEB-VS's fixed-rho warm plans (AdmmOptions::warm_rho_growth) hold the
  // split clearance less tightly than the per-plan rho ramp did: 2 of the 10^4
  // plans came back infeasible (0 with the ramp), with no collision; 4 when the
  // constraint values came to be recovered from the split residuals, which
  // changed only their last bits (docs/design.md, TEB-VS, Layering): over 10^4
  // cycles the count moves with round-off.
  EXPECT_LE(stats.failed_plans, 5);
  const double late_poses = (poses[8] + poses[9]) / 2;
  const double late_it = (iterations[8] + iterations[9]) / 2;
  EXPECT_LE(late_poses, 1.2 * poses[1]);
  EXPECT_LE(late_it, 1.2 * iterations[1]);
}

INSTANTIATE_TEST_SUITE_P(Planners, LongRunTest,
                         ::testing::Values("teb", "teb_vs"));

// A budget of 0.2 ms, below every planner's typical solve time (0.7-2 ms):
// plans stop early (time_limit), and the robot still never collides. (Classic
// TEB still reaches the goal, later; TEB-VS does not get far: docs/design.md,
// "Time budget".)
TEST(TightBudgetTest, ClosedLoopStaysSafe) {
  for (const char* name : {"teb", "teb_vs"}) {
    Scenario sc = Barn(0);
    sc.problem.config.optimization.max_solve_time = 0.0002;
    sc.problem.config.simulation.max_time = 40.0;  // TEB needs about 20 s
    auto planner = MakeLocalPlanner(name, sc.problem).value();
    const RunResult r = Simulate(sc, planner.get(), sc.seed).value();
    int limited = 0;
    for (const TraceSample& s : r.trace)
      limited += s.has_command && s.plan_status == PlanStatus::kTimeLimit;
    EXPECT_GT(limited, r.metrics.cycles / 2) << name;
    EXPECT_NE(r.metrics.outcome, Outcome::kCollision) << name;
    EXPECT_EQ(r.metrics.collisions, 0) << name;
    ASSERT_TRUE(r.metrics.min_clearance.has_value());
    EXPECT_GT(*r.metrics.min_clearance, 0.0) << name;
    std::printf(
        "%s with a 0.2 ms budget: %s at %.1f s, %d of %d plans cut, "
        "min clearance %.3f m\n",
        name, OutcomeName(r.metrics.outcome), r.metrics.time, limited,
        r.metrics.cycles, *r.metrics.min_clearance);
  }
}

}  // namespace
}  // namespace tebvs
