// Degenerate but valid inputs (issue 7): each plans to a sensible result with
// both methods, never an error or a hang. Checked from the result alone: start
// and goal exact, every value finite, every dt positive, the returned status a
// result status (not `failed`), and what the case says about the band.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "admm/admm.h"
#include "bench/bench_problems.h"
#include "core/problem.h"

namespace tebvs {
namespace {

Problem Base() {
  Problem p;
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 1.0;
  p.config.robot.acc_lim_x = 0.5;
  p.config.robot.acc_lim_theta = 1.0;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(3, 0, 0);
  return p;
}

// Plans `p` with classic TEB and TEB-VS and checks what holds for any result.
std::vector<Result> PlanBoth(Problem p) {
  std::vector<Result> out;
  for (Method m : {Method::kTeb, Method::kTebVs}) {
    p.method = m;
    StatusOr<Result> r = MakePlanner().Plan(p);
    EXPECT_TRUE(r.ok()) << MethodName(m) << ": " << r.status().message();
    if (!r.ok()) continue;
    EXPECT_NE(r->status, PlanStatus::kFailed) << MethodName(m);
    const auto& T = r->trajectory;
    EXPECT_GE(T.size(), 2u) << MethodName(m);
    if (T.size() < 2) continue;
    EXPECT_EQ(T.front().x, p.start.pose.x());
    EXPECT_EQ(T.front().y, p.start.pose.y());
    EXPECT_EQ(T.back().x, p.goal.pose.x());
    EXPECT_EQ(T.back().y, p.goal.pose.y());
    for (size_t i = 0; i < T.size(); ++i) {
      EXPECT_TRUE(std::isfinite(T[i].x) && std::isfinite(T[i].y) &&
                  std::isfinite(T[i].theta) && std::isfinite(T[i].v) &&
                  std::isfinite(T[i].omega))
          << MethodName(m) << " pose " << i;
      if (i > 0) {
        EXPECT_GT(T[i].t, T[i - 1].t) << MethodName(m);
      }
    }
    EXPECT_TRUE(std::isfinite(r->command.v) && std::isfinite(r->command.omega));
    out.push_back(std::move(r).value());
  }
  return out;
}

// Hardening (issue 14): each weight >= 0 is legal, all five at 0 leave some
// dT unread by any term; the banded solver used to dereference a null there.
TEST(Degenerate, EveryWeightOnTheIntervalsZero) {
  Problem p = Base();
  OptimizationOptions& o = p.config.optimization;
  o.weight_max_vel_x = o.weight_max_vel_theta = o.weight_acc_lim_x =
      o.weight_acc_lim_theta = o.weight_optimaltime = 0.0;
  EXPECT_EQ(PlanBoth(p).size(), 2u);
}

// The first band honours max_samples whatever dt_ref asks for (it gave 8001
// poses against 100, and a bad_alloc at dt_ref 1e-6).
TEST(Degenerate, FirstBandWithinMaxSamples) {
  for (double dt_ref : {1e-2, 1e-3, 1e-6}) {
    for (int max_samples : {100, 500}) {
      Problem p = Base();
      p.config.trajectory.dt_ref = dt_ref;
      p.config.trajectory.dt_hysteresis = dt_ref / 10;
      p.config.trajectory.dt_min = dt_ref / 10;
      p.config.trajectory.max_samples = max_samples;
      p.start.pose = Pose2(0, 0, M_PI);  // a rotation in place first
      for (const Result& r : PlanBoth(p)) {
        EXPECT_LE(r.stats.poses, max_samples) << dt_ref;
        EXPECT_GE(r.stats.poses, 3);
      }
    }
  }
}

// A goal far beyond max_samples poses at dt_ref plans, and says so.
TEST(Degenerate, FarGoalWarnsThatTheBandIsTooCoarse) {
  Problem p = Base();
  p.goal.pose = Pose2(1e5, 0, 0);
  for (const Result& r : PlanBoth(p)) {
    EXPECT_EQ(r.stats.poses, p.config.trajectory.max_samples);
    bool warned = false;
    for (const std::string& w : r.warnings)
      warned = warned || w.find("the goal is too far") != std::string::npos;
    EXPECT_TRUE(warned);
  }
  // A near goal does not warn.
  for (const Result& r : PlanBoth(Base())) EXPECT_TRUE(r.warnings.empty());
}

TEST(Degenerate, StartEqualsGoal) {
  Problem p = Base();
  p.goal.pose = p.start.pose;
  for (const Result& r : PlanBoth(p)) {
    EXPECT_LE(r.duration, 1.0);  // nothing to do: no long detour in time
    EXPECT_NEAR(r.command.v, 0.0, 1e-6);
  }
}

TEST(Degenerate, GoalOneMicrometreAway) {
  Problem p = Base();
  p.goal.pose = Pose2(1e-6, 0, 0);
  for (const Result& r : PlanBoth(p)) {
    EXPECT_LE(r.duration, 1.0);
    EXPECT_LE(std::abs(r.command.v), 0.01);
  }
}

TEST(Degenerate, ZeroVelocityStartFacingAwayFromTheGoal) {
  Problem p = Base();
  p.start.pose = Pose2(0, 0, M_PI);
  for (const Result& r : PlanBoth(p)) {
    // Turn first (the goal is behind), then drive: the duration covers both.
    EXPECT_GT(r.duration, 3.0 / 0.5);
    EXPECT_LT(r.duration, 4.0 * (3.0 / 0.5 + M_PI / 1.0));
    EXPECT_LE(std::abs(r.command.v), 0.2);
  }
}

TEST(Degenerate, AllObstaclesFarAway) {
  Problem p = Base();
  Problem free = Base();
  for (int i = 0; i < 50; ++i) {
    Obstacle o;
    o.type = Obstacle::Type::kCircle;
    o.position = {100.0 + i, -100.0};
    o.radius = 0.5;
    p.obstacles.push_back(o);
  }
  const std::vector<Result> with = PlanBoth(p), without = PlanBoth(free);
  ASSERT_EQ(with.size(), 2u);
  ASSERT_EQ(without.size(), 2u);
  for (int m = 0; m < 2; ++m) {
    // Far obstacles are never associated: the same band as without them.
    EXPECT_NEAR(with[m].duration, without[m].duration, 1e-9);
    ASSERT_TRUE(with[m].min_clearance.has_value());
    EXPECT_GT(*with[m].min_clearance, 90.0);
    EXPECT_TRUE(with[m].feasible);
  }
}

TEST(Degenerate, FiveThousandObstacles) {
  Problem p = Base();
  p.goal.pose = Pose2(8, 0, 0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  while (p.obstacles.size() < 5000) {
    Obstacle o;
    o.position = {u(rng), u(rng)};
    if (std::abs(o.position.y) < 1.0) continue;  // a free lane along the line
    p.obstacles.push_back(o);
  }
  for (const Result& r : PlanBoth(p)) {
    EXPECT_TRUE(r.feasible);
    ASSERT_TRUE(r.min_clearance.has_value());
    EXPECT_GT(*r.min_clearance, 0.5);
  }
}

TEST(Degenerate, FourThousandByFourThousandMap) {
  Problem p = Base();
  p.config.robot.footprint.type = FootprintSpec::Type::kCircle;
  p.config.robot.footprint.radius = 0.2;
  MapSpec map;
  map.resolution = 0.05;  // 200 m x 200 m
  map.origin = {-100.0, -100.0};
  map.width = map.height = 4000;
  map.data.assign(static_cast<size_t>(map.width) * map.height, 0);
  // A wall of occupied cells 1 m beside the path, and one far away.
  for (int col = 1900; col < 2200; ++col) {
    map.data[static_cast<size_t>(2020) * map.width + col] = 100;  // y = +1 m
    map.data[static_cast<size_t>(100) * map.width + col] = 100;   // y = -95 m
  }
  p.map = map;
  for (const Result& r : PlanBoth(p)) {
    EXPECT_TRUE(r.feasible);
    ASSERT_TRUE(r.min_clearance.has_value());
    EXPECT_GT(*r.min_clearance, 0.5);
    EXPECT_LT(*r.min_clearance, 1.0);  // the near wall is seen
  }
}

// A large problem (about 500 poses, 1000 point obstacles) with a budget far
// below its solve time: status time_limit and the best band so far, from
// start to goal. How far past the budget it returns is measured in
// bench/teb_bench (BM_TimeBudget), not asserted here.
TEST(TimeBudget, LargeProblemStopsWithTheBestBandSoFar) {
  Problem p = bench::LargeProblem();
  p.config.optimization.max_solve_time = 0.005;  // s
  for (const Result& r : PlanBoth(p)) {
    EXPECT_EQ(r.status, PlanStatus::kTimeLimit);
    EXPECT_GT(r.stats.poses, 300);
  }
  p.config.optimization.max_solve_time = 0.0;  // unlimited: a full solve
  p.method = Method::kTeb;
  StatusOr<Result> full = MakePlanner().Plan(p);
  ASSERT_TRUE(full.ok());
  EXPECT_NE(full->status, PlanStatus::kTimeLimit);
  EXPECT_GT(full->stats.poses, 450);
}

}  // namespace
}  // namespace tebvs
