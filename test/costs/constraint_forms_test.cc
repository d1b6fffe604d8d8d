// The penalty form reproduces teb_local_planner's penalty helpers and weight
// semantics.
#include "costs/constraint_forms.h"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace tebvs
