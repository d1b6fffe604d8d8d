# Written for tebvs's tests in the shape of the TEB parameters Jackal navigation setups ship
# (under TebLocalPlannerROS:, a polygon footprint given as a string as costmap footprints are);
# the values are this file's own.
TebLocalPlannerROS:
  odom_topic: odom
  map_frame: /odom

  teb_autosize: True
  dt_ref: 0.3
  dt_hysteresis: 0.1
  max_samples: 500
  global_plan_overwrite_orientation: True
  allow_init_with_backwards_motion: False
  max_global_plan_lookahead_dist: 8.0
  feasibility_check_no_poses: 5

  max_vel_x: 1.5               # the base's controller allows 2.0 m/s
  max_vel_x_backwards: 0.5
  max_vel_theta: 2.0
  acc_lim_x: 4.0
  acc_lim_theta: 5.0
  min_turning_radius: 0.0
  footprint_model:
    type: "polygon"
    vertices: "[[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]"

  xy_goal_tolerance: 0.2
  yaw_goal_tolerance: 0.1
  free_goal_vel: False

  min_obstacle_dist: 0.25
  inflation_dist: 0.6
  include_costmap_obstacles: True
  costmap_obstacles_behind_robot_dist: 1.0
  obstacle_poses_affected: 30

  no_inner_iterations: 5
  no_outer_iterations: 4
  weight_kinematics_nh: 1000
  weight_kinematics_forward_drive: 100
  weight_obstacle: 50
  weight_dynamic_obstacle: 10

  enable_homotopy_class_planning: False
