// The closed-loop supervisor (teb/recovery.h): the path helpers, the local
// goal clear of obstacles, the shrinking horizon and its duration, the fresh
// band and the back-off after infeasible plans in a row, the oscillation
// detector and its preferred direction; with them the planner-side options
// of the same issue: via-points from the global plan pulling the band onto
// it, divergence detection, proportional saturation.
#include "teb/recovery.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "collision/scene.h"
#include "core/geometry.h"
#include "core/json_io.h"
#include "teb/command.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

// A circle robot (radius 0.2, min_obstacle_dist 0.2) and a box [2, 3] x
// [0, 1] whose corner (2, 0) the path y = -0.05 grazes.
Problem BoxWorld() {
  StatusOr<Problem> p = ParseProblem(
      R"({"start": {"x": 0, "y": -0.05, "theta": 0},
          "goal": {"x": 6, "y": -0.05, "theta": 0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2},
                    "max_vel_x_backwards": 0.2},
          "obstacles": [{"type": "polygon",
                         "vertices": [[2, 0], [3, 0], [3, 1], [2, 1]]}],
          "obstacle_options": {"min_obstacle_dist": 0.2}})");
  EXPECT_TRUE(p.ok()) << p.status().message();
  return *p;
}

std::shared_ptr<const CollisionScene> SceneOf(const Problem& p) {
  return CollisionScene::Build(p).value();
}

// The window from (0, -0.05) along y = -0.05 to x = `end`, not the goal.
PlanWindow Window(double end, double time = 0.0) {
  PlanWindow w;
  w.state.pose = Pose2(0, -0.05, 0);
  w.goal.pose = Pose2(end, -0.05, 0);
  w.final_goal = false;
  w.path = {{0, -0.05}, {end, -0.05}};
  w.time = time;
  return w;
}

TEST(RecoveryActions, Names) {
  EXPECT_EQ(RecoveryActionsName(kRecoveryNone), "");
  EXPECT_EQ(RecoveryActionsName(kRecoveryClearGoal), "clear_goal");
  EXPECT_EQ(RecoveryActionsName(kRecoveryShrinkHorizon | kRecoveryBackOff |
                                kRecoveryOscillation),
            "shrink_horizon+back_off+oscillation");
  EXPECT_EQ(RecoveryActionsName(kRecoveryFreshBand), "fresh_band");
  EXPECT_EQ(RecoveryActionsName(kRecoveryOscillation | kRecoveryDetour),
            "oscillation+detour");
}

TEST(RecoveryPaths, CutAndViaPoints) {
  const std::vector<Vec2> path = {{0, 0}, {2, 0}, {2, 2}};
  EXPECT_DOUBLE_EQ(PathLength(path), 4.0);
  double heading = 0.0;
  const std::vector<Vec2> cut = CutPath(path, 3.0, &heading);
  ASSERT_EQ(cut.size(), 3u);
  EXPECT_DOUBLE_EQ(cut[2].x, 2.0);
  EXPECT_DOUBLE_EQ(cut[2].y, 1.0);
  EXPECT_DOUBLE_EQ(heading, kPi / 2);
  EXPECT_EQ(CutPath(path, 10.0, nullptr).size(), 3u);
  const std::vector<Vec2> via = ViaPointsAlong(path, 1.5);
  ASSERT_EQ(via.size(), 2u);  // at 1.5 and 3.0; not at the end
  EXPECT_DOUBLE_EQ(via[0].x, 1.5);
  EXPECT_DOUBLE_EQ(via[1].y, 1.0);
  EXPECT_TRUE(ViaPointsAlong(path, -0.1).empty());  // teb's default: off
  EXPECT_TRUE(ViaPointsAlong(path, 0.0).empty());
}

TEST(RecoveryGoal, FarthestPointTheFootprintClears) {
  const Problem p = BoxWorld();
  const auto scene = SceneOf(p);
  // Along y = -0.05 the centre must stay 0.4 from the box: x <= 2 -
  // sqrt(0.4^2 - 0.05^2) = 1.6031 before the corner.
  const std::vector<Vec2> path = {{0, -0.05}, {2.5, -0.05}};
  const std::optional<double> s = FarthestClearPoint(
      *scene, p.config.robot.footprint, path, 0.2, 0.0, 0.01);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(*s, 1.6031, 0.011);
  // A window whose end is clear keeps it.
  EXPECT_DOUBLE_EQ(
      *FarthestClearPoint(*scene, p.config.robot.footprint,
                          {{0, -0.05}, {1.0, -0.05}}, 0.2, 0.0, 0.01),
      1.0);
}

TEST(PlanSupervisorTest, MovesAnUnclearLocalGoalBack) {
  Problem p = BoxWorld();
  const auto scene = SceneOf(p);
  PlanSupervisor sup;
  PlanSupervisor::Prepared r = sup.Prepare(Window(2.1), scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryClearGoal);
  EXPECT_FALSE(r.fresh_band);
  EXPECT_LT(p.goal.pose.x(), 1.61);
  EXPECT_GT(p.goal.pose.x(), 1.55);
  EXPECT_NEAR(p.goal.pose.y(), -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(p.initial_path.back().x, p.goal.pose.x());
  // Off: the goal stays where the window ends.
  p.config.recovery.clear_local_goal = false;
  r = sup.Prepare(Window(2.1), scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 2.1);
  // The final goal is never moved.
  p.config.recovery.clear_local_goal = true;
  PlanWindow w = Window(2.1);
  w.final_goal = true;
  r = sup.Prepare(w, scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 2.1);
}

// The circle robot of BoxWorld and a circle of radius 0.3 at (`x0`, `y0`)
// moving at (`vx`, `vy`). CrossingWorld: crossing y = 0 at x = 2.5, from
// (2.5, `y0`) going up at 0.45 m/s (examples/crossing_scenario.json at y0 =
// -2.5); a centre on y = 0 keeps min_obstacle_dist from it at all times only
// at x <= 1.8 or x >= 3.2.
Problem MovingCircleWorld(double x0, double y0, double vx, double vy) {
  StatusOr<Problem> p = ParseProblem(
      R"({"start": {"x": 0, "y": 0, "theta": 0},
          "goal": {"x": 5, "y": 0, "theta": 0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2}},
          "obstacles": [{"type": "circle", "center": [)" +
      std::to_string(x0) + ", " + std::to_string(y0) +
      R"(], "radius": 0.3, "velocity": [)" + std::to_string(vx) + ", " +
      std::to_string(vy) + R"(]}],
          "obstacle_options": {"min_obstacle_dist": 0.2}})");
  EXPECT_TRUE(p.ok()) << p.status().message();
  return *p;
}

Problem CrossingWorld(double y0) {
  return MovingCircleWorld(2.5, y0, 0.0, 0.45);
}

PlanWindow CrossingWindow(double end, double time) {
  PlanWindow w;
  w.state.pose = Pose2(0, 0, 0);
  w.goal.pose = Pose2(end, 0, 0);
  w.final_goal = false;
  w.path = {{0, 0}, {end, 0}};
  w.time = time;
  return w;
}

TEST(RecoveryGoal, SweepKeepsThePointOutOfAMovingObstaclesWay) {
  const Problem p = CrossingWorld(-2.5);
  const auto scene = SceneOf(p);
  const std::vector<Vec2> path = {{0, 0}, {3, 0}};
  const FootprintSpec& fp = p.config.robot.footprint;
  // Now the circle is 2.5 m away: the whole window is clear.
  EXPECT_DOUBLE_EQ(*FarthestClearPoint(*scene, fp, path, 0.2, 0.0, 0.01), 3.0);
  // Within 2 s it comes no nearer than 1.6 m to the line.
  EXPECT_DOUBLE_EQ(*FarthestClearPoint(*scene, fp, path, 0.2, 0.0, 0.01, 2.0),
                   3.0);
  // Within 10 s it crosses (4.0-7.1 s at x = 2.5): in front of its lane.
  const std::optional<double> s =
      FarthestClearPoint(*scene, fp, path, 0.2, 0.0, 0.01, 10.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_LE(*s, 1.8 + 1e-9);
  EXPECT_GT(*s, 1.78);
}

TEST(PlanSupervisorTest, MovingObstaclesAreWhereTheyAreAtTheWindowsTime) {
  // The scene holds the circle where it is at window.time: 4.5 m below the
  // line. Predicted another 10 s ahead, as before, it would sit on the
  // window's end (2.5, 0) and cut the goal short.
  Problem p = CrossingWorld(-4.5);
  const auto scene = SceneOf(p);
  PlanSupervisor sup;
  const PlanSupervisor::Prepared r =
      sup.Prepare(CrossingWindow(2.5, 10.0), scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 2.5);
}

TEST(PlanSupervisorTest, ShrunkGoalStaysOutOfAMovingObstaclesWay) {
  // After an infeasible plan the window (0, 0) -> (4, 0) is halved to x = 2,
  // clear of the circle now but in its lane within 10 s (the window at the
  // default max_vel_x 0.4): the goal goes back to the lane's edge.
  Problem p = CrossingWorld(-2.5);
  const auto scene = SceneOf(p);
  PlanSupervisor sup;
  sup.Record(false, VelocityCommand(), 1.0, p.config);
  PlanSupervisor::Prepared r =
      sup.Prepare(CrossingWindow(4.0, 1.1), scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryShrinkHorizon | kRecoveryClearGoal);
  EXPECT_LE(p.goal.pose.x(), 1.8 + 1e-9);
  EXPECT_GT(p.goal.pose.x(), 1.7);
  // A window not shrunk keeps its end: its goal moves on with the robot.
  PlanSupervisor fresh;
  r = fresh.Prepare(CrossingWindow(4.0, 1.1), scene.get(), &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 4.0);
}

// A 0.2 m circle robot among `obstacles` (a JSON list's items), its window
// (0, 0) -> (end, 0) prepared at 1.1 s after one infeasible plan (so the
// horizon shrinks): the problem, what Prepare did, and the local goal's
// clearance now.
struct ShrunkWindow {
  Problem problem;
  PlanSupervisor::Prepared prepared;
  double goal_clearance = 0.0;
};
ShrunkWindow PrepareShrunk(const std::string& obstacles, double end) {
  StatusOr<Problem> parsed = ParseProblem(
      std::string(R"({"start": {"x": 0, "y": 0, "theta": 0},
          "goal": {"x": 8, "y": 0, "theta": 0},
          "robot": {"footprint": {"type": "circle", "radius": 0.2}},
          "obstacles": [)") +
      obstacles + R"(], "obstacle_options": {"min_obstacle_dist": 0.2}})");
  EXPECT_TRUE(parsed.ok()) << parsed.status().message();
  ShrunkWindow out;
  if (!parsed.ok()) return out;
  out.problem = *parsed;
  const auto scene = SceneOf(out.problem);
  PlanSupervisor sup;
  sup.Record(false, VelocityCommand(), 1.0, out.problem.config);
  out.prepared =
      sup.Prepare(CrossingWindow(end, 1.1), scene.get(), &out.problem);
  out.goal_clearance =
      scene
          ->Clearance(Footprint::From(out.problem.config.robot.footprint),
                      out.problem.goal.pose, 0.0)
          .distance;
  return out;
}

TEST(PlanSupervisorTest, ShrunkGoalClearsAStaticObstacleWhenNoPointStaysClear) {
  // The halved window ends at (2, 0), inside a static circle. A segment 3 m
  // off crosses the whole window within the sweep, so no point of it stays
  // clear throughout (the robot's own place does): the goal still goes back
  // to the farthest point clear now, as without the moving obstacle
  // (review: it stayed inside the static circle).
  for (int moving : {0, 1}) {
    std::string obstacles =
        R"({"type": "circle", "center": [2, 0], "radius": 0.25})";
    if (moving) {
      obstacles += R"(, {"type": "segment", "start": [0.42, -3],
                         "end": [2.6, -3], "velocity": [0, 0.5]})";
    }
    const ShrunkWindow w = PrepareShrunk(obstacles, 4.0);
    EXPECT_EQ(w.prepared.actions, kRecoveryShrinkHorizon | kRecoveryClearGoal)
        << moving;
    EXPECT_NEAR(w.problem.goal.pose.x(), 1.30, 0.03) << moving;
    EXPECT_GE(w.goal_clearance, 0.2) << moving;
  }
}

TEST(PlanSupervisorTest, ShrunkGoalCheckedNowWhenTheObstacleComesAtTheRobot) {
  // A circle coming head-on along y = 0.6 from x = 3 at 0.35 m/s reaches the
  // robot's place within the window's 20 s (8 m at 0.4 m/s): waiting cannot
  // keep out of its way, so the halved goal (4, 0) is checked now only. It
  // lies in a static circle at (4, 0) and goes back to where both clear it
  // now, x <= 3 - 0.36. (Swept, no point of the halved window would clear
  // the moving circle, and the goal would stay inside the static one.)
  const ShrunkWindow w = PrepareShrunk(
      R"({"type": "circle", "center": [4, 0], "radius": 0.25},
         {"type": "circle", "center": [3, 0.6], "radius": 0.3,
          "velocity": [-0.35, 0]})",
      8.0);
  EXPECT_EQ(w.prepared.actions, kRecoveryShrinkHorizon | kRecoveryClearGoal);
  EXPECT_LE(w.problem.goal.pose.x(), 3.0 - 0.36);
  EXPECT_GT(w.problem.goal.pose.x(), 2.55);
}

TEST(PlanSupervisorTest, ShrinkingHorizonForItsMinimumDuration) {
  Problem p = BoxWorld();
  p.obstacles.clear();
  PlanSupervisor sup;
  PlanSupervisor::Prepared r = sup.Prepare(Window(3.0, 0.0), nullptr, &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 3.0);
  sup.Record(false, VelocityCommand(), 0.0, p.config);
  EXPECT_EQ(sup.infeasible_in_row(), 1);
  r = sup.Prepare(Window(3.0, 0.1), nullptr, &p);
  EXPECT_EQ(r.actions, kRecoveryShrinkHorizon);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 1.5);
  // A feasible plan: still shrunk until shrink_horizon_min_duration (10 s)
  // after the last infeasible one.
  sup.Record(true, VelocityCommand(), 0.1, p.config);
  EXPECT_EQ(sup.infeasible_in_row(), 0);
  r = sup.Prepare(Window(3.0, 9.9), nullptr, &p);
  EXPECT_EQ(r.actions, kRecoveryShrinkHorizon);
  r = sup.Prepare(Window(3.0, 10.1), nullptr, &p);
  EXPECT_EQ(r.actions, kRecoveryNone);
  EXPECT_DOUBLE_EQ(p.goal.pose.x(), 3.0);
  // Off: never.
  p.config.recovery.shrink_horizon_backup = false;
  sup.Record(false, VelocityCommand(), 11.0, p.config);
  EXPECT_EQ(sup.Prepare(Window(3.0, 11.1), nullptr, &p).actions, kRecoveryNone);
}

TEST(PlanSupervisorTest, FreshBandThenBackingOffAfterInfeasiblePlansInARow) {
  Problem p = BoxWorld();
  const auto scene = SceneOf(p);
  p.config.recovery.shrink_horizon_backup = false;
  p.config.recovery.oscillation_recovery = false;
  PlanSupervisor sup;
  double t = 0.0;
  int fresh = 0;
  for (int k = 1; k <= 19; ++k) {
    sup.Record(false, VelocityCommand(), t, p.config);
    t += 0.1;
    const PlanSupervisor::Prepared r =
        sup.Prepare(Window(1.0, t), scene.get(), &p);
    EXPECT_FALSE(r.command.has_value()) << k;
    // Every fresh_band_after (3) infeasible plans in a row.
    EXPECT_EQ(r.fresh_band, k % 3 == 0) << k;
    fresh += r.fresh_band;
  }
  EXPECT_EQ(fresh, 6);
  sup.Record(false, VelocityCommand(), t, p.config);
  EXPECT_EQ(sup.infeasible_in_row(), 20);  // back_off_after
  t += 0.1;
  PlanSupervisor::Prepared r = sup.Prepare(Window(1.0, t), scene.get(), &p);
  ASSERT_TRUE(r.command.has_value());
  EXPECT_EQ(r.actions, kRecoveryBackOff);
  EXPECT_DOUBLE_EQ(r.command->v, -0.2);  // max_vel_x_backwards
  EXPECT_DOUBLE_EQ(r.command->omega, 0.0);
  // 0.3 m at 0.2 m/s: 1.5 s of backing off, then planning again.
  sup.Record(true, *r.command, t, p.config);
  r = sup.Prepare(Window(1.0, t + 1.4), scene.get(), &p);
  EXPECT_TRUE(r.command.has_value());
  r = sup.Prepare(Window(1.0, t + 1.6), scene.get(), &p);
  EXPECT_FALSE(r.command.has_value());
  EXPECT_EQ(sup.infeasible_in_row(), 0);
}

TEST(PlanSupervisorTest, NoBackingOffIntoAnObstacle) {
  Problem p = BoxWorld();
  // A wall 0.25 m behind the robot.
  Obstacle wall;
  wall.type = Obstacle::Type::kSegment;
  wall.start = {-0.45, -2};
  wall.end = {-0.45, 2};
  p.obstacles.push_back(wall);
  const auto scene = SceneOf(p);
  PlanSupervisor sup;
  for (int k = 0; k < 20; ++k)
    sup.Record(false, VelocityCommand(), 0.1 * k, p.config);
  const PlanSupervisor::Prepared r =
      sup.Prepare(Window(1.0, 2.0), scene.get(), &p);
  EXPECT_FALSE(r.command.has_value());
  EXPECT_EQ(r.actions & kRecoveryBackOff, 0);
}

TEST(OscillationDetectorTest, MeansNearZeroWithOmegaChangingSign) {
  RobotOptions robot;  // max_vel_x 0.4, max_vel_theta 0.3
  RecoveryOptions o;   // 10 s window, eps 0.1
  OscillationDetector d;
  // Turning back and forth on the spot, 1 s each way.
  for (int k = 0; k < 100; ++k) {
    const double omega = (k / 10) % 2 == 0 ? 0.3 : -0.3;
    d.Add(0.1 * k, 0.0, omega, robot, o);
    // Not before the window spans half its duration.
    if (k < 50) {
      EXPECT_FALSE(d.oscillating()) << k;
    }
  }
  EXPECT_TRUE(d.oscillating());
  // Turning one way: the mean is not small.
  OscillationDetector steady;
  for (int k = 0; k < 100; ++k) steady.Add(0.1 * k, 0.0, 0.2, robot, o);
  EXPECT_FALSE(steady.oscillating());
  // Driving: v's mean is not small.
  OscillationDetector driving;
  for (int k = 0; k < 100; ++k)
    driving.Add(0.1 * k, 0.3, (k / 10) % 2 == 0 ? 0.3 : -0.3, robot, o);
  EXPECT_FALSE(driving.oscillating());
}

TEST(PlanSupervisorTest, OscillationPrefersTheTurningDirectionForAWhile) {
  Problem p = BoxWorld();
  p.obstacles.clear();
  PlanSupervisor sup;
  double t = 0.0;
  int k = 0;
  for (; sup.preferred_rotation() == 0 && k < 200; ++k, t += 0.1) {
    PlanWindow w = Window(3.0, t);
    w.state.omega = -0.2;  // measured: turning right
    sup.Prepare(w, nullptr, &p);
    sup.Record(true, VelocityCommand(0, 0, (k / 10) % 2 == 0 ? 0.3 : -0.3), t,
               p.config);
  }
  ASSERT_EQ(sup.preferred_rotation(), -1) << "detected after " << k;
  // The next cycles prefer the right (the caller's prefer_rotdir, the
  // weight_prefer_rotdir term, as teb_local_planner); no fresh band.
  PlanSupervisor::Prepared r = sup.Prepare(Window(3.0, t), nullptr, &p);
  EXPECT_EQ(r.preferred_rotation, -1);
  EXPECT_NE(r.actions & kRecoveryOscillation, 0);
  EXPECT_FALSE(r.fresh_band);
  // Steady commands: the preference holds for
  // oscillation_recovery_min_duration (10 s) after the last detection.
  const double detected = t - 0.1;
  for (; t < detected + 25.0; t += 0.1) {
    sup.Record(true, VelocityCommand(0.3, 0, 0.0), t, p.config);
    if (t < detected + 9.9) {
      ASSERT_EQ(sup.preferred_rotation(), -1) << t;
    }
  }
  EXPECT_EQ(sup.preferred_rotation(), 0);
  // Off: never detected.
  PlanSupervisor off;
  p.config.recovery.oscillation_recovery = false;
  for (k = 0; k < 200; ++k)
    off.Record(true, VelocityCommand(0, 0, (k / 10) % 2 == 0 ? 0.3 : -0.3),
               0.1 * k, p.config);
  EXPECT_EQ(off.preferred_rotation(), 0);
}

// Mean distance of the trajectory's points from the polyline.
double MeanDistance(const std::vector<TrajectoryPoint>& traj,
                    const std::vector<Vec2>& path) {
  double sum = 0.0;
  for (const TrajectoryPoint& q : traj) {
    double best = 1e9;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      using geometry_internal::P2;
      P2<double> c;
      best = std::min(
          best, std::sqrt(geometry_internal::SegmentDistance2(
                    P2<double>{q.x, q.y}, P2<double>{path[i].x, path[i].y},
                    P2<double>{path[i + 1].x, path[i + 1].y}, &c)));
    }
    sum += best;
  }
  return sum / traj.size();
}

// global_plan_viapoint_sep: via-points every 0.3 m along a bent window hold
// the band on it; without them the band cuts the bend.
TEST(PlanSupervisorTest, ViaPointsFromTheGlobalPlanPullTheBandOntoIt) {
  StatusOr<Problem> parsed = ParseProblem(
      R"({"start": {"x": 0, "y": 0, "theta": 0},
          "goal": {"x": 4, "y": 0, "theta": 0},
          "robot": {"max_vel_x": 0.5, "max_vel_theta": 1.0}})");
  ASSERT_TRUE(parsed.ok());
  PlanWindow w;
  w.state.pose = Pose2(0, 0, 0);
  w.goal.pose = Pose2(4, 0, -0.4636);
  w.final_goal = false;
  w.path = {{0, 0}, {2, 1}, {4, 0}};
  double mean[2];
  for (int with = 0; with < 2; ++with) {
    Problem p = *parsed;
    p.config.trajectory.global_plan_viapoint_sep = with ? 0.3 : -0.1;
    PlanSupervisor sup;
    sup.Prepare(w, nullptr, &p);
    EXPECT_EQ(p.via_points.size(), with ? 14u : 0u);
    // A band that starts off the path: the straight line (as a warm band
    // planned before the global path changed would be).
    p.initial_path.clear();
    Planner planner;
    const StatusOr<Result> r = planner.Plan(p);
    ASSERT_TRUE(r.ok()) << r.status().message();
    mean[with] = MeanDistance(r->trajectory, w.path);
  }
  // Measured: 0.0065 m with, 0.36 m without.
  EXPECT_LT(mean[1], 0.03);
  EXPECT_GT(mean[0], 0.2);
}

// divergence_detection: a plan whose chi-squared exceeds the bound is
// infeasible, its command a stop; off (the default), the same plan is used.
TEST(Divergence, PlanAboveTheChiSquaredBoundIsInfeasible) {
  StatusOr<Problem> parsed = ParseProblem(
      R"({"start": {"x": 0, "y": 0, "theta": 0},
          "goal": {"x": 3, "y": 1, "theta": 1.5}, "robot": {}})");
  ASSERT_TRUE(parsed.ok());
  Problem p = *parsed;
  const Result plain = Planner().Plan(p).value();
  EXPECT_TRUE(plain.feasible);
  double cost = 0.0;
  for (const auto& [family, c] : plain.stats.cost) cost += c;
  ASSERT_GT(cost, 0.0);
  p.config.recovery.divergence_detection_enable = true;
  p.config.recovery.divergence_detection_max_chi_squared = 0.5 * cost;
  const Result diverged = Planner().Plan(p).value();
  EXPECT_FALSE(diverged.feasible);
  EXPECT_EQ(diverged.status, PlanStatus::kInfeasible);
  EXPECT_NE(diverged.message.find("diverged"), std::string::npos);
  EXPECT_FALSE(diverged.command.safe);
  EXPECT_EQ(diverged.command.v, 0.0);
  EXPECT_TRUE(PlanDiverged(plain, p.config.recovery));
  // A bound above it: not diverged.
  p.config.recovery.divergence_detection_max_chi_squared = 4.0 * cost;
  EXPECT_TRUE(Planner().Plan(p).value().feasible);
  EXPECT_FALSE(PlanDiverged(plain, p.config.recovery));
}

TEST(ProportionalSaturation, KeepsTheTurningRadius) {
  RobotOptions r;  // max_vel_x 0.4, max_vel_theta 0.3
  const VelocityCommand each = SaturateCommand({1.0, 0.0, 0.6}, r);
  EXPECT_DOUBLE_EQ(each.v, 0.4);
  EXPECT_DOUBLE_EQ(each.omega, 0.3);
  r.use_proportional_saturation = true;
  const VelocityCommand both = SaturateCommand({1.0, 0.0, 0.6}, r);
  EXPECT_DOUBLE_EQ(both.v, 0.4);  // ratio min(0.4, 0.5)
  EXPECT_DOUBLE_EQ(both.omega, 0.24);
  // Backwards and omega saturating: omega's ratio 0.5 wins.
  const VelocityCommand back = SaturateCommand({-0.3, 0.0, -0.6}, r);
  EXPECT_DOUBLE_EQ(back.v, -0.15);
  EXPECT_DOUBLE_EQ(back.omega, -0.3);
  // Within the limits: unchanged.
  const VelocityCommand within = SaturateCommand({0.2, 0.0, 0.1}, r);
  EXPECT_DOUBLE_EQ(within.v, 0.2);
  EXPECT_DOUBLE_EQ(within.omega, 0.1);
}

}  // namespace
}  // namespace tebvs
