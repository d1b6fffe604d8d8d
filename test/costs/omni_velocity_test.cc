#include "costs/omni_velocity.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

const OmniVelocityConstraint kLimits{0.45, 0.2, 0.25, 1.0, 0.45};

TEST(OmniVelocityConstraint, ValuesInTheRobotFrame) {
  // Heading +y; moving (-0.3, 0.4) in the world is vx = 0.4 forward, vy = 0.3
  // to the left.
  double a[3] = {0, 0, M_PI / 2}, b[3] = {-0.3, 0.4, M_PI / 2}, dt = 1.0, g[7];
  ASSERT_TRUE(kLimits(a, b, &dt, g));
  const double expected[7] = {-0.05, -0.6, 0.05, -0.55, -1.0, -1.0, 0.05};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(g[i], expected[i], 1e-12) << i;
}

TEST(OmniVelocityPenalty, ValueAndZeroWhenSatisfied) {
  const auto spec =
      MakeSpec<7>({2, 2, 3, 3, 1, 1, 2}, {0.05, 0.05, 0, 0, 0.05, 0.05, 0.05});
  std::unique_ptr<ceres::CostFunction> cost(
      CreateOmniVelocityPenalty(kLimits, spec));
  const auto r =
      Evaluate(*cost, {{0, 0, M_PI / 2}, {-0.3, 0.4, M_PI / 2}, {1.0}});
  EXPECT_NEAR(r[0], 0.0, 1e-12);                    // 0.4 <= 0.45 - 0.05
  EXPECT_NEAR(r[2], std::sqrt(6.0) * 0.05, 1e-12);  // vy: no epsilon
  EXPECT_NEAR(r[6], std::sqrt(4.0) * 0.1, 1e-12);   // |v| = 0.5 vs 0.45 - 0.05
  for (double x : Evaluate(*cost, {{0, 0, 0}, {0.2, 0.1, 0.2}, {1.0}}))
    EXPECT_EQ(x, 0.0);
}

TEST(OmniVelocityConstraint, JacobianMatchesNumericDifferentiation) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<OmniVelocityConstraint, 3, 3, 1>(kLimits));
  testing::ExpectJacobiansMatchNumericOnRandomSegments({value.get()}, 2,
                                                       /*with_dt=*/true);
}

}  // namespace
}  // namespace tebvs
