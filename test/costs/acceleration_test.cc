#include "costs/acceleration.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

const PenaltySpec<4> kSpec =
    MakeSpec<4>({1, 1, 1, 1}, {0.05, 0.05, 0.05, 0.05});

TEST(AccelerationConstraint, MiddleValues) {
  // v: 0.2 -> 0.4 m/s, omega: 0 -> 0.4 rad/s over dt 1 + 1: a = 0.2, alpha =
  // 0.4.
  double a[3] = {0, 0, 0}, b[3] = {0.2, 0, 0}, c[3] = {0.6, 0, 0.4}, dt1 = 1,
         dt2 = 1, g[4];
  ASSERT_TRUE((AccelerationConstraint{0.1, 0.3}(a, b, c, &dt1, &dt2, g)));
  EXPECT_NEAR(g[0], 0.1, 1e-12);
  EXPECT_NEAR(g[1], -0.3, 1e-12);
  EXPECT_NEAR(g[2], 0.1, 1e-12);
  EXPECT_NEAR(g[3], -0.7, 1e-12);
  std::unique_ptr<ceres::CostFunction> cost(
      CreateAccelerationPenalty({0.1, 0.3}, kSpec));
  const auto r =
      Evaluate(*cost, {{0, 0, 0}, {0.2, 0, 0}, {0.6, 0, 0.4}, {1}, {1}});
  EXPECT_NEAR(r[0], std::sqrt(2.0) * 0.15, 1e-12);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], std::sqrt(2.0) * 0.15, 1e-12);
  EXPECT_EQ(r[3], 0.0);
}

TEST(AccelerationConstraint, StartUsesMeasuredVelocity) {
  // Measured 0.5 m/s, first segment 0.4 m/s over 0.5 s: a = -0.2.
  double a[3] = {0, 0, 0}, b[3] = {0.2, 0, 0}, dt = 0.5, g[4];
  ASSERT_TRUE((AccelerationStartConstraint{0.1, 0.3, 0.5, 0.0}(a, b, &dt, g)));
  EXPECT_NEAR(g[0], -0.3, 1e-12);
  EXPECT_NEAR(g[1], 0.1, 1e-12);
  EXPECT_NEAR(g[2], -0.3, 1e-12);
}

TEST(AccelerationConstraint, GoalUsesGoalVelocity) {
  // Last segment 0.6 m/s, 0.3 rad/s over 0.5 s, to rest: a = -1.2, alpha =
  // -0.6.
  double a[3] = {0, 0, 0}, b[3] = {0.3, 0, 0.15}, dt = 0.5, g[4];
  ASSERT_TRUE((AccelerationGoalConstraint{1.0, 0.5, 0.0}(a, b, &dt, g)));
  EXPECT_NEAR(g[0], -2.2, 1e-12);
  EXPECT_NEAR(g[1], 0.2, 1e-12);
  EXPECT_NEAR(g[2], -1.1, 1e-12);
  EXPECT_NEAR(g[3], 0.1, 1e-12);
}

TEST(AccelerationPenalty, ZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> mid(
      CreateAccelerationPenalty({0.5, 0.5}, kSpec));
  std::unique_ptr<ceres::CostFunction> start(
      CreateAccelerationStartPenalty({0.5, 0.5, 0.3, 0.0}, kSpec));
  std::unique_ptr<ceres::CostFunction> goal(
      CreateAccelerationGoalPenalty({0.5, 0.5, 0.3}, kSpec));
  for (double x :
       Evaluate(*mid, {{0, 0, 0}, {0.3, 0, 0}, {0.6, 0, 0}, {1}, {1}}))
    EXPECT_EQ(x, 0);
  for (double x : Evaluate(*start, {{0, 0, 0}, {0.3, 0, 0}, {1}}))
    EXPECT_EQ(x, 0);
  for (double x : Evaluate(*goal, {{0, 0, 0}, {0.3, 0, 0}, {1}}))
    EXPECT_EQ(x, 0);
}

TEST(AccelerationConstraint, JacobiansMatchNumericDifferentiation) {
  std::mt19937 rng(3);
  std::unique_ptr<ceres::CostFunction> mid(
      MakeValueCost<AccelerationConstraint, 3, 3, 3, 1, 1>({0.5, 0.5}));
  std::unique_ptr<ceres::CostFunction> start(
      MakeValueCost<AccelerationStartConstraint, 3, 3, 1>(
          {0.5, 0.5, 0.2, 0.1}));
  std::unique_ptr<ceres::CostFunction> goal(
      MakeValueCost<AccelerationGoalConstraint, 3, 3, 1>({0.5, 0.5, 0.0}));
  std::unique_ptr<ceres::CostFunction> penalty(
      CreateAccelerationPenalty({0.01, 0.01}, kSpec));
  for (int i = 0; i < 200; ++i) {
    const auto s1 = testing::RandomSegment(&rng);
    auto s2 = testing::RandomSegment(&rng);
    // Chain: the second segment starts where the first ends.
    std::vector<double> c = {s1.b[0] + s2.b[0] - s2.a[0],
                             s1.b[1] + s2.b[1] - s2.a[1],
                             s1.b[2] + s2.b[2] - s2.a[2]};
    EXPECT_TRUE(JacobiansMatchNumeric(*mid, {s1.a, s1.b, c, s1.dt, s2.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*start, {s1.a, s1.b, s1.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*goal, {s1.a, s1.b, s1.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*penalty, {s1.a, s1.b, c, s1.dt, s2.dt}));
  }
}

}  // namespace
}  // namespace tebvs
