// Plans that show teb_local_planner's cost-side options at work (issue 20):
// obstacle_cost_exponent, the velocity-dependent obstacle term
// (weight_velocity_obstacle_ratio), the rotation-direction preference
// (weight_prefer_rotdir with prefer_rotdir) and exact_arc_length. Each test
// fails without its behaviour: the same problem is planned with and without
// the option and the bands differ as teb_local_planner's terms predict.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "admm/admm.h"
#include "core/problem_json.h"
#include "teb/command.h"
#include "teb/planner.h"

namespace tebvs {
namespace {

Problem Parse(const char* json, Method method) {
  StatusOr<Problem> p = ParseProblem(json);
  EXPECT_TRUE(p.ok()) << p.status().message();
  p->method = method;
  return *p;
}

Result PlanOnce(const Problem& p) {
  Planner planner = MakePlanner();
  StatusOr<Result> r = planner.Plan(p);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : Result{};
}

// The smallest distance of the band's poses to the point (px, py).
double MinDistance(const Result& r, double px, double py) {
  double d = 1e9;
  for (const TrajectoryPoint& q : r.trajectory)
    d = std::min(d, std::hypot(q.x - px, q.y - py));
  return d;
}

// The largest segment speed among segments starting within `radius` of x0 on
// the x axis.
double MaxSpeedNear(const Result& r, double x0, double radius) {
  double v = 0.0;
  const auto& T = r.trajectory;
  for (size_t i = 0; i + 1 < T.size(); ++i) {
    if (std::abs(T[i].x - x0) > radius) continue;
    v = std::max(v, std::hypot(T[i + 1].x - T[i].x, T[i + 1].y - T[i].y) /
                        (T[i + 1].t - T[i].t));
  }
  return v;
}

// The band's total heading change, segment by segment (wrapped).
double TotalTurn(const Result& r) {
  double turn = 0.0;
  const auto& T = r.trajectory;
  for (size_t i = 0; i + 1 < T.size(); ++i)
    turn += NormalizeAngle(T[i + 1].theta - T[i].theta);
  return turn;
}

class CostOptions : public ::testing::TestWithParam<Method> {};

// A straight 4 m run past a point 0.3 m beside the line, inside
// min_obstacle_dist 0.5. Near the margin (e = 0.55 - d small) the penalty
// 0.5 (e / 0.5)^k pushes less the larger k, so classic TEB's band ends
// closer to the point with exponent 2 and closer still with 4. TEB-VS splits
// the clearance: its split rounds hold d >= min_obstacle_dist whatever the
// exponent (docs/design.md).
const char* kPastPoint = R"({
  "start": {"x": 0, "y": 0, "theta": 0},
  "goal": {"x": 4, "y": 0, "theta": 0},
  "robot": {},
  "obstacles": [{"type": "point", "position": [2, 0.3]}],
  "obstacle_options": {"min_obstacle_dist": 0.5, "inflation_dist": 0.5}})";

TEST(CostOptionsTeb, ObstacleCostExponentMovesTheBandAsPredicted) {
  Problem p = Parse(kPastPoint, Method::kTeb);
  const double linear = MinDistance(PlanOnce(p), 2, 0.3);
  p.config.optimization.obstacle_cost_exponent = 2.0;
  const double squared = MinDistance(PlanOnce(p), 2, 0.3);
  p.config.optimization.obstacle_cost_exponent = 4.0;
  const double quartic = MinDistance(PlanOnce(p), 2, 0.3);
  EXPECT_LT(squared, linear - 0.03) << linear << " " << squared;
  EXPECT_LT(quartic, squared - 0.01) << squared << " " << quartic;
}

TEST(CostOptionsTebVs, SplitClearanceHoldsWhateverTheExponent) {
  Problem p = Parse(kPastPoint, Method::kTebVs);
  for (double exponent : {1.0, 2.0, 4.0}) {
    p.config.optimization.obstacle_cost_exponent = exponent;
    EXPECT_GT(MinDistance(PlanOnce(p), 2, 0.3), 0.49) << exponent;
  }
}

// A straight 4 m run past a point 0.7 m beside the line (clear of
// min_obstacle_dist 0.5): with the velocity-obstacle term the speed limit
// there is 0.4 m/s * (0.7 - 0) / (1.5 - 0), and the band slows down near it.
const char* kBesidePoint = R"({
  "start": {"x": 0, "y": 0, "theta": 0},
  "goal": {"x": 4, "y": 0, "theta": 0},
  "robot": {},
  "obstacles": [{"type": "point", "position": [2, 0.7]}],
  "obstacle_options": {"min_obstacle_dist": 0.5,
                       "obstacle_proximity_upper_bound": 1.5}})";

TEST_P(CostOptions, VelocityObstacleRatioSlowsTheBandNearAnObstacle) {
  Problem p = Parse(kBesidePoint, GetParam());
  const Result off = PlanOnce(p);
  p.config.optimization.weight_velocity_obstacle_ratio = 10.0;
  const Result on = PlanOnce(p);
  const double v_off = MaxSpeedNear(off, 2.0, 0.3);
  const double v_on = MaxSpeedNear(on, 2.0, 0.3);
  EXPECT_GT(v_off, 0.33);
  EXPECT_LT(v_on, 0.26) << v_off << " " << v_on;  // limit 0.19 m/s, soft
  EXPECT_GT(on.duration, off.duration + 0.5);
  // Far from the obstacle the limit is the robot's.
  EXPECT_GT(MaxSpeedNear(on, 0.8, 0.3), 0.3);
}

// A turn by 168 degrees over 0.3 m: the band turns left, the short way, and
// its first segments start turning at once. With right preferred the first
// three segments (teb_local_planner's EdgePreferRotDir acts on those only)
// turn left much less; left preferred, about as much. Within one plan the
// band does not flip sides: the initial band sets them, and
// teb_local_planner's oscillation recovery holds the preference over many
// cycles.
const char* kTurnAround = R"({
  "start": {"x": 0, "y": 0, "theta": 0},
  "goal": {"x": 0.3, "y": 0, "theta": 2.94},
  "robot": {},
  "optimization": {"weight_prefer_rotdir": 500}})";

// The heading change over the band's first three segments.
double FirstTurn(const Result& r) {
  double turn = 0.0;
  for (size_t i = 0; i < 3 && i + 1 < r.trajectory.size(); ++i)
    turn += NormalizeAngle(r.trajectory[i + 1].theta - r.trajectory[i].theta);
  return turn;
}

TEST_P(CostOptions, PreferRotDirHoldsTheFirstSegmentsToThePreferredSide) {
  Problem p = Parse(kTurnAround, GetParam());
  const Result none = PlanOnce(p);
  p.config.optimization.prefer_rotdir = RotDir::kRight;
  const Result right = PlanOnce(p);
  p.config.optimization.prefer_rotdir = RotDir::kLeft;
  const Result left = PlanOnce(p);
  EXPECT_GT(FirstTurn(none), 0.02);
  EXPECT_LT(FirstTurn(right), 0.6 * FirstTurn(none))
      << FirstTurn(none) << " " << FirstTurn(right);
  EXPECT_GT(FirstTurn(left), 0.8 * FirstTurn(none));
  // The whole band still turns the short way, to the goal.
  EXPECT_NEAR(TotalTurn(right), 2.94, 0.05);
  EXPECT_GT(right.stats.cost.count("prefer_rotdir"), 0u);
  EXPECT_EQ(none.stats.cost.count("prefer_rotdir"), 0u);
}

// A quarter circle at the speed limit: by the chord the segments may be
// longer than by the arc, so with exact_arc_length the band takes longer.
const char* kQuarterTurn = R"({
  "start": {"x": 0, "y": 0, "theta": 0},
  "goal": {"x": 1, "y": 1, "theta": 1.5707963},
  "robot": {"max_vel_theta": 3.0, "acc_lim_theta": 5.0},
  "trajectory": {"dt_ref": 0.6, "dt_hysteresis": 0.2}})";

TEST_P(CostOptions, ExactArcLengthCountsTheArc) {
  Problem p = Parse(kQuarterTurn, GetParam());
  const Result chord = PlanOnce(p);
  p.config.trajectory.exact_arc_length = true;
  const Result arc = PlanOnce(p);
  EXPECT_GT(arc.duration, chord.duration + 0.005)
      << chord.duration << " " << arc.duration;
}

// prevent_look_ahead_poses_near_goal: the command looks at most to pose
// n - 1 - that (teb_local_planner's getVelocityCommand).
TEST(Command, PreventLookAheadPosesNearGoal) {
  PlannerConfig c;
  c.robot.max_vel_x = 1.0;
  c.trajectory.dt_ref = 1.0;
  c.trajectory.control_look_ahead_poses = 4;
  Band b;
  b.poses() = {Pose2(0, 0, 0), Pose2(0.1, 0, 0), Pose2(0.2, 0, 0),
               Pose2(0.5, 0, 0), Pose2(0.8, 0, 0)};
  b.dts() = {0.5, 0.5, 0.5, 0.5};
  EXPECT_NEAR(ExtractCommand(b, c).v, 0.8 / 2.0, 1e-12);  // towards pose 4
  c.trajectory.prevent_look_ahead_poses_near_goal = 2;
  EXPECT_NEAR(ExtractCommand(b, c).v, 0.2 / 1.0, 1e-12);  // towards pose 2
  c.trajectory.prevent_look_ahead_poses_near_goal = 10;
  EXPECT_NEAR(ExtractCommand(b, c).v, 0.1 / 0.5, 1e-12);  // at least pose 1
}

// feasibility_check_lookahead_distance: a band driven straight through a
// circle 0.4-0.8 m ahead (obstacle weights 0) collides within its first 10
// poses, but not within 0.3 m of the start.
TEST(FeasibilityCheck, LookaheadDistanceBoundsTheCheckedRegion) {
  Problem p = Parse(R"({
    "start": {"x": 0, "y": 0, "theta": 0},
    "goal": {"x": 2, "y": 0, "theta": 0},
    "robot": {},
    "obstacles": [{"type": "circle", "center": [0.6, 0], "radius": 0.2}],
    "trajectory": {"feasibility_check_no_poses": 10, "detour_search": false},
    "optimization": {"weight_obstacle": 0, "weight_inflation": 0}})",
                    Method::kTeb);
  const Result all = PlanOnce(p);
  EXPECT_EQ(all.status, PlanStatus::kInfeasible);
  EXPECT_EQ(all.message,
            "the first poses of the band collide (feasibility check)");
  p.config.trajectory.feasibility_check_lookahead_distance = 0.3;
  const Result near = PlanOnce(p);
  EXPECT_EQ(near.status, PlanStatus::kInfeasible);  // collides all the same
  EXPECT_EQ(near.message, "the band collides with an obstacle");
}

INSTANTIATE_TEST_SUITE_P(Methods, CostOptions,
                         ::testing::Values(Method::kTeb, Method::kTebVs));

}  // namespace
}  // namespace tebvs
