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
