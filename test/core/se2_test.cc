#include "core/se2.h"

#include <gtest/gtest.h>

namespace tebvs {
namespace {

TEST(NormalizeAngle, WrapsIntoMinusPiToPi) {
  EXPECT_NEAR(NormalizeAngle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(NormalizeAngle(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(NormalizeAngle(-2 * kPi - 0.5), -0.5, 1e-12);
  EXPECT_NEAR(NormalizeAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(NormalizeAngle(kPi), -kPi, 1e-12);  // [-pi, pi)
}

TEST(SafeNorm, ExactAwayFromZeroAndFiniteAtZero) {
  EXPECT_DOUBLE_EQ(SafeNorm(3.0, 4.0), 5.0);
  EXPECT_NEAR(SafeNorm(0.0, 0.0), 0.5e-9, 1e-18);
  EXPECT_LT(std::abs(SafeNorm(1e-10, 0.0) - 1e-10), 1e-9);
}

TEST(DiffDriveVelocity, SignFollowsTheHeading) {
  double a[3] = {0, 0, kPi / 2}, fwd[3] = {0, 0.6, kPi / 2},
         back[3] = {0, -0.6, kPi};
  double v, w;
  DiffDriveVelocity(a, fwd, 2.0, &v, &w);
  EXPECT_DOUBLE_EQ(v, 0.3);
  EXPECT_DOUBLE_EQ(w, 0.0);
  DiffDriveVelocity(a, back, 2.0, &v, &w);
  EXPECT_DOUBLE_EQ(v, -0.3);
  EXPECT_NEAR(w, kPi / 4, 1e-15);
}

TEST(OmniVelocity, InTheFrameOfTheFirstPose) {
  double a[3] = {1, 1, kPi / 2},
         b[3] = {0, 1, kPi / 2};  // moved -x = to the robot's left
  double vx, vy, w;
  OmniVelocity(a, b, 0.5, &vx, &vy, &w);
  EXPECT_NEAR(vx, 0.0, 1e-15);
  EXPECT_NEAR(vy, 2.0, 1e-15);
}

TEST(Acceleration, CentralFormula) {
  EXPECT_DOUBLE_EQ(Acceleration(0.1, 0.5, 0.3, 0.5), 2 * 0.4 / 0.8);
}

TEST(TurningRadius, ArcAndStraight) {
  double a[3] = {0, 0, 0}, b[3] = {0.5, 0, 0.25}, c[3] = {0.5, 0, 0};
  EXPECT_DOUBLE_EQ(TurningRadius(a, b), 2.0);
  EXPECT_DOUBLE_EQ(TurningRadius(a, c), kStraightTurningRadius);
}

}  // namespace
}  // namespace tebvs
