#include "sim/dwa.h"

#include <gtest/gtest.h>

#include <cmath>

#include "collision/scene.h"

namespace tebvs {
namespace {

Problem World(std::vector<Obstacle> obstacles = {}) {
  Problem p;
  p.config.robot.footprint.type = FootprintSpec::Type::kCircle;
  p.config.robot.footprint.radius = 0.2;
  p.config.robot.max_vel_x = 0.5;
  p.config.robot.max_vel_theta = 1.0;
  p.config.robot.acc_lim_x = 0.5;
  p.config.robot.acc_lim_theta = 1.0;
  p.obstacles = std::move(obstacles);
  return p;
}

std::shared_ptr<const CollisionScene> SceneOf(const Problem& p) {
  if (p.obstacles.empty()) return nullptr;
  return CollisionScene::Build(p).value();
}

PlannerInput Input(const Pose2& pose, double v, double w, const Pose2& goal,
                   bool final_goal = false) {
  PlannerInput in;
  in.state.pose = pose;
  in.state.v = v;
  in.state.omega = w;
  in.goal.pose = goal;
  in.final_goal = final_goal;
  in.path = {pose.position(), goal.position()};
  return in;
}

Obstacle Circle(double x, double y, double r) {
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {x, y};
  o.radius = r;
  return o;
}

TEST(DwaTest, DrivesStraightAtTheGoalAtTheWindowsTopSpeed) {
  const Problem w = World();
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.3, 0.0, Pose2(5, 0, 0))).value();
  ASSERT_TRUE(out.ok);
  EXPECT_NEAR(out.command.v, 0.35, 1e-12);  // 0.3 + acc_lim_x * 0.1
  EXPECT_NEAR(out.command.omega, 0.0, 1e-12);
  // vx_samples 3 x (vth_samples 20 + the zero inserted in [-0.1, 0.1]).
  EXPECT_EQ(dwa.samples().size(), 63u);
}

TEST(DwaTest, SamplesStayInTheDynamicWindow) {
  const Problem w = World();
  DwaPlanner dwa(w.config, SceneOf(w));
  ASSERT_TRUE(
      dwa.Compute(Input(Pose2(0, 0, 0), 0.2, 0.5, Pose2(0, 5, 0))).ok());
  double vmin = 1e9, vmax = -1e9, wmin = 1e9, wmax = -1e9;
  for (const DwaPlanner::Sample& s : dwa.samples()) {
    vmin = std::min(vmin, s.v), vmax = std::max(vmax, s.v);
    wmin = std::min(wmin, s.omega), wmax = std::max(wmax, s.omega);
  }
  EXPECT_NEAR(vmin, 0.15, 1e-12);
  EXPECT_NEAR(vmax, 0.25, 1e-12);
  EXPECT_NEAR(wmin, 0.4, 1e-12);
  EXPECT_NEAR(wmax, 0.6, 1e-12);
}

TEST(DwaTest, TurnsInPlaceTowardsAGoalBehind) {
  const Problem w = World();
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.0, 0.0, Pose2(-5, 0.5, 0))).value();
  ASSERT_TRUE(out.ok);
  EXPECT_NEAR(out.command.v, 0.0, 1e-12);
  EXPECT_GT(out.command.omega, 0.05);  // the goal is to the left-behind
}

TEST(DwaTest, AvoidsAnObstacleAhead) {
  Problem w = World({Circle(1.2, 0.0, 0.3)});
  w.config.robot.acc_lim_theta = 5.0;  // omega in [-0.5, 0.5]
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.5, 0.0, Pose2(3, 0, 0))).value();
  ASSERT_TRUE(out.ok);
  // Straight rollouts (v >= 0.45 for 1.9 s) reach the obstacle at x = 0.9.
  int straight = 0;
  for (const DwaPlanner::Sample& s : dwa.samples()) {
    if (std::abs(s.omega) < 1e-9) {
      EXPECT_FALSE(s.valid) << s.v;
      ++straight;
    }
  }
  EXPECT_EQ(straight, 3);
  EXPECT_GT(std::abs(out.command.omega), 0.2);
}

TEST(DwaTest, StopsWhenItCannotTurnAwayInTime) {
  // The same obstacle with omega in [-0.1, 0.1]: every rollout hits it.
  const Problem w = World({Circle(1.2, 0.0, 0.3)});
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.5, 0.0, Pose2(3, 0, 0))).value();
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.status, PlanStatus::kInfeasible);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(out.command.omega, 0.0);
}

TEST(DwaTest, StopsWhenEverySampleCollides) {
  // A ring of circles overlapping the footprint: even turning in place
  // collides.
  std::vector<Obstacle> ring;
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * kPi * k / 24;
    ring.push_back(Circle(0.24 * std::cos(a), 0.24 * std::sin(a), 0.05));
  }
  const Problem w = World(ring);
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.0, 0.0, Pose2(3, 0, 0))).value();
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_EQ(out.command.omega, 0.0);
}

TEST(DwaTest, AtTheFinalGoalStopsThenTurnsToItsHeading) {
  const Problem w = World();
  DwaPlanner dwa(w.config, SceneOf(w));
  // Within xy_goal_tolerance (0.1) and still moving: brake first.
  PlannerOutput out =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.2, 0.0, Pose2(0.05, 0, 1.0), true))
          .value();
  EXPECT_NEAR(out.command.v, 0.15, 1e-12);
  EXPECT_EQ(out.command.omega, 0.0);
  // Stopped: turn towards +1 rad within the acceleration window.
  out = dwa.Compute(Input(Pose2(0, 0, 0), 0.0, 0.0, Pose2(0.05, 0, 1.0), true))
            .value();
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_NEAR(out.command.omega, 0.1, 1e-12);  // acc_lim_theta * 0.1
  // Latched: a little outside the tolerance it keeps turning in place.
  out = dwa.Compute(
               Input(Pose2(-0.08, 0, 0.9), 0.0, 0.1, Pose2(0.05, 0, 1.0), true))
            .value();
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_GT(out.command.omega, 0.0);
  EXPECT_LE(out.command.omega, std::sqrt(2.0 * 1.0 * 0.1) + 1e-12);
}

TEST(DwaTest, ObstacleCostPrefersClearance) {
  // An obstacle left of the straight line: with the default occdist_scale the
  // path term keeps the robot straight; weighted up, the clearance term turns
  // it away (right).
  Problem w = World({Circle(0.8, 0.55, 0.2)});
  DwaPlanner dwa(w.config, SceneOf(w));
  const PlannerOutput straight =
      dwa.Compute(Input(Pose2(0, 0, 0), 0.3, 0.0, Pose2(4, 0, 0))).value();
  ASSERT_TRUE(straight.ok);
  EXPECT_EQ(straight.command.omega, 0.0);
  w.config.dwa.occdist_scale = 1.0;
  DwaPlanner careful(w.config, SceneOf(w));
  const PlannerOutput away =
      careful.Compute(Input(Pose2(0, 0, 0), 0.3, 0.0, Pose2(4, 0, 0))).value();
  ASSERT_TRUE(away.ok);
  EXPECT_LT(away.command.omega, -0.01);
}

}  // namespace
}  // namespace tebvs
