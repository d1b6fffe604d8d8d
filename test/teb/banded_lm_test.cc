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

// The left-looking factorization SolveBandedCholesky replaced (dot products
// row by row), kept here as the reference its results must equal bit for bit.
bool LeftLookingCholesky(int n, int w, std::vector<double> *band,
                         std::vector<double> *b) {
  std::vector<double> &a = *band;
  auto at = [&](int i, int j) -> double & { return a[i * (w + 1) + (i - j)]; };
  for (int j = 0; j < n; ++j) {
    double s = at(j, j);
    for (int k = std::max(0, j - w); k < j; ++k) s -= at(j, k) * at(j, k);
    if (!(s > 0.0)) return false;
    const double d = std::sqrt(s);
    at(j, j) = d;
    for (int i = j + 1; i <= std::min(n - 1, j + w); ++i) {
      double t = at(i, j);
      for (int k = std::max(0, i - w); k < j; ++k) t -= at(i, k) * at(j, k);
      at(i, j) = t / d;
    }
  }
  std::vector<double> &x = *b;
  for (int i = 0; i < n; ++i) {
    double s = x[i];
    for (int k = std::max(0, i - w); k < i; ++k) s -= at(i, k) * x[k];
    x[i] = s / at(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k <= std::min(n - 1, i + w); ++k) s -= at(k, i) * x[k];
    x[i] = s / at(i, i);
  }
  return true;
}

TEST(SolveBandedCholesky, EqualsTheLeftLookingFactorBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int w : {0, 1, 3, 10, 70}) {
    for (int n : {1, 2, 11, 241}) {
      std::vector<double> band(n * (w + 1), 0.0), rhs(n);
      for (int i = 0; i < n; ++i) {
        rhs[i] = u(rng);
        band[i * (w + 1)] = 2.0 * (w + 1);  // diagonally dominant
        for (int j = std::max(0, i - w); j < i; ++j)
          band[i * (w + 1) + (i - j)] = u(rng);
      }
      std::vector<double> band_ref = band, x = rhs, x_ref = rhs;
      ASSERT_TRUE(SolveBandedCholesky(n, w, &band, &x));
      ASSERT_TRUE(LeftLookingCholesky(n, w, &band_ref, &x_ref));
      EXPECT_EQ(band, band_ref) << "n " << n << " w " << w;
      EXPECT_EQ(x, x_ref) << "n " << n << " w " << w;
    }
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

// Two copies of p's straight initial band, a TEB problem on each.
struct TwoCopies {
  explicit TwoCopies(const Problem &p)
      : a(Straight(p)),
        b(a),
        ta(&a, p, {}, DtLowerBound::kManifold),
        tb(&b, p, {}, DtLowerBound::kManifold) {}
  static Band Straight(const Problem &p) {
    Band band;
    band.InitStraight(p.start.pose, p.goal.pose,
                      BandInitOptions::From(p.config));
    return band;
  }
  Band a, b;
  TebProblem ta, tb;
};

// Run to convergence, the banded iteration and ceres::Solve reach the same
// band.
TEST(BandedLevenbergMarquardt, ConvergesToTheSameBandAsCeres) {
  const Problem p = PaperCase();
  TwoCopies c(p);
  Band &a = c.a, &b = c.b;
  TebProblem &ta = c.ta, &tb = c.tb;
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

// TEB-VS's x-steps continue with the trust region the previous one ended with:
// two 2-iteration solves, the second started at the first's final radius,
// take the same steps as one 4-iteration solve (nu restarts at 2 after every
// accepted step, so the radius is all the state there is).
TEST(BandedLevenbergMarquardt, ContinuesFromTheFinalTrustRegionRadius) {
  const Problem p = PaperCase();
  TwoCopies c(p);
  Band &a = c.a, &b = c.b;
  TebProblem &ta = c.ta, &tb = c.tb;
  BandedLmOptions lm;
  lm.function_tolerance = 0;  // only the iteration limit stops
  lm.max_iterations = 4;
  const BandedLmSummary whole = ta.MakeBandedSolver().Solve(lm);
  lm.max_iterations = 2;
  const BandedLmSummary first = tb.MakeBandedSolver().Solve(lm);
  EXPECT_GT(first.final_trust_region_radius, lm.initial_trust_region_radius);
  lm.initial_trust_region_radius = first.final_trust_region_radius;
  const BandedLmSummary second = tb.MakeBandedSolver().Solve(lm);
  EXPECT_EQ(whole.successful_steps, 4);
  EXPECT_EQ(first.successful_steps + second.successful_steps, 4);
  EXPECT_NEAR(second.final_cost, whole.final_cost, 1e-12 * whole.final_cost);
  EXPECT_EQ(second.final_trust_region_radius, whole.final_trust_region_radius);
  for (int i = 0; i < a.num_poses(); ++i) {
    EXPECT_NEAR(a.pose(i).x(), b.pose(i).x(), 1e-12);
    EXPECT_NEAR(a.pose(i).theta(), b.pose(i).theta(), 1e-12);
  }
}

}  // namespace
}  // namespace tebvs
