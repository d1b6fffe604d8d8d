#include "costs/forward_drive.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

TEST(ForwardDrivePenalty, ValueOfBackwardsMotion) {
  // Heading +x, moved (-0.3, 0.1): progress -0.3, g = 0.3.
  std::unique_ptr<ceres::CostFunction> cost(
      CreateForwardDrivePenalty(MakeSpec<1>({1}, {0})));
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {-0.3, 0.1, 0}})[0],
              std::sqrt(2.0) * 0.3, 1e-12);
  // Heading +y, moved -y by 0.5.
  EXPECT_NEAR(Evaluate(*cost, {{1, 1, M_PI / 2}, {1, 0.5, M_PI / 2}})[0],
              std::sqrt(2.0) * 0.5, 1e-12);
}

TEST(ForwardDrivePenalty, ZeroWhenDrivingForward) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateForwardDrivePenalty(MakeSpec<1>({1}, {0})));
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 0}, {0.3, -0.1, 0.2}})[0], 0.0);
  EXPECT_EQ(Evaluate(*cost, {{0, 0, 2.0}, {0, 0, 2.5}})[0],
            0.0);  // rotation in place
}

TEST(ForwardDriveConstraint, JacobianMatchesNumericDifferentiation) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<ForwardDriveConstraint, 3, 3>({}));
  std::unique_ptr<ceres::CostFunction> penalty(
      CreateForwardDrivePenalty(MakeSpec<1>({1}, {0})));
  testing::ExpectJacobiansMatchNumericOnRandomSegments(
      {value.get(), penalty.get()}, 6, /*with_dt=*/false);
}

}  // namespace
}  // namespace tebvs
