#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "sim/scenario_json.h"
#include "teb/recovery.h"
#include "test/sim/sim_test_util.h"

namespace tebvs {
namespace {

// A planner that sends one fixed command, whatever the input.
class FixedPlanner final : public LocalPlanner {
 public:
  explicit FixedPlanner(VelocityCommand c) : c_(c) {}
  const char* name() const override { return "fixed"; }
  void Reset() override { inputs_.clear(); }
  StatusOr<PlannerOutput> Compute(const PlannerInput& in) override {
    inputs_.push_back(in);
    PlannerOutput out;
    out.command = c_;
    return out;
  }
  std::vector<PlannerInput> inputs_;

 private:
  VelocityCommand c_;
};

Scenario Corridor() {
  Scenario sc;
  Problem& p = sc.problem;
  p.start.pose = Pose2(0, 0, 0);
  p.goal.pose = Pose2(4, 0, 0);
  p.config.robot.footprint.type = FootprintSpec::Type::kCircle;
  p.config.robot.footprint.radius = 0.2;
  p.config.robot.acc_lim_x = 100.0;  // reaches the command within a substep
  p.config.robot.acc_lim_theta = 100.0;
  p.config.simulation.max_time = 20.0;
  p.config.simulation.xy_goal_tolerance = 0.06;
  return sc;
}

TEST(MakeLocalPlannerTest, ViaPointsAreRefusedNotDropped) {
  Problem world = Corridor().problem;
  world.via_points = {{2, 0.5}};
  for (const char* name : {"dwa", "teb", "teb_vs"}) {
    StatusOr<std::unique_ptr<LocalPlanner>> made =
        MakeLocalPlanner(name, world);
    ASSERT_FALSE(made.ok()) << name;
    EXPECT_EQ(made.status().code(), StatusCode::kInvalidArgument);
    EXPECT_EQ(made.status().message().rfind("/problem/via_points: ", 0), 0u)
        << made.status().message();
  }
  world.via_points.clear();
  EXPECT_TRUE(MakeLocalPlanner("teb", world).ok());
}

TEST(StatsTest, HandComputed) {
  const VariationStats s = Stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.variance, 1.25);  // population: / n
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(1.25));
  EXPECT_EQ(Stats({}).count, 0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.95), 5.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.0), 1.0);
}

TEST(PhaseTest, ByTurningRadius) {
  EXPECT_EQ(PhaseOf({0.1, 0, 1.0, 0}, 0.5), MotionPhase::kRotation);
  EXPECT_EQ(PhaseOf({0.0, 0, -0.2, 0}, 0.5), MotionPhase::kRotation);
  EXPECT_EQ(PhaseOf({0.5, 0, 0.2, 0}, 0.5), MotionPhase::kLinear);
  EXPECT_EQ(PhaseOf({0.0, 0, 0.0, 0}, 0.5), MotionPhase::kLinear);  // a stop
  EXPECT_EQ(PhaseOf({0.5, 0, 1.0, 0}, 0.5), MotionPhase::kLinear);  // r = 0.5
}

TEST(CommandVariationTest, PairsGoToTheLaterCommandsPhase) {
  std::vector<TraceSample> t(5);
  const double v[] = {0.0, 0.0, 0.1, 0.5, 0.4};
  const double w[] = {0.0, 0.5, 0.4, 0.1, 0.0};
  for (int i = 0; i < 5; ++i) {
    t[i].command = {v[i], 0.0, w[i], 0.0};
    t[i].phase = PhaseOf(t[i].command, 0.5);
  }
  t[4].has_command = false;  // the final state adds nothing
  const VariationSamples s = CommandVariation(t);
  // Pairs (0,1) and (1,2) end in rotation commands, (2,3) in a linear one.
  ASSERT_EQ(s[kDvRotation].size(), 2u);
  EXPECT_DOUBLE_EQ(s[kDvRotation][0], 0.0);
  EXPECT_DOUBLE_EQ(s[kDvRotation][1], 0.1);
  EXPECT_DOUBLE_EQ(s[kDomegaRotation][0], 0.5);
  EXPECT_NEAR(s[kDomegaRotation][1], 0.1, 1e-15);
  ASSERT_EQ(s[kDvLinear].size(), 1u);
  EXPECT_DOUBLE_EQ(s[kDvLinear][0], 0.4);
  EXPECT_NEAR(s[kDomegaLinear][0], 0.3, 1e-15);
}

TEST(PathFollowerTest, LookaheadPointThenTheFinalGoal) {
  GoalState goal;
  goal.pose = Pose2(10, 0, 0.3);
  PathFollower f({{0, 0}, {10, 0}}, goal, 3.0);
  PlannerInput in;
  f.Target(Pose2(1, 0.2, 0), &in);
  EXPECT_FALSE(in.final_goal);
  EXPECT_NEAR(in.goal.pose.x(), 4.0, 1e-12);
  EXPECT_NEAR(in.goal.pose.y(), 0.0, 1e-12);
  EXPECT_NEAR(in.goal.pose.theta(), 0.0, 1e-12);
  ASSERT_EQ(in.path.size(), 2u);  // robot, lookahead point
  EXPECT_NEAR(in.path[0].y, 0.2, 1e-12);
  f.Target(Pose2(7.5, 0, 0), &in);
  EXPECT_TRUE(in.final_goal);
  EXPECT_DOUBLE_EQ(in.goal.pose.theta(), 0.3);
  // Progress never goes back: a robot pushed back still aims past 7.5.
  f.Target(Pose2(2, 0, 0), &in);
  EXPECT_TRUE(in.final_goal);
}

TEST(PathFollowerTest, HeadingAndCornersOfAPolyline) {
  GoalState goal;
  goal.pose = Pose2(2, 2, kPi / 2);
  PathFollower f({{0, 0}, {2, 0}, {2, 2}}, goal, 3.0);
  PlannerInput in;
  f.Target(Pose2(0, 0, 0), &in);
  EXPECT_FALSE(in.final_goal);
  EXPECT_NEAR(in.goal.pose.x(), 2.0, 1e-12);
  EXPECT_NEAR(in.goal.pose.y(), 1.0, 1e-12);
  EXPECT_NEAR(in.goal.pose.theta(), kPi / 2, 1e-12);
  ASSERT_EQ(in.path.size(), 3u);  // robot, the corner, the point
  EXPECT_DOUBLE_EQ(in.path[1].x, 2.0);
  EXPECT_DOUBLE_EQ(in.path[1].y, 0.0);
  // Without a path: the goal itself.
  PathFollower none({}, goal, 3.0);
  none.Target(Pose2(0, 0, 0), &in);
  EXPECT_TRUE(in.final_goal);
  EXPECT_TRUE(in.path.empty());
}

TEST(SimulateTest, ReachesTheGoalDrivingStraight) {
  Scenario sc = Corridor();
  // The fixed command never stops: the goal counts at speed.
  sc.problem.config.simulation.trans_stopped_vel = 1.0;
  FixedPlanner p({0.5, 0, 0, 0});
  const RunResult r = Simulate(sc, &p, 1).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached);
  EXPECT_TRUE(r.metrics.reached);
  // 4 m at 0.5 m/s, within 0.06 m: 7.9 s, the first cycle on the grid.
  EXPECT_NEAR(r.metrics.time, 7.9, 1e-9);
  EXPECT_NEAR(r.metrics.path_length, 3.95, 1e-6);
  EXPECT_NEAR(r.metrics.end_position_error, 0.05, 1e-6);
  EXPECT_FALSE(r.metrics.min_clearance.has_value());
  EXPECT_EQ(r.metrics.cycles, 79);
  EXPECT_EQ(r.trace.size(), 80u);
  EXPECT_FALSE(r.trace.back().has_command);
  // A constant command: no variation, all linear.
  EXPECT_EQ(r.metrics.variation[kDvLinear].count, 78);
  EXPECT_EQ(r.metrics.variation[kDvLinear].mean, 0.0);
  EXPECT_EQ(r.metrics.variation[kDvRotation].count, 0);
  // The planner was given the true pose (no noise) and the goal.
  EXPECT_DOUBLE_EQ(p.inputs_[10].state.pose.x(), r.trace[10].pose.x());
  EXPECT_TRUE(p.inputs_[10].final_goal);
}

TEST(SimulateTest, DetectsACollisionWithTheFootprint) {
  Scenario sc = Corridor();
  Obstacle wall;
  wall.type = Obstacle::Type::kSegment;
  wall.start = {2.0, -1.0};
  wall.end = {2.0, 1.0};
  sc.problem.obstacles = {wall};
  FixedPlanner p({0.5, 0, 0, 0});
  const RunResult r = Simulate(sc, &p, 1).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kCollision);
  EXPECT_EQ(r.metrics.collisions, 1);
  // The footprint (radius 0.2) passes x = 1.8 between t = 3.6 and 3.7.
  EXPECT_NEAR(r.metrics.time, 3.7, 1e-9);
  ASSERT_TRUE(r.metrics.min_clearance.has_value());
  EXPECT_LT(*r.metrics.min_clearance, 0.0);
  EXPECT_NEAR(r.trace.front().clearance, 1.8, 1e-9);

  // Without stopping: it drives through and counts one entry.
  sc.problem.config.simulation.stop_on_collision = false;
  const RunResult through = Simulate(sc, &p, 1).value();
  EXPECT_EQ(through.metrics.outcome, Outcome::kCollision);
  EXPECT_FALSE(through.metrics.reached);
  EXPECT_EQ(through.metrics.collisions, 1);
  EXPECT_GT(through.trace.back().pose.x(), 3.9);
}

TEST(SimulateTest, TimesOut) {
  Scenario sc = Corridor();
  sc.problem.config.simulation.max_time = 2.0;
  FixedPlanner p({0.0, 0, 0.3, 0});
  const RunResult r = Simulate(sc, &p, 1).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.metrics.time, 2.0, 1e-9);
  EXPECT_EQ(r.metrics.cycles, 20);
  EXPECT_NEAR(r.metrics.end_position_error, 4.0, 1e-9);
  EXPECT_NEAR(r.metrics.end_heading_error, 0.3 * 2.0, 1e-9);
  EXPECT_EQ(r.metrics.variation[kDvRotation].count, 19);  // all rotation
}

const char* kScenario = R"json({
  "name": "short",
  "problem": {
    "start": {"x": 0, "y": 0, "theta": 3.141592653589793},
    "goal": {"x": 2.5, "y": 0, "theta": 0},
    "robot": {"kinematics": "diff_drive",
              "footprint": {"type": "circle", "radius": 0.18},
              "max_vel_x": 0.5, "max_vel_theta": 1.0,
              "acc_lim_x": 0.5, "acc_lim_theta": 1.0},
    "obstacles": [{"type": "circle", "center": [1.2, 1.2], "radius": 0.3}],
    "obstacle_options": {"min_obstacle_dist": 0.3}
  },
  "global_path": [[0, 0], [2.5, 0]],
  "simulation": {"max_time": 40, "xy_goal_tolerance": 0.1,
                 "yaw_goal_tolerance": 0.1, "seed": 3,
                 "noise": {"v_std": 0.01, "omega_std": 0.02, "pose_std": 0.005},
                 "actuator_time_constant": 0.1}
})json";

class AllPlannersTest : public ::testing::TestWithParam<const char*> {};

TEST_P(AllPlannersTest, TurnAndDriveToTheGoal) {
  const Scenario sc = ParseScenario(kScenario).value();
  const RunResult r = Simulate(sc, GetParam(), sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached) << GetParam();
  EXPECT_LE(r.metrics.end_position_error, 0.1);
  EXPECT_LE(r.metrics.end_heading_error, 0.1);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(*r.metrics.min_clearance, 0.3);
  EXPECT_EQ(r.metrics.failed_plans, 0);
  // It turned (rotation phase) and drove (linear phase).
  EXPECT_GT(r.metrics.variation[kDvRotation].count, 3);
  EXPECT_GT(r.metrics.variation[kDvLinear].count, 10);
  // Deterministic for a seed; another seed drives differently.
  const RunResult again = Simulate(sc, GetParam(), sc.seed).value();
  ASSERT_EQ(again.trace.size(), r.trace.size());
  for (size_t i = 0; i < r.trace.size(); ++i) {
    EXPECT_EQ(again.trace[i].pose.x(), r.trace[i].pose.x());
    EXPECT_EQ(again.trace[i].command.omega, r.trace[i].command.omega);
  }
  const RunResult other = Simulate(sc, GetParam(), sc.seed + 1).value();
  EXPECT_NE(other.trace[20].pose.y(), r.trace[20].pose.y());
}

INSTANTIATE_TEST_SUITE_P(Planners, AllPlannersTest,
                         ::testing::Values("dwa", "teb", "teb_vs"));

// BARN world 195: TEB-VS's first, cold plan used to diverge into the field,
// fail the feasibility check and come back the same every cycle (1000 failed
// plans, the robot never moved). It starts classic now.
TEST(SimulateTest, TebVsLeavesTheStartOfBarnWorld195) {
  const Scenario sc = LoadScenarioFile(std::string(TEBVS_SHARED_DIR) +
                                       "/datasets/barn/barn_195.json")
                          .value();
  const RunResult r = Simulate(sc, "teb_vs", sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_LE(r.metrics.failed_plans, 5);
}

// BARN world 129 without its global path, TEB-VS with classes: at 7.2 s, at
// 0.96 m/s, the class planner left the band it drove for the other class's,
// which swings hard right, and the footprint met a cylinder half a second
// later. The driven band was feasible; its selection cost was its
// augmented-Lagrangian value, which TEB-VS's rho ramp had multiplied by 1e4.
// stats.cost now prices every band by its trajectory: the penalty form, the
// split limits without their penalty_epsilon margin.
TEST(SimulateTest, TebVsClassesKeepTheirBandThroughBarnWorld129) {
  Scenario sc = LoadScenarioFile(std::string(TEBVS_SHARED_DIR) +
                                 "/datasets/barn/barn_129.json")
                    .value();
  sc.global_path.clear();  // as bench/barn.py --no_global_path
  sc.problem.config.simulation.trans_stopped_vel = 1e9;
  sc.problem.config.simulation.theta_stopped_vel = 1e9;
  sc.problem.config.homotopy.enable_homotopy_class_planning = true;
  const RunResult r = Simulate(sc, "teb_vs", sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached);
  EXPECT_EQ(r.metrics.collisions, 0);
  ASSERT_TRUE(r.metrics.min_clearance.has_value());
  EXPECT_GT(*r.metrics.min_clearance, 0.0);
}

// DWA drives at a wall that closes the corridor, the goal behind it: it stops
// in front and never touches it (the run times out).
TEST(SimulateTest, DwaStopsBeforeAWall) {
  Scenario sc = Corridor();
  sc.problem.config.robot.acc_lim_x = 0.5;
  sc.problem.config.robot.acc_lim_theta = 1.0;
  sc.problem.config.simulation.max_time = 15.0;
  Obstacle wall;
  wall.type = Obstacle::Type::kPolygon;
  wall.vertices = {{2.0, -5.0}, {2.2, -5.0}, {2.2, 5.0}, {2.0, 5.0}};
  sc.problem.obstacles = {wall};
  const RunResult r = Simulate(sc, "dwa", 1).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kTimeout);
  EXPECT_EQ(r.metrics.collisions, 0);
  ASSERT_TRUE(r.metrics.min_clearance.has_value());
  EXPECT_GT(*r.metrics.min_clearance, 0.0);
  EXPECT_LT(*r.metrics.min_clearance, 0.5);  // it did drive up to the wall
  EXPECT_NEAR(r.trace.back().v, 0.0, 1e-9);  // and stands there
}

// Every planner reaches the goal of the paper's experiment without a
// collision (seed 1, with its noise and actuator lag).
TEST_P(AllPlannersTest, PaperExperimentReached) {
  const Scenario sc = LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) +
                                       "/examples/paper_experiment.json")
                          .value();
  const RunResult r = Simulate(sc, GetParam(), sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached) << GetParam();
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_LE(r.metrics.end_position_error, 0.1);
  EXPECT_LE(r.metrics.end_heading_error, 0.1);
  EXPECT_EQ(r.metrics.failed_plans, 0);
}

// examples/crossing_scenario.json: a circle crosses the robot's line just
// when the robot gets there. TEB and TEB-VS predict it along the band and wait
// or slow down for it: both reach the goal without a collision (seed 1, noise
// and lag on). DWA, as dwa_local_planner, sees it only where it is now
// (docs/simulation.md).
// TEB's and TEB-VS's runs of an example scenario (its seed), each checked
// to have reached the goal without a collision.
std::vector<RunResult> ReachedByTebAndTebVs(const Scenario& sc) {
  std::vector<RunResult> runs;
  for (const char* planner : {"teb", "teb_vs"}) {
    runs.push_back(Simulate(sc, planner, sc.seed).value());
    EXPECT_EQ(runs.back().metrics.outcome, Outcome::kReached) << planner;
    EXPECT_EQ(runs.back().metrics.collisions, 0) << planner;
  }
  return runs;
}

Scenario Example(const std::string& name) {
  return LoadScenarioFile(std::string(TEBVS_SOURCE_DIR) + "/examples/" + name)
      .value();
}

TEST(SimulateTest, CrossingMovingObstacleNoCollision) {
  for (const RunResult& r :
       ReachedByTebAndTebVs(Example("crossing_scenario.json"))) {
    const std::string& planner = r.planner;
    ASSERT_TRUE(r.metrics.min_clearance.has_value());
    EXPECT_GT(*r.metrics.min_clearance, 0.0) << planner;
    // Slower than driving straight through (10.5 s): it let the obstacle
    // pass.
    EXPECT_GT(r.metrics.time, 11.0) << planner;
  }
}

// In seeds 5 and 8 of the crossing scenario TEB-VS reaches the braking
// distance at full speed. With the kinematics split up to the goal
// (soft_kinematics_near_goal 0) and the last plans' deceleration prices
// carried, one warm plan commanded a curve (0.21 m/s, omega 0.30) instead of
// braking, the band grew into a loop and the robot took 3-4 s to settle
// (16.6 and 17.0 s); admm.forget_prices_near_goal stops it there as TEB does
// (13.0-13.5 s). With the defaults (kinematics a penalty within two braking
// distances, prices kept) it stops as well.
TEST(SimulateTest, TebVsBrakesAtTheGoal) {
  struct Case {
    double soft;
    bool forget, fast;
  };
  for (const Case c : {Case{0.0, true, true}, Case{0.0, false, false},
                       Case{2.0, false, true}}) {
    Scenario sc = Example("crossing_scenario.json");
    sc.problem.config.admm.soft_kinematics_near_goal = c.soft;
    sc.problem.config.admm.forget_prices_near_goal = c.forget;
    for (const uint64_t seed : {5u, 8u}) {
      const RunResult r = Simulate(sc, "teb_vs", seed).value();
      ASSERT_EQ(r.metrics.outcome, Outcome::kReached) << seed;
      EXPECT_EQ(r.metrics.collisions, 0) << seed;
      if (c.fast) {
        EXPECT_LT(r.metrics.time, 14.0) << seed << " " << c.soft;
      } else {
        EXPECT_GT(r.metrics.time, 15.5) << seed << " " << c.soft;
      }
    }
  }
}

// The near-goal rules (forget_prices_near_goal, soft_kinematics_near_goal)
// do not act while a moving obstacle comes towards the robot. In
// homotopy_closing's seed 1 a recovery cuts the local goal short at x = 1.33
// m in front of the static circle while the moving circle closes from 2 m
// off; forgetting the prices there made the robot brake, turn left into the
// moving circle's lane at 7-8 s and stand there, every plan infeasible, until
// it was hit at 8.8 s (this test's first case fails without the guard,
// checked). The soft kinematics reaches the goal there without the guard too;
// it keeps the guard for the same reason, and the second case checks that it
// does not collide.
TEST(SimulateTest, TebVsNearGoalRulesWaitWhileAMovingObstacleCloses) {
  for (const bool forget : {true, false}) {
    Scenario sc = Example("homotopy_closing_scenario.json");
    sc.problem.config.admm.forget_prices_near_goal = forget;
    sc.problem.config.admm.soft_kinematics_near_goal = forget ? 0.0 : 2.0;
    const RunResult r = Simulate(sc, "teb_vs", 1).value();
    EXPECT_EQ(r.metrics.outcome, Outcome::kReached) << forget;
    EXPECT_EQ(r.metrics.collisions, 0) << forget;
    ASSERT_TRUE(r.metrics.min_clearance.has_value());
    EXPECT_GT(*r.metrics.min_clearance, 0.1) << forget;
  }
}

// admm.soft_kinematics_near_goal: with odometry the robot believes itself a
// few centimetres to the side of its path when it reaches the goal. With the
// kinematics split (0) the last plans reach the goal pose through an S-curve
// within half a metre, the robot turns 0.3 rad, overshoots and shuffles for
// seconds (paper experiment with odometry, seeds 5 and 18: 23.0 and 22.6 s);
// kept a penalty within two braking distances of the goal (the default) it
// slides the offset as classic TEB does and stops (17.7 and 16.9 s).
TEST(SimulateTest, TebVsStopsAtTheGoalWithSoftKinematicsNearIt) {
  for (const double soft : {2.0, 0.0}) {
    Scenario sc = Example("paper_experiment.json");
    sc.problem.config.simulation.odometry = true;
    sc.problem.config.admm.soft_kinematics_near_goal = soft;
    for (const uint64_t seed : {5u, 18u}) {
      const RunResult r = Simulate(sc, "teb_vs", seed).value();
      ASSERT_EQ(r.metrics.outcome, Outcome::kReached) << seed;
      EXPECT_EQ(r.metrics.collisions, 0) << seed;
      if (soft > 0) {
        EXPECT_LT(r.metrics.time, 18.5) << seed;
      } else {
        EXPECT_GT(r.metrics.time, 21.0) << seed;
      }
    }
  }
}

// A car-like robot in closed loop (examples/car_like_scenario.json, no
// global path): the first plans drive backwards before the turn. With the
// turning radius split in its radius form, uncapped, TEB-VS's first warm plan
// diverged (a straight segment's slack near 1e9), the band grew to
// max_samples poses and the robot reversed for 60 s in every seed; with the
// angle form (costs/turning_radius.h) it turns to the goal.
TEST(SimulateTest, CarLikeTebVsReachesTheGoal) {
  const Scenario sc = Example("car_like_scenario.json");
  for (const uint64_t seed : {1u, 2u}) {
    const RunResult r = Simulate(sc, "teb_vs", seed).value();
    EXPECT_EQ(r.metrics.outcome, Outcome::kReached) << seed;
    EXPECT_EQ(r.metrics.collisions, 0) << seed;
    EXPECT_LT(r.metrics.time, 14.0) << seed;
  }
}

// Near the goal of examples/car_like_scenario.json the remaining turn needs a
// radius just below min_turning_radius. With the radius form R = |d| /
// |dtheta| in TEB-VS's split constraint, warm plans of seeds 9, 12 and 18
// grew the band to max_samples (500) poses and planned 70-190 ms per cycle
// (seed 9 reached the goal after 33.8 s); with the angle form
// (TurningRadiusConstraint::SplitForm) the band stays below 70 poses.
TEST(SimulateTest, CarLikeTebVsBandStaysShortNearTheGoal) {
  const Scenario sc = Example("car_like_scenario.json");
  for (const uint64_t seed : {9u, 12u, 18u}) {
    const RunResult r = Simulate(sc, "teb_vs", seed).value();
    EXPECT_EQ(r.metrics.outcome, Outcome::kReached) << seed;
    EXPECT_LT(r.metrics.time, 14.0) << seed;
    int most = 0;
    for (const TraceSample& c : r.trace) most = std::max(most, c.plan_poses);
    EXPECT_LT(most, 100) << seed;
  }
}

// teb_local_planner's goal test: within the tolerances and stopped (|v| <
// trans_stopped_vel, |omega| < theta_stopped_vel), unless free_goal_vel.
TEST(SimulateTest, GoalReachedOnlyOnceStopped) {
  Scenario sc = Corridor();
  FixedPlanner p({0.5, 0, 0, 0});  // drives through the goal
  EXPECT_EQ(Simulate(sc, &p, 1).value().metrics.outcome, Outcome::kTimeout);
  sc.problem.config.trajectory.free_goal_vel = true;
  const RunResult at_speed = Simulate(sc, &p, 1).value();
  EXPECT_EQ(at_speed.metrics.outcome, Outcome::kReached);
  EXPECT_NEAR(at_speed.metrics.time, 7.9, 1e-9);
  // Slow enough: reached, whatever free_goal_vel says.
  sc.problem.config.trajectory.free_goal_vel = false;
  FixedPlanner slow({0.05, 0, 0, 0});
  sc.problem.config.simulation.max_time = 100.0;
  EXPECT_EQ(Simulate(sc, &slow, 1).value().metrics.outcome, Outcome::kReached);
  // ... unless turning faster than theta_stopped_vel.
  sc.problem.config.simulation.theta_stopped_vel = 0.0;
  EXPECT_EQ(Simulate(sc, &slow, 1).value().metrics.outcome, Outcome::kTimeout);
}

// complete_global_plan (teb_local_planner's): on a global path that starts
// at the goal and loops back to it, the robot at the start is not at the
// goal while via-points of the path are left ahead; it is once it has driven
// the loop. A circle of radius 1 m at 0.5 m/s and 0.5 rad/s takes 4 pi s.
TEST(SimulateTest, CompleteGlobalPlanDrivesALoopThroughTheGoal) {
  Scenario sc = Corridor();
  sc.problem.goal.pose = Pose2(0, 0, 0);
  sc.problem.config.trajectory.free_goal_vel = true;
  sc.problem.config.trajectory.global_plan_viapoint_sep = 0.5;
  for (int k = 0; k <= 64; ++k) {
    const double a = 2.0 * kPi * k / 64;
    sc.global_path.push_back({std::sin(a), 1.0 - std::cos(a)});
  }
  FixedPlanner p({0.5, 0, 0.5, 0});
  ASSERT_TRUE(sc.problem.config.simulation.complete_global_plan);  // default
  const RunMetrics loop = Simulate(sc, &p, 1).value().metrics;
  EXPECT_EQ(loop.outcome, Outcome::kReached);
  // Within xy_goal_tolerance (0.06 m) of the start again: 0.06 rad of the
  // circle before its end, on a 0.1 s control period.
  EXPECT_NEAR(loop.time, 4.0 * kPi - 0.12, 0.1);
  EXPECT_NEAR(loop.path_length, 2.0 * kPi - 0.06, 0.06);
  // Without it (or without via-points) the start is the goal.
  for (int variant = 0; variant < 2; ++variant) {
    Scenario off = sc;
    if (variant == 0)
      off.problem.config.simulation.complete_global_plan = false;
    if (variant == 1)
      off.problem.config.trajectory.global_plan_viapoint_sep = -0.1;
    const RunMetrics m = Simulate(off, &p, 1).value().metrics;
    EXPECT_EQ(m.outcome, Outcome::kReached) << variant;
    EXPECT_EQ(m.time, 0.0) << variant;
  }
}

// global_plan_prune_distance: the robot's progress may move back this far
// along the path (a robot that backed off finds itself again); 0 keeps it
// monotonic.
TEST(PathFollowerTest, PruneDistanceLetsProgressMoveBack) {
  GoalState goal;
  goal.pose = Pose2(10, 0, 0);
  for (double prune : {0.0, 1.0}) {
    PathFollower f({{0, 0}, {10, 0}}, goal, 3.0, prune);
    PlannerInput in;
    f.Target(Pose2(2, 0, 0), &in);
    EXPECT_NEAR(in.goal.pose.x(), 5.0, 1e-12);
    f.Target(Pose2(1.5, 0, 0), &in);  // backed off 0.5 m
    EXPECT_NEAR(in.goal.pose.x(), prune > 0 ? 4.5 : 5.0, 1e-12) << prune;
    f.Target(Pose2(0.0, 0, 0), &in);  // 1.5 m further: beyond the pruning
    EXPECT_NEAR(in.goal.pose.x(), prune > 0 ? 3.5 : 5.0, 1e-12) << prune;
  }
}

// global_plan_overwrite_orientation: the local goal's heading is the mean
// direction over the next 0.1 m of the path (a dense plan's next poses), and
// the goal's own heading within 0.1 m of the end.
TEST(PathFollowerTest, OverwriteOrientationAveragesThePathAhead) {
  GoalState goal;
  goal.pose = Pose2(2, 2, 0.3);
  const std::vector<Vec2> path = {{0, 0}, {2, 0}, {2, 2}};
  PlannerInput in;
  // The local goal 0.05 m before the corner: its segment heads +x; the mean
  // of the directions at 0, 0.05 and 0.1 m ahead is atan2(2, 1).
  PathFollower plain(path, goal, 1.95, 0.0, false);
  plain.Target(Pose2(0, 0, 0), &in);
  EXPECT_NEAR(in.goal.pose.theta(), 0.0, 1e-12);
  PathFollower over(path, goal, 1.95, 0.0, true);
  over.Target(Pose2(0, 0, 0), &in);
  EXPECT_NEAR(in.goal.pose.theta(), std::atan2(2.0, 1.0), 1e-9);
  // 0.05 m before the end: the goal's heading.
  PathFollower near_end(path, goal, 3.95, 0.0, true);
  near_end.Target(Pose2(0, 0, 0), &in);
  EXPECT_FALSE(in.final_goal);
  EXPECT_NEAR(in.goal.pose.theta(), 0.3, 1e-12);
}

// The closed-loop recoveries (teb/recovery.h) off.
void NoRecovery(Scenario* sc) {
  RecoveryOptions& r = sc->problem.config.recovery;
  r.clear_local_goal = false;
  r.shrink_horizon_backup = false;
  r.fresh_band_after = 0;
  r.back_off_after = 0;
  r.oscillation_recovery = false;
}

// examples/blocked_gap_scenario.json: the global path runs through a gap
// narrower than the robot. The local goal moves back in front of the wall and
// the robot dithers there (v and omega about 0, omega changing sign: an
// oscillation). The oscillation recovery's detour (the window's farthest clear
// point, routed round the wall) ends it and both planners reach the goal;
// without the detour, or without the oscillation recovery, they dither until
// the time-out.
TEST(SimulateTest, OscillationInFrontOfABlockedGapEndsWithADetour) {
  Scenario sc = Example("blocked_gap_scenario.json");
  for (const RunResult& r : ReachedByTebAndTebVs(sc)) {
    int oscillating = 0, detour = 0, fresh = 0;
    for (const TraceSample& s : r.trace) {
      oscillating += (s.recovery & kRecoveryOscillation) != 0;
      detour += (s.recovery & kRecoveryDetour) != 0;
      fresh += (s.recovery & kRecoveryDetour) != 0 &&
               (s.recovery & kRecoveryFreshBand) != 0;
    }
    EXPECT_GT(oscillating, 0) << r.planner;
    EXPECT_GT(detour, 0) << r.planner;
    EXPECT_GE(fresh, 1) << r.planner;
    // Round the wall: the path is longer than the straight 5 m.
    EXPECT_GT(r.metrics.path_length, 6.0) << r.planner;
  }
  for (int variant = 0; variant < 2; ++variant) {
    Scenario off = sc;
    RecoveryOptions& rc = off.problem.config.recovery;
    (variant == 0 ? rc.oscillation_detour : rc.oscillation_recovery) = false;
    for (const char* planner : {"teb", "teb_vs"}) {
      const RunResult stuck = Simulate(off, planner, off.seed).value();
      EXPECT_EQ(stuck.metrics.outcome, Outcome::kTimeout)
          << planner << " " << variant;
      EXPECT_GT(stuck.metrics.end_position_error, 2.0) << planner;
    }
  }
}

// examples/blocked_path_scenario.json: the global path runs through a circle.
// A cold band starts along the detour search's path round it (teb/detour.h);
// with the search off the band stayed in front of the circle, every plan
// infeasible, until the run timed out. With the search off the recoveries
// still get it round (the local goal moved clear of the circle).
TEST(SimulateTest, GlobalPathThroughAnObstacle) {
  Scenario sc = Example("blocked_path_scenario.json");
  ReachedByTebAndTebVs(sc);
  sc.problem.config.trajectory.detour_search = false;
  sc.problem.config.simulation.max_time = 20.0;
  EXPECT_EQ(Simulate(sc, "teb", sc.seed).value().metrics.outcome,
            Outcome::kReached);
  NoRecovery(&sc);
  const RunResult stuck = Simulate(sc, "teb", sc.seed).value();
  EXPECT_EQ(stuck.metrics.outcome, Outcome::kTimeout);
  EXPECT_LT(stuck.metrics.path_length, 1.0);
}

// examples/corner_graze_scenario.json: a global path 0.045 m from a box
// corner puts the look-ahead local goal inside the inflated box; every plan
// to it was infeasible and the robot stood until the time-out. The local goal
// moved back to where the footprint clears the box gets both planners past.
TEST(SimulateTest, GlobalPathGrazingABoxCorner) {
  Scenario sc = Example("corner_graze_scenario.json");
  for (const RunResult& r : ReachedByTebAndTebVs(sc)) {
    int cleared = 0;
    for (const TraceSample& s : r.trace)
      cleared += (s.recovery & kRecoveryClearGoal) != 0;
    EXPECT_GT(cleared, 0) << r.planner << ": the trace reports it";
  }
  NoRecovery(&sc);
  for (const char* planner : {"teb", "teb_vs"}) {
    const RunResult stuck = Simulate(sc, planner, sc.seed).value();
    EXPECT_EQ(stuck.metrics.outcome, Outcome::kTimeout) << planner;
    EXPECT_GT(stuck.metrics.failed_plans, stuck.metrics.cycles / 2) << planner;
  }
}

// examples/ros_params_scenario.json: the world in JSON, everything else from
// a teb_local_planner YAML file, in closed loop.
TEST(SimulateTest, ScenarioDrivenByATebLocalPlannerYamlFile) {
  const Scenario sc = Example("ros_params_scenario.json");
  const PlannerConfig& c = sc.problem.config;
  EXPECT_DOUBLE_EQ(c.robot.footprint.radius, 0.2);
  EXPECT_DOUBLE_EQ(c.simulation.lookahead, 1.5);  // max_global_plan_...
  EXPECT_DOUBLE_EQ(c.trajectory.global_plan_viapoint_sep, 0.5);
  EXPECT_DOUBLE_EQ(c.obstacles.min_obstacle_dist, 0.2);
  EXPECT_TRUE(c.recovery.oscillation_recovery);
  ReachedByTebAndTebVs(sc);
}

// Two simulations (TEB-VS and DWA, each with its own planner and robot) in
// two threads, three times over: the same traces as single-threaded runs.
// Run under ThreadSanitizer by scripts/sanitize.sh.
TEST(Threads, TwoSimulationsInTwoThreadsMatchSingleThreadedRuns) {
  const Scenario sc = ParseScenario(kScenario).value();
  const RunResult vs = Simulate(sc, "teb_vs", sc.seed).value();
  const RunResult dwa = Simulate(sc, "dwa", sc.seed + 1).value();
  for (int round = 0; round < 3; ++round) {
    StatusOr<RunResult> a = InternalError("not run"), b = a;
    std::thread t1([&] { a = Simulate(sc, "teb_vs", sc.seed); });
    std::thread t2([&] { b = Simulate(sc, "dwa", sc.seed + 1); });
    t1.join();
    t2.join();
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a->trace.size(), vs.trace.size());
    ASSERT_EQ(b->trace.size(), dwa.trace.size());
    for (size_t i = 0; i < vs.trace.size(); ++i) {
      EXPECT_EQ(a->trace[i].pose.x(), vs.trace[i].pose.x());
      EXPECT_EQ(a->trace[i].command.omega, vs.trace[i].command.omega);
    }
    for (size_t i = 0; i < dwa.trace.size(); ++i)
      EXPECT_EQ(b->trace[i].pose.y(), dwa.trace[i].pose.y());
  }
}

TEST(SimulateTest, UnknownPlannerIsAnError) {
  const Scenario sc = ParseScenario(kScenario).value();
  const StatusOr<RunResult> r = Simulate(sc, "mpc", 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(),
            "unknown planner 'mpc' (expected dwa, teb or teb_vs)");
}

TEST(SimulateTest, MovingObstaclesReachThePlannerWhereTheyAreNow) {
  Scenario sc = ParseScenario(kScenario).value();
  Obstacle o;
  o.type = Obstacle::Type::kCircle;
  o.position = {1.2, -3.0};
  o.radius = 0.2;
  o.dynamic = true;
  o.velocity = {0.0, -0.1};  // moving away
  sc.problem.obstacles.push_back(o);
  const RunResult r = Simulate(sc, "teb", sc.seed).value();
  EXPECT_EQ(r.metrics.outcome, Outcome::kReached);
  // The simulator's clearance sees the obstacle at its predicted place.
  EXPECT_GT(*r.metrics.min_clearance, 0.5);
}

// A planner whose command depends on the time only (not on the state), so
// that runs with different latencies get the same commands; optionally it
// sleeps in Compute() so that its wall time is not negligible.
class TimedPlanner final : public LocalPlanner {
 public:
  explicit TimedPlanner(double omega = 0.0, int sleep_us = 0)
      : omega_(omega), sleep_us_(sleep_us) {}
  const char* name() const override { return "timed"; }
  void Reset() override {}
  static double V(double t) {
    const int k = static_cast<int>(std::lround(t / 0.1));
    return 0.1 + 0.05 * (k % 5) + (k % 3 == 0 ? 0.2 : 0.0);
  }
  StatusOr<PlannerOutput> Compute(const PlannerInput& in) override {
    if (sleep_us_ > 0)
      std::this_thread::sleep_for(std::chrono::microseconds(sleep_us_));
    PlannerOutput out;
    out.command = VelocityCommand(V(in.time), 0.0, omega_);
    return out;
  }

 private:
  double omega_;
  int sleep_us_;
};

// The corridor with an actuator that follows a command within a substep.
Scenario InstantCorridor(double latency) {
  Scenario sc = Corridor();
  sc.problem.config.robot.acc_lim_x = 1e9;
  sc.problem.config.robot.acc_lim_theta = 1e9;
  sc.problem.config.simulation.max_time = 4.0;
  sc.problem.config.simulation.command_latency = latency;
  return sc;
}

// With a fixed latency of k periods the executed velocity is the commanded
// one k periods later than without (zero latency: one sample later, the
// period it was executed in), the trace records the latency, and the run is
// the zero-latency run shifted by k periods bit for bit (the robot stands
// still, at its start velocity 0, until the first command takes effect).
TEST(LatencyTest, FixedLatencyDelaysTheExecutedVelocityByThatTime) {
  TimedPlanner p(0.2);
  const RunResult now = Simulate(InstantCorridor(0.0), &p, 1).value();
  const RunResult late = Simulate(InstantCorridor(0.3), &p, 1).value();
  ASSERT_GT(now.trace.size(), 30u);
  ASSERT_GT(late.trace.size(), 30u);
  for (size_t i = 0; i + 1 < now.trace.size(); ++i) {
    EXPECT_EQ(now.trace[i].latency, 0.0);
    EXPECT_NEAR(now.trace[i + 1].v, now.trace[i].command.v, 1e-12) << i;
    EXPECT_NEAR(now.trace[i + 1].omega, 0.2, 1e-12) << i;
  }
  for (size_t i = 0; i + 4 < late.trace.size(); ++i) {
    EXPECT_EQ(late.trace[i].latency, 0.3);
    EXPECT_NEAR(late.trace[i + 4].v, late.trace[i].command.v, 1e-12) << i;
    // The same commands: the planner does not look at the state.
    EXPECT_EQ(late.trace[i].command.v, now.trace[i].command.v);
  }
  for (size_t i = 0; i <= 3; ++i) {
    EXPECT_EQ(late.trace[i].v, 0.0) << i;  // not yet in effect
    EXPECT_EQ(late.trace[i].pose.x(), 0.0) << i;
  }
  for (size_t i = 0; i + 3 < late.trace.size() && i < now.trace.size(); ++i) {
    EXPECT_EQ(late.trace[i + 3].pose.x(), now.trace[i].pose.x()) << i;
    EXPECT_EQ(late.trace[i + 3].pose.y(), now.trace[i].pose.y()) << i;
    EXPECT_EQ(late.trace[i + 3].pose.theta(), now.trace[i].pose.theta()) << i;
  }
}

// A latency inside a substep (0.035 s of a 0.1 s period): the period drives
// the previous command for 0.035 s and the new one for the rest.
TEST(LatencyTest, ASwitchInsideASubstepSplitsIt) {
  TimedPlanner p;
  const RunResult r = Simulate(InstantCorridor(0.035), &p, 1).value();
  ASSERT_GT(r.trace.size(), 20u);
  for (size_t i = 1; i + 1 < r.trace.size(); ++i) {
    const double dx = r.trace[i + 1].pose.x() - r.trace[i].pose.x();
    const double expected =
        0.035 * r.trace[i - 1].command.v + 0.065 * r.trace[i].command.v;
    EXPECT_NEAR(dx, expected, 1e-12) << i;
  }
  EXPECT_NEAR(r.trace[1].pose.x(), 0.065 * r.trace[0].command.v, 1e-12);
}

// The velocity in effect at time `tau` by the rule of docs/simulation.md:
// the newest command whose time plus latency has passed (a newer one that
// takes effect first cancels an older pending one); the start's 0 before.
double InEffect(const std::vector<TraceSample>& trace, double tau) {
  double v = 0.0;
  for (const TraceSample& s : trace) {
    if (s.has_command && s.t + s.latency <= tau) v = s.command.v;
  }
  return v;
}

// Measured latency: each command waits latency_scale times its plan's own
// wall time (a planner that sleeps, so that it is milliseconds), and the
// robot drives the command in effect by the rule above. No wall-clock
// assertion: the check is against the latencies the trace recorded.
TEST(LatencyTest, MeasuredLatencyIsThePlansWallTime) {
  Scenario sc = InstantCorridor(0.01);
  sc.problem.config.simulation.max_time = 2.0;
  sc.problem.config.simulation.measured_latency = true;
  sc.problem.config.simulation.latency_scale = 10.0;
  TimedPlanner p(0.0, 3000);
  const RunResult r = Simulate(sc, &p, 1).value();
  ASSERT_EQ(r.trace.size(), 21u);
  for (size_t i = 0; i + 1 < r.trace.size(); ++i) {
    const TraceSample& s = r.trace[i];
    EXPECT_GT(s.latency, 0.01 + 10.0 * 3e-3 - 1e-12);
    EXPECT_NEAR(s.latency, 0.01 + 10.0 * 1e-3 * s.planning_ms, 1e-12);
    // The distance driven over the period, integrated at the switch times.
    std::vector<double> cuts = {s.t, s.t + 0.1};
    for (const TraceSample& o : r.trace) {
      const double e = o.t + o.latency;
      if (o.has_command && e > s.t && e < s.t + 0.1) cuts.push_back(e);
    }
    std::sort(cuts.begin(), cuts.end());
    double expected = 0.0;
    for (size_t k = 0; k + 1 < cuts.size(); ++k)
      expected += (cuts[k + 1] - cuts[k]) *
                  InEffect(r.trace, 0.5 * (cuts[k] + cuts[k + 1]));
    EXPECT_NEAR(r.trace[i + 1].pose.x() - s.pose.x(), expected, 1e-9) << i;
  }
}

// Every planner of tebvs simulate pays the latency: with 0.2 s the executed
// velocity follows the commanded one three samples later instead of one.
TEST(LatencyTest, AppliesToEveryPlanner) {
  Scenario sc = ParseScenario(kScenario).value();
  SimulationOptions& sim = sc.problem.config.simulation;
  sim.v_std = sim.omega_std = sim.pose_std = 0.0;
  sim.actuator_time_constant = 0.0;
  sim.max_time = 6.0;
  sc.problem.config.robot.acc_lim_x = 1e9;
  sc.problem.config.robot.acc_lim_theta = 1e9;
  for (const char* planner : {"dwa", "teb", "teb_vs"}) {
    for (double latency : {0.0, 0.2}) {
      sim.command_latency = latency;
      const RunResult r = Simulate(sc, planner, 1).value();
      const size_t lag = latency > 0 ? 3 : 1;
      ASSERT_GT(r.trace.size(), 20u) << planner;
      int moving = 0;
      for (size_t i = 0; i + lag < r.trace.size(); ++i) {
        EXPECT_NEAR(r.trace[i + lag].v, r.trace[i].command.v, 1e-9)
            << planner << " " << latency << " " << i;
        EXPECT_NEAR(r.trace[i + lag].omega, r.trace[i].command.omega, 1e-9)
            << planner << " " << latency << " " << i;
        moving += std::abs(r.trace[i].command.omega) > 0.05;
      }
      EXPECT_GT(moving, 5) << planner;
    }
  }
}

TEST(LatencyTest, TooLongALatencyIsRefused) {
  const std::string head = testing::kScenarioHead;
  StatusOr<Scenario> ok = ParseScenario(
      head + R"({"command_latency": 0.25, "measured_latency": true,
                 "latency_scale": 4}})");
  ASSERT_TRUE(ok.ok()) << ok.status().message();
  EXPECT_EQ(ok->problem.config.simulation.command_latency, 0.25);
  EXPECT_TRUE(ok->problem.config.simulation.measured_latency);
  EXPECT_EQ(ok->problem.config.simulation.latency_scale, 4.0);
  StatusOr<Scenario> bad =
      ParseScenario(head + R"({"command_latency": 2000}})");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("/simulation/command_latency"),
            std::string::npos)
      << bad.status().message();
}

}  // namespace
}  // namespace tebvs
