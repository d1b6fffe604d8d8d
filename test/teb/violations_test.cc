// The violations come from the term table's functors called with doubles.
#include "teb/violations.h"

#include <gtest/gtest.h>

#include "core/families.h"
#include "core/se2.h"
#include "test/hand_band.h"

namespace tebvs {
namespace {

using tebvs_test::HandBand;

TEST(ComputeViolations, LargestExcessPerLimit) {
  Problem p;
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 0.3;
  p.config.robot.acc_lim_x = 0.5;
  p.config.robot.acc_lim_theta = 0.5;
  const Violations v = ComputeViolations(HandBand(), p);
  EXPECT_NEAR(v.velocity, 0.1, 1e-12);          // 0.6 - 0.5
  EXPECT_NEAR(v.angular_velocity, 0.2, 1e-12);  // 0.5 - 0.3
  // Start: 0 -> 0.6 in 1 s = 0.6; middle: 2 (0.2 - 0.6) / 2 = -0.4; goal: -0.2
  // / 1.
  EXPECT_NEAR(v.acceleration, 0.1, 1e-12);
  // omega: 0 -> 0 -> 0.5 -> 0: middle 0.5, goal -0.5: within 0.5.
  EXPECT_NEAR(v.angular_acceleration, 0.0, 1e-12);
  // Segment 2 turns 0.5 rad over 0.2 m straight ahead: not an arc.
  double a[3] = {0.6, 0, 0}, b[3] = {0.8, 0, 0.5};
  EXPECT_NEAR(v.kinematics, std::abs(NonholonomicResidual(a, b)), 1e-15);
  EXPECT_GT(v.kinematics, 0.0);
  EXPECT_EQ(v.turning_radius, 0.0);  // diff-drive
}

TEST(ComputeViolations, CarLikeTurningRadius) {
  Problem p;
  p.config.robot.kinematics = Kinematics::kCarLike;
  p.config.robot.min_turning_radius = 1.0;
  EXPECT_NEAR(ComputeViolations(HandBand(), p).turning_radius, 1.0 - 0.2 / 0.5,
              1e-12);
}

TEST(ComputeViolations, ReportedWhateverTheWeight) {
  Problem p;
  p.config.robot.max_vel_x = 0.5;
  p.config.optimization.weight_max_vel_x = 0.0;
  p.config.optimization.weight_kinematics_nh = 0.0;
  const Violations v = ComputeViolations(HandBand(), p);
  EXPECT_NEAR(v.velocity, 0.1, 1e-12);
  EXPECT_GT(v.kinematics, 0.0);
}

TEST(ComputeViolations, OmniLateralAndTranslationalLimits) {
  Problem p;
  p.config.robot.kinematics = Kinematics::kOmni;
  p.config.robot.max_vel_x = 1.0;
  p.config.robot.max_vel_y = 0.1;
  p.config.robot.max_vel_trans = 0.5;
  Band b;
  // 0.4 m ahead and 0.3 m to the left in 1 s: |v| = 0.5, vy = 0.3.
  b.poses() = {Pose2(0, 0, 0), Pose2(0.4, 0.3, 0)};
  b.dts() = {1.0};
  const Violations v = ComputeViolations(b, p);
  EXPECT_NEAR(v.velocity, 0.2, 1e-12);  // vy 0.3 over 0.1; |v| at the limit
}

TEST(ComputeViolations, NoExtraFamiliesToday) {
  EXPECT_TRUE(ExtraViolationNames().empty());
  EXPECT_TRUE(ComputeViolations(HandBand(), Problem()).extra.empty());
}

TEST(Families, NamesRoundTrip) {
  for (int f = 0; f < kNumFamilies; ++f) {
    const Family family = static_cast<Family>(f);
    ASSERT_TRUE(FamilyFromName(FamilyName(family)).has_value());
    EXPECT_EQ(*FamilyFromName(FamilyName(family)), family);
  }
  EXPECT_FALSE(FamilyFromName("speed").has_value());
  EXPECT_EQ(FamilyNameList().rfind("velocity, angular_velocity", 0), 0u);
}

TEST(Families, SlotsOfReportedFamilies) {
  Violations v;
  EXPECT_EQ(ViolationSlot(&v, Family::kVelocity), &v.velocity);
  EXPECT_EQ(ViolationSlot(&v, Family::kKinematics), &v.kinematics);
  EXPECT_EQ(ViolationSlot(&v, Family::kClearance), nullptr);  // CheckBand
  EXPECT_EQ(ViolationSlot(&v, Family::kForwardDrive), nullptr);
}

}  // namespace
}  // namespace tebvs
