// The parameter table. Defaults are not repeated here: they live in the option
// structs (core/options.h) and are read from a default-constructed
// PlannerConfig.
#include "core/parameters.h"

#include <cmath>

namespace tebvs {
namespace {

constexpr double kBig = kParameterMagnitudeLimit;

#define TEBVS_DOUBLE(SECTION, MEMBER, NAME, MIN, MAX, MIN_EXCL, DOC)    \
  ParamInfo {                                                           \
    NAME, #SECTION, ParamType::kDouble, MIN, MAX, MIN_EXCL, DOC,        \
        [](PlannerConfig& c) -> double* { return &c.MEMBER; }, nullptr, \
        nullptr                                                         \
  }
#define TEBVS_INT(SECTION, MEMBER, NAME, MIN, MAX, DOC)             \
  ParamInfo {                                                       \
    NAME, #SECTION, ParamType::kInt, MIN, MAX, false, DOC, nullptr, \
        [](PlannerConfig& c) -> int* { return &c.MEMBER; }, nullptr \
  }
#define TEBVS_BOOL(SECTION, MEMBER, NAME, DOC)                            \
  ParamInfo {                                                             \
    NAME, #SECTION, ParamType::kBool, 0, 1, false, DOC, nullptr, nullptr, \
        [](PlannerConfig& c) -> bool* { return &c.MEMBER; }               \
  }
// Positive (> 0) and non-negative (>= 0) doubles are most of the table.
// Positive and non-negative options are bounded too: no meaningful setting is
// above 1e9 in any unit, and a larger one only overflows later arithmetic.
#define TEBVS_POS(SECTION, FIELD, DOC) \
  TEBVS_DOUBLE(SECTION, SECTION.FIELD, #FIELD, 0.0, kBig, true, DOC)
#define TEBVS_NONNEG(SECTION, FIELD, DOC) \
  TEBVS_DOUBLE(SECTION, SECTION.FIELD, #FIELD, 0.0, kBig, false, DOC)
#define TEBVS_WEIGHT(FIELD, DOC) TEBVS_NONNEG(optimization, FIELD, DOC)

std::vector<ParamInfo> MakeTable() {
  return {
      TEBVS_POS(robot, max_vel_x, "Maximum forward velocity [m/s]"),
      TEBVS_NONNEG(robot, max_vel_x_backwards,
                   "Maximum backward velocity, a magnitude [m/s]"),
      TEBVS_NONNEG(robot, max_vel_y,
                   "Maximum lateral velocity, omni robots [m/s]"),
      TEBVS_NONNEG(
          robot, max_vel_trans,
          "Maximum translational speed, omni robots; 0 means max_vel_x [m/s]"),
      TEBVS_POS(robot, max_vel_theta, "Maximum angular velocity [rad/s]"),
      TEBVS_POS(robot, acc_lim_x, "Maximum linear acceleration [m/s^2]"),
      TEBVS_POS(robot, acc_lim_y,
                "Maximum lateral acceleration, omni robots [m/s^2]"),
      TEBVS_POS(robot, acc_lim_theta, "Maximum angular acceleration [rad/s^2]"),
      TEBVS_NONNEG(robot, min_turning_radius,
                   "Minimum turning radius, car-like robots [m]"),
      TEBVS_POS(
          robot, wheelbase,
          "Distance between axles, car-like robots (steering command) [m]"),

      TEBVS_BOOL(trajectory, trajectory.teb_autosize, "teb_autosize",
                 "Resize the band between outer rounds"),
      TEBVS_POS(trajectory, dt_ref, "Desired time resolution of the band [s]"),
      TEBVS_POS(trajectory, dt_hysteresis,
                "Hysteresis of the resize, must be < dt_ref [s]"),
      TEBVS_INT(trajectory, trajectory.min_samples, "min_samples", 2, 10000,
                "Fewest poses in the band"),
      TEBVS_INT(trajectory, trajectory.max_samples, "max_samples", 2, 10000,
                "Most poses in the band"),
      TEBVS_POS(trajectory, dt_min, "Lower bound of every time interval [s]"),
      TEBVS_BOOL(
          trajectory, trajectory.allow_init_with_backwards_motion,
          "allow_init_with_backwards_motion",
          "Initialize driving backwards when the goal is behind the start"),
      TEBVS_BOOL(trajectory, trajectory.via_points_ordered,
                 "via_points_ordered",
                 "Attach via-points to poses in their given order"),
      TEBVS_NONNEG(
          trajectory, force_reinit_new_goal_dist,
          "Re-initialize the band if the goal moved farther than this [m]"),
      TEBVS_NONNEG(
          trajectory, force_reinit_new_goal_angular,
          "Re-initialize the band if the goal turned more than this [rad]"),
      TEBVS_INT(trajectory, trajectory.control_look_ahead_poses,
                "control_look_ahead_poses", 1, 10000,
                "Pose index the velocity command is extracted towards"),
      TEBVS_INT(trajectory, trajectory.feasibility_check_no_poses,
                "feasibility_check_no_poses", 0, 10000,
                "Poses checked for collision after each plan"),
      TEBVS_BOOL(trajectory, trajectory.detour_search, "detour_search",
                 "Start a fresh band whose straight line is blocked along a "
                 "grid A* path around the obstacles"),
      TEBVS_DOUBLE(trajectory, trajectory.detour_resolution,
                   "detour_resolution", 1e-3, 10.0, false,
                   "Grid cell of the detour search [m]"),
      TEBVS_DOUBLE(
          trajectory, trajectory.detour_margin, "detour_margin", 0.0, 1000.0,
          false,
          "Window of the detour search: the leg's box plus this plus a "
          "quarter of the leg [m]"),

      TEBVS_NONNEG(obstacles, min_obstacle_dist,
                   "Desired clearance to obstacles [m]"),
      TEBVS_NONNEG(obstacles, inflation_dist,
                   "Buffer zone around obstacles with a small penalty [m]"),
      TEBVS_NONNEG(obstacles, dynamic_obstacle_inflation_dist,
                   "Buffer zone around moving obstacles [m]"),
      TEBVS_BOOL(obstacles, obstacles.include_dynamic_obstacles,
                 "include_dynamic_obstacles",
                 "Predict moving obstacles along the band"),
      TEBVS_INT(obstacles, obstacles.dynamic_obstacle_extra_rounds,
                "dynamic_obstacle_extra_rounds", 0, 1000,
                "Rounds added while the band's time stamps drift more than "
                "dt_hysteresis from the moving obstacles' prediction"),
      TEBVS_NONNEG(obstacles, obstacle_association_force_inclusion_factor,
                   "Obstacles within factor * min_obstacle_dist always count"),
      TEBVS_NONNEG(obstacles, obstacle_association_cutoff_factor,
                   "Obstacles beyond factor * min_obstacle_dist are ignored"),
      TEBVS_BOOL(obstacles, obstacles.unknown_is_occupied,
                 "unknown_is_occupied",
                 "Treat unknown map cells (-1) as occupied"),

      TEBVS_INT(optimization, optimization.no_inner_iterations,
                "no_inner_iterations", 1, 1000,
                "Solver iterations per outer round"),
      TEBVS_INT(optimization, optimization.no_outer_iterations,
                "no_outer_iterations", 1, 1000, "Rounds of {resize, solve}"),
      TEBVS_NONNEG(
          optimization, penalty_epsilon,
          "Safety margin pulling each bound inside, must be < max_vel_x"),
      TEBVS_WEIGHT(weight_max_vel_x, "Weight of the linear velocity limit"),
      TEBVS_WEIGHT(weight_max_vel_y,
                   "Weight of the lateral velocity limit (omni)"),
      TEBVS_WEIGHT(weight_max_vel_theta,
                   "Weight of the angular velocity limit"),
      TEBVS_WEIGHT(weight_acc_lim_x, "Weight of the linear acceleration limit"),
      TEBVS_WEIGHT(weight_acc_lim_y,
                   "Weight of the lateral acceleration limit (omni)"),
      TEBVS_WEIGHT(weight_acc_lim_theta,
                   "Weight of the angular acceleration limit"),
      TEBVS_WEIGHT(weight_kinematics_nh,
                   "Weight of the non-holonomic kinematics"),
      TEBVS_WEIGHT(weight_kinematics_forward_drive,
                   "Weight against backwards motion"),
      TEBVS_WEIGHT(weight_kinematics_turning_radius,
                   "Weight of the minimum turning radius (car-like)"),
      TEBVS_WEIGHT(weight_optimaltime,
                   "Weight of time optimality (sum of dt^2)"),
      TEBVS_WEIGHT(weight_shortest_path, "Weight of the path length"),
      TEBVS_WEIGHT(weight_obstacle, "Weight of the obstacle clearance"),
      TEBVS_WEIGHT(weight_inflation, "Weight of the inflation buffer"),
      TEBVS_WEIGHT(weight_dynamic_obstacle,
                   "Weight of moving-obstacle clearance"),
      TEBVS_WEIGHT(weight_dynamic_obstacle_inflation,
                   "Weight of the moving-obstacle inflation buffer"),
      TEBVS_WEIGHT(weight_viapoint, "Weight of the via-point attraction"),
      TEBVS_DOUBLE(optimization, optimization.weight_adapt_factor,
                   "weight_adapt_factor", 1.0, kBig, false,
                   "Obstacle weights are multiplied by this each outer round"),
      TEBVS_NONNEG(optimization, max_solve_time,
                   "Time budget of one plan; 0 means unlimited [s]"),

      TEBVS_POS(admm, rho, "ADMM penalty parameter of split inequalities"),
      TEBVS_POS(admm, gamma, "ADMM penalty parameter of split equalities"),
      TEBVS_INT(admm, admm.max_iterations, "max_iterations", 1, 100000,
                "ADMM iteration limit"),
      TEBVS_INT(admm, admm.max_extra_iterations, "max_extra_iterations", 0,
                100000,
                "ADMM iterations added after max_iterations while the primal "
                "residual is above primal_tolerance"),
      TEBVS_POS(admm, primal_tolerance, "ADMM primal residual tolerance"),
      TEBVS_POS(admm, dual_tolerance, "ADMM dual residual tolerance"),
      TEBVS_BOOL(admm, admm.adaptive_rho, "adaptive_rho",
                 "Balance rho between primal and dual residuals"),
      TEBVS_BOOL(
          admm, admm.joint_slack, "joint_slack",
          "Minimize the slacks with x in the x-step (method of multipliers)"),
      TEBVS_BOOL(admm, admm.classic_start, "classic_start",
                 "A fresh band's first round (with moving obstacles: rounds "
                 "until its stamps settle) is solved classic, then split"),
      TEBVS_BOOL(admm, admm.rho_growth, "rho_growth",
                 "Double rho while the primal residual falls too slowly"),
      TEBVS_DOUBLE(admm, admm.max_rho_factor, "max_rho_factor", 1.0, kBig,
                   false, "rho_growth stops at this multiple of rho"),
      TEBVS_INT(admm, admm.x_step_iterations, "x_step_iterations", 0, 1000,
                "Solver iterations per ADMM x-step; 0: no_inner_iterations"),
      TEBVS_BOOL(admm, admm.warm_rho_growth, "warm_rho_growth",
                 "Warm plans without moving obstacles restart rho and grow it "
                 "too (off: rho fixed, prices carried)"),
      TEBVS_INT(admm, admm.warm_max_iterations, "warm_max_iterations", 0, 1000,
                "ADMM iterations of a warm plan without moving obstacles; 0: "
                "max_iterations"),
      TEBVS_INT(admm, admm.warm_x_step_iterations, "warm_x_step_iterations", 0,
                1000,
                "Solver iterations per x-step of a warm plan without moving "
                "obstacles; 0: x_step_iterations"),

      TEBVS_POS(dwa, sim_time, "DWA: rollout horizon of each sample [s]"),
      TEBVS_POS(dwa, sim_granularity,
                "DWA: distance between checked rollout points [m]"),
      TEBVS_INT(dwa, dwa.vx_samples, "vx_samples", 1, 1000,
                "DWA: samples of the linear velocity"),
      TEBVS_INT(dwa, dwa.vy_samples, "vy_samples", 1, 1000,
                "DWA: samples of the lateral velocity (omni)"),
      TEBVS_INT(dwa, dwa.vth_samples, "vth_samples", 1, 1000,
                "DWA: samples of the angular velocity"),
      TEBVS_NONNEG(dwa, path_distance_bias,
                   "DWA: weight of the distance to the global path"),
      TEBVS_NONNEG(dwa, goal_distance_bias,
                   "DWA: weight of the distance to the local goal"),
      TEBVS_NONNEG(dwa, occdist_scale,
                   "DWA: weight of the obstacle cost (0 to 252)"),
      TEBVS_NONNEG(dwa, forward_point_distance,
                   "DWA: point ahead of the rollout end scored for alignment "
                   "[m]"),
      TEBVS_POS(dwa, angular_sim_granularity,
                "DWA: heading change between checked rollout points [rad]"),
      TEBVS_NONNEG(dwa, stop_time_buffer,
                   "DWA: a rollout must stay free this much longer [s]"),
      TEBVS_NONNEG(dwa, cost_scaling_factor,
                   "DWA: obstacle cost 252 exp(-factor * clearance) [1/m]"),
      TEBVS_NONNEG(dwa, footprint_padding,
                   "DWA: rollouts closer than this to an obstacle collide [m]"),

      TEBVS_POS(simulation, control_period,
                "Simulation: one planning cycle [s]"),
      TEBVS_POS(simulation, max_time,
                "Simulation: a run times out after this [s]"),
      TEBVS_POS(simulation, xy_goal_tolerance,
                "Simulation: goal reached within this distance [m]"),
      TEBVS_POS(simulation, yaw_goal_tolerance,
                "Simulation: ... and this heading error [rad]"),
      TEBVS_POS(simulation, lookahead,
                "Simulation: local goal this far along global_path [m]"),
      TEBVS_DOUBLE(noise, simulation.v_std, "v_std", 0.0, 10.0, false,
                   "Simulation: noise std of the executed velocity [m/s]"),
      TEBVS_DOUBLE(noise, simulation.omega_std, "omega_std", 0.0, 10.0, false,
                   "Simulation: noise std of the executed angular velocity "
                   "[rad/s]"),
      TEBVS_DOUBLE(noise, simulation.pose_std, "pose_std", 0.0, 10.0, false,
                   "Simulation: noise std of the pose the planner sees (x, "
                   "y [m] and heading [rad])"),
      TEBVS_NONNEG(simulation, actuator_time_constant,
                   "Simulation: first-order lag of the executed velocity [s]"),
      TEBVS_POS(simulation, phase_radius,
                "Simulation: commands turning tighter than this radius are "
                "the rotation phase [m]"),
      TEBVS_BOOL(simulation, simulation.stop_on_collision, "stop_on_collision",
                 "Simulation: end a run at its first collision"),
  };
}

#undef TEBVS_WEIGHT
#undef TEBVS_NONNEG
#undef TEBVS_POS
#undef TEBVS_BOOL
#undef TEBVS_INT
#undef TEBVS_DOUBLE

}  // namespace

std::string ParamInfo::Path() const {
  // The obstacles section is called obstacle_options in the problem file.
  // The noise parameters sit in the simulation section's "noise" object.
  const std::string sec = section;
  const std::string s = sec == "obstacles" ? "obstacle_options"
                        : sec == "noise"   ? "simulation/noise"
                                           : sec;
  return "/" + s + "/" + name;
}

std::string ParamInfo::RangeText() const {
  if (type == ParamType::kBool) return "true or false";
  std::string lo, hi;
  if (std::isfinite(min))
    lo = (min_exclusive ? "> " : ">= ") + FormatNumber(min);
  // The sanity bound of options without a natural one is not shown as a
  // range (docs/formats.md, "Limits", names it).
  if (std::isfinite(max) && max < kParameterMagnitudeLimit)
    hi = "<= " + FormatNumber(max);
  if (lo.empty() && hi.empty()) return "any number";
  if (lo.empty()) return hi;
  if (hi.empty()) return lo;
  return lo + " and " + hi;
}

double ParamInfo::Get(const PlannerConfig& config) const {
  auto& c = const_cast<PlannerConfig&>(config);  // the accessors only read here
  switch (type) {
    case ParamType::kDouble:
      return *double_field(c);
    case ParamType::kInt:
      return *int_field(c);
    case ParamType::kBool:
      return *bool_field(c) ? 1.0 : 0.0;
  }
  return 0.0;
}

const std::vector<ParamInfo>& Parameters() {
  static const std::vector<ParamInfo> table =
      MakeTable();  // immutable after init
  return table;
}

const ParamInfo* FindParameter(std::string_view name) {
  for (const ParamInfo& p : Parameters()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

const ParamInfo* FindParameter(std::string_view section,
                               std::string_view name) {
  for (const ParamInfo& p : Parameters()) {
    if (section == p.section && name == p.name) return &p;
  }
  return nullptr;
}

namespace {
Status CheckValue(const ParamInfo& param, double value,
                  const std::string& where) {
  if (param.type == ParamType::kBool) return Status::Ok();
  const bool below =
      param.min_exclusive ? !(value > param.min) : !(value >= param.min);
  if (!std::isfinite(value) || below || value > param.max ||
      (param.type == ParamType::kInt && value != std::floor(value))) {
    const char* what = param.type == ParamType::kInt ? "an integer " : "";
    if (std::isfinite(value) && !below && value > param.max &&
        param.max >= kParameterMagnitudeLimit)
      return InvalidArgumentError(
          where + ": must be at most " + FormatNumber(param.max) +
          " (the bound of options without a natural one, docs/formats.md), "
          "got " +
          FormatNumber(value));
    return InvalidArgumentError(where + ": must be " + what +
                                param.RangeText() + ", got " +
                                FormatNumber(value));
  }
  return Status::Ok();
}
}  // namespace

Status SetParameter(const ParamInfo& param, double value,
                    const std::string& where, PlannerConfig* config) {
  Status s = CheckValue(param, value, where);
  if (!s.ok()) return s;
  switch (param.type) {
    case ParamType::kDouble:
      *param.double_field(*config) = value;
      break;
    case ParamType::kInt:
      *param.int_field(*config) = static_cast<int>(value);
      break;
    case ParamType::kBool:
      *param.bool_field(*config) = value != 0.0;
      break;
  }
  return Status::Ok();
}

Status CheckParameter(const ParamInfo& param, const PlannerConfig& config) {
  return CheckValue(param, param.Get(config), param.Path());
}

}  // namespace tebvs
