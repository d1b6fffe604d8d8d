# A teb_local_planner parameter file as move_base loads it (keys under the TebLocalPlannerROS
# namespace), for a small diff-drive robot; examples/ros_params_scenario.json drives with it.
# Every key is teb_local_planner's (0.9.1); the ones tebvs does not apply are listed in the
# warning `tebvs simulate` prints (docs/parameters.md, "teb_local_planner mapping").
TebLocalPlannerROS:
  odom_topic: odom
  map_frame: map

  # Trajectory
  teb_autosize: True
  dt_ref: 0.3
  dt_hysteresis: 0.1
  global_plan_overwrite_orientation: True
  max_global_plan_lookahead_dist: 1.5
  global_plan_viapoint_sep: 0.5
  global_plan_prune_distance: 1.0
  feasibility_check_no_poses: 5

  # Robot
  max_vel_x: 0.5
  max_vel_x_backwards: 0.2
  max_vel_theta: 1.0
  acc_lim_x: 0.5
  acc_lim_theta: 1.0
  min_turning_radius: 0.0
  use_proportional_saturation: False
  footprint_model:
    type: "circular"
    radius: 0.2

  # Goal tolerance
  xy_goal_tolerance: 0.1
  yaw_goal_tolerance: 0.1
  free_goal_vel: False
  trans_stopped_vel: 0.1
  theta_stopped_vel: 0.1

  # Obstacles
  min_obstacle_dist: 0.2
  inflation_dist: 0.35
  include_costmap_obstacles: True
  costmap_obstacles_behind_robot_dist: 1.0
  costmap_converter_plugin: ""

  # Optimization
  no_inner_iterations: 5
  no_outer_iterations: 4
  optimization_activate: True
  optimization_verbose: False
  penalty_epsilon: 0.05
  weight_max_vel_x: 2
  weight_max_vel_theta: 1
  weight_acc_lim_x: 1
  weight_acc_lim_theta: 1
  weight_kinematics_nh: 1000
  weight_kinematics_forward_drive: 1
  weight_optimaltime: 1
  weight_obstacle: 50
  weight_viapoint: 1

  # Homotopy class planner
  enable_homotopy_class_planning: False

  # Recovery
  shrink_horizon_backup: True
  shrink_horizon_min_duration: 10
  oscillation_recovery: True
  oscillation_v_eps: 0.1
  oscillation_omega_eps: 0.1
  oscillation_recovery_min_duration: 10
  oscillation_filter_duration: 10
  divergence_detection_enable: False
  divergence_detection_max_chi_squared: 10
