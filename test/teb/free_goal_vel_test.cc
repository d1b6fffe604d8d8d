// teb_local_planner's free_goal_vel: without the goal's acceleration term the
// band may end at speed (a local goal the robot drives through); with it the
// band brakes to goal.v. The speeds are recomputed from the returned poses.
#include <gtest/gtest.h>

#include <cmath>

#include "admm/admm.h"
#include "core/problem_json.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

// A straight 3 m run at 0.4 m/s, acc_lim_x 0.5 m/s^2.
Problem Straight(bool free_goal_vel, Method method) {
  StatusOr<Problem> p = ParseProblem(R"({
    "start": {"x": 0, "y": 0, "theta": 0, "v": 0.4},
    "goal": {"x": 3, "y": 0, "theta": 0},
    "robot": {"max_vel_x": 0.4, "acc_lim_x": 0.5}})");
  EXPECT_TRUE(p.ok()) << p.status().message();
  p->config.trajectory.free_goal_vel = free_goal_vel;
  p->method = method;
  return *p;
}

// The speed of the band's last segment, from its poses and times.
double LastSpeed(const Result& r) {
  const auto& T = r.trajectory;
  const size_t n = T.size();
  return std::hypot(T[n - 1].x - T[n - 2].x, T[n - 1].y - T[n - 2].y) /
         (T[n - 1].t - T[n - 2].t);
}

class FreeGoalVel : public ::testing::TestWithParam<Method> {};

TEST_P(FreeGoalVel, LetsTheBandEndAtSpeed) {
  // MakePlanner: a planner that runs TEB-VS too.
  Planner planner = MakePlanner();
  StatusOr<Result> fixed = planner.Plan(Straight(false, GetParam()));
  ASSERT_TRUE(fixed.ok()) << fixed.status().message();
  Planner planner2 = MakePlanner();
  StatusOr<Result> free = planner2.Plan(Straight(true, GetParam()));
  ASSERT_TRUE(free.ok()) << free.status().message();
  // goal.v 0: the last segment brakes (at most about acc_lim_x * dt).
  EXPECT_LT(LastSpeed(*fixed), 0.25);
  EXPECT_DOUBLE_EQ(fixed->trajectory.back().v, 0.0);
  // Free: it keeps going at the limit, and the last point says so.
  EXPECT_GT(LastSpeed(*free), 0.35);
  EXPECT_NEAR(free->trajectory.back().v, LastSpeed(*free), 0.05);
  // Without braking the run is shorter.
  EXPECT_LT(free->duration, fixed->duration - 0.2);
}

INSTANTIATE_TEST_SUITE_P(Methods, FreeGoalVel,
                         ::testing::Values(Method::kTeb, Method::kTebVs));

}  // namespace
}  // namespace tebvs
