// The velocity-dependent obstacle term (teb_local_planner's
// EdgeVelocityObstacleRatio): the speed limits scale with the clearance of the
// segment's first pose between obstacle_proximity_lower_bound and _upper_bound.
#include "costs/velocity_obstacle_ratio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

// A point robot, a point obstacle at (0, 1); limits 0.4 m/s, 0.3 rad/s scaled
// by 0.8 * clamp((d - 0.2) / (1.0 - 0.2), 0, 1).
VelocityObstacleRatioConstraint Constraint() {
  return {Footprint::From(FootprintSpec{}),
          ConvexShape{{{0, 1}}, 0},
          0.4,
          0.3,
          0.8,
          0.2,
          1.0};
}
const PenaltySpec<4> kSpec = MakeSpec<4>({10, 10, 10, 10}, {0, 0, 0, 0});

TEST(VelocityObstacleRatioConstraint, ValuesAgainstHandComputed) {
  // At (0, 0.4): d = 0.6, ratio 0.8 * 0.5 = 0.4: v_max 0.16, omega_max 0.12.
  // Segment: 0.3 m forward with a turn of 0.2 rad in 1 s.
  const VelocityObstacleRatioConstraint c = Constraint();
  double a[3] = {0, 0.4, 0}, b[3] = {0.3, 0.4, 0.2}, dt = 1.0, g[4];
  ASSERT_TRUE(c(a, b, &dt, g));
  EXPECT_NEAR(g[0], 0.3 - 0.16, 1e-12);
  EXPECT_NEAR(g[1], -0.3 - 0.16, 1e-12);
  EXPECT_NEAR(g[2], 0.2 - 0.12, 1e-12);
  EXPECT_NEAR(g[3], -0.2 - 0.12, 1e-12);
  // Closer than the lower bound: nothing may move.
  double near[3] = {0, 0.9, 0}, ahead[3] = {0.1, 0.9, 0};
  ASSERT_TRUE(c(near, ahead, &dt, g));
  EXPECT_NEAR(g[0], 0.1, 1e-12);
  EXPECT_NEAR(g[1], -0.1, 1e-12);
  EXPECT_EQ(c.ProximityRatio(0.1), 0.0);
  // Beyond the upper bound: the full share, ratio_max_vel.
  EXPECT_EQ(c.ProximityRatio(1.5), 1.0);
  EXPECT_NEAR(c.ProximityRatio(0.6), 0.5, 1e-12);
  // upper <= lower: a step at lower.
  VelocityObstacleRatioConstraint step = c;
  step.upper_bound = step.lower_bound;
  EXPECT_EQ(step.ProximityRatio(0.1), 0.0);
  EXPECT_EQ(step.ProximityRatio(0.2), 1.0);
}

TEST(VelocityObstacleRatioPenalty, ValueIsTheExcessOverTheScaledLimit) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityObstacleRatioPenalty(Constraint(), kSpec));
  const auto r = Evaluate(*cost, {{0, 0.4, 0}, {0.3, 0.4, 0.2}, {1.0}});
  const double s = std::sqrt(2 * 10.0);
  EXPECT_NEAR(r[0], s * 0.14, 1e-12);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], s * 0.08, 1e-12);
  EXPECT_EQ(r[3], 0.0);
}

TEST(VelocityObstacleRatioPenalty, ZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityObstacleRatioPenalty(Constraint(), kSpec));
  for (const auto& r : {
           // Far from the obstacle (d = 3): limits 0.32, 0.24.
           Evaluate(*cost, {{0, -2, 0}, {0.3, -2, 0.2}, {1.0}}),
           // Near it, slow enough (limits 0.16, 0.12).
           Evaluate(*cost, {{0, 0.4, 0}, {0.1, 0.4, -0.1}, {1.0}}),
           // Standing still near it (d = 0.6).
           Evaluate(*cost, {{0, 0.4, 0}, {0, 0.4, 0}, {1.0}}),
       }) {
    for (double x : r) EXPECT_EQ(x, 0.0);
  }
}

TEST(VelocityObstacleRatioConstraint, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(11);
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<VelocityObstacleRatioConstraint, 3, 3, 1>(Constraint()));
  std::unique_ptr<ceres::CostFunction> penalty(
      CreateVelocityObstacleRatioPenalty(Constraint(), kSpec));
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    auto s = testing::RandomSegment(&rng, i % 2 == 1);
    // Keep the first pose off the kinks at d = 0.2 and d = 1.0.
    const double d = std::hypot(s.a[0], s.a[1] - 1.0);
    if (std::abs(d - 0.2) < 1e-3 || std::abs(d - 1.0) < 1e-3) continue;
    EXPECT_TRUE(JacobiansMatchNumeric(*value, {s.a, s.b, s.dt}));
    EXPECT_TRUE(JacobiansMatchNumeric(*penalty, {s.a, s.b, s.dt}));
    ++checked;
  }
  EXPECT_GT(checked, 250);
  // Inside the ramp the limit's derivative through the clearance is there.
  const std::vector<double> a = {0, 0.4, 0}, b = {0.3, 0.4, 0.2}, dt = {1.0};
  EXPECT_TRUE(JacobiansMatchNumeric(*value, {a, b, dt}));
}

TEST(VelocityObstacleRatioConstraint, ExactArcLengthUsesTheArc) {
  VelocityObstacleRatioConstraint c = Constraint();
  c.exact_arc_length = true;
  // Chord 0.3 turning by 1 rad: arc = 0.3 * 0.5 / sin(0.5).
  double a[3] = {0, -5, 0}, b[3] = {0.3, -5, 1.0}, dt = 1.0, g[4];
  ASSERT_TRUE(c(a, b, &dt, g));
  EXPECT_NEAR(g[0], 0.3 * 0.5 / std::sin(0.5) - 0.32, 1e-12);
}

}  // namespace
}  // namespace tebvs
