#include "sim/localization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/simulator.h"

namespace tebvs {
namespace {

// The variance of the sum of N steps of a stationary AR(1) sequence with
// coefficient a and variance 1: N + 2 sum_{j=1}^{N-1} (N - j) a^j.
double Ar1SumVariance(int n, double a) {
  double v = n;
  for (int j = 1; j < n; ++j) v += 2.0 * (n - j) * std::pow(a, j);
  return v;
}

struct Moments {
  double mean = 0.0, stddev = 0.0;
};
Moments MomentsOf(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v / x.size();
  for (double v : x) m.stddev += (v - m.mean) * (v - m.mean) / x.size();
  m.stddev = std::sqrt(m.stddev);
  return m;
}

TEST(SE2Test, ComposeInverseBetween) {
  const Pose2 a(1.0, 2.0, 0.5), b(-0.3, 0.7, -1.2);
  const Pose2 ab = Compose(a, b);
  // a * b by hand: a's rotation applied to b's translation.
  EXPECT_NEAR(ab.x(), 1.0 + std::cos(0.5) * -0.3 - std::sin(0.5) * 0.7, 1e-12);
  EXPECT_NEAR(ab.y(), 2.0 + std::sin(0.5) * -0.3 + std::cos(0.5) * 0.7, 1e-12);
  EXPECT_NEAR(ab.theta(), -0.7, 1e-12);
  const Pose2 id = Compose(a, Inverse(a));
  EXPECT_NEAR(id.x(), 0.0, 1e-12);
  EXPECT_NEAR(id.y(), 0.0, 1e-12);
  EXPECT_NEAR(id.theta(), 0.0, 1e-12);
  const Pose2 d = Between(a, ab);
  EXPECT_NEAR(d.x(), b.x(), 1e-12);
  EXPECT_NEAR(d.y(), b.y(), 1e-12);
  EXPECT_NEAR(d.theta(), b.theta(), 1e-12);
}

// Straight driving at v for N periods: odometry's along-track error is
// v dt sum e_s,k and its heading error dt sum e_b,k (no turning), sums of a
// stationary AR(1) sequence with a = exp(-dt / odom_slip_time): their stds
// must be sigma v dt sqrt(Ar1SumVariance) and sigma_b dt sqrt(...).
TEST(OdometryModelTest, DriftStatisticsMatchTheParameters) {
  SimulationOptions sim;  // control_period 0.1
  sim.odom_slip_std = 0.03;
  sim.odom_yaw_slip_std = 0.05;
  sim.odom_yaw_bias_std = 0.004;
  sim.odom_slip_time = 2.0;
  sim.localization_rate = 0.0;  // pure odometry
  const double dt = sim.control_period, v = 0.5;
  const int n = 100;  // 10 s, five correlation times
  const int runs = 3000;
  std::vector<double> along, heading, slip_now, slip_lag;
  for (int seed = 1; seed <= runs; ++seed) {
    OdometryModel odo(sim, seed);
    odo.Reset(Pose2(0.0, 0.0, 0.0));
    double slip20 = 0.0;
    for (int k = 0; k < n; ++k) {
      odo.Step(Pose2(v * dt * k, 0.0, 0.0), Pose2(v * dt * (k + 1), 0.0, 0.0),
               (k + 1) * dt);
      if (k == 79) slip20 = odo.slip();  // e_s at step 80
    }
    along.push_back(odo.odom_pose().x() - v * dt * n);
    heading.push_back(odo.odom_pose().theta());
    slip_lag.push_back(slip20);
    slip_now.push_back(odo.slip());  // e_s at step 100
  }
  const double a = std::exp(-dt / sim.odom_slip_time);
  const double sum_sd = std::sqrt(Ar1SumVariance(n, a));
  // The continuous-time value, by hand: 2 (tau / dt)^2 (T / tau - 1 +
  // exp(-T / tau)) = 2 * 400 * (4 + e^-5) = 3205.4, sqrt 56.62.
  EXPECT_NEAR(sum_sd, 56.62, 0.02);
  const Moments ma = MomentsOf(along), mh = MomentsOf(heading);
  EXPECT_NEAR(ma.mean, 0.0, 0.1 * sim.odom_slip_std * v * dt * sum_sd);
  EXPECT_NEAR(ma.stddev / (sim.odom_slip_std * v * dt * sum_sd), 1.0, 0.08);
  EXPECT_NEAR(mh.stddev / (sim.odom_yaw_bias_std * dt * sum_sd), 1.0, 0.08);
  // The slip process itself: stationary std and correlation exp(-lag / tau)
  // (lag 2 s = one correlation time: e^-1).
  const Moments ms = MomentsOf(slip_now);
  EXPECT_NEAR(ms.stddev / sim.odom_slip_std, 1.0, 0.06);
  double cov = 0.0;
  const Moments ml = MomentsOf(slip_lag);
  for (int i = 0; i < runs; ++i)
    cov += (slip_now[i] - ms.mean) * (slip_lag[i] - ml.mean) / runs;
  EXPECT_NEAR(cov / (ms.stddev * ml.stddev), std::exp(-1.0), 0.05);
}

// Corrections every second: right after one, the estimated map pose is the
// true pose plus N(0, localization_std); between them it drifts with
// odometry.
TEST(OdometryModelTest, CorrectionsResetTheEstimate) {
  SimulationOptions sim;
  sim.localization_rate = 1.0;
  sim.localization_std = 0.03;
  sim.localization_yaw_std = 0.02;
  sim.odom_slip_std = 0.2;  // a large drift, so that the reset shows
  const double dt = sim.control_period, v = 0.5;
  std::vector<double> ex, eth, before;
  for (int seed = 1; seed <= 2000; ++seed) {
    OdometryModel odo(sim, seed);
    odo.Reset(Pose2(1.0, 2.0, 0.0));
    for (int k = 0; k < 30; ++k) {
      const Pose2 from(1.0 + v * dt * k, 2.0, 0.0);
      const Pose2 to(1.0 + v * dt * (k + 1), 2.0, 0.0);
      odo.Step(from, to, (k + 1) * dt);
      if (k == 28) before.push_back(odo.estimated_map_pose().x() - to.x());
    }
    EXPECT_EQ(odo.corrections(), 3);  // at 1, 2 and 3 s
    ex.push_back(odo.estimated_map_pose().x() - (1.0 + v * dt * 30));
    eth.push_back(odo.estimated_map_pose().theta());
  }
  EXPECT_NEAR(MomentsOf(ex).stddev / 0.03, 1.0, 0.06);
  EXPECT_NEAR(MomentsOf(eth).stddev / 0.02, 1.0, 0.06);
  // 0.9 s after the correction at 2 s: correction error plus the drift of
  // 9 steps of 0.05 m with slip std 0.2 (almost constant over 0.9 s: about
  // 0.2 * 0.45 = 0.09 m), so clearly more than the correction's 0.03.
  EXPECT_GT(MomentsOf(before).stddev, 0.08);
}

Scenario Corridor() {
  Scenario sc;
  sc.problem.start.pose = Pose2(0.0, 0.0, 0.0);
  sc.problem.goal.pose = Pose2(4.0, 0.0, 0.0);
  sc.problem.config.robot.max_vel_x = 0.5;
  sc.problem.config.robot.max_vel_theta = 1.0;
  sc.problem.config.simulation.max_time = 30.0;
  sc.global_path = {{0.0, 0.0}, {4.0, 0.0}};
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {2.0, 1.0};
  o.radius = 0.3;
  sc.problem.obstacles.push_back(o);
  return sc;
}

// With no slip and exact corrections the odometry model is the noiseless
// white-noise model: the same trace.
TEST(OdometryModelTest, WithoutErrorsItIsTheExactPose) {
  Scenario exact = Corridor();
  Scenario odo = Corridor();
  SimulationOptions& s = odo.problem.config.simulation;
  s.odometry = true;
  s.odom_slip_std = s.odom_yaw_slip_std = s.odom_yaw_bias_std = 0.0;
  s.localization_std = s.localization_yaw_std = 0.0;
  StatusOr<RunResult> a = Simulate(exact, "teb", 1);
  StatusOr<RunResult> b = Simulate(odo, "teb", 1);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->trace.size(), b->trace.size());
  for (size_t i = 0; i < a->trace.size(); ++i) {
    EXPECT_NEAR(a->trace[i].pose.x(), b->trace[i].pose.x(), 1e-9);
    EXPECT_NEAR(a->trace[i].command.omega, b->trace[i].command.omega, 1e-9);
  }
  EXPECT_TRUE(b->metrics.reached);
}

// With drift and corrections the run still reaches the goal, is the same for
// a seed, and differs between seeds.
TEST(OdometryModelTest, ClosedLoopIsSeededAndReaches) {
  Scenario sc = Corridor();
  SimulationOptions& s = sc.problem.config.simulation;
  s.odometry = true;
  s.xy_goal_tolerance = 0.2;
  StatusOr<RunResult> a = Simulate(sc, "teb", 3);
  StatusOr<RunResult> b = Simulate(sc, "teb", 3);
  StatusOr<RunResult> c = Simulate(sc, "teb", 4);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_TRUE(a->metrics.reached);
  ASSERT_EQ(a->trace.size(), b->trace.size());
  for (size_t i = 0; i < a->trace.size(); ++i)
    EXPECT_EQ(a->trace[i].command.omega, b->trace[i].command.omega);
  bool differs = a->trace.size() != c->trace.size();
  for (size_t i = 0; !differs && i < a->trace.size(); ++i)
    differs = a->trace[i].command.omega != c->trace[i].command.omega;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace tebvs
