// The rotation-direction preference (teb_local_planner's EdgePreferRotDir):
// g = -dir * wrap(th_b - th_a), penalty max(0, g) with epsilon 0.
#include "costs/prefer_rotdir.h"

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

const PenaltySpec<1> kSpec = MakeSpec<1>({50}, {0.0});
const PreferRotDirConstraint kLeft{1.0}, kRight{-1.0};

TEST(PreferRotDirConstraint, ValuesAgainstHandComputed) {
  double a[3] = {0, 0, 0.2}, b[3] = {0.1, 0, 0.5}, g;  // turns left by 0.3
  ASSERT_TRUE(kLeft(a, b, &g));
  EXPECT_NEAR(g, -0.3, 1e-12);
  ASSERT_TRUE(kRight(a, b, &g));
  EXPECT_NEAR(g, 0.3, 1e-12);
  // The turn is wrapped: from 3.0 to -3.0 is a left turn of 2 pi - 6.
  double c[3] = {0, 0, 3.0}, d[3] = {0, 0, -3.0};
  ASSERT_TRUE(kRight(c, d, &g));
  EXPECT_NEAR(g, 2 * M_PI - 6.0, 1e-12);
}

TEST(PreferRotDirPenalty, ValueIsTheTurnTheOtherWay) {
  std::unique_ptr<ceres::CostFunction> right(
      CreatePreferRotDirPenalty(kRight, kSpec));
  EXPECT_NEAR(Evaluate(*right, {{0, 0, 0.2}, {0.1, 0, 0.5}})[0],
              std::sqrt(2 * 50.0) * 0.3, 1e-12);
  std::unique_ptr<ceres::CostFunction> left(
      CreatePreferRotDirPenalty(kLeft, kSpec));
  EXPECT_NEAR(Evaluate(*left, {{0, 0, 0.5}, {0.1, 0, 0.2}})[0],
              std::sqrt(2 * 50.0) * 0.3, 1e-12);
}

TEST(PreferRotDirPenalty, ZeroWhenSatisfied) {
  std::unique_ptr<ceres::CostFunction> left(
      CreatePreferRotDirPenalty(kLeft, kSpec));
  std::unique_ptr<ceres::CostFunction> right(
      CreatePreferRotDirPenalty(kRight, kSpec));
  EXPECT_EQ(Evaluate(*left, {{0, 0, 0.2}, {0.1, 0, 0.5}})[0], 0.0);
  EXPECT_EQ(Evaluate(*left, {{0, 0, 0.2}, {0.1, 0, 0.2}})[0], 0.0);  // straight
  EXPECT_EQ(Evaluate(*right, {{0, 0, 0.5}, {0.1, 0, 0.2}})[0], 0.0);
  EXPECT_EQ(Evaluate(*right, {{0, 0, -3.0}, {0, 0, 3.0}})[0], 0.0);  // wrapped
}

TEST(PreferRotDirConstraint, JacobianMatchesNumericDifferentiation) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<PreferRotDirConstraint, 3, 3>(kLeft));
  std::unique_ptr<ceres::CostFunction> penalty(
      CreatePreferRotDirPenalty(kRight, kSpec));
  testing::ExpectJacobiansMatchNumericOnRandomSegments(
      {value.get(), penalty.get()}, 7, /*with_dt=*/false);
}

}  // namespace
}  // namespace tebvs
