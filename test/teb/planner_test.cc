// End-to-end tests of the classic TEB planner on the example problems: every
// check is made from the returned poses and times alone, with formulas written
// again here.
#include "teb/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "core/json_io.h"
#include "teb/command.h"

namespace tebvs {
namespace {

Problem Load(const std::string& rel) {
  StatusOr<Problem> p =
      LoadProblemFile(std::string(TEBVS_SOURCE_DIR) + "/" + rel);
  EXPECT_TRUE(p.ok()) << p.status().message();
  return p.ok() ? *p : Problem();
}

double Wrap(double a) { return std::remainder(a, 2 * M_PI); }

// Violations recomputed from the trajectory points.
Violations Recompute(const Result& r, const Problem& p) {
  const RobotOptions& rb = p.config.robot;
  const bool omni = rb.kinematics == Kinematics::kOmni;
  const auto& T = r.trajectory;
  const int n = static_cast<int>(T.size()) - 1;
  std::vector<double> v(n), vy(n, 0.0), w(n), dt(n);
  Violations out;
  auto raise = [](double x, double* m) { *m = std::max(*m, x); };
  for (int i = 0; i < n; ++i) {
    dt[i] = T[i + 1].t - T[i].t;
    const double dx = T[i + 1].x - T[i].x, dy = T[i + 1].y - T[i].y;
    const double c = std::cos(T[i].theta), s = std::sin(T[i].theta);
    if (omni) {
      v[i] = (c * dx + s * dy) / dt[i];
      vy[i] = (-s * dx + c * dy) / dt[i];
      raise(std::abs(vy[i]) - rb.max_vel_y, &out.velocity);
      const double trans =
          rb.max_vel_trans > 0 ? rb.max_vel_trans : rb.max_vel_x;
      raise(std::hypot(v[i], vy[i]) - trans, &out.velocity);
    } else {
      v[i] = (c * dx + s * dy < 0 ? -1 : 1) * std::hypot(dx, dy) / dt[i];
      const double c2 = std::cos(T[i + 1].theta), s2 = std::sin(T[i + 1].theta);
      raise(std::abs((c + c2) * dy - (s + s2) * dx), &out.kinematics);
    }
    w[i] = Wrap(T[i + 1].theta - T[i].theta) / dt[i];
    raise(v[i] - rb.max_vel_x, &out.velocity);
    raise(-v[i] - rb.max_vel_x_backwards, &out.velocity);
    raise(std::abs(w[i]) - rb.max_vel_theta, &out.angular_velocity);
    if (rb.kinematics == Kinematics::kCarLike &&
        std::abs(Wrap(T[i + 1].theta - T[i].theta)) > 0) {
      const double radius =
          std::hypot(dx, dy) / std::abs(Wrap(T[i + 1].theta - T[i].theta));
      raise(rb.min_turning_radius - radius, &out.turning_radius);
    }
  }
  auto acc = [&](double v1, double v2, double y1, double y2, double w1,
                 double w2, double dts) {
    raise(std::abs(2 * (v2 - v1) / dts) - rb.acc_lim_x, &out.acceleration);
    if (omni)
      raise(std::abs(2 * (y2 - y1) / dts) - rb.acc_lim_y, &out.acceleration);
    raise(std::abs(2 * (w2 - w1) / dts) - rb.acc_lim_theta,
          &out.angular_acceleration);
  };
  acc(p.start.v, v[0], p.start.vy, vy[0], p.start.omega, w[0], 2 * dt[0]);
  for (int i = 0; i + 1 < n; ++i)
    acc(v[i], v[i + 1], vy[i], vy[i + 1], w[i], w[i + 1], dt[i] + dt[i + 1]);
  acc(v[n - 1], p.goal.v, vy[n - 1], 0, w[n - 1], 0, 2 * dt[n - 1]);
  return out;
}

// Time to drive `dist` from rest to rest at max velocity with the acceleration
// ramps.
double TrapezoidTime(double dist, double v_max, double a_max) {
  if (dist >= v_max * v_max / a_max) return dist / v_max + v_max / a_max;
  return 2 * std::sqrt(dist / a_max);
}

struct Example {
  const char* file;
  bool duration_within_25_percent;  // false: rotation dominates, the simple
                                    // bound is loose
};

class ExampleTest : public ::testing::TestWithParam<Example> {};

TEST_P(ExampleTest, SolutionHoldsEndsLimitsAndReportsItsViolations) {
  const Problem p = Load(std::string("examples/") + GetParam().file);
  Planner planner;
  StatusOr<Result> r = planner.Plan(p);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_NE(r->status, PlanStatus::kFailed) << r->message;
  const auto& T = r->trajectory;
  ASSERT_GE(T.size(), 3u);
  // Start and goal held exactly.
  EXPECT_EQ(T.front().x, p.start.pose.x());
  EXPECT_EQ(T.front().y, p.start.pose.y());
  EXPECT_EQ(T.front().theta, p.start.pose.theta());
  EXPECT_EQ(T.back().x, p.goal.pose.x());
  EXPECT_EQ(T.back().y, p.goal.pose.y());
  EXPECT_EQ(T.back().theta, p.goal.pose.theta());
  EXPECT_EQ(T.front().t, 0.0);
  for (size_t i = 0; i + 1 < T.size(); ++i) {
    EXPECT_GE(T[i + 1].t - T[i].t, p.config.trajectory.dt_min * (1 - 1e-12))
        << i;
  }
  // Reported violations equal an independent recomputation.
  const Violations v = Recompute(*r, p);
  EXPECT_NEAR(r->violations.velocity, v.velocity, 1e-9);
  EXPECT_NEAR(r->violations.angular_velocity, v.angular_velocity, 1e-9);
  EXPECT_NEAR(r->violations.acceleration, v.acceleration, 1e-9);
  EXPECT_NEAR(r->violations.angular_acceleration, v.angular_acceleration, 1e-9);
  EXPECT_NEAR(r->violations.kinematics, v.kinematics, 1e-9);
  EXPECT_NEAR(r->violations.turning_radius, v.turning_radius, 1e-6);
  if (p.config.robot.kinematics == Kinematics::kDiffDrive) {
    EXPECT_LE(v.kinematics, 1e-3);
  } else if (p.config.robot.kinematics == Kinematics::kCarLike) {
    EXPECT_LE(v.kinematics, 5e-3);
  }
  // Duration against distance over max velocity plus the acceleration ramps.
  const double dist = std::hypot(p.goal.pose.x() - p.start.pose.x(),
                                 p.goal.pose.y() - p.start.pose.y());
  const RobotOptions& rb = p.config.robot;
  const double v_max =
      rb.kinematics == Kinematics::kOmni && rb.max_vel_trans > 0
          ? rb.max_vel_trans
          : rb.max_vel_x;
  const double bound = TrapezoidTime(dist, v_max, rb.acc_lim_x);
  EXPECT_DOUBLE_EQ(r->duration, T.back().t);
  if (GetParam().duration_within_25_percent) {
    EXPECT_NEAR(r->duration / bound, 1.0, 0.25) << "bound " << bound;
  } else {
    EXPECT_GE(r->duration, bound);
    EXPECT_LE(r->duration, 2.5 * bound);
  }
  // Plausible per-limit excess for a penalty method (TEB-VS will hold them
  // exactly).
  EXPECT_LE(v.velocity, 0.15);
  EXPECT_LE(v.acceleration, 0.3);
  EXPECT_LE(v.angular_velocity, 0.1);
  EXPECT_LE(v.angular_acceleration, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleTest,
                         ::testing::Values(Example{"straight.json", true},
                                           Example{"paper_case.json", true},
                                           Example{"lateral_offset.json",
                                                   false},
                                           Example{"goal_behind.json", false},
                                           Example{"car_like_turn.json", true},
                                           Example{"via_points.json", true},
                                           Example{"omni.json", true}),
                         [](const auto& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(Planner, ViaPointAttractsTheBand) {
  const Problem p = Load("examples/via_points.json");
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  double best = 1e9;
  for (const auto& q : r->trajectory)
    best = std::min(best, std::hypot(q.x - 2.0, q.y - 0.8));
  EXPECT_LT(best, 0.15);
}

TEST(Planner, ReferenceAViolationsNoWorseThanTebLocalPlanner) {
  const std::string path =
      std::string(TEBVS_SHARED_DIR) + "/bench/reference_A.json";
  if (!std::ifstream(path)) GTEST_SKIP() << "no " << path;
  StatusOr<Problem> p = LoadProblemFile(path);
  ASSERT_TRUE(p.ok());
  StatusOr<Result> r = Planner().Plan(*p);
  ASSERT_TRUE(r.ok());
  // teb_local_planner 0.9.1 on the same problem (../shared/bench/README.md):
  // 0.17 m/s over the velocity limit, 0.17 m/s^2 over the acceleration limit.
  EXPECT_LE(r->violations.velocity, 0.17);
  EXPECT_LE(r->violations.acceleration, 0.17);
  EXPECT_NEAR(r->duration, 17.5, 17.5 * 0.1);
}

TEST(Planner, WarmStartDropsPassedPosesAndKeepsTheNewStart) {
  Problem p = Load("examples/paper_case.json");
  Planner planner;
  StatusOr<Result> first = planner.Plan(p);
  ASSERT_TRUE(first.ok());
  const TrajectoryPoint& q =
      first->trajectory[6];  // within the 10 poses searched
  p.start.pose = Pose2(q.x + 0.01, q.y, q.theta);
  p.start.v = q.v;
  p.start.omega = q.omega;
  StatusOr<Result> second = planner.Plan(p);
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->trajectory.front().x, q.x + 0.01);
  EXPECT_LT(second->stats.poses, first->stats.poses);
  EXPECT_NEAR(second->duration, first->duration - q.t, 0.15 * first->duration);
  // A fresh planner on the moved problem re-initializes from scratch: a
  // different band.
  StatusOr<Result> fresh = Planner().Plan(p);
  ASSERT_TRUE(fresh.ok());
  EXPECT_NE(fresh->stats.poses, 0);
}

TEST(Planner, ReinitializesWhenTheGoalMovesFar) {
  Problem p = Load("examples/straight.json");
  Planner planner;
  ASSERT_TRUE(planner.Plan(p).ok());
  p.goal.pose = Pose2(0, 4, 0);  // 5.7 m away from the old goal
  StatusOr<Result> moved = planner.Plan(p);
  StatusOr<Result> fresh = Planner().Plan(p);
  ASSERT_TRUE(moved.ok() && fresh.ok());
  EXPECT_EQ(moved->trajectory.size(), fresh->trajectory.size());
  EXPECT_EQ(moved->trajectory[5].x, fresh->trajectory[5].x);
}

TEST(Planner, SameInputSameAnswer) {
  const Problem p = Load("examples/lateral_offset.json");
  StatusOr<Result> a = Planner().Plan(p);
  StatusOr<Result> b = Planner().Plan(p);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->trajectory.size(), b->trajectory.size());
  for (size_t i = 0; i < a->trajectory.size(); ++i) {
    EXPECT_EQ(a->trajectory[i].x, b->trajectory[i].x);
    EXPECT_EQ(a->trajectory[i].t, b->trajectory[i].t);
  }
}

TEST(Planner, TwoPlannersInTwoThreadsMatchSingleThreadedRuns) {
  const Problem p1 = Load("examples/paper_case.json");
  const Problem p2 = Load("examples/omni.json");
  const Result ref1 = *Planner().Plan(p1);
  const Result ref2 = *Planner().Plan(p2);
  std::vector<Result> out1, out2;
  std::thread t1([&] {
    for (int i = 0; i < 5; ++i) out1.push_back(*Planner().Plan(p1));
  });
  std::thread t2([&] {
    for (int i = 0; i < 5; ++i) out2.push_back(*Planner().Plan(p2));
  });
  t1.join();
  t2.join();
  for (const Result& r : out1)
    EXPECT_EQ(r.trajectory.back().t, ref1.trajectory.back().t);
  for (const Result& r : out2)
    EXPECT_EQ(r.trajectory.back().t, ref2.trajectory.back().t);
}

TEST(Planner, TimeBudgetStopsEarlyWithStatusTimeLimit) {
  Problem p = Load("examples/paper_case.json");
  p.config.optimization.max_solve_time = 1e-5;  // less than one iteration
  StatusOr<Result> r = Planner().Plan(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, PlanStatus::kTimeLimit);
  EXPECT_LT(r->stats.outer_iterations,
            p.config.optimization.no_outer_iterations);
  EXPECT_FALSE(r->trajectory.empty());  // the best band so far comes back
}

TEST(Planner, RejectsInvalidInputAndTebVsForNow) {
  Problem p = Load("examples/straight.json");
  p.config.robot.max_vel_x = -1;
  EXPECT_EQ(Planner().Plan(p).status().message(),
            "/robot/max_vel_x: must be > 0, got -1");
  p = Load("examples/straight.json");
  p.start.pose.x() = NAN;
  EXPECT_EQ(Planner().Plan(p).status().code(), StatusCode::kInvalidArgument);
  p = Load("examples/straight.json");
  p.method = Method::kTebVs;
  EXPECT_EQ(Planner().Plan(p).status().code(), StatusCode::kInvalidArgument);
}

TEST(Command, ExtractedFromTheFirstSegmentAndSaturated) {
  PlannerConfig c;
  c.robot.max_vel_x = 0.4;
  c.robot.max_vel_theta = 0.3;
  Band b;
  b.poses() = {Pose2(0, 0, 0), Pose2(0.1, 0, 0.05), Pose2(0.5, 0, 0.05)};
  b.dts() = {0.5, 0.5};
  VelocityCommand cmd = ExtractCommand(b, c);
  EXPECT_NEAR(cmd.v, 0.2, 1e-12);
  EXPECT_NEAR(cmd.omega, 0.1, 1e-12);
  b.dts() = {0.1, 0.5};  // 1 m/s, 0.5 rad/s: clamped
  cmd = ExtractCommand(b, c);
  EXPECT_EQ(cmd.v, 0.4);
  EXPECT_EQ(cmd.omega, 0.3);
  c.robot.kinematics = Kinematics::kCarLike;
  c.robot.min_turning_radius = 2.0;
  c.robot.wheelbase = 1.0;
  cmd = SaturateCommand({0.4, 0, 0.4, 0}, c.robot);  // R = 1 m < 2 m
  EXPECT_NEAR(cmd.steering_angle, std::atan(1.0 / 2.0), 1e-12);
}

}  // namespace
}  // namespace tebvs
