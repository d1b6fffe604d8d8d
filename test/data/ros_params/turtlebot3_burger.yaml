# Written for tebvs's tests in the shape of a TurtleBot3 navigation package's
# param/teb_local_planner_params_burger.yaml: flat (the launch file loads it into the
# move_base/TebLocalPlannerROS namespace), a circular footprint; the values are this file's own.
odom_topic: odom
map_frame: map

teb_autosize: true
dt_ref: 0.3
dt_hysteresis: 0.1
global_plan_overwrite_orientation: true
max_global_plan_lookahead_dist: 1.5
feasibility_check_no_poses: 5

max_vel_x: 0.22
max_vel_x_backwards: 0.1
max_vel_theta: 2.75
acc_lim_x: 2.5
acc_lim_theta: 3.2
min_turning_radius: 0.0

footprint_model:
  type: "circular"
  radius: 0.105

xy_goal_tolerance: 0.05
yaw_goal_tolerance: 0.17
free_goal_vel: false

min_obstacle_dist: 0.1
include_costmap_obstacles: true
costmap_obstacles_behind_robot_dist: 1.0
obstacle_poses_affected: 30
costmap_converter_plugin: ""
costmap_converter_spin_thread: true
costmap_converter_rate: 5

no_inner_iterations: 5
no_outer_iterations: 4
optimization_activate: true
optimization_verbose: false
penalty_epsilon: 0.1
weight_max_vel_x: 2
weight_max_vel_theta: 1
weight_acc_lim_x: 1
weight_acc_lim_theta: 1
weight_kinematics_nh: 1000
weight_kinematics_forward_drive: 1
weight_kinematics_turning_radius: 1
weight_optimaltime: 1
weight_obstacle: 50

enable_homotopy_class_planning: false
enable_multithreading: true
max_number_classes: 2

controller_frequency: 10.0
