#include "costs/kinematics.h"

#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

TEST(KinematicsPenalty, ValueOfASidewaysStep) {
  // Heading 0 at both poses, moved (1, 1): c = (1 + 1) * 1 - (0 + 0) * 1 = 2.
  std::unique_ptr<ceres::CostFunction> cost(
      CreateKinematicsPenalty(MakeSpec<1>({1000}, {0})));
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {1, 1, 0}})[0],
              std::sqrt(2000.0) * 2.0, 1e-9);
}

TEST(KinematicsPenalty, ZeroOnAnyArcOfConstantCurvature) {
  std::unique_ptr<ceres::CostFunction> cost(
      CreateKinematicsPenalty(MakeSpec<1>({1000}, {0})));
  for (double radius : {0.5, 2.0, -3.0}) {
    for (double phi : {0.1, 0.7, -0.4}) {
      const double th0 = 0.3;
      // Pose b on the circle through a tangent to th0, turned by phi.
      const std::vector<double> a = {1, 2, th0};
      const double lx = radius * std::sin(phi),
                   ly = radius * (1 - std::cos(phi));
      const std::vector<double> b = {
          1 + std::cos(th0) * lx - std::sin(th0) * ly,
          2 + std::sin(th0) * lx + std::cos(th0) * ly, th0 + phi};
      EXPECT_NEAR(Evaluate(*cost, {a, b})[0], 0.0, 1e-12)
          << radius << " " << phi;
    }
  }
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {0, 0, 1.0}})[0], 0.0,
              1e-15);  // rotation in place
}

TEST(KinematicsConstraint, JacobianMatchesNumericDifferentiation) {
  std::unique_ptr<ceres::CostFunction> value(
      MakeValueCost<KinematicsConstraint, 3, 3>({}));
  std::unique_ptr<ceres::CostFunction> penalty(
      CreateKinematicsPenalty(MakeSpec<1>({10}, {0})));
  testing::ExpectJacobiansMatchNumericOnRandomSegments(
      {value.get(), penalty.get()}, 5, /*with_dt=*/false);
}

}  // namespace
}  // namespace tebvs
