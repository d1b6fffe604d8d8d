// The penalty form reproduces teb_local_planner's penalty helpers and weight
// semantics.
#include "costs/constraint_forms.h"

#include <gtest/gtest.h>

#include <random>

#include "costs/acceleration.h"
#include "costs/velocity.h"

namespace tebvs {
namespace {

TEST(PenaltyHelpers, MatchTebLocalPlannerDefinitions) {
  EXPECT_DOUBLE_EQ(PenaltyBoundToInterval(0.6, -0.2, 0.4, 0.05), 0.25);
  EXPECT_DOUBLE_EQ(PenaltyBoundToInterval(-0.3, -0.2, 0.4, 0.05), 0.15);
  EXPECT_DOUBLE_EQ(PenaltyBoundToInterval(0.1, -0.2, 0.4, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(PenaltyBoundToInterval(-1.2, 1.0, 0.1), 0.3);
  EXPECT_DOUBLE_EQ(PenaltyBoundFromBelow(0.5, 1.0, 0.1), 0.6);
  EXPECT_DOUBLE_EQ(PenaltyBoundFromBelow(1.5, 1.0, 0.1), 0.0);
}

// Ceres cost 1/2 |r|^2 of the velocity penalty equals g2o's chi^2 = sum w e^2
// with teb_local_planner's errors e = penaltyBoundToInterval(...), on random
// values.
TEST(PenaltyForm, CeresCostEqualsTebChiSquare) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const VelocityConstraint lim{0.4, 0.2, 0.3};
  const double wv = 2.0, ww = 1.0, eps = 0.05;
  PenaltyForm<VelocityConstraint> form(
      lim, MakeSpec<4>({wv, wv, ww, ww}, {eps, eps, eps, eps}));
  for (int i = 0; i < 1000; ++i) {
    double a[3] = {u(rng), u(rng), u(rng)};
    double b[3] = {a[0] + u(rng), a[1] + u(rng), a[2] + u(rng)};
    double dt = 0.5 + 0.4 * u(rng), r[4], v, w;
    ASSERT_TRUE(form(a, b, &dt, r));
    DiffDriveVelocity(a, b, dt, &v, &w);
    const double e0 =
        PenaltyBoundToInterval(v, -lim.max_vel_x_backwards, lim.max_vel_x, eps);
    const double e1 = PenaltyBoundToInterval(w, lim.max_vel_theta, eps);
    const double ceres_cost =
        0.5 * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    EXPECT_NEAR(ceres_cost, wv * e0 * e0 + ww * e1 * e1, 1e-12);
  }
}

TEST(PenaltyForm, ScaleMultipliesTheWeightAtEvaluationTime) {
  double scale = 1.0;
  PenaltyForm<VelocityConstraint> form(
      {0.4, 0.2, 0.3}, MakeSpec<4>({1, 1, 1, 1}, {0, 0, 0, 0}, &scale));
  double a[3] = {0, 0, 0}, b[3] = {1.0, 0, 0}, dt = 1.0, r[4];
  ASSERT_TRUE(form(a, b, &dt, r));
  const double r1 = r[0];
  scale = 4.0;
  ASSERT_TRUE(form(a, b, &dt, r));
  EXPECT_NEAR(r[0], 2.0 * r1, 1e-12);
}

// PenaltyCost (the cost function MakePenaltyCost returns) gives the residuals
// and Jacobians of the plain autodiff cost function bit for bit, whether it
// skips the autodiff evaluation (every component inactive) or not, also with a
// split component (never skipped while the split is active).
template <class C, int... Blocks>
void ExpectPenaltyCostIsAutodiff(const C& c, const PenaltySpec<4>& spec,
                                 int* skipped, int* evaluated) {
  std::unique_ptr<ceres::CostFunction> cost(
      MakePenaltyCost<C, Blocks...>(c, spec));
  ceres::AutoDiffCostFunction<PenaltyForm<C>, 4, Blocks...> plain(
      new PenaltyForm<C>(c, spec));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  constexpr int kSizes[] = {Blocks...};
  constexpr int kN = sizeof...(Blocks);
  for (int trial = 0; trial < 400; ++trial) {
    // Poses along x with small perturbations and intervals near 1 s: most
    // trials inside the limits (skipped), some outside.
    std::vector<std::vector<double>> values(kN);
    std::vector<const double*> params(kN);
    double along = 0.0;
    for (int k = 0; k < kN; ++k) {
      values[k].resize(kSizes[k]);
      if (kSizes[k] == 3) {
        along += 0.3 + u(rng);
        values[k] = {along, 0.2 * u(rng), u(rng)};
      } else {
        values[k] = {1.0 + u(rng)};
      }
      params[k] = values[k].data();
    }
    double r[4], r_plain[4];
    std::vector<std::vector<double>> jac(kN), jac_plain(kN);
    std::vector<double*> rows(kN), rows_plain(kN);
    for (int k = 0; k < kN; ++k) {
      jac[k].assign(4 * kSizes[k], -1.0);
      jac_plain[k].assign(4 * kSizes[k], -2.0);
      rows[k] = jac[k].data();
      rows_plain[k] = jac_plain[k].data();
    }
    ASSERT_TRUE(cost->Evaluate(params.data(), r, rows.data()));
    ASSERT_TRUE(plain.Evaluate(params.data(), r_plain, rows_plain.data()));
    bool all_zero = true;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(std::signbit(r[i]), std::signbit(r_plain[i]));
      EXPECT_EQ(r[i], r_plain[i]);
      all_zero = all_zero && r[i] == 0.0;
    }
    for (int k = 0; k < kN; ++k) {
      for (size_t j = 0; j < jac[k].size(); ++j) {
        EXPECT_EQ(jac[k][j], jac_plain[k][j]) << trial << " " << k << " " << j;
        EXPECT_EQ(std::signbit(jac[k][j]), std::signbit(jac_plain[k][j]));
      }
    }
    ++*(all_zero ? skipped : evaluated);
  }
}

TEST(PenaltyCost, EqualsThePlainAutodiffCostToTheBit) {
  const VelocityConstraint vel{0.4, 0.2, 0.3};
  const AccelerationConstraint acc{0.5, 0.5};
  const PenaltySpec<4> spec =
      MakeSpec<4>({1.0, 1.0, 2.0, 2.0}, {0.05, 0.05, 0.05, 0.05});
  int skipped = 0, evaluated = 0;
  ExpectPenaltyCostIsAutodiff<VelocityConstraint, 3, 3, 1>(vel, spec, &skipped,
                                                           &evaluated);
  ExpectPenaltyCostIsAutodiff<AccelerationConstraint, 3, 3, 3, 1, 1>(
      acc, spec, &skipped, &evaluated);
  EXPECT_GT(skipped, 50);    // inactive blocks were seen ...
  EXPECT_GT(evaluated, 50);  // ... and active ones
  // A split component (TEB-VS's split velocity): evaluated, also when g is
  // inside its limit; its penalty siblings as before.
  PenaltySpec<4> split = spec;
  double multiplier[4] = {0.1, 0.0, 0.0, 0.0}, rho = 10.0, slack[4] = {};
  bool active = true;
  split.split = {true, false, false, false};
  split.multiplier = multiplier;
  split.rho = &rho;
  split.slack = slack;
  split.active = &active;
  int split_skipped = 0, split_evaluated = 0;
  ExpectPenaltyCostIsAutodiff<VelocityConstraint, 3, 3, 1>(
      vel, split, &split_skipped, &split_evaluated);
  EXPECT_EQ(split_skipped, 0);
  active = false;  // the classic phase: the penalty form again
  split_skipped = split_evaluated = 0;
  ExpectPenaltyCostIsAutodiff<VelocityConstraint, 3, 3, 1>(
      vel, split, &split_skipped, &split_evaluated);
  EXPECT_GT(split_skipped, 0);
  // no_margin (the class planner's price, TebProblem::BandCostPerTerm): the
  // split component's margin goes, its siblings keep theirs; skipped or not,
  // the same as the plain cost.
  bool no_margin = true;
  split.no_margin = &no_margin;
  split_skipped = split_evaluated = 0;
  ExpectPenaltyCostIsAutodiff<VelocityConstraint, 3, 3, 1>(
      vel, split, &split_skipped, &split_evaluated);
  EXPECT_GT(split_skipped, 0);
  EXPECT_GT(split_evaluated, 0);
}

// g + eps within an ulp of 0: Ceres divides Jets by a reciprocal and a
// product, so on doubles v / dt - max_vel_x + eps came out -4.2e-17 (inactive)
// where the Jets give +1.4e-17 and a Jacobian entry of 0.9966. The skip test
// runs on Jets without derivatives and agrees with the autodiff cost.
TEST(PenaltyCost, SkipTestRoundsAsTheJetsDo) {
  const VelocityConstraint vel{0.4, 0.2, 0.3};
  const PenaltySpec<4> spec =
      MakeSpec<4>({1.0, 1.0, 2.0, 2.0}, {0.05, 0.05, 0.05, 0.05});
  std::unique_ptr<ceres::CostFunction> cost(
      MakePenaltyCost<VelocityConstraint, 3, 3, 1>(vel, spec));
  ceres::AutoDiffCostFunction<PenaltyForm<VelocityConstraint>, 4, 3, 3, 1>
      plain(new PenaltyForm<VelocityConstraint>(vel, spec));
  const double a[3] = {0, 0, 0}, b[3] = {0.49667409177462946, 0, 0};
  const double dt[1] = {1.4190688336417985};
  const double* params[3] = {a, b, dt};
  double r[4], r_plain[4], ja[12], jb[12], jt[4], pa[12], pb[12], pt[4];
  double* jac[3] = {ja, jb, jt};
  double* jac_plain[3] = {pa, pb, pt};
  ASSERT_TRUE(cost->Evaluate(params, r, jac));
  ASSERT_TRUE(plain.Evaluate(params, r_plain, jac_plain));
  ASSERT_GT(r_plain[0], 0.0);  // the case: active on the Jets, by an ulp
  EXPECT_GT(std::abs(pb[0]), 0.5);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r[i], r_plain[i]) << i;
  for (int j = 0; j < 12; ++j) {
    EXPECT_EQ(ja[j], pa[j]) << j;
    EXPECT_EQ(jb[j], pb[j]) << j;
  }
  for (int j = 0; j < 4; ++j) EXPECT_EQ(jt[j], pt[j]) << j;
}

}  // namespace
}  // namespace tebvs
