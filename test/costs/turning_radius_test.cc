#include "costs/turning_radius.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

TEST(TurningRadiusPenalty, ValueOfATightTurn) {
  // 0.5 m while turning 0.5 rad: R = 1 m against 2 m.
  std::unique_ptr<ceres::CostFunction> cost(
      CreateTurningRadiusPenalty({2.0}, MakeSpec<1>({1}, {0})));
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.5}})[0],
              std::sqrt(2.0) * 1.0, 1e-12);
  // Rotation in place: R = 0, g = 2.
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0, 0, 0.5}})[0],
              std::sqrt(2.0) * 2.0, 1e-6);
}

TEST(TurningRadiusPenalty, ZeroForWideTurnsAndStraightLines) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateTurningRadiusPenalty({2.0}, MakeSpec<1>({1}, {0})));
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 0.0);  // R = 2.5
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.5, 0, 0.0}})[0], 0.0);  // straight
}

// g = min_turning_radius - min(R, kTurningRadiusCap * min_turning_radius):
// below the cap g is the plain bound, above it (and for a straight segment,
// R = 1e9) it stays at -(cap - 1) * min_turning_radius = -1 m with a zero
// derivative, so a TEB-VS slack of an inactive component stays bounded.
TEST(TurningRadiusConstraint, RadiusEntersCapped) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<TurningRadiusConstraint, 3, 3>({2.0}));
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.2}})[0], 2.0 - 2.5,
              1e-12);  // R = 2.5 m, below the 3 m cap
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.1}})[0], -1.0,
              1e-12);  // R = 5 m: capped
  EXPECT_NEAR(Evaluate(*value, {{0, 0, 0}, {0.5, 0, 0.0}})[0], -1.0,
              1e-12);  // straight: capped
  double a[3] = {0, 0, 0}, b[3] = {0.5, 0, 0.1};
  const double* params[2] = {a, b};
  double r[1], ja[3], jb[3];
  double* jac[2] = {ja, jb};
  ASSERT_TRUE(value->Evaluate(params, r, jac));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ja[k], 0.0);
    EXPECT_EQ(jb[k], 0.0);
  }
}

TEST(TurningRadiusConstraint, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(7);
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<TurningRadiusConstraint, 3, 3>({2.0}));
  for (int i = 0; i < 200; ++i) {
    auto s = testing::RandomSegment(&rng);
    if (std::abs(s.b[2] - s.a[2]) < 0.05)
      s.b[2] += 0.1;  // away from the straight-line cap
    EXPECT_TRUE(JacobiansMatchNumeric(*value, {s.a, s.b}));
  }
}

}  // namespace
}  // namespace tebvs
