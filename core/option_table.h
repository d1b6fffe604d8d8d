// The options, each declared once: one row per option gives its struct field
// and default (core/options.h), and its registry row: name, JSON section,
// type, range and doc, from which the JSON reader, ValidateConfig(), the
// program's flags, `tebvs params` and docs/parameters.md are made
// (core/parameters.h). Why X-macro lists and not a generator or a constexpr
// table: docs/design.md, "Options declared once".
//
//   X(member, section, type, name, default, min, max, min_exclusive, doc)
//
// `member` is the PlannerConfig struct the field lives in, `section` the
// registry section (its JSON object; the noise options sit in "noise" inside
// the simulation). Ranges: [min, max], min excluded when min_exclusive; for
// bools [0, 1]. kParameterMagnitudeLimit bounds options without a natural
// upper bound. Why a default is what it is: the comments beside the rows.
//
// The options whose value is a name or a list of names are rows of
// TEBVS_CHOICE_OPTIONS below (core/parameters.h, ChoiceInfo):
//
//   X(name, path, kind, flag, field, values, noun, doc)
//
// `name` is the row's flat name and, with `flag` true, its command-line flag;
// `path` its JSON path; `kind` One (a string) or List (an array of strings, a
// comma-separated flag); `field` where the value lives in a Problem `p` (an
// enum, a std::string or a std::vector<std::string>); `values` the allowed
// names, from the list beside the enum; `noun` what one value is called in
// messages ("a constraint family"), or nullptr to list the quoted names. The
// defaults are the fields' own (core/options.h, core/problem.h).
#ifndef TEBVS_CORE_OPTION_TABLE_H_
#define TEBVS_CORE_OPTION_TABLE_H_

namespace tebvs {
// The upper bound of options that have no natural one (weights, times,
// distances): a sanity limit, not a range to sample from.
inline constexpr double kParameterMagnitudeLimit = 1e9;
}  // namespace tebvs

#define TEBVS_ROBOT_OPTIONS(X)                                                 \
  X(robot, robot, double, max_vel_x, 0.4, 0.0, kParameterMagnitudeLimit, true, \
    "Maximum forward velocity [m/s]")                                          \
  X(robot, robot, double, max_vel_x_backwards, 0.2, 0.0,                       \
    kParameterMagnitudeLimit, false,                                           \
    "Maximum backward velocity, a magnitude [m/s]")                            \
  X(robot, robot, double, max_vel_y, 0.0, 0.0, kParameterMagnitudeLimit,       \
    false, "Maximum lateral velocity, omni robots [m/s]")                      \
  X(robot, robot, double, max_vel_trans, 0.0, 0.0, kParameterMagnitudeLimit,   \
    false,                                                                     \
    "Maximum translational speed, omni robots; 0 means max_vel_x [m/s]")       \
  X(robot, robot, double, max_vel_theta, 0.3, 0.0, kParameterMagnitudeLimit,   \
    true, "Maximum angular velocity [rad/s]")                                  \
  X(robot, robot, double, acc_lim_x, 0.5, 0.0, kParameterMagnitudeLimit, true, \
    "Maximum linear acceleration [m/s^2]")                                     \
  X(robot, robot, double, acc_lim_y, 0.5, 0.0, kParameterMagnitudeLimit, true, \
    "Maximum lateral acceleration, omni robots [m/s^2]")                       \
  X(robot, robot, double, acc_lim_theta, 0.5, 0.0, kParameterMagnitudeLimit,   \
    true, "Maximum angular acceleration [rad/s^2]")                            \
  X(robot, robot, double, min_turning_radius, 0.0, 0.0,                        \
    kParameterMagnitudeLimit, false,                                           \
    "Minimum turning radius, car-like robots [m]")                             \
  X(robot, robot, double, wheelbase, 1.0, 0.0, kParameterMagnitudeLimit, true, \
    "Distance between axles, car-like robots (steering command) [m]")          \
  X(robot, robot, bool, use_proportional_saturation, false, 0, 1, false,       \
    "Scale v and omega by the same factor when one of them saturates")

#define TEBVS_TRAJECTORY_OPTIONS(X)                                            \
  X(trajectory, trajectory, bool, teb_autosize, true, 0, 1, false,             \
    "Resize the band between outer rounds")                                    \
  X(trajectory, trajectory, double, dt_ref, 0.3, 0.0,                          \
    kParameterMagnitudeLimit, true, "Desired time resolution of the band [s]") \
  X(trajectory, trajectory, double, dt_hysteresis, 0.1, 0.0,                   \
    kParameterMagnitudeLimit, true,                                            \
    "Hysteresis of the resize, must be < dt_ref [s]")                          \
  X(trajectory, trajectory, int, min_samples, 3, 2, 10000, false,              \
    "Fewest poses in the band")                                                \
  X(trajectory, trajectory, int, max_samples, 500, 2, 10000, false,            \
    "Most poses in the band")                                                  \
  X(trajectory, trajectory, double, dt_min, 0.01, 0.0,                         \
    kParameterMagnitudeLimit, true, "Lower bound of every time interval [s]")  \
  X(trajectory, trajectory, bool, allow_init_with_backwards_motion, false, 0,  \
    1, false,                                                                  \
    "Initialize driving backwards when the goal is behind the start")          \
  X(trajectory, trajectory, bool, via_points_ordered, false, 0, 1, false,      \
    "Attach via-points to poses in their given order")                         \
  X(trajectory, trajectory, bool, free_goal_vel, false, 0, 1, false,           \
    "Leave the velocity at the goal free (no acceleration term to goal.v)")    \
  X(trajectory, trajectory, bool, exact_arc_length, false, 0, 1, false,        \
    "Velocity and acceleration terms use the arc length of each segment, not " \
    "its chord (diff-drive, car-like)")                                        \
  X(trajectory, trajectory, double, force_reinit_new_goal_dist, 1.0, 0.0,      \
    kParameterMagnitudeLimit, false,                                           \
    "Re-initialize the band if the goal moved farther than this [m]")          \
  X(trajectory, trajectory, double, force_reinit_new_goal_angular, 0.5 * kPi,  \
    0.0, kParameterMagnitudeLimit, false,                                      \
    "Re-initialize the band if the goal turned more than this [rad]")          \
  X(trajectory, trajectory, int, control_look_ahead_poses, 1, 1, 10000, false, \
    "Pose index the velocity command is extracted towards")                    \
  X(trajectory, trajectory, int, prevent_look_ahead_poses_near_goal, 0, 0,     \
    10000, false,                                                              \
    "The command's look-ahead pose stays this many poses before the goal")     \
  X(trajectory, trajectory, int, feasibility_check_no_poses, 5, 0, 10000,      \
    false, "Poses checked for collision after each plan")                      \
  X(trajectory, trajectory, double, feasibility_check_lookahead_distance,      \
    -1.0, -1.0, kParameterMagnitudeLimit, false,                               \
    "The feasibility check also stops at the first pose farther than this "    \
    "from the start; <= 0: no bound [m]")                                      \
  /* A fresh band whose straight line, or a leg of its initial_path or via- */ \
  /* points, is blocked by a static obstacle starts along a grid A* path */    \
  /* around it (tebvs; teb/detour.h). */                                       \
  X(trajectory, trajectory, bool, detour_search, true, 0, 1, false,            \
    "Start a fresh band whose straight line is blocked along a grid A* path "  \
    "around the obstacles")                                                    \
  X(trajectory, trajectory, double, detour_resolution, 0.05, 1e-3, 10.0,       \
    false, "Grid cell of the detour search [m]")                               \
  /* Its window: the leg's box plus this plus a quarter of the leg [m]. */     \
  X(trajectory, trajectory, double, detour_margin, 2.0, 0.0, 1000.0, false,    \
    "Window of the detour search: the leg's box plus this plus a quarter of "  \
    "the leg [m]")                                                             \
  /* Closed loop (tebvs simulate, PlanSupervisor in teb/recovery.h): how */    \
  /* the global path ahead becomes a cycle's problem, teb_local_planner's. */  \
  X(trajectory, trajectory, double, global_plan_viapoint_sep, -0.1,            \
    -kParameterMagnitudeLimit, kParameterMagnitudeLimit, false,                \
    "Closed loop: a via-point every this along the global path ahead; <= 0 "   \
    "none [m]")                                                                \
  X(trajectory, trajectory, double, global_plan_prune_distance, 1.0, 0.0,      \
    kParameterMagnitudeLimit, false,                                           \
    "Closed loop: the global path is pruned this far behind the robot [m]")    \
  X(trajectory, trajectory, bool, global_plan_overwrite_orientation, true, 0,  \
    1, false,                                                                  \
    "Closed loop: a local goal's heading from the global path's direction "    \
    "over the next metre (false: the direction of its segment)")

#define TEBVS_OBSTACLE_OPTIONS(X)                                              \
  X(obstacles, obstacles, double, min_obstacle_dist, 0.5, 0.0,                 \
    kParameterMagnitudeLimit, false, "Desired clearance to obstacles [m]")     \
  X(obstacles, obstacles, double, inflation_dist, 0.6, 0.0,                    \
    kParameterMagnitudeLimit, false,                                           \
    "Buffer zone around obstacles with a small penalty [m]")                   \
  X(obstacles, obstacles, double, dynamic_obstacle_inflation_dist, 0.6, 0.0,   \
    kParameterMagnitudeLimit, false,                                           \
    "Buffer zone around moving obstacles [m]")                                 \
  X(obstacles, obstacles, bool, include_dynamic_obstacles, true, 0, 1, false,  \
    "Predict moving obstacles along the band")                                 \
  /* Rounds added after the last one while the band's time stamps have */      \
  /* drifted more than dt_hysteresis from those the moving obstacles were */   \
  /* predicted at (tebvs; docs/design.md, "Moving obstacles"). */              \
  X(obstacles, obstacles, int, dynamic_obstacle_extra_rounds, 4, 0, 1000,      \
    false,                                                                     \
    "Rounds added while the band's time stamps drift more than dt_hysteresis " \
    "from the moving obstacles' prediction")                                   \
  X(obstacles, obstacles, bool, legacy_obstacle_association, false, 0, 1,      \
    false,                                                                     \
    "Associate each static obstacle with its nearest pose and neighbours "     \
    "(obstacle_poses_affected) instead of each pose with its relevant "        \
    "obstacles")                                                               \
  X(obstacles, obstacles, int, obstacle_poses_affected, 25, 0, 10000, false,   \
    "Legacy association: poses around the nearest one an obstacle acts on")    \
  /* tebvs: the obstacle terms act at the poses, so a band may pass a point */ \
  /* between two poses closer than min_obstacle_dist (docs/design.md, */       \
  /* "Clearance between poses"). */                                            \
  X(obstacles, obstacles, bool, segment_clearance, false, 0, 1, false,         \
    "Also keep min_obstacle_dist between poses from static points and "        \
    "circles associated with either end of a segment")                         \
  X(obstacles, obstacles, double, obstacle_association_force_inclusion_factor, \
    1.5, 0.0, kParameterMagnitudeLimit, false,                                 \
    "Obstacles within factor * min_obstacle_dist always count")                \
  X(obstacles, obstacles, double, obstacle_association_cutoff_factor, 5.0,     \
    0.0, kParameterMagnitudeLimit, false,                                      \
    "Obstacles beyond factor * min_obstacle_dist are ignored")                 \
  X(obstacles, obstacles, bool, unknown_is_occupied, false, 0, 1, false,       \
    "Treat unknown map cells (-1) as occupied")                                \
  X(obstacles, obstacles, double, obstacle_proximity_ratio_max_vel, 1.0, 0.0,  \
    kParameterMagnitudeLimit, false,                                           \
    "Velocity-obstacle term: share of max_vel_x and max_vel_theta allowed "    \
    "beyond obstacle_proximity_upper_bound")                                   \
  X(obstacles, obstacles, double, obstacle_proximity_lower_bound, 0.0, 0.0,    \
    kParameterMagnitudeLimit, false,                                           \
    "Velocity-obstacle term: clearance at which the limits are 0 [m]")         \
  X(obstacles, obstacles, double, obstacle_proximity_upper_bound, 0.5, 0.0,    \
    kParameterMagnitudeLimit, false,                                           \
    "Velocity-obstacle term: clearance from which the limits are whole [m]")

#define TEBVS_OPTIMIZATION_OPTIONS(X)                                          \
  X(optimization, optimization, int, no_inner_iterations, 5, 1, 1000, false,   \
    "Solver iterations per outer round")                                       \
  X(optimization, optimization, int, no_outer_iterations, 4, 1, 1000, false,   \
    "Rounds of {resize, solve}")                                               \
  X(optimization, optimization, double, penalty_epsilon, 0.05, 0.0,            \
    kParameterMagnitudeLimit, false,                                           \
    "Safety margin pulling each bound inside, must be < max_vel_x")            \
  X(optimization, optimization, double, weight_max_vel_x, 2.0, 0.0,            \
    kParameterMagnitudeLimit, false, "Weight of the linear velocity limit")    \
  X(optimization, optimization, double, weight_max_vel_y, 2.0, 0.0,            \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of the lateral velocity limit (omni)")                             \
  X(optimization, optimization, double, weight_max_vel_theta, 1.0, 0.0,        \
    kParameterMagnitudeLimit, false, "Weight of the angular velocity limit")   \
  X(optimization, optimization, double, weight_acc_lim_x, 1.0, 0.0,            \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of the linear acceleration limit")                                 \
  X(optimization, optimization, double, weight_acc_lim_y, 1.0, 0.0,            \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of the lateral acceleration limit (omni)")                         \
  X(optimization, optimization, double, weight_acc_lim_theta, 1.0, 0.0,        \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of the angular acceleration limit")                                \
  X(optimization, optimization, double, weight_kinematics_nh, 1000.0, 0.0,     \
    kParameterMagnitudeLimit, false, "Weight of the non-holonomic kinematics") \
  X(optimization, optimization, double, weight_kinematics_forward_drive, 1.0,  \
    0.0, kParameterMagnitudeLimit, false, "Weight against backwards motion")   \
  X(optimization, optimization, double, weight_kinematics_turning_radius, 1.0, \
    0.0, kParameterMagnitudeLimit, false,                                      \
    "Weight of the minimum turning radius (car-like)")                         \
  X(optimization, optimization, double, weight_optimaltime, 1.0, 0.0,          \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of time optimality (sum of dt^2)")                                 \
  X(optimization, optimization, double, weight_shortest_path, 0.0, 0.0,        \
    kParameterMagnitudeLimit, false, "Weight of the path length")              \
  X(optimization, optimization, double, weight_obstacle, 50.0, 0.0,            \
    kParameterMagnitudeLimit, false, "Weight of the obstacle clearance")       \
  X(optimization, optimization, double, weight_inflation, 0.1, 0.0,            \
    kParameterMagnitudeLimit, false, "Weight of the inflation buffer")         \
  X(optimization, optimization, double, weight_dynamic_obstacle, 50.0, 0.0,    \
    kParameterMagnitudeLimit, false, "Weight of moving-obstacle clearance")    \
  X(optimization, optimization, double, weight_dynamic_obstacle_inflation,     \
    0.1, 0.0, kParameterMagnitudeLimit, false,                                 \
    "Weight of the moving-obstacle inflation buffer")                          \
  X(optimization, optimization, double, weight_viapoint, 1.0, 0.0,             \
    kParameterMagnitudeLimit, false, "Weight of the via-point attraction")     \
  X(optimization, optimization, double, weight_velocity_obstacle_ratio, 0.0,   \
    0.0, kParameterMagnitudeLimit, false,                                      \
    "Weight of the velocity limits shrinking near static obstacles (0: off)")  \
  X(optimization, optimization, double, weight_prefer_rotdir, 50.0, 0.0,       \
    kParameterMagnitudeLimit, false,                                           \
    "Weight of the preferred turning direction (with prefer_rotdir)")          \
  X(optimization, optimization, double, obstacle_cost_exponent, 1.0, 0.01,     \
    100.0, false, "Exponent of the obstacle clearance penalty (1: linear)")    \
  X(optimization, optimization, double, weight_adapt_factor, 2.0, 1.0,         \
    kParameterMagnitudeLimit, false,                                           \
    "Obstacle weights are multiplied by this each outer round")                \
  X(optimization, optimization, double, max_solve_time, 0.0, 0.0,              \
    kParameterMagnitudeLimit, false,                                           \
    "Time budget of one plan; 0 means unlimited [s]")

// Planning in distinctive topologies (homotopy/class_planner.h):
// teb_local_planner's HomotopyClassPlanner parameters (its "hcp" group) with
// its names and defaults, except enable_homotopy_class_planning (false here:
// one band unless asked) and the rows marked tebvs's own.
#define TEBVS_HOMOTOPY_OPTIONS(X)                                              \
  X(homotopy, homotopy, bool, enable_homotopy_class_planning, false, 0, 1,     \
    false,                                                                     \
    "Plan one band per homotopy class and drive the best (tebvs default "      \
    "false; teb_local_planner true)")                                          \
  X(homotopy, homotopy, bool, enable_multithreading, true, 0, 1, false,        \
    "Optimize the classes' bands in parallel threads")                         \
  /* tebvs's own: teb_local_planner starts one thread per band. */             \
  X(homotopy, homotopy, int, homotopy_threads, 0, 0, 256, false,               \
    "Threads of the parallel bands; 0: one per band")                          \
  X(homotopy, homotopy, bool, simple_exploration, false, 0, 1, false,          \
    "Explore with left/right keypoints around the obstacles (false: a "        \
    "sampled roadmap)")                                                        \
  X(homotopy, homotopy, int, max_number_classes, 5, 1, 100, false,             \
    "Most bands (homotopy classes) planned at once")                           \
  X(homotopy, homotopy, int, max_number_plans_in_current_class, 1, 1, 100,     \
    false,                                                                     \
    "Most bands kept in the class of the band driven (more than 1: extra "     \
    "bands there, from other starts, against its local minima)")               \
  X(homotopy, homotopy, double, selection_cost_hysteresis, 1.0, 0.0,           \
    kParameterMagnitudeLimit, false,                                           \
    "A new class is chosen only if its cost < the current's times this")       \
  X(homotopy, homotopy, double, selection_prefer_initial_plan, 0.95, 0.0, 1.0, \
    false, "Cost factor of the class of the initial plan (global path)")       \
  X(homotopy, homotopy, double, selection_obst_cost_scale, 100.0, 0.0,         \
    kParameterMagnitudeLimit, false,                                           \
    "Extra scale of the obstacle costs when choosing the best band")           \
  X(homotopy, homotopy, double, selection_viapoint_cost_scale, 1.0, 0.0,       \
    kParameterMagnitudeLimit, false,                                           \
    "Extra scale of the via-point cost when choosing the best band")           \
  X(homotopy, homotopy, bool, selection_alternative_time_cost, false, 0, 1,    \
    false, "Choose with the band's duration in place of its time cost")        \
  X(homotopy, homotopy, double, selection_dropping_probability, 0.0, 0.0, 1.0, \
    false,                                                                     \
    "Probability of dropping each band but the best every plan (seeded)")      \
  X(homotopy, homotopy, double, switching_blocking_period, 0.0, 0.0,           \
    kParameterMagnitudeLimit, false,                                           \
    "Time after a class switch during which no other switch is made [s]")      \
  X(homotopy, homotopy, int, roadmap_graph_no_samples, 15, 1, 1000, false,     \
    "Samples of the roadmap between start and goal")                           \
  X(homotopy, homotopy, double, roadmap_graph_area_width, 6.0, 0.0,            \
    kParameterMagnitudeLimit, true,                                            \
    "Width of the roadmap's sampling rectangle [m]")                           \
  X(homotopy, homotopy, double, roadmap_graph_area_length_scale, 1.0, 0.0,     \
    kParameterMagnitudeLimit, true,                                            \
    "Length of the sampling rectangle over the start-goal distance")           \
  /* tebvs's own: the roadmap's samples are drawn from this seed and the */    \
  /* plan count, so a run is repeatable. */                                    \
  X(homotopy, homotopy, int, roadmap_graph_seed, 0, 0, 2147483647, false,      \
    "Seed of the roadmap samples")                                             \
  X(homotopy, homotopy, double, h_signature_prescaler, 1.0, 0.1, 1.0, true,    \
    "Scale of the H-signature's obstacle values, in (0.1, 1]")                 \
  X(homotopy, homotopy, double, h_signature_threshold, 0.1, 0.0,               \
    kParameterMagnitudeLimit, true,                                            \
    "Two H-signatures are equal when both parts differ by less than this")     \
  X(homotopy, homotopy, double, obstacle_keypoint_offset, 0.1, 0.0,            \
    kParameterMagnitudeLimit, false,                                           \
    "Keypoints this far beside each obstacle (simple_exploration) [m]")        \
  X(homotopy, homotopy, double, obstacle_heading_threshold, 0.45, 0.0, 1.0,    \
    false,                                                                     \
    "Least normalized dot product of an edge with the start-goal direction")   \
  X(homotopy, homotopy, bool, viapoints_all_candidates, true, 0, 1, false,     \
    "Via-points for every band (false: only the initial plan's class)")        \
  X(homotopy, homotopy, bool, delete_detours_backwards, true, 0, 1, false,     \
    "Drop bands that start off backwards relative to the best")                \
  X(homotopy, homotopy, double, detours_orientation_tolerance,                 \
    1.5707963267948966, 0.0, 3.141592653589793, false,                         \
    "A band whose start heading differs from the best's by more is a detour "  \
    "[rad]")                                                                   \
  X(homotopy, homotopy, double, length_start_orientation_vector, 0.4, 0.0,     \
    kParameterMagnitudeLimit, true,                                            \
    "Length of the vector that measures a band's start heading [m]")           \
  X(homotopy, homotopy, double, max_ratio_detours_duration_best_duration, 3.0, \
    0.0, kParameterMagnitudeLimit, true,                                       \
    "Bands longer than this times the best's duration are dropped")

#define TEBVS_ADMM_OPTIONS(X)                                                  \
  X(admm, admm, double, rho, 10.0, 0.0, kParameterMagnitudeLimit, true,        \
    "ADMM penalty parameter of split inequalities")                            \
  /* Penalty parameter of split equalities. 2000 starts the kinematics */      \
  /* equality where classic TEB's penalty (weight_kinematics_nh 1000, r = */   \
  /* sqrt(2 w) c) is (at gamma 10 it started 200x weaker and ended 100x */     \
  /* worse); 4000 met the tolerances in fewer iterations (car_like_turn 35 */  \
  /* -> 28, obstacles 29 -> 25, none more) with the same closed-loop */        \
  /* results (docs/design.md). */                                              \
  X(admm, admm, double, gamma, 4000.0, 0.0, kParameterMagnitudeLimit, true,    \
    "ADMM penalty parameter of split equalities")                              \
  X(admm, admm, int, max_iterations, 20, 1, 100000, false,                     \
    "ADMM iteration limit")                                                    \
  /* Iterations added after max_iterations while the primal residual is */     \
  /* above primal_tolerance: the limits are met to the user's tolerance */     \
  /* where 20 iterations do not (car_like_turn, obstacles), without 40 */      \
  /* everywhere. */                                                            \
  X(admm, admm, int, max_extra_iterations, 20, 0, 100000, false,               \
    "ADMM iterations added after max_iterations while the primal residual is " \
    "above primal_tolerance")                                                  \
  /* What a cold plan's extra iterations wait for: the limits (the largest */  \
  /* excess max(g, 0), |c| within primal_tolerance), or (off) the primal */    \
  /* residual |g + v|, which stays up while a satisfied limit's too high */    \
  /* price drains. On: cold reference_B 38 -> 20 ADMM iterations, but BARN */  \
  /* 0.07 s slower with 6 failed plans against 3 (docs/design.md, "Extra */    \
  /* iterations that wait for the limits"). */                                 \
  X(admm, admm, bool, extra_iterations_on_excess, false, 0, 1, false,          \
    "A cold plan's extra iterations run while a split limit is exceeded by "   \
    "more than primal_tolerance (off: while the primal residual is above it)") \
  /* A cold plan's last round ends at the first iteration (at least the */     \
  /* round's second) whose primal test passes and whose objective moved by */  \
  /* less than this relative amount: the dual test never passes */             \
  /* (docs/design.md, "Why the status stays iteration_limit"), and the */      \
  /* rest of max_iterations polishes a feasible band. Measured: single */      \
  /* plans 1.48x classic TEB's instructions instead of 1.68x, but BARN's */    \
  /* min clearance 0.031 -> 0.008 m, failed plans 3 -> 5 (docs/design.md, */   \
  /* "Where a cold plan's extra work goes"). */                                \
  X(admm, admm, double, cold_primal_stop, 0.0, 0.0, 1.0, false,                \
    "A cold plan's last round stops once the primal test passes and the "      \
    "objective changed by less than this (relative) in that iteration; 0: "    \
    "never")                                                                   \
  X(admm, admm, double, primal_tolerance, 1e-4, 0.0, kParameterMagnitudeLimit, \
    true, "ADMM primal residual tolerance")                                    \
  X(admm, admm, double, dual_tolerance, 1e-4, 0.0, kParameterMagnitudeLimit,   \
    true, "ADMM dual residual tolerance")                                      \
  X(admm, admm, double, primal_relative_tolerance, 0.0, 0.0,                   \
    kParameterMagnitudeLimit, false,                                           \
    "Relative part of the primal tolerance: times max(|g|, |v|, |c|)")         \
  X(admm, admm, double, dual_relative_tolerance, 1e-3, 0.0,                    \
    kParameterMagnitudeLimit, false,                                           \
    "Relative part of the dual tolerance: times max(|grad F|, |J^T eta|, "     \
    "|J^T zeta|)")                                                             \
  X(admm, admm, double, over_relaxation, 1.0, 0.0, 1.99, true,                 \
    "Over-relaxation alpha of the v- and multiplier steps (1: none)")          \
  X(admm, admm, bool, repredict_moving_obstacles, true, 0, 1, false,           \
    "Moving obstacles are predicted at the band's stamps after every ADMM "    \
    "x-step (off: once per round, as classic TEB)")                            \
  /* Off by default: the carried slacks hold the band to the last plan's */    \
  /* shape (the x-step's proximal pull); refreshed, the paper experiment */    \
  /* took 20.6 s to the goal instead of 16.7 with |dv| 0.077 m/s instead */    \
  /* of 0.008 (docs/design.md, "In closed loop"). */                           \
  X(admm, admm, bool, refresh_slacks, false, 0, 1, false,                      \
    "A (re)built problem's carried slacks get a v-step on the new band "       \
    "before the first x-step (off: carried as they were)")                     \
  X(admm, admm, bool, check_stationarity, true, 0, 1, false,                   \
    "Also require |grad_x L(x, eta, zeta)| within the dual tolerance (the "    \
    "x-steps are inexact)")                                                    \
  /* OSQP's residual balancing on the normalised residuals; it replaces */     \
  /* rho_growth. Off by default: the normalised dual residual stays near 1 */  \
  /* whatever rho is, so it drove rho from 10 to 0.01 on paper_case and */     \
  /* obstacles, whose primal residual then rose to 0.3-3 (docs/design.md). */  \
  X(admm, admm, bool, adaptive_rho, false, 0, 1, false,                        \
    "OSQP's rho rule on the normalised residuals (replaces rho_growth)")       \
  X(admm, admm, int, rho_update_interval, 5, 1, 1000, false,                   \
    "adaptive_rho changes rho at most every this many ADMM iterations")        \
  /* x-step with each slack held fixed (the paper's alternating ADMM) or */    \
  /* minimized jointly with x (r = sqrt(rho) max(0, g + eta / rho), the */     \
  /* method of multipliers); the updates after the x-step are the same. */     \
  /* Measured in the README (Status). */                                       \
  X(admm, admm, bool, joint_slack, false, 0, 1, false,                         \
    "Minimize the slacks with x in the x-step (method of multipliers)")        \
  /* A plan that starts a fresh band solves its first round classic (every */  \
  /* family a penalty; with moving obstacles, every round until its time */    \
  /* stamps settle) and splits from the band it leaves, in at least one */     \
  /* round. From the initial band, hard constraints let */                     \
  /* examples/obstacles.json cross its segment obstacle and car_like_turn */   \
  /* stall 0.22 m inside its turning radius (docs/design.md). */               \
  X(admm, admm, bool, classic_start, true, 0, 1, false,                        \
    "A fresh band's first round (with moving obstacles: rounds until its "     \
    "stamps settle) is solved classic, then split")                            \
  /* The method of multipliers' penalty growth: rho (and gamma) double */      \
  /* after an iteration whose primal residual is above primal_tolerance and */ \
  /* did not fall to a quarter of the previous one, up to max_rho_factor */    \
  /* times the initial rho. Measured in the README (Status). */                \
  X(admm, admm, bool, rho_growth, true, 0, 1, false,                           \
    "Double rho while the primal residual falls too slowly")                   \
  X(admm, admm, double, max_rho_factor, 1e3, 1.0, kParameterMagnitudeLimit,    \
    false,                                                                     \
    "rho_growth stops at this multiple of rho; adaptive_rho stays within "     \
    "rho / this and rho * this")                                               \
  /* Levenberg-Marquardt iterations of one x-step; 0: no_inner_iterations. */  \
  /* One iteration per x-step (an inexact ADMM), with the trust region */      \
  /* carried from x-step to x-step, met the limits to 2e-5 at 1.1-2.0x */      \
  /* classic TEB's time; five met them no better at 4-5x (README, Status). */  \
  X(admm, admm, int, x_step_iterations, 1, 0, 1000, false,                     \
    "Solver iterations per ADMM x-step; 0: no_inner_iterations")               \
  /* Warm-started plans of a scene without moving obstacles (the closed- */    \
  /* loop case): without warm_rho_growth they keep rho and gamma at their */   \
  /* initial values and carry the multipliers eta, zeta (scaled to the */      \
  /* initial rho after a ramped plan, unchanged after a fixed-rho one) with */ \
  /* the slacks, instead of restarting the rho ramp every cycle; they run */   \
  /* warm_max_iterations ADMM iterations (0: max_iterations; no extra ones) */ \
  /* of warm_x_step_iterations Levenberg-Marquardt iterations each (0: */      \
  /* x_step_iterations). Measured in closed loop (docs/design.md, "In */       \
  /* closed loop"): paper experiment 22.5 -> 16.6 s to the goal (TEB 16.9), */ \
  /* BARN 17.2 -> 11.5 s (TEB 11.6). With a moving obstacle near the band */   \
  /* (priced by the last plan, or within the inflation distances of */         \
  /* min_obstacle_dist) every prediction moves the constraints, the carried */ \
  /* prices are stale, and the ramp stays (fixed rho there left 82 of 1200 */  \
  /* plans of crossing_scenario infeasible, against 4). */                     \
  X(admm, admm, bool, warm_rho_growth, false, 0, 1, false,                     \
    "Warm plans without moving obstacles near the band restart rho and grow "  \
    "it too (off: rho fixed, prices carried)")                                 \
  X(admm, admm, int, warm_max_iterations, 12, 0, 1000, false,                  \
    "ADMM iterations of a fixed-rho warm plan; 0: max_iterations")             \
  X(admm, admm, int, warm_x_step_iterations, 3, 0, 1000, false,                \
    "Solver iterations per x-step of a fixed-rho warm plan; 0: "               \
    "x_step_iterations")                                                       \
  /* A fixed-rho warm plan starts at rho = max(rho, warm_rho_decay times */    \
  /* the rho the last plan ended at), gamma alike, and carries the */          \
  /* multipliers unscaled: the prices survive a ramped or escalated plan */    \
  /* and rho decays back to its initial value over the next cycles. 0: */      \
  /* every warm plan at the initial rho with the multipliers scaled to it. */  \
  /* Off: BARN 0.6-0.9 s slower at 0.1-0.5, the paper experiment 18.99 s at */ \
  /* 0.5 against 17.80 (docs/design.md, "How many a warm plan takes"). */      \
  X(admm, admm, double, warm_rho_decay, 0.0, 0.0, 1.0, false,                  \
    "Fixed-rho warm plan: start at max(rho, this times the last plan's rho) "  \
    "with the multipliers unscaled; 0: at rho, multipliers scaled")            \
  /* A fixed-rho warm plan whose split clearance is still more than this */    \
  /* inside min_obstacle_dist after warm_max_iterations goes on as a cold */   \
  /* plan does: rho growth and extra iterations (docs/design.md, "Warm */      \
  /* escalation"). 0: never. */                                                \
  X(admm, admm, double, warm_escalation_clearance, 5e-3, 0.0,                  \
    kParameterMagnitudeLimit, false,                                           \
    "A warm plan still this far inside min_obstacle_dist after "               \
    "warm_max_iterations continues with rho growth [m]; 0: never")             \
  /* A fixed-rho warm plan checks its split clearance for the escalation */    \
  /* already once this many ADMM iterations have run (in its last round), */   \
  /* so that a plan that will escalate does not first spend */                 \
  /* warm_max_iterations at the initial rho (docs/design.md, "Warm */          \
  /* escalation"). 0: only after warm_max_iterations. */                       \
  X(admm, admm, int, warm_escalation_iteration, 0, 0, 1000, false,             \
    "A warm plan still warm_escalation_clearance inside min_obstacle_dist "    \
    "after this many ADMM iterations escalates then; 0: after "                \
    "warm_max_iterations")                                                     \
  /* An escalating warm plan jumps to this times the rho the last escalated */ \
  /* plan of the band ended at (when that is higher), instead of doubling */   \
  /* from rho again: reference_B's repeated warm plans 34.4 -> 27.1 ADMM */    \
  /* iterations, BARN unchanged (docs/design.md, "Warm escalation"). 0: the */ \
  /* ramp from the plan's rho. */                                              \
  X(admm, admm, double, warm_escalation_rho_carry, 0.5, 0.0, 1.0, false,       \
    "An escalating warm plan jumps to this times the rho the last escalated "  \
    "plan ended at; 0: rho grows from its initial value")                      \
  /* Near the goal the carried prices of the motion limits are stale: the */   \
  /* final deceleration's active limits move along the few poses left every */ \
  /* cycle. Not while a moving obstacle is engaged or comes towards the */     \
  /* robot. Off: soft_kinematics_near_goal fixed the slow arrivals it was */   \
  /* built for (docs/design.md, "Prices near the goal"). */                    \
  X(admm, admm, bool, forget_prices_near_goal, false, 0, 1, false,             \
    "A warm plan starting within the braking distance max_vel_x^2 / "          \
    "(2 acc_lim_x) of its goal carries no prices of the motion limits, "       \
    "unless a moving obstacle is near or comes towards the robot")             \
  /* Near the goal a hard kinematics equality turns a few centimetres of */    \
  /* lateral offset (localization noise) into an S-curve the robot */          \
  /* overshoots and corrects for seconds; classic TEB's penalty slides. */     \
  /* Measured 0, 1, 2, 4 (docs/design.md, "Soft kinematics near the */         \
  /* goal"): paper experiment with odometry 18.84 -> 17.31 s at 2. */          \
  X(admm, admm, double, soft_kinematics_near_goal, 2.0, 0.0,                   \
    kParameterMagnitudeLimit, false,                                           \
    "A warm plan starting within this many braking distances max_vel_x^2 / "   \
    "(2 acc_lim_x) of its goal keeps the kinematics a penalty, as classic "    \
    "TEB (not while a moving obstacle is near or comes towards the robot, "    \
    "for a goal passed at speed, or with weight_kinematics_nh 0); 0: never")   \
  /* A warm plan whose returned band is more than this inside */               \
  /* min_obstacle_dist at its poses is planned again cold in the same call */  \
  /* (a fresh band, the classic start, the rho ramp). Off: measured worse */   \
  /* in closed loop (docs/design.md, "Warm escalation"). 0: never. */          \
  X(admm, admm, double, warm_fallback_clearance, 0.0, 0.0,                     \
    kParameterMagnitudeLimit, false,                                           \
    "A warm plan this far inside min_obstacle_dist at its poses is planned "   \
    "again from a fresh band [m]; 0: never")

#define TEBVS_DWA_OPTIONS(X)                                                   \
  X(dwa, dwa, double, sim_time, 1.7, 0.0, kParameterMagnitudeLimit, true,      \
    "DWA: rollout horizon of each sample [s]")                                 \
  X(dwa, dwa, double, sim_granularity, 0.025, 0.0, kParameterMagnitudeLimit,   \
    true, "DWA: distance between checked rollout points [m]")                  \
  X(dwa, dwa, int, vx_samples, 3, 1, 1000, false,                              \
    "DWA: samples of the linear velocity")                                     \
  X(dwa, dwa, int, vy_samples, 10, 1, 1000, false,                             \
    "DWA: samples of the lateral velocity (omni)")                             \
  X(dwa, dwa, int, vth_samples, 20, 1, 1000, false,                            \
    "DWA: samples of the angular velocity")                                    \
  X(dwa, dwa, double, path_distance_bias, 32.0, 0.0, kParameterMagnitudeLimit, \
    false, "DWA: weight of the distance to the global path")                   \
  X(dwa, dwa, double, goal_distance_bias, 24.0, 0.0, kParameterMagnitudeLimit, \
    false, "DWA: weight of the distance to the local goal")                    \
  X(dwa, dwa, double, occdist_scale, 0.01, 0.0, kParameterMagnitudeLimit,      \
    false, "DWA: weight of the obstacle cost (0 to 252)")                      \
  X(dwa, dwa, double, forward_point_distance, 0.325, 0.0,                      \
    kParameterMagnitudeLimit, false,                                           \
    "DWA: point ahead of the rollout end scored for alignment [m]")            \
  X(dwa, dwa, double, angular_sim_granularity, 0.1, 0.0,                       \
    kParameterMagnitudeLimit, true,                                            \
    "DWA: heading change between checked rollout points [rad]")                \
  X(dwa, dwa, double, stop_time_buffer, 0.2, 0.0, kParameterMagnitudeLimit,    \
    false, "DWA: a rollout must stay free this much longer [s]")               \
  X(dwa, dwa, double, cost_scaling_factor, 10.0, 0.0,                          \
    kParameterMagnitudeLimit, false,                                           \
    "DWA: obstacle cost 252 exp(-factor * clearance) [1/m]")                   \
  /* A rollout is rejected where the footprint comes closer than this to an */ \
  /* obstacle (costmap_2d's footprint_padding): the rollout is at constant */  \
  /* velocity, the robot ramps up to it. */                                    \
  X(dwa, dwa, double, footprint_padding, 0.01, 0.0, kParameterMagnitudeLimit,  \
    false, "DWA: rollouts closer than this to an obstacle collide [m]")

// teb_local_planner's recovery group: what its ROS plugin does around the
// planner each control cycle (PlanSupervisor, teb/recovery.h; tebvs simulate
// uses it for TEB and TEB-VS), and the divergence check of a plan. The rows
// marked tebvs are tebvs's own (docs/simulation.md, "Recovery").
#define TEBVS_RECOVERY_OPTIONS(X)                                              \
  X(recovery, recovery, bool, shrink_horizon_backup, true, 0, 1, false,        \
    "Closed loop: halve the local goal's distance after an infeasible plan")   \
  X(recovery, recovery, double, shrink_horizon_min_duration, 10.0, 0.0,        \
    kParameterMagnitudeLimit, false,                                           \
    "Closed loop: keep the shrunk horizon this long after the last "           \
    "infeasible plan [s]")                                                     \
  X(recovery, recovery, bool, oscillation_recovery, true, 0, 1, false,         \
    "Closed loop: detect oscillation and prefer one turning direction")        \
  X(recovery, recovery, double, oscillation_v_eps, 0.1, 0.0, 1.0, false,       \
    "Closed loop: oscillating below this mean |v| / max_vel_x")                \
  X(recovery, recovery, double, oscillation_omega_eps, 0.1, 0.0, 1.0, false,   \
    "Closed loop: ... and this mean |omega| / max_vel_theta")                  \
  X(recovery, recovery, double, oscillation_recovery_min_duration, 10.0, 0.0,  \
    kParameterMagnitudeLimit, false,                                           \
    "Closed loop: a turning direction is preferred at least this long [s]")    \
  /* tebvs: oscillating while the window is cut short by an obstacle, the */   \
  /* window's farthest clear point is the local goal, routed round it. */      \
  X(recovery, recovery, bool, oscillation_detour, true, 0, 1, false,           \
    "Closed loop: while oscillating in front of a blockage, plan to the "      \
    "window's farthest clear point along a detour round it")                   \
  X(recovery, recovery, double, oscillation_filter_duration, 10.0, 0.0,        \
    kParameterMagnitudeLimit, true,                                            \
    "Closed loop: the moving averages of v and omega span this [s]")           \
  X(recovery, recovery, bool, divergence_detection_enable, false, 0, 1, false, \
    "A plan whose final chi-squared exceeds the bound is diverged")            \
  X(recovery, recovery, double, divergence_detection_max_chi_squared, 10.0,    \
    0.0, kParameterMagnitudeLimit, true,                                       \
    "Bound of the plan's final chi-squared (sum of squared residuals)")        \
  /* tebvs: the local goal clear of obstacles (teb/recovery.h). */             \
  X(recovery, recovery, bool, clear_local_goal, true, 0, 1, false,             \
    "Closed loop: a local goal the footprint does not clear by "               \
    "min_obstacle_dist moves back to the farthest clear point of the "         \
    "window")                                                                  \
  /* tebvs: after this many infeasible plans in a row, a fresh band along */   \
  /* a detour that keeps min_obstacle_dist (0: never). */                      \
  X(recovery, recovery, int, fresh_band_after, 3, 0, 100000, false,            \
    "Closed loop: infeasible plans in a row before a fresh band along a "      \
    "clear detour (0: never)")                                                 \
  /* tebvs: after this many, back off (0: never). */                           \
  X(recovery, recovery, int, back_off_after, 20, 0, 100000, false,             \
    "Closed loop: infeasible plans in a row before backing off (0: never)")    \
  X(recovery, recovery, double, back_off_distance, 0.3, 0.0,                   \
    kParameterMagnitudeLimit, false,                                           \
    "Closed loop: how far a back-off reverses [m]")

#define TEBVS_SIMULATION_OPTIONS(X)                                            \
  X(simulation, simulation, double, control_period, 0.1, 0.0,                  \
    kParameterMagnitudeLimit, true, "Simulation: one planning cycle [s]")      \
  X(simulation, simulation, double, max_time, 120.0, 0.0,                      \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: a run times out after this [s]")                              \
  X(simulation, simulation, double, xy_goal_tolerance, 0.1, 0.0,               \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: goal reached within this distance [m]")                       \
  X(simulation, simulation, double, yaw_goal_tolerance, 0.1, 0.0,              \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: ... and this heading error [rad]")                            \
  X(simulation, simulation, double, lookahead, 3.0, 0.0,                       \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: local goal this far along global_path [m]")                   \
  X(simulation, simulation, double, trans_stopped_vel, 0.1, 0.0,               \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: the goal is reached only with |v| below this [m/s]")          \
  X(simulation, simulation, double, theta_stopped_vel, 0.1, 0.0,               \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: ... and |omega| below this (free_goal_vel: not needed) "      \
    "[rad/s]")                                                                 \
  X(simulation, simulation, bool, complete_global_plan, true, 0, 1, false,     \
    "Simulation: the goal is reached only once no via-point of the global "    \
    "path is left ahead (at most global_plan_viapoint_sep of it; off when "    \
    "that is not positive)")                                                   \
  X(simulation, noise, double, v_std, 0.0, 0.0, 10.0, false,                   \
    "Simulation: noise std of the executed velocity [m/s]")                    \
  X(simulation, noise, double, omega_std, 0.0, 0.0, 10.0, false,               \
    "Simulation: noise std of the executed angular velocity [rad/s]")          \
  X(simulation, noise, double, pose_std, 0.0, 0.0, 10.0, false,                \
    "Simulation: noise std of the pose the planner sees (x, y [m] and "        \
    "heading [rad])")                                                          \
  X(simulation, simulation, double, actuator_time_constant, 0.0, 0.0,          \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: first-order lag of the executed velocity [s]")                \
  /* A command is in the rotation phase when its turning radius |v / omega| */ \
  /* is below this (the robot turns more than it drives), else in the */       \
  /* linear phase: the paper's Table I is computed per phase */                \
  /* (docs/simulation.md). */                                                  \
  X(simulation, simulation, double, phase_radius, 0.5, 0.0,                    \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: commands turning tighter than this radius are the rotation "  \
    "phase [m]")                                                               \
  X(simulation, simulation, bool, stop_on_collision, true, 0, 1, false,        \
    "Simulation: end a run at its first collision")                            \
  /* Latency (docs/simulation.md, "Latency"): a command takes effect */        \
  /* command_latency s after its cycle started, plus latency_scale times */    \
  /* the plan's own wall time with measured_latency; until then the */         \
  /* previous command stays in effect. 0 and false: at once, as before. */     \
  X(simulation, simulation, double, command_latency, 0.0, 0.0,                 \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: fixed delay before a command takes effect [s]")               \
  X(simulation, simulation, bool, measured_latency, false, 0, 1, false,        \
    "Simulation: a command also waits for the plan's own wall time "           \
    "(times latency_scale)")                                                   \
  X(simulation, simulation, double, latency_scale, 1.0, 0.0, 1000.0, false,    \
    "Simulation: measured_latency counts this many times the plan's wall "     \
    "time (a slower computer)")                                                \
  /* The localization model (docs/simulation.md, "Localization"): false */     \
  /* keeps the white pose noise (pose_std) of before. */                       \
  X(simulation, noise, bool, odometry, false, 0, 1, false,                     \
    "Simulation: the planner sees an odometry-frame pose with correlated "     \
    "slip and low-rate map corrections (false: pose_std white noise)")         \
  /* Slip: first-order Gauss-Markov (Ornstein-Uhlenbeck) errors with */        \
  /* correlation time odom_slip_time, scaling odometry's increments. */        \
  X(simulation, noise, double, odom_slip_std, 0.02, 0.0, 1.0, false,           \
    "Simulation: std of odometry's relative error of the distance driven")     \
  X(simulation, noise, double, odom_yaw_slip_std, 0.05, 0.0, 1.0, false,       \
    "Simulation: std of odometry's relative error of the angle turned")        \
  X(simulation, noise, double, odom_yaw_bias_std, 0.005, 0.0, 10.0, false,     \
    "Simulation: std of odometry's heading drift rate [rad/s]")                \
  X(simulation, noise, double, odom_slip_time, 5.0, 0.0,                       \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: correlation time of odometry's slip errors [s]")              \
  /* AMCL-like: every 1 / localization_rate s the map->odom estimate is */     \
  /* reset to the truth plus N(0, localization_std) (x, y) and */              \
  /* N(0, localization_yaw_std); 0: never (the map frame is odom's start). */  \
  X(simulation, noise, double, localization_rate, 1.0, 0.0, 1000.0, false,     \
    "Simulation: map-frame corrections per second, odometry model [Hz]")       \
  X(simulation, noise, double, localization_std, 0.02, 0.0, 10.0, false,       \
    "Simulation: std of a map-frame correction's position error [m]")          \
  X(simulation, noise, double, localization_yaw_std, 0.01, 0.0, 10.0, false,   \
    "Simulation: std of a map-frame correction's heading error [rad]")         \
  /* Perception (docs/simulation.md, "Perception"): a 2D laser into a */       \
  /* rolling costmap instead of the exact obstacles. Defaults: a Hokuyo */     \
  /* UTM-30LX (270 deg, 0.1-30 m; 720 beams as on a Jackal) and */             \
  /* costmap_2d's / teb_local_planner's tutorial local costmap. */             \
  X(simulation, perception, bool, perception, false, 0, 1, false,              \
    "Simulation: planners see obstacles through the laser and the rolling "    \
    "costmap (false: the exact obstacle list)")                                \
  X(simulation, perception, double, laser_fov, 4.71238898038469, 0.0,          \
    6.283185307179586, true, "Simulation: laser field of view [rad]")          \
  X(simulation, perception, int, laser_beams, 720, 1, 100000, false,           \
    "Simulation: laser beams per scan, spread evenly over the field of view")  \
  X(simulation, perception, double, laser_range_min, 0.1, 0.0,                 \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: shorter laser returns are dropped [m]")                       \
  X(simulation, perception, double, laser_range_max, 30.0, 0.0,                \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: laser range; nothing closer: no return [m]")                  \
  X(simulation, perception, double, laser_range_std, 0.01, 0.0, 10.0, false,   \
    "Simulation: noise std of a laser range [m]")                              \
  X(simulation, perception, double, laser_rate, 10.0, 0.0,                     \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: scans per second, taken at control cycles (at most one per "  \
    "cycle) [Hz]")                                                             \
  X(simulation, perception, double, costmap_size, 6.0, 0.0,                    \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: side of the rolling local costmap around the robot [m]")      \
  X(simulation, perception, double, costmap_resolution, 0.05, 0.0,             \
    kParameterMagnitudeLimit, true, "Simulation: costmap cell size [m]")       \
  X(simulation, perception, double, costmap_inflation, 0.3, 0.0,               \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: costmap inflation radius around lethal cells [m]")            \
  X(simulation, perception, double, obstacle_range, 2.5, 0.0,                  \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: laser returns closer than this mark the costmap [m]")         \
  X(simulation, perception, double, raytrace_range, 3.0, 0.0,                  \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: each beam clears the costmap up to this far [m]")             \
  X(simulation, perception, bool, costmap_static_map, true, 0, 1, false,       \
    "Simulation: the scenario's map is the costmap's static layer")            \
  X(simulation, perception, double, costmap_obstacles_behind_robot_dist, 1.5,  \
    0.0, kParameterMagnitudeLimit, false,                                      \
    "Simulation: costmap cells further behind the robot are not obstacles "    \
    "for TEB [m]")                                                             \
  X(simulation, perception, bool, extract_obstacles, false, 0, 1, false,       \
    "Simulation: TEB gets lines and convex polygons extracted from the "       \
    "costmap (false: every occupied cell as a point)")                         \
  X(simulation, perception, double, extract_cluster_extent, 1.0, 0.0,          \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: extraction splits clusters of cells larger than this [m]")    \
  X(simulation, perception, bool, track_obstacles, false, 0, 1, false,         \
    "Simulation: TEB gets tracked moving obstacles with their velocity "       \
    "instead of their cells")                                                  \
  X(simulation, perception, double, tracker_gap, 0.15, 0.0,                    \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: tracker: consecutive returns further apart start a new "      \
    "segment [m]")                                                             \
  X(simulation, perception, double, tracker_gate, 0.3, 0.0,                    \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: tracker: a segment joins a track predicted within this [m]")  \
  X(simulation, perception, double, tracker_window, 1.0, 0.0,                  \
    kParameterMagnitudeLimit, true,                                            \
    "Simulation: tracker: velocity fitted over this long [s]")                 \
  X(simulation, perception, double, tracker_min_speed, 0.1, 0.0,               \
    kParameterMagnitudeLimit, false,                                           \
    "Simulation: tracker: slower tracks are static (their cells stay) [m/s]")

// Solver choices that are implementation details rather than TEB parameters
// (SolverSettings; the problem file's "solver" section).
#define TEBVS_SOLVER_OPTIONS(X)                                               \
  /* Solve each round with BandedLevenbergMarquardt (teb/banded_lm.h: */      \
  /* Ceres's LM iteration on the band's banded J^T J) instead of */           \
  /* ceres::Solve on the same residual blocks. Measured on reference_A: */    \
  /* README "Benchmarks". Requires dt_bound_with_manifold; TEB-VS always */   \
  /* runs on it. */                                                           \
  X(solver, solver, bool, banded_solver, true, 0, 1, false,                   \
    "Solve classic rounds with the banded Levenberg-Marquardt (false: "       \
    "ceres::Solve); needs dt_bound_with_manifold")                            \
  /* A manifold that cannot cross dt_min (fewer Jacobian evaluations) or */   \
  /* Ceres parameter bounds. */                                               \
  X(solver, solver, bool, dt_bound_with_manifold, true, 0, 1, false,          \
    "Keep dt >= dt_min with a manifold (false: Ceres parameter bounds)")      \
  X(solver, solver, bool, dense_linear_solver, false, 0, 1, false,            \
    "ceres::Solve with dense QR instead of sparse normal Cholesky")           \
  /* Ceres's default (1e4) is close to Gauss-Newton: on a fresh band most */  \
  /* steps are rejected and later rounds stall (reference_A: 4 of 5 steps */  \
  /* rejected per round, acceleration excess 1.45 m/s^2). 1 to 10 converge */ \
  /* within 4 x 5 iterations (0.06 m/s^2). */                                 \
  X(solver, solver, double, initial_trust_region_radius, 1.0, 0.0,            \
    kParameterMagnitudeLimit, true,                                           \
    "Levenberg-Marquardt's first trust region radius in every round")         \
  /* Ceres's default is 1e-6. Ceres damps with diag(J^T J), g2o with */       \
  /* lambda * I; directions of almost no curvature (an omni robot's */        \
  /* headings) then get almost no damping and steps 10^4 times the radius. */ \
  /* 0.1 restores g2o-like behaviour: examples/omni.json acceleration */      \
  /* excess 1.14 -> 0.05 m/s^2, other examples unchanged. */                  \
  X(solver, solver, double, min_lm_diagonal, 0.1, 0.0,                        \
    kParameterMagnitudeLimit, true,                                           \
    "Floor of Levenberg-Marquardt's damping diagonal")

// The name and name-list options. The footprint's type has no flag: a
// footprint is an object whose other keys (radius, vertices, ...) depend on
// its type, so a type alone cannot make one; it is set in the problem file.
#define TEBVS_CHOICE_OPTIONS(X)                                                \
  X(method, "/method", One, true, p.method,                                    \
    EnumNames(MethodName, Method::kTebVs), nullptr,                            \
    "Planning method (tebvs solve; simulate: --planners, sweep: --methods)")   \
  X(kinematics, "/robot/kinematics", One, true, p.config.robot.kinematics,     \
    EnumNames(KinematicsName, Kinematics::kOmni), nullptr,                     \
    "Drive of the robot: its kinematic constraint and command")                \
  X(footprint_type, "/robot/footprint/type", One, false,                       \
    p.config.robot.footprint.type,                                             \
    EnumNames(FootprintTypeName, FootprintSpec::Type::kPolygon), nullptr,      \
    "Shape of the robot's footprint (file only: its other keys depend on the " \
    "type, docs/formats.md)")                                                  \
  X(prefer_rotdir, "/optimization/prefer_rotdir", One, true,                   \
    p.config.optimization.prefer_rotdir,                                       \
    EnumNames(RotDirName, RotDir::kRight), nullptr,                            \
    "Turning direction the first segments prefer (weight_prefer_rotdir; "      \
    "teb_local_planner's oscillation recovery sets it)")                       \
  X(admm_preset, "/admm/preset", One, true, p.config.admm.preset,              \
    AdmmPresetNames(), nullptr,                                                \
    "TEB-VS: paper splits the velocity limits only (ignored when admm_split "  \
    "is given)")                                                               \
  X(admm_split, "/admm/split", List, true, p.config.admm.split, FamilyNames(), \
    "a constraint family",                                                     \
    "TEB-VS: the families taking the split form; none: every family but "      \
    "forward_drive, or admm_preset's")

#endif  // TEBVS_CORE_OPTION_TABLE_H_
