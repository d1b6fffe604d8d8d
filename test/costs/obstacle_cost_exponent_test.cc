// obstacle_cost_exponent (teb_local_planner's EdgeObstacle /
// EdgeInflatedObstacle): the clearance penalty e = max(0, min_obstacle_dist +
// eps - d) becomes min_obstacle_dist (e / min_obstacle_dist)^exponent; the
// inflation component stays linear.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "costs/constraint_forms.h"
#include "costs/obstacle.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

const ConvexShape kPointAt2{{{2, 0}}, 0};  // a point obstacle at (2, 0)
// The constraint points to its footprint and obstacle: both outlive it.
const Footprint kPointRobot = Footprint::From(FootprintSpec{});

ObstacleConstraint Constraint(double exponent) {
  ObstacleConstraint c{&kPointRobot, &kPointAt2, 0.5, 0.8};
  c.cost_exponent = exponent;
  return c;
}

PenaltySpec<2> Spec() {
  PenaltySpec<2> s = MakeSpec<2>({50, 0.1}, {0.05, 0.0});
  s.unscaled = {false, true};
  return s;
}

TEST(ObstacleCostExponent, ValueIsScaledPowerOfTheLinearPenalty) {
  // Pose at (1.8, 0): d = 0.2, e = 0.5 + 0.05 - 0.2 = 0.35.
  const std::vector<double> pose = {1.8, 0, 0};
  std::unique_ptr<ceres::CostFunction> linear(
      CreateObstaclePenalty(Constraint(1.0), Spec()));
  std::unique_ptr<ceres::CostFunction> squared(
      CreateObstaclePenalty(Constraint(2.0), Spec()));
  std::unique_ptr<ceres::CostFunction> quartic(
      CreateObstaclePenalty(Constraint(4.0), Spec()));
  const double s0 = std::sqrt(2 * 50.0), s1 = std::sqrt(2 * 0.1);
  EXPECT_NEAR(Evaluate(*linear, {pose})[0], s0 * 0.35, 1e-12);
  EXPECT_NEAR(Evaluate(*squared, {pose})[0], s0 * 0.5 * std::pow(0.7, 2),
              1e-12);
  EXPECT_NEAR(Evaluate(*quartic, {pose})[0], s0 * 0.5 * std::pow(0.7, 4),
              1e-12);
  // The inflation buffer (0.8 - 0.2) is linear whatever the exponent.
  for (auto* c : {linear.get(), squared.get(), quartic.get()})
    EXPECT_NEAR(Evaluate(*c, {pose})[1], s1 * 0.6, 1e-12);
  // At e = min_obstacle_dist (d = 0.05) every exponent gives the line's value;
  // beyond it (d = 0.01, e = 0.54) a power above 1 grows faster.
  for (auto* c : {linear.get(), squared.get(), quartic.get()})
    EXPECT_NEAR(Evaluate(*c, {{2.05, 0, 0}})[0], s0 * 0.5, 1e-12);
  EXPECT_NEAR(Evaluate(*squared, {{2.01, 0, 0}})[0],
              s0 * 0.5 * std::pow(0.54 / 0.5, 2), 1e-12);
  EXPECT_GT(Evaluate(*squared, {{2.01, 0, 0}})[0],
            Evaluate(*linear, {{2.01, 0, 0}})[0]);
}

TEST(ObstacleCostExponent, ExponentOneIsBitForBitTheLinearPenalty) {
  // The default takes the linear branch: the same bits as before the option.
  ObstacleConstraint c = Constraint(1.0);
  std::unique_ptr<ceres::CostFunction> a(CreateObstaclePenalty(c, Spec()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const std::vector<double> pose = {2 + u(rng), u(rng), 3 * u(rng)};
    const auto r = Evaluate(*a, {pose});
    // The linear penalty's arithmetic: (min_obstacle_dist - d) + eps.
    const double d = c.footprint->SignedDistanceTo(pose.data(), kPointAt2);
    const double e = (0.5 - d) + 0.05;
    EXPECT_EQ(r[0], e > 0 ? std::sqrt(2 * 50.0) * e : 0.0);
  }
}

TEST(ObstacleCostExponent, ZeroWhenSatisfied) {
  for (double exponent : {0.5, 1.0, 2.0, 4.0}) {
    std::unique_ptr<ceres::CostFunction> c(
        CreateObstaclePenalty(Constraint(exponent), Spec()));
    // d = 0.9 >= min_obstacle_dist + eps and >= inflation_dist.
    for (const auto& r :
         {Evaluate(*c, {{1.1, 0, 0}}), Evaluate(*c, {{2, 1, 1}}),
          Evaluate(*c, {{2.9, 0.1, -2}})}) {
      EXPECT_EQ(r[0], 0.0) << exponent;
      EXPECT_EQ(r[1], 0.0) << exponent;
    }
  }
}

TEST(ObstacleCostExponent, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double exponent : {0.5, 2.0, 4.0}) {
    std::unique_ptr<ceres::CostFunction> c(
        CreateObstaclePenalty(Constraint(exponent), Spec()));
    for (int i = 0; i < 200; ++i) {
      // Within the clearance zone, away from its border and the point itself.
      const double r = 0.1 + 0.35 * (1 + u(rng)) / 2;
      const double a = 3 * u(rng);
      const std::vector<double> pose = {2 + r * std::cos(a), r * std::sin(a),
                                        u(rng)};
      EXPECT_TRUE(JacobiansMatchNumeric(*c, {pose})) << exponent;
    }
  }
}

}  // namespace
}  // namespace tebvs
