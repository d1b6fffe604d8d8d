// The round solvers' one termination enum and per-iteration record.
#include "teb/round_solvers.h"

#include <gtest/gtest.h>

#include <numeric>

#include "admm/admm.h"
#include "core/json_io.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

TEST(RoundSolvers, BandedLmTerminationMapsOntoTheRoundEnum) {
  BandedLmSummary s;
  s.iterations = 7;
  s.termination = BandedLmSummary::Termination::kConvergence;
  EXPECT_EQ(FromBandedLm(s).termination, RoundTermination::kConverged);
  EXPECT_EQ(FromBandedLm(s).trials, 7);
  s.termination = BandedLmSummary::Termination::kNoConvergence;
  EXPECT_EQ(FromBandedLm(s).termination, RoundTermination::kIterationLimit);
  s.time_limit = true;
  EXPECT_EQ(FromBandedLm(s).termination, RoundTermination::kTimeLimit);
  s.termination = BandedLmSummary::Termination::kFailure;
  const RoundSummary failed = FromBandedLm(s);
  EXPECT_EQ(failed.termination, RoundTermination::kFailed);
  EXPECT_EQ(failed.message, "the band could not be evaluated");
}

Problem PaperCase() {
  StatusOr<Problem> p = LoadProblemFile(std::string(TEBVS_SOURCE_DIR) +
                                        "/examples/paper_case.json");
  EXPECT_TRUE(p.ok());
  return p.ok() ? *p : Problem();
}

// Classic TEB records every LM trial of every round: as many rows as
// stats.ceres_iterations counts, rounds in order, accepted steps lowering the
// cost by what they report, and the last accepted cost equal to the final
// cost per term summed (no obstacles: nothing is reweighted after the solve).
TEST(RoundSolvers, ClassicPlanCarriesEveryStep) {
  Problem p = PaperCase();
  p.method = Method::kTeb;
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  const std::vector<SolverIteration>& h = r->solver_history;
  ASSERT_EQ(static_cast<int>(h.size()), r->stats.ceres_iterations);
  int accepted = 0;
  const SolverIteration* last_accepted = nullptr;
  for (size_t k = 0; k < h.size(); ++k) {
    EXPECT_GE(h[k].round, 0);
    EXPECT_LT(h[k].round, r->stats.outer_iterations);
    if (k > 0) {
      EXPECT_GE(h[k].round, h[k - 1].round);
    }
    EXPECT_GT(h[k].trust_region_radius, 0.0);
    if (h[k].step_is_successful) {
      ++accepted;
      EXPECT_GT(h[k].cost_change, 0.0);
      last_accepted = &h[k];
    } else {
      EXPECT_EQ(h[k].cost_change, 0.0);
    }
  }
  EXPECT_GT(accepted, 0);
  ASSERT_NE(last_accepted, nullptr);
  double total = 0.0;
  for (const auto& [term, cost] : r->stats.cost) total += cost;
  EXPECT_NEAR(last_accepted->cost, total, 1e-9 * (1.0 + total));
}

TEST(RoundSolvers, TebVsRecordsItsXSteps) {
  Problem p = PaperCase();
  p.method = Method::kTebVs;
  StatusOr<Result> r = MakePlanner().Plan(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(static_cast<int>(r->solver_history.size()),
            r->stats.ceres_iterations);
  EXPECT_FALSE(r->admm_history.empty());
}

// ceres::Solve leaves no per-step record; its trials are still counted.
TEST(RoundSolvers, CeresSolveCountsTrials) {
  Problem p = PaperCase();
  SolverSettings settings;
  settings.banded_solver = false;
  StatusOr<Result> r = Planner(settings).Plan(p);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r->stats.ceres_iterations, 0);
  EXPECT_TRUE(r->solver_history.empty());
  EXPECT_NE(r->status, PlanStatus::kFailed);
}

}  // namespace
}  // namespace tebvs

namespace tebvs {
namespace {

// The solver settings come from the problem ("solver" section, flags) unless
// the planner was given its own.
TEST(RoundSolvers, SettingsFromTheProblemUnlessThePlannerFixesThem) {
  StatusOr<Problem> p = ParseProblem(R"({
      "start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 2, "y": 0, "theta": 0},
      "robot": {"max_vel_x": 0.5}, "solver": {"banded_solver": false}})");
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_FALSE(p->config.solver.banded_solver);
  StatusOr<Result> ceres = Planner().Plan(*p);  // ceres::Solve: no steps kept
  ASSERT_TRUE(ceres.ok());
  EXPECT_TRUE(ceres->solver_history.empty());
  StatusOr<Result> fixed = Planner(SolverSettings()).Plan(*p);  // banded LM
  ASSERT_TRUE(fixed.ok());
  EXPECT_FALSE(fixed->solver_history.empty());
  StatusOr<Problem> bad = ParseProblem(R"({
      "start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 2, "y": 0, "theta": 0},
      "robot": {"max_vel_x": 0.5}, "solver": {"min_lm_diagonal": 0}})");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(),
            "/solver/min_lm_diagonal: must be > 0, got 0");
}

}  // namespace
}  // namespace tebvs
