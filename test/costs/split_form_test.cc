// The augmented-Lagrangian (TEB-VS) form of a constraint: value, state read at
// evaluation time, mixed with penalty components, derivatives.
#include <gtest/gtest.h>

#include "costs/constraint_forms.h"
#include "costs/kinematics.h"
#include "costs/velocity.h"
#include "test/costs/cost_test_util.h"

namespace tebvs {
namespace {

using testing::Evaluate;
using testing::JacobiansMatchNumeric;

TEST(SplitForm, InequalityResidualIsShiftedByTheSlackAndMultiplier) {
  // v = 0.6, omega = 0.3 against 0.4 / 0.2 / 0.2: g = [0.2, -0.8, 0.1, -0.5].
  double slack[4] = {0.0, 0.8, 0.05, 0.5}, eta[4] = {2.0, 0.0, 1.0, 0.0},
         rho = 10.0;
  PenaltySpec<4> spec = MakeSpec<4>({2, 2, 1, 1}, {0.05, 0.05, 0.05, 0.05});
  spec.split = {true, true, false,
                false};  // velocity split, angular velocity a penalty
  spec.slack = slack;
  spec.multiplier = eta;
  spec.rho = &rho;
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty({0.4, 0.2, 0.2}, spec));
  auto r = Evaluate(*cost, {{0, 0, 0}, {0.6, 0, 0.3}, {1.0}});
  EXPECT_NEAR(r[0], std::sqrt(10.0) * (0.2 + 0.0 + 2.0 / 10.0), 1e-12);
  EXPECT_NEAR(r[1], std::sqrt(10.0) * (-0.8 + 0.8 + 0.0), 1e-12);
  EXPECT_NEAR(r[2], std::sqrt(2.0) * 0.15, 1e-12);  // penalty as before
  EXPECT_EQ(r[3], 0.0);
  // The state is read at evaluation time: change it, no new cost function.
  rho = 40.0;
  eta[0] = 4.0;
  r = Evaluate(*cost, {{0, 0, 0}, {0.6, 0, 0.3}, {1.0}});
  EXPECT_NEAR(r[0], std::sqrt(40.0) * (0.2 + 4.0 / 40.0), 1e-12);
}

TEST(SplitForm, EqualityUsesNoSlack) {
  double zeta[1] = {3.0}, gamma = 5.0, unused[1] = {99.0};
  PenaltySpec<1> spec = MakeSpec<1>({1000}, {0});
  spec.split = {true};
  spec.slack = unused;  // equalities have none: ignored
  spec.multiplier = zeta;
  spec.rho = &gamma;
  std::unique_ptr<ceres::CostFunction> cost(CreateKinematicsPenalty(spec));
  // c = 2 for a sideways step (see kinematics_test.cc).
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {1, 1, 0}})[0],
              std::sqrt(5.0) * (2.0 + 3.0 / 5.0), 1e-12);
  // Zero residual exactly when c = -zeta / gamma: the x-step's target.
  EXPECT_NEAR(Evaluate(*cost, {{0, 0, 0}, {1, -0.3, 0}})[0],
              std::sqrt(5.0) * (-0.6 + 0.6), 1e-12);
}

TEST(SplitForm, JointSlackAndInactive) {
  double eta[4] = {2.0, 0.0, 1.0, 0.0}, rho = 10.0;
  bool active = true;
  PenaltySpec<4> spec = MakeSpec<4>({2, 2, 1, 1}, {0.05, 0.05, 0.05, 0.05});
  spec.split = {true, true, true, true};
  spec.multiplier = eta;
  spec.rho = &rho;
  spec.active = &active;  // no slack: minimized with x
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty({0.4, 0.2, 0.2}, spec));
  // g = [0.2, -0.8, 0.1, -0.5]: r = sqrt(rho) max(0, g + eta / rho).
  auto r = Evaluate(*cost, {{0, 0, 0}, {0.6, 0, 0.3}, {1.0}});
  EXPECT_NEAR(r[0], std::sqrt(10.0) * 0.4, 1e-12);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], std::sqrt(10.0) * 0.2, 1e-12);
  EXPECT_EQ(r[3], 0.0);
  // Inactive (TEB-VS's classic phase): the penalty form, sqrt(2 w) max(0, g +
  // eps), whatever the multipliers.
  active = false;
  r = Evaluate(*cost, {{0, 0, 0}, {0.6, 0, 0.3}, {1.0}});
  EXPECT_NEAR(r[0], 2.0 * 0.25, 1e-12);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], std::sqrt(2.0) * 0.15, 1e-12);
  EXPECT_EQ(r[3], 0.0);
}

TEST(SplitForm, JacobianMatchesNumericDifferentiation) {
  double slack[4] = {0.1, 0.2, 0.0, 0.3}, eta[4] = {1.0, 0.5, 0.0, 2.0},
         rho = 7.0;
  PenaltySpec<4> spec = MakeSpec<4>({2, 2, 1, 1}, {0.05, 0.05, 0.05, 0.05});
  spec.split = {true, true, true, true};
  spec.slack = slack;
  spec.multiplier = eta;
  spec.rho = &rho;
  std::unique_ptr<ceres::CostFunction> cost(
      CreateVelocityPenalty({0.4, 0.2, 0.3}, spec));
  testing::ExpectJacobiansMatchNumericOnRandomSegments({cost.get()}, 31,
                                                       /*with_dt=*/true);
}

}  // namespace
}  // namespace tebvs
