#include "costs/omni_acceleration.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

const OmniAccelerationLimits kLim{0.5, 0.4, 1.0};
const PenaltySpec<6> kSpec =
    MakeSpec<6>({1, 1, 1, 1, 1, 1}, {0.05, 0.05, 0.05, 0.05, 0.05, 0.05});

TEST(OmniAccelerationConstraint, MiddleValuesPerAxis) {
  // Heading 0; segment 1: (0.2, 0.1) in 1 s; segment 2: (0.2, 0.5) in 1 s:
  // ax = 0, ay = 2 (0.5 - 0.1) / 2 = 0.4, alpha = 0.
  double a[3] = {0, 0, 0}, b[3] = {0.2, 0.1, 0}, c[3] = {0.4, 0.6, 0}, dt1 = 1,
         dt2 = 1, g[6];
  ASSERT_TRUE((OmniAccelerationConstraint{kLim}(a, b, c, &dt1, &dt2, g)));
  EXPECT_NEAR(g[0], -0.5, 1e-12);
  EXPECT_NEAR(g[2], 0.0, 1e-12);
  EXPECT_NEAR(g[3], -0.8, 1e-12);
  EXPECT_NEAR(g[4], -1.0, 1e-12);
  std::unique_ptr<ceres::CostFunction> cost(
      CreateOmniAccelerationPenalty({kLim}, kSpec));
  const auto r =
      Evaluate(*cost, {{0, 0, 0}, {0.2, 0.1, 0}, {0.4, 0.6, 0}, {1}, {1}});
  EXPECT_NEAR(r[2], std::sqrt(2.0) * 0.05, 1e-12);
  EXPECT_EQ(r[0], 0.0);
}

TEST(OmniAccelerationConstraint, StartAndGoal) {
  double a[3] = {0, 0, 0}, b[3] = {0.1, 0.3, 0}, dt = 0.5, g[6];
  // Start at rest: ax = 0.2 / 0.5 = 0.4, ay = 0.6 / 0.5 = 1.2.
  ASSERT_TRUE((OmniAccelerationStartConstraint{kLim, 0, 0, 0}(a, b, &dt, g)));
  EXPECT_NEAR(g[0], 0.4 - 0.5, 1e-12);
  EXPECT_NEAR(g[2], 1.2 - 0.4, 1e-12);
  // To rest at the goal: ax = -0.4, ay = -1.2.
  ASSERT_TRUE((OmniAccelerationGoalConstraint{kLim, 0}(a, b, &dt, g)));
  EXPECT_NEAR(g[1], 0.4 - 0.5, 1e-12);
  EXPECT_NEAR(g[3], 1.2 - 0.4, 1e-12);
}

TEST(OmniAccelerationPenalty, ZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> mid(
      CreateOmniAccelerationPenalty({kLim}, kSpec));
  std::unique_ptr<ceres::CostFunction> start(
      CreateOmniAccelerationStartPenalty({kLim, 0.2, 0.1, 0}, kSpec));
  std::unique_ptr<ceres::CostFunction> goal(
      CreateOmniAccelerationGoalPenalty({kLim, 0.2}, kSpec));
  for (double x :
       Evaluate(*mid, {{0, 0, 0}, {0.2, 0.1, 0}, {0.4, 0.2, 0}, {1}, {1}}))
    EXPECT_EQ(x, 0);
  for (double x : Evaluate(*start, {{0, 0, 0}, {0.2, 0.1, 0}, {1}}))
    EXPECT_EQ(x, 0);
  for (double x : Evaluate(*goal, {{0, 0, 0}, {0.2, 0.1, 0}, {1}}))
    EXPECT_EQ(x, 0);
}

TEST(OmniAccelerationConstraint, JacobiansMatchNumericDifferentiation) {
  std::mt19937 rng(4);
  std::unique_ptr<ceres::CostFunction> mid(
      MakeValueCost<OmniAccelerationConstraint, 3, 3, 3, 1, 1>({kLim}));
  std::unique_ptr<ceres::CostFunction> start(
      MakeValueCost<OmniAccelerationStartConstraint, 3, 3, 1>(
          {kLim, 0.1, 0.2, 0.3}));
  std::unique_ptr<ceres::CostFunction> goal(
      MakeValueCost<OmniAccelerationGoalConstraint, 3, 3, 1>({kLim, 0.1}));
  for (int i = 0; i < 200; ++i) {
    const auto s1 = testing::RandomSegment(&rng);
    const auto s2 = testing::RandomSegment(&rng);
    std::vector<double> c = {s1.b[0] + s2.b[0] - s2.a[0],
                             s1.b[1] + s2.b[1] - s2.a[1],
                             s1.b[2] + s2.b[2] - s2.a[2]};
    EXPECT_TRUE(JacobiansMatchNumeric(*mid, {s1.a, s1.b, c, s1.dt, s2.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*start, {s1.a, s1.b, s1.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*goal, {s1.a, s1.b, s1.dt}));
  }
}

}  // namespace
}  // namespace tebvs
