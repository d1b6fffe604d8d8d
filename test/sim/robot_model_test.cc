#include "sim/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tebvs {
namespace {

RobotOptions FastRobot(Kinematics k = Kinematics::kDiffDrive) {
  RobotOptions r;
  r.kinematics = k;
  r.acc_lim_x = r.acc_lim_y = r.acc_lim_theta = 1e6;  // no saturation
  r.min_turning_radius = 1.0;
  return r;
}

TEST(SimRobotTest, DiffDriveFollowsTheExactArc) {
  SimulationOptions sim;
  SimRobot robot(FastRobot(), sim, 1);
  robot.Reset({Pose2(1.0, 2.0, 0.3), 0.0, 0.0, 0.0});
  const double v = 0.5, w = 0.4;
  for (int i = 0; i < 20; ++i) robot.Step({v, 0.0, w, 0.0});
  // 2 s on the circle of radius v / w.
  const double t = 2.0, th = 0.3 + w * t;
  const double x = 1.0 + v / w * (std::sin(th) - std::sin(0.3));
  const double y = 2.0 - v / w * (std::cos(th) - std::cos(0.3));
  EXPECT_NEAR(robot.state().pose.x(), x, 1e-5);
  EXPECT_NEAR(robot.state().pose.y(), y, 1e-5);
  EXPECT_NEAR(robot.state().pose.theta(), th, 1e-12);
  EXPECT_DOUBLE_EQ(robot.state().v, v);
  EXPECT_DOUBLE_EQ(robot.state().omega, w);
}

TEST(SimRobotTest, AccelerationSaturates) {
  RobotOptions r;
  r.acc_lim_x = 0.5;
  r.acc_lim_theta = 2.0;
  SimulationOptions sim;  // control_period 0.1, no lag
  SimRobot robot(r, sim, 1);
  robot.Reset({Pose2(), 0.0, 0.0, 0.0});
  robot.Step({1.0, 0.0, 1.0, 0.0});
  EXPECT_NEAR(robot.state().v, 0.05, 1e-12);
  EXPECT_NEAR(robot.state().omega, 0.2, 1e-12);
  // Ramp from 0: x = sum over the 10 substeps of v_k h.
  EXPECT_NEAR(robot.state().pose.x(), 0.5 * 0.1 * 0.1 * 1.1 / 2 * 1.0, 1e-4);
}

TEST(SimRobotTest, FirstOrderLag) {
  SimulationOptions sim;
  sim.actuator_time_constant = 0.5;
  SimRobot robot(FastRobot(), sim, 1);
  robot.Reset({Pose2(), 0.0, 0.0, 0.0});
  robot.Step({1.0, 0.0, -2.0, 0.0});
  EXPECT_NEAR(robot.state().v, 1.0 - std::exp(-0.1 / 0.5), 1e-12);
  EXPECT_NEAR(robot.state().omega, -2.0 * (1.0 - std::exp(-0.1 / 0.5)), 1e-12);
  for (int i = 0; i < 9; ++i) robot.Step({1.0, 0.0, -2.0, 0.0});
  EXPECT_NEAR(robot.state().v, 1.0 - std::exp(-1.0 / 0.5), 1e-12);
}

TEST(SimRobotTest, CarLikeCannotTurnTighterThanItsRadius) {
  SimulationOptions sim;
  RobotOptions r = FastRobot(Kinematics::kCarLike);
  r.min_turning_radius = 2.0;
  SimRobot robot(r, sim, 1);
  robot.Reset({Pose2(), 0.0, 0.0, 0.0});
  robot.Step({0.4, 0.0, 1.0, 0.0});
  EXPECT_NEAR(robot.state().omega, 0.2, 1e-12);  // |v| / r_min
  robot.Step({0.0, 0.0, 1.0, 0.0});
  EXPECT_NEAR(robot.state().omega, 0.0, 1e-12);  // no turning on the spot
}

TEST(SimRobotTest, OmniDrivesSideways) {
  SimulationOptions sim;
  SimRobot robot(FastRobot(Kinematics::kOmni), sim, 1);
  robot.Reset({Pose2(0, 0, kPi / 2), 0.0, 0.0, 0.0});
  robot.Step({0.0, 0.3, 0.0, 0.0});  // robot-frame left = world -x
  EXPECT_NEAR(robot.state().pose.x(), -0.03, 1e-12);
  EXPECT_NEAR(robot.state().pose.y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(robot.state().vy, 0.3);
  // A diff-drive robot ignores vy.
  SimRobot diff(FastRobot(), sim, 1);
  diff.Reset({Pose2(), 0.0, 0.0, 0.0});
  diff.Step({0.0, 0.3, 0.0, 0.0});
  EXPECT_EQ(diff.state().pose.y(), 0.0);
}

TEST(SimRobotTest, WithoutNoiseTheSeedDoesNotMatter) {
  SimulationOptions sim;
  sim.actuator_time_constant = 0.2;
  auto run = [&](uint64_t seed) {
    SimRobot robot(FastRobot(), sim, seed);
    robot.Reset({Pose2(0, 0, 0), 0.0, 0.0, 0.0});
    for (int i = 0; i < 30; ++i) robot.Step({0.4, 0.0, 0.3 - 0.02 * i, 0.0});
    return std::make_pair(robot.state(), robot.MeasuredPose());
  };
  const auto a = run(1), b = run(99);
  EXPECT_EQ(a.first.pose.x(), b.first.pose.x());
  EXPECT_EQ(a.first.pose.y(), b.first.pose.y());
  EXPECT_EQ(a.first.omega, b.first.omega);
  EXPECT_EQ(a.second.x(), a.first.pose.x());  // no pose noise either
}

TEST(SimRobotTest, NoiseIsSeededAndHasItsStd) {
  SimulationOptions sim;
  sim.v_std = 0.1;
  sim.omega_std = 0.2;
  sim.pose_std = 0.05;
  auto run = [&](uint64_t seed) {
    SimRobot robot(FastRobot(), sim, seed);
    robot.Reset({Pose2(), 0.0, 0.0, 0.0});
    for (int i = 0; i < 50; ++i) robot.Step({0.5, 0.0, 0.1, 0.0});
    return robot.state();
  };
  const RobotState a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a.pose.x(), b.pose.x());
  EXPECT_EQ(a.v, b.v);
  EXPECT_NE(a.pose.x(), c.pose.x());

  SimRobot robot(FastRobot(), sim, 3);
  robot.Reset({Pose2(1, 2, 0.5), 0.0, 0.0, 0.0});
  const int n = 20000;
  double sx = 0, sxx = 0, sv = 0, svv = 0, sw = 0, sww = 0;
  for (int i = 0; i < n; ++i) {
    const double ex = robot.MeasuredPose().x() - 1.0;
    sx += ex, sxx += ex * ex;
  }
  for (int i = 0; i < n; ++i) {
    robot.Step({0.5, 0.0, 0.1, 0.0});
    const double ev = robot.state().v - 0.5, ew = robot.state().omega - 0.1;
    sv += ev, svv += ev * ev, sw += ew, sww += ew * ew;
  }
  EXPECT_NEAR(sx / n, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.05, 0.002);
  EXPECT_NEAR(sv / n, 0.0, 0.004);
  EXPECT_NEAR(std::sqrt(svv / n), 0.1, 0.004);
  EXPECT_NEAR(std::sqrt(sww / n), 0.2, 0.008);
  EXPECT_NEAR(sw / n, 0.0, 0.008);
}

}  // namespace
}  // namespace tebvs
