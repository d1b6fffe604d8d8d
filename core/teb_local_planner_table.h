// teb_local_planner's parameters mapped to tebvs, one row per field of
// teb_local_planner 0.9.1's TebConfig (include/teb_local_planner/teb_config.h,
// the list kept in test/data/ros_params/teb_config_fields.txt with where it
// came from) plus the ROS parameters its plugin reads outside TebConfig
// (footprint_model). One table drives the "teb_local_planner mapping" section
// of docs/parameters.md (`tebvs params --teb_local_planner`), the reader of
// teb_local_planner YAML files (core/ros_params.h) and the test that fails
// when it and the registry disagree (test/core/teb_mapping_test.cc).
//
//   X(group, field, kind, tebvs, note)
//
// `group` is TebConfig's struct (trajectory, robot, goal_tolerance,
// obstacles, optim, hcp, recovery; "config" for its top-level fields; "ros"
// for a parameter outside TebConfig), `field` the name (also the YAML key),
// `kind` how tebvs takes it (TebMappingKind, core/ros_params.h), `tebvs` the
// registry parameter of the same meaning (kSame: the same name; kRenamed:
// another name; empty otherwise), `note` what replaces it or why it does not
// apply.
#ifndef TEBVS_CORE_TEB_LOCAL_PLANNER_TABLE_H_
#define TEBVS_CORE_TEB_LOCAL_PLANNER_TABLE_H_

// clang-format off
#define TEBVS_TEB_LOCAL_PLANNER_FIELDS(X) \
  X(config, odom_topic, kNotApplicable, "", "ROS plumbing (a topic): the measured velocity is the problem's start.v, start.omega") \
  X(config, map_frame, kNotApplicable, "", "ROS plumbing (a frame): a problem is planned in its one frame") \
  X(trajectory, teb_autosize, kSame, "teb_autosize", "") \
  X(trajectory, dt_ref, kSame, "dt_ref", "") \
  X(trajectory, dt_hysteresis, kSame, "dt_hysteresis", "") \
  X(trajectory, min_samples, kSame, "min_samples", "") \
  X(trajectory, max_samples, kSame, "max_samples", "") \
  X(trajectory, global_plan_overwrite_orientation, kSame, "global_plan_overwrite_orientation", "tebvs simulate: the local goal's heading from the global path's direction (PathFollower, sim/simulator.h)") \
  X(trajectory, allow_init_with_backwards_motion, kSame, "allow_init_with_backwards_motion", "") \
  X(trajectory, global_plan_viapoint_sep, kSame, "global_plan_viapoint_sep", "tebvs simulate: via-points along the path ahead (PlanSupervisor, teb/recovery.h); a problem file gives via_points directly") \
  X(trajectory, via_points_ordered, kSame, "via_points_ordered", "") \
  X(trajectory, max_global_plan_lookahead_dist, kRenamed, "lookahead", "tebvs simulate's local goal this far along global_path (teb_local_planner also bounds it by the local costmap; <= 0 there: not applied)") \
  X(trajectory, global_plan_prune_distance, kSame, "global_plan_prune_distance", "tebvs simulate: how far behind its progress the path is searched for the robot (PathFollower, sim/simulator.h)") \
  X(trajectory, exact_arc_length, kSame, "exact_arc_length", "in the velocity, acceleration and velocity-obstacle terms of diff-drive and car-like robots, as teb_local_planner") \
  X(trajectory, force_reinit_new_goal_dist, kSame, "force_reinit_new_goal_dist", "") \
  X(trajectory, force_reinit_new_goal_angular, kSame, "force_reinit_new_goal_angular", "") \
  X(trajectory, feasibility_check_no_poses, kSame, "feasibility_check_no_poses", "") \
  X(trajectory, feasibility_check_lookahead_distance, kSame, "feasibility_check_lookahead_distance", "the feasibility region (the poses whose collision is reported as the first poses colliding) ends before the first pose farther than this from the start; a collision anywhere on the band makes it infeasible either way") \
  X(trajectory, publish_feedback, kNotApplicable, "", "ROS plumbing (a feedback topic): the result JSON holds the trajectory, violations and stats") \
  X(trajectory, min_resolution_collision_check_angular, kReplaced, "", "the feasibility check measures the exact clearance of the footprint at the poses and between them (result min_clearance)") \
  X(trajectory, control_look_ahead_poses, kSame, "control_look_ahead_poses", "") \
  X(trajectory, prevent_look_ahead_poses_near_goal, kSame, "prevent_look_ahead_poses_near_goal", "the command's look-ahead pose is at most n - 1 - this (at least pose 1)") \
  X(robot, max_vel_x, kSame, "max_vel_x", "") \
  X(robot, max_vel_x_backwards, kSame, "max_vel_x_backwards", "") \
  X(robot, max_vel_y, kSame, "max_vel_y", "> 0 also makes the robot omni when the JSON names no kinematics") \
  X(robot, max_vel_trans, kSame, "max_vel_trans", "") \
  X(robot, max_vel_theta, kSame, "max_vel_theta", "") \
  X(robot, acc_lim_x, kSame, "acc_lim_x", "") \
  X(robot, acc_lim_y, kSame, "acc_lim_y", "") \
  X(robot, acc_lim_theta, kSame, "acc_lim_theta", "") \
  X(robot, min_turning_radius, kSame, "min_turning_radius", "> 0 also makes the robot car_like when the JSON names no kinematics") \
  X(robot, wheelbase, kSame, "wheelbase", "") \
  X(robot, cmd_angle_instead_rotvel, kReplaced, "", "a car-like robot's result has command.steering_angle (atan(wheelbase / R)) beside omega") \
  X(robot, is_footprint_dynamic, kNotApplicable, "", "each problem carries its footprint; a live loop sends a new problem per cycle") \
  X(robot, use_proportional_saturation, kSame, "use_proportional_saturation", "") \
  X(robot, transform_tolerance, kNotApplicable, "", "ROS plumbing (tf look-ups)") \
  X(goal_tolerance, yaw_goal_tolerance, kSame, "yaw_goal_tolerance", "tebvs simulate's goal test") \
  X(goal_tolerance, xy_goal_tolerance, kSame, "xy_goal_tolerance", "tebvs simulate's goal test") \
  X(goal_tolerance, free_goal_vel, kSame, "free_goal_vel", "trajectory.free_goal_vel: no acceleration term to goal.v; the last point carries the band's end velocity") \
  X(goal_tolerance, trans_stopped_vel, kSame, "trans_stopped_vel", "tebvs simulate's goal test (simulation section)") \
  X(goal_tolerance, theta_stopped_vel, kSame, "theta_stopped_vel", "tebvs simulate's goal test (simulation section)") \
  X(goal_tolerance, complete_global_plan, kSame, "complete_global_plan", "tebvs simulate's goal test (simulation section): reached only once the global path ahead is no longer than global_plan_viapoint_sep") \
  X(obstacles, min_obstacle_dist, kSame, "min_obstacle_dist", "") \
  X(obstacles, inflation_dist, kSame, "inflation_dist", "") \
  X(obstacles, dynamic_obstacle_inflation_dist, kSame, "dynamic_obstacle_inflation_dist", "") \
  X(obstacles, include_dynamic_obstacles, kSame, "include_dynamic_obstacles", "") \
  X(obstacles, include_costmap_obstacles, kReplaced, "", "the problem's map (an occupancy grid) and obstacles are what is avoided: leave map out for false") \
  X(obstacles, costmap_obstacles_behind_robot_dist, kSame, "costmap_obstacles_behind_robot_dist", "tebvs simulate's perception: costmap cells further behind the robot are not obstacles") \
  X(obstacles, obstacle_poses_affected, kSame, "obstacle_poses_affected", "with legacy_obstacle_association") \
  X(obstacles, legacy_obstacle_association, kSame, "legacy_obstacle_association", "static obstacles only (moving ones keep the default association); the nearest pose gets its term once, not three times as in teb_local_planner's loop") \
  X(obstacles, obstacle_association_force_inclusion_factor, kSame, "obstacle_association_force_inclusion_factor", "") \
  X(obstacles, obstacle_association_cutoff_factor, kSame, "obstacle_association_cutoff_factor", "") \
  X(obstacles, costmap_converter_plugin, kNotApplicable, "", "ROS plumbing (costmap_converter plugins): polygons, segments, circles and points are given directly as obstacles") \
  X(obstacles, costmap_converter_spin_thread, kNotApplicable, "", "ROS plumbing (costmap_converter plugins)") \
  X(obstacles, costmap_converter_rate, kNotApplicable, "", "ROS plumbing (costmap_converter plugins)") \
  X(obstacles, obstacle_proximity_ratio_max_vel, kSame, "obstacle_proximity_ratio_max_vel", "the velocity-dependent obstacle term (weight_velocity_obstacle_ratio)") \
  X(obstacles, obstacle_proximity_lower_bound, kSame, "obstacle_proximity_lower_bound", "the velocity-dependent obstacle term (weight_velocity_obstacle_ratio)") \
  X(obstacles, obstacle_proximity_upper_bound, kSame, "obstacle_proximity_upper_bound", "the velocity-dependent obstacle term (weight_velocity_obstacle_ratio)") \
  X(optim, no_inner_iterations, kSame, "no_inner_iterations", "") \
  X(optim, no_outer_iterations, kSame, "no_outer_iterations", "") \
  X(optim, optimization_activate, kNotApplicable, "", "a debugging switch: off, teb_local_planner returns no plan at all; a tebvs user who wants none does not call Plan()") \
  X(optim, optimization_verbose, kNotApplicable, "", "solver logging: the result's solver_history records every step") \
  X(optim, penalty_epsilon, kSame, "penalty_epsilon", "") \
  X(optim, weight_max_vel_x, kSame, "weight_max_vel_x", "") \
  X(optim, weight_max_vel_y, kSame, "weight_max_vel_y", "") \
  X(optim, weight_max_vel_theta, kSame, "weight_max_vel_theta", "") \
  X(optim, weight_acc_lim_x, kSame, "weight_acc_lim_x", "") \
  X(optim, weight_acc_lim_y, kSame, "weight_acc_lim_y", "") \
  X(optim, weight_acc_lim_theta, kSame, "weight_acc_lim_theta", "") \
  X(optim, weight_kinematics_nh, kSame, "weight_kinematics_nh", "") \
  X(optim, weight_kinematics_forward_drive, kSame, "weight_kinematics_forward_drive", "") \
  X(optim, weight_kinematics_turning_radius, kSame, "weight_kinematics_turning_radius", "") \
  X(optim, weight_optimaltime, kSame, "weight_optimaltime", "") \
  X(optim, weight_shortest_path, kSame, "weight_shortest_path", "") \
  X(optim, weight_obstacle, kSame, "weight_obstacle", "") \
  X(optim, weight_inflation, kSame, "weight_inflation", "") \
  X(optim, weight_dynamic_obstacle, kSame, "weight_dynamic_obstacle", "") \
  X(optim, weight_dynamic_obstacle_inflation, kSame, "weight_dynamic_obstacle_inflation", "") \
  X(optim, weight_velocity_obstacle_ratio, kSame, "weight_velocity_obstacle_ratio", "static obstacles associated with each segment's first pose, the start included") \
  X(optim, weight_viapoint, kSame, "weight_viapoint", "") \
  X(optim, weight_prefer_rotdir, kSame, "weight_prefer_rotdir", "acts while optimization.prefer_rotdir is left or right (teb_local_planner's oscillation recovery sets the direction)") \
  X(optim, weight_adapt_factor, kSame, "weight_adapt_factor", "") \
  X(optim, obstacle_cost_exponent, kSame, "obstacle_cost_exponent", "static obstacles' clearance penalty, as teb_local_planner (not the moving obstacles' nor the split clearance of TEB-VS)") \
  X(hcp, enable_homotopy_class_planning, kSame, "enable_homotopy_class_planning", "") \
  X(hcp, enable_multithreading, kSame, "enable_multithreading", "") \
  X(hcp, simple_exploration, kSame, "simple_exploration", "") \
  X(hcp, max_number_classes, kSame, "max_number_classes", "") \
  X(hcp, max_number_plans_in_current_class, kSame, "max_number_plans_in_current_class", "") \
  X(hcp, selection_cost_hysteresis, kSame, "selection_cost_hysteresis", "") \
  X(hcp, selection_prefer_initial_plan, kSame, "selection_prefer_initial_plan", "") \
  X(hcp, selection_obst_cost_scale, kSame, "selection_obst_cost_scale", "") \
  X(hcp, selection_viapoint_cost_scale, kSame, "selection_viapoint_cost_scale", "") \
  X(hcp, selection_alternative_time_cost, kSame, "selection_alternative_time_cost", "") \
  X(hcp, selection_dropping_probability, kSame, "selection_dropping_probability", "") \
  X(hcp, switching_blocking_period, kSame, "switching_blocking_period", "") \
  X(hcp, roadmap_graph_no_samples, kSame, "roadmap_graph_no_samples", "") \
  X(hcp, roadmap_graph_area_width, kSame, "roadmap_graph_area_width", "") \
  X(hcp, roadmap_graph_area_length_scale, kSame, "roadmap_graph_area_length_scale", "") \
  X(hcp, h_signature_prescaler, kSame, "h_signature_prescaler", "") \
  X(hcp, h_signature_threshold, kSame, "h_signature_threshold", "") \
  X(hcp, obstacle_keypoint_offset, kSame, "obstacle_keypoint_offset", "") \
  X(hcp, obstacle_heading_threshold, kSame, "obstacle_heading_threshold", "") \
  X(hcp, viapoints_all_candidates, kSame, "viapoints_all_candidates", "") \
  X(hcp, visualize_hc_graph, kNotApplicable, "", "ROS visualization (rviz markers)") \
  X(hcp, visualize_with_time_as_z_axis_scale, kNotApplicable, "", "ROS visualization (rviz markers)") \
  X(hcp, delete_detours_backwards, kSame, "delete_detours_backwards", "") \
  X(hcp, detours_orientation_tolerance, kSame, "detours_orientation_tolerance", "") \
  X(hcp, length_start_orientation_vector, kSame, "length_start_orientation_vector", "") \
  X(hcp, max_ratio_detours_duration_best_duration, kSame, "max_ratio_detours_duration_best_duration", "") \
  X(recovery, shrink_horizon_backup, kSame, "shrink_horizon_backup", "closed loop (PlanSupervisor, teb/recovery.h)") \
  X(recovery, shrink_horizon_min_duration, kSame, "shrink_horizon_min_duration", "closed loop (PlanSupervisor, teb/recovery.h)") \
  X(recovery, oscillation_recovery, kSame, "oscillation_recovery", "closed loop (PlanSupervisor, teb/recovery.h): the preferred direction sets optimization.prefer_rotdir (the weight_prefer_rotdir term)") \
  X(recovery, oscillation_v_eps, kSame, "oscillation_v_eps", "closed loop (PlanSupervisor, teb/recovery.h)") \
  X(recovery, oscillation_omega_eps, kSame, "oscillation_omega_eps", "closed loop (PlanSupervisor, teb/recovery.h)") \
  X(recovery, oscillation_recovery_min_duration, kSame, "oscillation_recovery_min_duration", "closed loop (PlanSupervisor, teb/recovery.h)") \
  X(recovery, oscillation_filter_duration, kSame, "oscillation_filter_duration", "closed loop (PlanSupervisor, teb/recovery.h): a time window, not a count of cycles") \
  X(recovery, divergence_detection_enable, kSame, "divergence_detection_enable", "") \
  X(recovery, divergence_detection_max_chi_squared, kSame, "divergence_detection_max_chi_squared", "chi-squared: twice the sum of the result's stats.cost") \
  X(ros, footprint_model, kFootprint, "footprint_type", "robot.footprint: point, circular (circle), line, two_circles, polygon with their keys")
// clang-format on

#endif  // TEBVS_CORE_TEB_LOCAL_PLANNER_TABLE_H_
