#include "teb/banded_lm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <random>

#include "ceres/autodiff_cost_function.h"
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
bool LeftLookingCholesky(int n, int w, std::vector<double>* band,
                         std::vector<double>* b) {
  std::vector<double>& a = *band;
  auto at = [&](int i, int j) -> double& { return a[i * (w + 1) + (i - j)]; };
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
  std::vector<double>& x = *b;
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

// w = 10 takes the unrolled columns where all 10 entries below the diagonal
// lie inside the matrix: a matrix that stops being positive definite at a
// column in that range, at one near the end (the general code) or at the
// first, is refused there too.
TEST(SolveBandedCholesky, RejectsAnIndefiniteMatrixInTheUnrolledColumns) {
  const int n = 41, w = 10;
  for (int bad : {0, 5, 20, 35, 40}) {
    std::vector<double> band(n * (w + 1), 0.0), x(n, 1.0);
    for (int i = 0; i < n; ++i) {
      band[i * (w + 1)] = 2.0 * (w + 1);  // diagonally dominant ...
      for (int j = std::max(0, i - w); j < i; ++j)
        band[i * (w + 1) + (i - j)] = 0.5;
    }
    band[bad * (w + 1)] = -1.0;  // ... but for one negative pivot
    EXPECT_FALSE(SolveBandedCholesky(n, w, &band, &x)) << bad;
  }
}

// Residuals of a linear least-squares problem on three 2-vectors x, y, z
// (band unknowns 0-1, 2-3, 4-5) that take every path of the Jacobian
// accumulation: a block on x and z (a gap in its window), a block on y twice
// (two blocks on the same unknowns), one with 6 residuals (the general loops),
// one with 1.
struct OnXY {  // 2 residuals, evaluated before OnXZ (scratch it reuses)
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    r[0] = x[0] - y[1];
    r[1] = T(2.0) * x[1] + y[0] - T(1.0);
    return true;
  }
};
struct OnXZ {  // 2 residuals
  template <typename T>
  bool operator()(const T* x, const T* z, T* r) const {
    r[0] = x[0] + T(2.0) * z[0] - T(1.0);
    r[1] = x[1] - z[1] + T(0.5);
    return true;
  }
};
struct OnYTwice {  // 1 residual
  template <typename T>
  bool operator()(const T* p, const T* q, T* r) const {
    r[0] = T(3.0) * p[0] + q[1] - T(3.0);
    return true;
  }
};
struct Prior {  // 6 residuals, x y z - (1, 2, ..., 6)
  template <typename T>
  bool operator()(const T* x, const T* y, const T* z, T* r) const {
    for (int i = 0; i < 2; ++i) {
      r[i] = x[i] - T(1.0 + i);
      r[2 + i] = y[i] - T(3.0 + i);
      r[4 + i] = T(0.5) * (z[i] - T(5.0 + i));
    }
    return true;
  }
};

TEST(BandedLevenbergMarquardt, AccumulatesGapsRepeatedBlocksAndWideBlocks) {
  std::array<double, 6> v{};  // x, y, z
  ceres::AutoDiffCostFunction<OnXY, 2, 2, 2> xy(new OnXY);
  ceres::AutoDiffCostFunction<OnXZ, 2, 2, 2> xz(new OnXZ);
  ceres::AutoDiffCostFunction<OnYTwice, 1, 2, 2> yy(new OnYTwice);
  ceres::AutoDiffCostFunction<Prior, 6, 2, 2, 2> prior(new Prior);
  auto block = [&](const ceres::CostFunction* cost, std::vector<int> offsets) {
    BandResidualBlock b;
    b.cost = cost;
    b.num_blocks = static_cast<int>(offsets.size());
    for (int k = 0; k < b.num_blocks; ++k) {
      b.values[k] = v.data() + offsets[k];
      b.offset[k] = offsets[k];
      b.size[k] = 2;
    }
    return b;
  };
  BandedLevenbergMarquardt lm({block(&xy, {0, 2}), block(&xz, {0, 4}),
                               block(&yy, {2, 2}), block(&prior, {0, 2, 4})},
                              6, std::vector<bool>(6, false), nullptr);
  BandedLmOptions o;
  o.max_iterations = 200;
  o.min_lm_diagonal = 1e-12;
  o.function_tolerance = 1e-16;
  o.parameter_tolerance = 1e-16;
  lm.Solve(o);
  // The same least squares, dense: rows of A x = b.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(11, 6);
  Eigen::VectorXd b(11);
  a(9, 0) = 1, a(9, 3) = -1, b[9] = 0;
  a(10, 1) = 2, a(10, 2) = 1, b[10] = 1;
  a(0, 0) = 1, a(0, 4) = 2, b[0] = 1;
  a(1, 1) = 1, a(1, 5) = -1, b[1] = -0.5;
  a(2, 2) = 3, a(2, 3) = 1, b[2] = 3;
  for (int i = 0; i < 6; ++i) {
    const double wgt = i < 4 ? 1.0 : 0.5;
    a(3 + i, i) = wgt;
    b[3 + i] = wgt * (1.0 + i);
  }
  const Eigen::VectorXd expected = a.colPivHouseholderQr().solve(b);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(v[i], expected[i], 1e-8) << i;
  EXPECT_NEAR(lm.Cost(), 0.5 * (a * expected - b).squaredNorm(), 1e-12);
}

// Nonlinear residuals on the band's block layouts: an acceleration block
// (3 poses, 2 intervals), a velocity block (2 poses, 1 interval), a
// kinematics block (2 poses), an obstacle block (1 pose).
struct AccelerationLike {
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* d0,
                  const T* d1, T* r) const {
    for (int i = 0; i < 4; ++i) {
      r[i] = sin(T(0.3 + i) * p0[i % 3] + p1[(i + 1) % 3]) * d0[0] +
             cos(p2[(i + 2) % 3] - T(0.7 * i) * p1[i % 3]) * d1[0] +
             T(0.1) * p0[(i + 1) % 3] * p2[i % 3];
    }
    return true;
  }
};
struct VelocityLike {
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* d0, T* r) const {
    for (int i = 0; i < 4; ++i)
      r[i] = (p1[i % 3] - p0[(i + 2) % 3]) / d0[0] + sin(p0[i % 3] * T(i + 1));
    return true;
  }
};
// A penalty-like acceleration block: residuals 1 and 3 inactive (0, zero
// Jacobian rows), residual 2 zero at `at` with a nonzero Jacobian row (active
// at its boundary), residual 0 nonzero.
struct PartlyInactive {
  double at = 0.0;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* d0,
                  const T* d1, T* r) const {
    r[0] = p0[1] * d0[0] - p2[2] * d1[0] + p1[0];
    r[1] = T(0.0);
    r[2] = p0[0] - T(at);
    r[3] = T(0.0);
    return true;
  }
};
struct AllInactive {  // velocity layout, every residual inactive
  template <typename T>
  bool operator()(const T*, const T*, const T*, T* r) const {
    for (int i = 0; i < 4; ++i) r[i] = T(0.0);
    return true;
  }
};
struct KinematicsLike {  // on two poses: the interval between is a gap
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    r[0] = (p0[0] - p1[1]) * cos(p0[2]) + sin(p1[2]) * p1[0];
    return true;
  }
};
struct ObstacleLike {
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = sin(p[0]) * p[1] + cos(p[2]);
    r[1] = p[0] * p[0] - T(0.5) * p[1] * p[2];
    return true;
  }
};

// The accumulation of acceleration, velocity, obstacle and kinematics blocks
// (kernels for their layouts) gives the band and gradient of the plain
// definition: per block, each entry's sum over the residuals (i increasing,
// from 0) added to the entry, blocks in order. Bit for bit.
TEST(BandedLevenbergMarquardt, LayoutKernelsAccumulateTheDefinitionBitForBit) {
  // Poses 0 .. 5 (0 and 5 held), intervals 0 .. 4: dt k at 4k, pose i at
  // 4i - 3 .. 4i - 1, 17 unknowns.
  const int n = 17;
  std::vector<double> x(n), held(6);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 1.0);
  for (double& v : x) v = u(rng);
  for (double& v : held) v = u(rng);
  ceres::AutoDiffCostFunction<AccelerationLike, 4, 3, 3, 3, 1, 1> acc(
      new AccelerationLike);
  ceres::AutoDiffCostFunction<VelocityLike, 4, 3, 3, 1> vel(new VelocityLike);
  ceres::AutoDiffCostFunction<ObstacleLike, 2, 3> obs(new ObstacleLike);
  ceres::AutoDiffCostFunction<KinematicsLike, 1, 3, 3> kin(new KinematicsLike);
  ceres::AutoDiffCostFunction<PartlyInactive, 4, 3, 3, 3, 1, 1> partly(
      new PartlyInactive{x[4 * 2 - 3]});  // residual 2 is 0 at pose 2's x
  ceres::AutoDiffCostFunction<AllInactive, 4, 3, 3, 1> none(new AllInactive);
  auto pose = [&](int i) { return 4 * i - 3; };
  auto dt = [&](int k) { return 4 * k; };
  // offset -1: a held pose (values from `held`).
  auto block = [&](const ceres::CostFunction* cost, std::vector<int> offsets) {
    BandResidualBlock b;
    b.cost = cost;
    b.num_blocks = static_cast<int>(offsets.size());
    for (int k = 0; k < b.num_blocks; ++k) {
      b.offset[k] = offsets[k];
      b.values[k] =
          offsets[k] < 0 ? held.data() + 3 * (k % 2) : x.data() + offsets[k];
      b.size[k] = cost->parameter_block_sizes()[k];
    }
    return b;
  };
  std::vector<BandResidualBlock> blocks = {
      block(&acc, {-1, pose(1), pose(2), dt(0), dt(1)}),  // at the start
      block(&acc, {pose(1), pose(2), pose(3), dt(1), dt(2)}),
      block(&acc, {pose(2), pose(3), pose(4), dt(2), dt(3)}),
      block(&vel, {pose(2), pose(3), dt(2)}),
      block(&vel, {pose(4), -1, dt(4)}),  // at the goal
      block(&obs, {pose(3)}),
      block(&obs, {pose(3)}),
      block(&vel, {pose(3), pose(4), dt(3)}),
      block(&kin, {pose(1), pose(2)}),
      block(&kin, {pose(2), pose(3)}),
      block(&kin, {-1, pose(1)}),  // at the start
      block(&partly, {pose(2), pose(3), pose(4), dt(2), dt(3)}),
      block(&none, {pose(1), pose(2), dt(1)}),
  };
  BandedLevenbergMarquardt lm(blocks, n, std::vector<bool>(n, false), nullptr);
  ASSERT_EQ(lm.bandwidth(), 10);
  std::vector<double> band, grad;
  ASSERT_TRUE(lm.LinearizeAt(&band, &grad));
  // The two-wide kernels give the same band as the four-wide ones (where the
  // CPU has AVX: on by default there).
  {
    const bool wide = lm.wide_kernels();
    lm.set_wide_kernels(false);
    std::vector<double> narrow_band, narrow_grad;
    ASSERT_TRUE(lm.LinearizeAt(&narrow_band, &narrow_grad));
    EXPECT_EQ(narrow_band, band);
    EXPECT_EQ(narrow_grad, grad);
    lm.set_wide_kernels(wide);
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    if (__builtin_cpu_supports("avx")) {
      EXPECT_TRUE(wide);
    }
#endif
  }
  // The definition, dense.
  const int w1 = lm.bandwidth() + 1;
  std::vector<double> h(n * n, 0.0), g(n, 0.0);
  for (const BandResidualBlock& b : blocks) {
    const int m = b.cost->num_residuals();
    std::vector<double> r(m);
    std::vector<std::vector<double>> jac(b.num_blocks);
    std::vector<double*> rows(b.num_blocks);
    for (int k = 0; k < b.num_blocks; ++k) {
      jac[k].resize(m * b.size[k]);
      rows[k] = jac[k].data();
    }
    ASSERT_TRUE(b.cost->Evaluate(b.values.data(), r.data(), rows.data()));
    // Unknown -> (block, column) of the block's Jacobian.
    std::vector<std::pair<int, int>> cols;
    for (int k = 0; k < b.num_blocks; ++k)
      for (int a = 0; b.offset[k] >= 0 && a < b.size[k]; ++a)
        cols.emplace_back(k, a);
    for (auto [kp, ap] : cols) {
      const int row = b.offset[kp] + ap;
      double gr = 0.0;
      for (int i = 0; i < m; ++i) gr += jac[kp][i * b.size[kp] + ap] * r[i];
      g[row] += gr;
      for (auto [kq, aq] : cols) {
        const int col = b.offset[kq] + aq;
        if (col > row) continue;
        double s = 0.0;
        for (int i = 0; i < m; ++i)
          s += jac[kp][i * b.size[kp] + ap] * jac[kq][i * b.size[kq] + aq];
        h[row * n + col] += s;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(grad[i], g[i]) << i;
    for (int j = std::max(0, i - 10); j <= i; ++j)
      EXPECT_EQ(band[i * w1 + (i - j)], h[i * n + j]) << i << " " << j;
  }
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
  explicit TwoCopies(const Problem& p)
      : a(Straight(p)),
        b(a),
        ta(&a, p, {}, DtLowerBound::kManifold),
        tb(&b, p, {}, DtLowerBound::kManifold) {}
  static Band Straight(const Problem& p) {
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

// A solver reset for another problem (BandedLevenbergMarquardt::Reset, kept
// by the round solvers across rebuilds) solves it exactly as a new solver
// does, after it served a problem of another size and other blocks; likewise
// a problem built in the buffers a larger one gave back (TebProblemBuffers).
TEST(BandedLevenbergMarquardt, AResetSolverAndRecycledBuffersSolveAsNewOnes) {
  const Problem p = PaperCase();
  Problem fine = p;
  fine.config.trajectory.dt_ref = 0.1;  // about three times the poses
  fine.config.trajectory.dt_hysteresis = 0.02;
  fine.config.optimization.weight_kinematics_forward_drive = 0.0;
  TebProblemBuffers buffers;
  BandedLmOptions lm;
  lm.function_tolerance = 0;  // only the iteration limit stops
  lm.max_iterations = 6;
  Band other = TwoCopies::Straight(fine);
  std::optional<BandedLevenbergMarquardt> solver;
  {
    TebProblem big(&other, fine, {}, DtLowerBound::kManifold, nullptr, nullptr,
                   &buffers);
    ASSERT_GT(big.num_residual_blocks(), 0);
    solver.emplace(big.MakeBandedSolver());
    solver->Solve(lm);
  }
  EXPECT_GT(buffers.band_blocks.capacity(), 0u);
  EXPECT_TRUE(buffers.band_blocks.empty());
  EXPECT_FALSE(buffers.in_use);
  Band a = TwoCopies::Straight(p), b = a;
  ASSERT_LT(a.num_poses(), other.num_poses());
  TebProblem fresh(&a, p, {}, DtLowerBound::kManifold);
  TebProblem recycled(&b, p, {}, DtLowerBound::kManifold, nullptr, nullptr,
                      &buffers);
  ASSERT_EQ(fresh.num_residual_blocks(), recycled.num_residual_blocks());
  EXPECT_TRUE(buffers.in_use);
  {
    // A second problem on the same buffers while the first lives takes the
    // heap: the first's cost functions stay where they are.
    Band c = a;
    TebProblem second(&c, p, {}, DtLowerBound::kManifold, nullptr, nullptr,
                      &buffers);
    EXPECT_EQ(second.cost_arena(), nullptr);
    EXPECT_NE(recycled.cost_arena(), nullptr);
  }
  EXPECT_TRUE(buffers.in_use);
  recycled.ResetBandedSolver(&*solver);
  const BandedLmSummary want = fresh.MakeBandedSolver().Solve(lm);
  const BandedLmSummary got = solver->Solve(lm);
  EXPECT_EQ(solver->bandwidth(), 10);
  EXPECT_EQ(got.iterations, want.iterations);
  EXPECT_EQ(got.successful_steps, want.successful_steps);
  EXPECT_EQ(got.final_cost, want.final_cost);
  EXPECT_EQ(got.final_trust_region_radius, want.final_trust_region_radius);
  for (int i = 0; i < a.num_poses(); ++i) {
    EXPECT_EQ(a.pose(i).x(), b.pose(i).x());
    EXPECT_EQ(a.pose(i).y(), b.pose(i).y());
    EXPECT_EQ(a.pose(i).theta(), b.pose(i).theta());
  }
  for (int i = 0; i < a.num_intervals(); ++i) EXPECT_EQ(a.dt(i), b.dt(i));
}

// The penalty blocks of the common layouts write their Jacobian straight in
// the window layout (a problem with an arena, as a plan builds it): the same
// band and gradient bit for bit as through Ceres's layout, with active and
// inactive residuals, and the same solve.
TEST(BandedLevenbergMarquardt, WindowJacobiansGiveTheSameBandBitForBit) {
  const Problem p = PaperCase();
  TebProblemBuffers buffers;
  Band a = TwoCopies::Straight(p);
  for (int i = 1; i + 1 < a.num_poses(); ++i) {
    const Pose2& q = a.pose(i);
    a.poses()[i] = Pose2(q.x() + 0.05 * std::sin(1.7 * i),
                         q.y() + 0.08 * std::cos(2.3 * i),
                         q.theta() + 0.3 * std::sin(0.9 * i));
  }
  for (int i = 0; i < a.num_intervals(); i += 2) a.dts()[i] *= 0.4;
  Band b = a;
  TebProblem teb(&a, p, {}, DtLowerBound::kManifold, nullptr, nullptr,
                 &buffers);
  ASSERT_NE(teb.cost_arena(), nullptr);
  BandedLevenbergMarquardt on = teb.MakeBandedSolver();
  BandedLevenbergMarquardt off = teb.MakeBandedSolver();
  off.set_window_jacobians(false);
  EXPECT_GT(on.window_blocks(), teb.num_residual_blocks() / 3);
  EXPECT_EQ(off.window_blocks(), 0);
  std::vector<double> h_on, g_on, h_off, g_off;
  ASSERT_TRUE(on.LinearizeAt(&h_on, &g_on));
  ASSERT_TRUE(off.LinearizeAt(&h_off, &g_off));
  ASSERT_EQ(h_on.size(), h_off.size());
  ASSERT_EQ(g_on.size(), g_off.size());
  int nonzero = 0;
  for (size_t i = 0; i < h_on.size(); ++i) {
    EXPECT_EQ(h_on[i], h_off[i]) << i;
    EXPECT_EQ(std::signbit(h_on[i]), std::signbit(h_off[i])) << i;
    nonzero += h_on[i] != 0.0;
  }
  for (size_t i = 0; i < g_on.size(); ++i) {
    EXPECT_EQ(g_on[i], g_off[i]) << i;
    EXPECT_EQ(std::signbit(g_on[i]), std::signbit(g_off[i])) << i;
  }
  EXPECT_GT(nonzero, static_cast<int>(h_on.size()) / 2);
  // The same solve from the same band.
  TebProblem other(&b, p, {}, DtLowerBound::kManifold);
  BandedLevenbergMarquardt plain = other.MakeBandedSolver();
  plain.set_window_jacobians(false);
  BandedLmOptions lm;
  lm.max_iterations = 8;
  const BandedLmSummary got = on.Solve(lm);
  const BandedLmSummary want = plain.Solve(lm);
  EXPECT_EQ(got.iterations, want.iterations);
  EXPECT_EQ(got.final_cost, want.final_cost);
  for (int i = 0; i < a.num_poses(); ++i) {
    EXPECT_EQ(a.pose(i).x(), b.pose(i).x());
    EXPECT_EQ(a.pose(i).y(), b.pose(i).y());
    EXPECT_EQ(a.pose(i).theta(), b.pose(i).theta());
  }
  for (int i = 0; i < a.num_intervals(); ++i) EXPECT_EQ(a.dt(i), b.dt(i));
}

}  // namespace
}  // namespace tebvs
