#include "teb/banded_lm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ceres/solver.h"
#include "core/json_io.h"
#include "teb/teb_problem.h"

namespace tebvs {
namespace {

TEST(SolveBandedCholesky, MatchesADenseSolve) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int w : {0, 1, 4, 10}) {
    const int n = 37;
    // A = B B^T + I with B lower-banded: symmetric positive definite,
    // half-bandwidth w.
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - w / 2); j <= i; ++j) b(i, j) = u(rng);
    const Eigen::MatrixXd a =
        b * b.transpose() + Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd rhs = Eigen::VectorXd::Random(n);
    std::vector<double> band(n * (w + 1), 0.0), x(rhs.data(), rhs.data() + n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - w); j <= i; ++j)
        band[i * (w + 1) + (i - j)] = a(i, j);
    ASSERT_TRUE(SolveBandedCholesky(n, w, &band, &x));
    const Eigen::VectorXd expected = a.ldlt().solve(rhs);
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(x[i], expected[i], 1e-10) << w << " " << i;
  }
}

TEST(SolveBandedCholesky, RejectsAnIndefiniteMatrix) {
  // n = 2, w = 1, A = [[1, .5], [.5, -1]]; rows store [a_ii, a_i,i-1].
  std::vector<double> band = {1.0, 0.0, -1.0, 0.5};
  std::vector<double> x = {1.0, 1.0};
  EXPECT_FALSE(SolveBandedCholesky(2, 1, &band, &x));
}

Problem PaperCase() {
  StatusOr<Problem> p = LoadProblemFile(std::string(TEBVS_SOURCE_DIR) +
                                        "/examples/paper_case.json");
  EXPECT_TRUE(p.ok());
  return *p;
}

TEST(BandedLevenbergMarquardt, BandwidthIsTenInBandOrder) {
  const Problem p = PaperCase();
  Band band;
  band.InitStraight(p.start.pose, p.goal.pose, BandInitOptions::From(p.config));
  TebProblem teb(&band, p, {}, DtLowerBound::kManifold);
  EXPECT_EQ(teb.MakeBandedSolver().bandwidth(), 10);
  EXPECT_NEAR(teb.MakeBandedSolver().Cost(), teb.TotalCost(),
              1e-12 * teb.TotalCost());
}

// Run to convergence, the banded iteration and ceres::Solve reach the same
// band.
TEST(BandedLevenbergMarquardt, ConvergesToTheSameBandAsCeres) {
  const Problem p = PaperCase();
  Band a;
  a.InitStraight(p.start.pose, p.goal.pose, BandInitOptions::From(p.config));
  Band b = a;
  TebProblem ta(&a, p, {}, DtLowerBound::kManifold);
  TebProblem tb(&b, p, {}, DtLowerBound::kManifold);
  BandedLmOptions lm;
  lm.max_iterations = 500;
  lm.function_tolerance = 1e-12;
  const BandedLmSummary s = ta.MakeBandedSolver().Solve(lm);
  EXPECT_NE(s.termination, BandedLmSummary::Termination::kFailure);
  EXPECT_LT(s.final_cost, s.initial_cost);
  ceres::Solver::Options o;
  o.max_num_iterations = 500;
  o.initial_trust_region_radius = 1.0;
  o.min_lm_diagonal = 0.1;
  o.function_tolerance = 1e-12;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary cs;
  ceres::Solve(o, &tb.problem(), &cs);
  // Both at the same local minimum of the same cost.
  EXPECT_NEAR(ta.TotalCost(), tb.TotalCost(), 1e-6 * tb.TotalCost());
  EXPECT_NEAR(a.Duration(), b.Duration(), 0.01 * b.Duration());
  for (double dt : a.dts()) EXPECT_GT(dt, p.config.trajectory.dt_min);
}

TEST(BandedLevenbergMarquardt, StopsAtTheIterationLimitAndKeepsEndsFixed) {
  const Problem p = PaperCase();
  Band band;
  band.InitStraight(p.start.pose, p.goal.pose, BandInitOptions::From(p.config));
  const Pose2 start = band.pose(0), goal = band.poses().back();
  TebProblem teb(&band, p, {}, DtLowerBound::kManifold);
  BandedLmOptions lm;
  lm.max_iterations = 3;
  const BandedLmSummary s = teb.MakeBandedSolver().Solve(lm);
  EXPECT_EQ(s.iterations, 3);
  EXPECT_EQ(band.pose(0).theta(), start.theta());
  EXPECT_EQ(band.poses().back().x(), goal.x());
  EXPECT_NEAR(s.final_cost, teb.TotalCost(), 1e-12 * s.final_cost);
}

}  // namespace
}  // namespace tebvs
