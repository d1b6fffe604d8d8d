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
  EXPECT_GT(r->stats.successful_steps, 0);
  EXPECT_LE(r->stats.successful_steps, r->stats.ceres_iterations);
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
  EXPECT_EQ(accepted, r->stats.successful_steps);
  for (const SolverIteration& s : h) EXPECT_EQ(s.admm_iteration, 0);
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
  // Each x-step's trials are marked with their ADMM iteration, and add up to
  // the iteration's own count.
  int successful = 0;
  for (const AdmmIteration& a : r->admm_history) {
    int rows = 0;
    for (const SolverIteration& s : r->solver_history)
      rows += s.admm_iteration == a.iteration ? 1 : 0;
    EXPECT_EQ(rows, a.ceres_iterations) << a.iteration;
  }
  for (const SolverIteration& s : r->solver_history) {
    EXPECT_GE(s.admm_iteration, 0);
    EXPECT_LE(s.admm_iteration, r->stats.admm_iterations);
    successful += s.step_is_successful ? 1 : 0;
  }
  EXPECT_EQ(successful, r->stats.successful_steps);
}

// ceres::Solve's steps are recorded as the banded LM's: one row per trial
// after Ceres's iteration 0 (the starting point), counted the same way.
TEST(RoundSolvers, CeresSolveRecordsAndCountsItsTrials) {
  Problem p = PaperCase();
  SolverSettings settings;
  settings.banded_solver = false;
  StatusOr<Result> r = Planner(settings).Plan(p);
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r->status, PlanStatus::kFailed);
  EXPECT_GT(r->stats.ceres_iterations, 0);
  ASSERT_EQ(static_cast<int>(r->solver_history.size()),
            r->stats.ceres_iterations);
  int successful = 0;
  for (const SolverIteration& s : r->solver_history) {
    EXPECT_GE(s.iteration, 1);
    EXPECT_GT(s.trust_region_radius, 0.0);
    successful += s.step_is_successful ? 1 : 0;
    if (!s.step_is_successful) {
      EXPECT_EQ(s.cost_change, 0.0);
    }
  }
  EXPECT_EQ(successful, r->stats.successful_steps);
  EXPECT_EQ(r->solver_history[0].round, 0);
  EXPECT_EQ(r->solver_history[0].iteration, 1);
  EXPECT_EQ(r->solver_history[0].trust_region_radius,
            p.config.solver.initial_trust_region_radius);
}

// Ceres's iteration list as records, by hand: iteration 0 dropped, the radius
// of each trial the one before it, rejected steps without a cost change.
TEST(RoundSolvers, CeresIterationsMapOntoTheRecord) {
  std::vector<ceres::IterationSummary> its(3);
  its[0].iteration = 0;
  its[0].cost = 10;
  its[0].trust_region_radius = 1.0;
  its[0].step_is_successful = true;
  its[1].iteration = 1;
  its[1].cost = 10;
  its[1].cost_change = -2;
  its[1].step_norm = 0.5;
  its[1].trust_region_radius = 0.5;
  its[1].step_is_successful = false;
  its[2].iteration = 2;
  its[2].cost = 7;
  its[2].cost_change = 3;
  its[2].step_norm = 0.25;
  its[2].trust_region_radius = 1.5;
  its[2].step_is_successful = true;
  const std::vector<SolverIteration> h = FromCeresIterations(2, its);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].round, 2);
  EXPECT_EQ(h[0].iteration, 1);
  EXPECT_EQ(h[0].cost, 10);
  EXPECT_EQ(h[0].cost_change, 0);
  EXPECT_EQ(h[0].step_norm, 0.5);
  EXPECT_EQ(h[0].trust_region_radius, 1.0);
  EXPECT_FALSE(h[0].step_is_successful);
  EXPECT_EQ(h[1].iteration, 2);
  EXPECT_EQ(h[1].cost, 7);
  EXPECT_EQ(h[1].cost_change, 3);
  EXPECT_EQ(h[1].trust_region_radius, 0.5);
  EXPECT_TRUE(h[1].step_is_successful);
  EXPECT_TRUE(FromCeresIterations(0, {its[0]}).empty());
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
  StatusOr<Result> ceres = Planner().Plan(*p);  // ceres::Solve
  ASSERT_TRUE(ceres.ok());
  StatusOr<Result> fixed = Planner(SolverSettings()).Plan(*p);  // banded LM
  ASSERT_TRUE(fixed.ok());
  // Both record their steps; which solver ran shows in the costs along the
  // way (sparse Cholesky and the banded one round differently, and Ceres
  // drops the step that meets its function tolerance).
  auto costs = [](const Result& r) {
    std::vector<double> c;
    for (const SolverIteration& s : r.solver_history) c.push_back(s.cost);
    return c;
  };
  ASSERT_FALSE(ceres->solver_history.empty());
  ASSERT_FALSE(fixed->solver_history.empty());
  EXPECT_NE(costs(*ceres), costs(*fixed));
  StatusOr<Problem> bad = ParseProblem(R"({
      "start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 2, "y": 0, "theta": 0},
      "robot": {"max_vel_x": 0.5}, "solver": {"min_lm_diagonal": 0}})");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(),
            "/solver/min_lm_diagonal: must be > 0, got 0");
}

}  // namespace
}  // namespace tebvs
