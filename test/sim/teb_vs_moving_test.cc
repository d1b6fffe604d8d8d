// TEB-VS with a moving obstacle in closed loop: the split clearance holds at
// the poses of every plan (issue 13, item 5).
#include <gtest/gtest.h>

#include <string>

#include "sim/scenario_json.h"
#include "sim/simulator.h"

namespace tebvs {
namespace {

// examples/crossing_scenario.json, its seed: every plan's clearance_at_poses
// within 1e-3 m. With the moving obstacle predicted before each x-step (the v-
// and multiplier steps then saw g at the previous x-step's stamps) two plans
// ended at 1.1e-3 and 1.2e-3; with the prediction refreshed after each x-step
// none (docs/design.md, "Moving obstacles"). Over 10 seeds 1 of 1447 plans
// stays above (1.3e-2, seed 8 at 3.9 s, after its 40 iterations).
TEST(TebVsMovingObstacle, SplitClearanceHeldInClosedLoop) {
  const Scenario sc = LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) +
                                       "/examples/crossing_scenario.json")
                          .value();
  const RunResult r = Simulate(sc, "teb_vs", sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached);
  EXPECT_EQ(r.metrics.collisions, 0);
  int plans = 0;
  for (const TraceSample& s : r.trace) {
    if (!s.has_command || s.plan_clearance_excess < 0) continue;
    ++plans;
    EXPECT_LE(s.plan_clearance_excess, 1e-3) << "at t = " << s.t;
  }
  EXPECT_GT(plans, 100);
}

}  // namespace
}  // namespace tebvs
