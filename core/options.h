// Option structs of the planner, with teb_local_planner's parameter names and
// defaults held in the structs themselves. Every numeric field is declared once
// more in the parameter registry (core/parameters.h) with its range and doc;
// ValidateConfig() checks ranges and the cross-field rules and names the
// offending field by its JSON path.
#ifndef TEBVS_CORE_OPTIONS_H_
#define TEBVS_CORE_OPTIONS_H_

#include <string>
#include <vector>

#include "tebvs/core/se2.h"
#include "tebvs/core/status.h"

namespace tebvs {

enum class Kinematics { kDiffDrive, kCarLike, kOmni };
const char* KinematicsName(Kinematics k);

// The robot's outline in its own frame (plain geometry; collision/ turns it
// into shapes).
struct FootprintSpec {
  enum class Type { kPoint, kCircle, kTwoCircles, kLine, kPolygon };
  Type type = Type::kPoint;
  double radius = 0.0;        // circle
  double front_offset = 0.0;  // two_circles: centres on the x axis
  double front_radius = 0.0;
  double rear_offset = 0.0;
  double rear_radius = 0.0;
  Vec2 line_start;  // line
  Vec2 line_end;
  std::vector<Vec2> vertices;  // polygon, robot frame
};
const char* FootprintTypeName(FootprintSpec::Type t);

struct RobotOptions {
  Kinematics kinematics = Kinematics::kDiffDrive;
  FootprintSpec footprint;
  double max_vel_x = 0.4;  // forward velocity limit [m/s]
  double max_vel_x_backwards =
      0.2;                 // backward velocity limit [m/s] (a magnitude)
  double max_vel_y = 0.0;  // lateral velocity limit [m/s], omni robots only
  double max_vel_trans =
      0.0;  // translational speed limit [m/s], omni; 0: max_vel_x
  double max_vel_theta = 0.3;       // angular velocity limit [rad/s]
  double acc_lim_x = 0.5;           // forward acceleration limit [m/s^2]
  double acc_lim_y = 0.5;           // lateral acceleration limit [m/s^2], omni
  double acc_lim_theta = 0.5;       // angular acceleration limit [rad/s^2]
  double min_turning_radius = 0.0;  // car-like robots [m]
  double wheelbase =
      1.0;  // car-like robots [m], for the steering angle command
};

struct TrajectoryOptions {
  bool teb_autosize = true;  // resize the band between outer rounds
  double dt_ref = 0.3;       // desired time resolution of the band [s]
  double dt_hysteresis =
      0.1;                // resize when dt leaves [dt_ref - h, dt_ref + h] [s]
  int min_samples = 3;    // fewest poses in the band
  int max_samples = 500;  // most poses in the band
  double dt_min = 0.01;   // every interval stays >= dt_min > 0 [s] (tebvs)
  bool allow_init_with_backwards_motion =
      false;  // initialize backwards if goal is behind
  bool via_points_ordered =
      false;  // attach via-points in their order along the band
  double force_reinit_new_goal_dist =
      1.0;  // re-initialize if the goal moved farther [m]
  double force_reinit_new_goal_angular = 0.5 * kPi;  // ... or turned more [rad]
  int control_look_ahead_poses = 1;  // pose the command is extracted towards
  int feasibility_check_no_poses =
      5;  // poses checked for collisions after the solve
  // A fresh band whose straight line, or a leg of its initial_path or
  // via-points, is blocked by a static obstacle starts along a grid A* path
  // around it (tebvs; teb/detour.h).
  bool detour_search = true;
  double detour_resolution = 0.05;  // grid cell of that search [m]
  // Its window: the leg's box plus this plus a quarter of the leg [m].
  double detour_margin = 2.0;
};

struct ObstacleOptions {
  double min_obstacle_dist = 0.5;  // desired clearance [m]
  double inflation_dist = 0.6;     // buffer zone with a small penalty [m]
  double dynamic_obstacle_inflation_dist =
      0.6;  // same for moving obstacles [m]
  bool include_dynamic_obstacles =
      true;  // predict moving obstacles along the band
  // Rounds added after the last one while the band's time stamps have drifted
  // more than dt_hysteresis from those the moving obstacles were predicted at
  // (tebvs; docs/design.md, "Moving obstacles").
  int dynamic_obstacle_extra_rounds = 4;
  double obstacle_association_force_inclusion_factor = 1.5;
  double obstacle_association_cutoff_factor = 5.0;
  bool unknown_is_occupied = false;  // map cells with value -1
};

struct OptimizationOptions {
  int no_inner_iterations = 5;    // solver iterations per outer round
  int no_outer_iterations = 4;    // rounds of {resize, solve}
  double penalty_epsilon = 0.05;  // safety margin that pulls each bound inside
  double weight_max_vel_x = 2.0;
  double weight_max_vel_y = 2.0;
  double weight_max_vel_theta = 1.0;
  double weight_acc_lim_x = 1.0;
  double weight_acc_lim_y = 1.0;
  double weight_acc_lim_theta = 1.0;
  double weight_kinematics_nh = 1000.0;
  double weight_kinematics_forward_drive = 1.0;
  double weight_kinematics_turning_radius = 1.0;
  double weight_optimaltime = 1.0;
  double weight_shortest_path = 0.0;
  double weight_obstacle = 50.0;
  double weight_inflation = 0.1;
  double weight_dynamic_obstacle = 50.0;
  double weight_dynamic_obstacle_inflation = 0.1;
  double weight_viapoint = 1.0;
  double weight_adapt_factor =
      2.0;  // obstacle weights grow by this factor each round
  double max_solve_time = 0.0;  // time budget of one plan [s]; 0: unlimited
};

struct AdmmOptions {
  double rho = 10.0;  // penalty parameter of split inequalities
  // Penalty parameter of split equalities. 2000 starts the kinematics equality
  // where classic TEB's penalty (weight_kinematics_nh 1000, r = sqrt(2 w) c)
  // is (at gamma 10 it started 200x weaker and ended 100x worse); 4000 met the
  // tolerances in fewer iterations (car_like_turn 35 -> 28, obstacles 29 -> 25,
  // none more) with the same closed-loop results (docs/design.md).
  double gamma = 4000.0;
  int max_iterations = 20;  // 30 met the limits no better (README, Status)
  // Iterations added after max_iterations while the primal residual is above
  // primal_tolerance: the limits are met to the user's tolerance where 20
  // iterations do not (car_like_turn, obstacles), without 40 everywhere.
  int max_extra_iterations = 20;
  double primal_tolerance = 1e-4;
  double dual_tolerance = 1e-4;
  // Residual balancing. Off by default: on the paper's manoeuvre it lowered rho
  // from 10 to 2.5 (the dual residual is dominated by slacks that track
  // inactive constraints) and left a velocity excess of 6.2e-3 m/s after 100
  // iterations against 3.9e-3 with rho fixed.
  bool adaptive_rho = false;
  // The method of multipliers' penalty growth: rho (and gamma) double after an
  // iteration whose primal residual is above primal_tolerance and did not fall
  // to a quarter of the previous one, up to max_rho_factor times the initial
  // rho.
  // Measured in the README (Status).
  bool rho_growth = true;
  double max_rho_factor = 1e3;  // rho_growth stops at rho * max_rho_factor
  // Levenberg-Marquardt iterations of one x-step; 0: no_inner_iterations. One
  // iteration per x-step (an inexact ADMM), with the trust region carried from
  // x-step to x-step, met the limits to 2e-5 at 1.1-2.0x classic TEB's time;
  // five met them no better at 4-5x (README, Status).
  int x_step_iterations = 1;
  // Warm-started plans of a scene without moving obstacles (the closed-loop
  // case): without warm_rho_growth they keep rho and gamma at their initial
  // values and carry the multipliers eta, zeta (scaled to the initial rho
  // after a ramped plan, unchanged after a fixed-rho one) with the slacks,
  // instead of restarting the rho ramp every cycle; they run
  // warm_max_iterations ADMM iterations (0: max_iterations; no extra ones) of
  // warm_x_step_iterations Levenberg-Marquardt iterations each (0:
  // x_step_iterations). Measured in closed loop (docs/design.md, "In closed
  // loop"): paper experiment 22.5 -> 16.6 s to the goal (TEB 16.9), BARN 17.2
  // -> 11.5 s (TEB 11.6). With moving obstacles every prediction moves the
  // constraints, the carried prices are stale, and the ramp stays (fixed rho
  // left 82 of 1200 plans of crossing_scenario infeasible, against 4).
  bool warm_rho_growth = false;
  int warm_max_iterations = 12;
  int warm_x_step_iterations = 3;
  // x-step with each slack held fixed (the paper's alternating ADMM) or
  // minimized jointly with x (r = sqrt(rho) max(0, g + eta / rho), the method
  // of multipliers); the updates after the x-step are the same. Measured in the
  // README (Status).
  bool joint_slack = false;
  // A plan that starts a fresh band solves its first round classic (every
  // family a penalty; with moving obstacles, every round until its time stamps
  // settle) and splits from the band it leaves, in at least one round. From
  // the initial
  // band, hard constraints let examples/obstacles.json cross its segment
  // obstacle and car_like_turn stall 0.22 m inside its turning radius
  // (docs/design.md).
  bool classic_start = true;
  std::string preset;  // "" or "paper" (split velocity only)
  std::vector<std::string>
      split;  // families to split; empty with no preset: all
};

// The DWA baseline of `tebvs simulate` (sim/dwa.h), with ROS
// dwa_local_planner's parameter names and defaults. Path and goal distances are
// metres (ROS: costmap cells times the resolution, the same thing).
struct DwaOptions {
  double sim_time = 1.7;                 // rollout horizon of each sample [s]
  double sim_granularity = 0.025;        // step between checked points [m]
  double angular_sim_granularity = 0.1;  // ... or heading change [rad]
  int vx_samples = 3;                    // samples of v in the dynamic window
  int vy_samples = 10;                   // samples of vy (omni robots)
  int vth_samples = 20;                  // samples of omega
  double path_distance_bias = 32.0;      // weight of the distance to the path
  double goal_distance_bias = 24.0;      // weight of the distance to the goal
  double occdist_scale = 0.01;           // weight of the obstacle cost (0..252)
  double forward_point_distance = 0.325;  // point ahead scored for alignment
  double stop_time_buffer = 0.2;  // a rollout must stay free this long more [s]
  double cost_scaling_factor = 10.0;  // obstacle cost 252 exp(-f d) [1/m]
  // A rollout is rejected where the footprint comes closer than this to an
  // obstacle (costmap_2d's footprint_padding): the rollout is at constant
  // velocity, the robot ramps up to it.
  double footprint_padding = 0.01;
};

// The closed-loop simulation of a scenario (sim/simulator.h).
struct SimulationOptions {
  double control_period = 0.1;      // one planning cycle [s]
  double max_time = 120.0;          // a run ends (timeout) after this [s]
  double xy_goal_tolerance = 0.1;   // goal reached within this distance [m]
  double yaw_goal_tolerance = 0.1;  // ... and this heading error [rad]
  double lookahead = 3.0;           // local goal this far along global_path [m]
  double v_std = 0.0;      // noise on the executed linear velocity [m/s]
  double omega_std = 0.0;  // noise on the executed angular velocity [rad/s]
  double pose_std = 0.0;   // noise on the pose the planner sees [m, rad]
  double actuator_time_constant = 0.0;  // first-order lag of v, omega [s]
  // A command is in the rotation phase when its turning radius |v / omega| is
  // below this (the robot turns more than it drives), else in the linear
  // phase: the paper's Table I is computed per phase (docs/simulation.md).
  double phase_radius = 0.5;
  bool stop_on_collision = true;  // end a run at its first collision
};

enum class Method { kTeb, kTebVs };
const char* MethodName(Method m);

// Everything that tunes a plan: one struct per section of the problem file.
struct PlannerConfig {
  RobotOptions robot;
  TrajectoryOptions trajectory;
  ObstacleOptions obstacles;
  OptimizationOptions optimization;
  AdmmOptions admm;
  DwaOptions dwa;
  SimulationOptions simulation;  // read from scenarios only
};

// Ranges of every registered parameter, then the cross-field rules:
// dt_hysteresis < dt_ref, dt_min < dt_ref - dt_hysteresis, penalty_epsilon <
// max_vel_x, min_samples <= max_samples, car_like needs min_turning_radius > 0,
// omni needs max_vel_y > 0, footprint geometry not degenerate. The message
// names the field by its JSON path.
Status ValidateConfig(const PlannerConfig& config);

// Formats a number for messages and help: shortest of %.10g.
std::string FormatNumber(double value);

}  // namespace tebvs

#endif  // TEBVS_CORE_OPTIONS_H_
