#include "costs/velocity.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

const VelocityConstraint kLimits{0.4, 0.2, 0.2};
const PenaltySpec<4> kSpec =
    MakeSpec<4>({2, 2, 1, 1}, {0.05, 0.05, 0.05, 0.05});

TEST(VelocityConstraint, ValuesAgainstHandComputed) {
  // v = 0.6 m/s, omega = 0.3 rad/s.
  double a[3] = {0, 0, 0}, b[3] = {0.6, 0, 0.3}, dt = 1.0, g[4];
  ASSERT_TRUE(kLimits(a, b, &dt, g));
  EXPECT_NEAR(g[0], 0.2, 1e-12);
  EXPECT_NEAR(g[1], -0.8, 1e-12);
  EXPECT_NEAR(g[2], 0.1, 1e-12);
  EXPECT_NEAR(g[3], -0.5, 1e-12);
}

TEST(VelocityPenalty, ValueIsScaledExcessBeyondEpsilon) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty(kLimits, kSpec));
  const auto r = Evaluate(*cost, {{0, 0, 0}, {0.6, 0, 0.3}, {1.0}});
  EXPECT_NEAR(r[0], std::sqrt(2 * 2.0) * 0.25, 1e-12);  // (0.6 - (0.4 - 0.05))
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], std::sqrt(2 * 1.0) * 0.15, 1e-12);  // (0.3 - (0.2 - 0.05))
  EXPECT_EQ(r[3], 0.0);
}

TEST(VelocityPenalty, BackwardsMotionUsesBackwardsLimit) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty(kLimits, kSpec));
  // Heading +x, moving to -x: v = -0.5 against max_vel_x_backwards 0.2.
  const auto r = Evaluate(*cost, {{0, 0, 0}, {-0.5, 0, 0}, {1.0}});
  EXPECT_EQ(r[0], 0.0);
  EXPECT_NEAR(r[1], 2.0 * (0.5 - 0.15), 1e-12);
}

TEST(VelocityPenalty, ZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty(kLimits, kSpec));
  for (const auto& r :
       {Evaluate(*cost, {{0, 0, 0}, {0.3, 0, 0.1}, {1.0}}),
        Evaluate(*cost, {{1, 1, 0}, {1, 1, 0}, {0.5}}),  // standing still
        Evaluate(*cost, {{0, 0, 0}, {-0.1, 0, -0.1}, {1.0}})}) {
    for (double x : r) EXPECT_EQ(x, 0.0);
  }
}

TEST(VelocityConstraint, JacobianMatchesNumericDifferentiation) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<VelocityConstraint, 3, 3, 1>(kLimits));
  // The penalty's tiny limits keep it active.
  std::unique_ptr<ceres::CostFunction> penalty(
      CreateVelocityPenalty({0.01, 0.01, 0.01}, kSpec));
  testing::ExpectJacobiansMatchNumericOnRandomSegments(
      {value.get(), penalty.get()}, 1, /*with_dt=*/true);
}

}  // namespace
}  // namespace tebvs
