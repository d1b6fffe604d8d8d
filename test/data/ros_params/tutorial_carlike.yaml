# Written for tebvs's tests after the documented keys of teb_local_planner_tutorials'
# cfg/carlike/teb_local_planner_params.yaml; the values are this file's own.
TebLocalPlannerROS:
 max_vel_x: 0.4
 max_vel_x_backwards: 0.2
 max_vel_theta: 0.3
 acc_lim_x: 0.5
 acc_lim_theta: 0.5
 min_turning_radius: 0.5
 wheelbase: 0.4
 cmd_angle_instead_rotvel: True
 footprint_model:
   type: "two_circles"
   front_offset: 0.2
   front_radius: 0.2
   rear_offset: 0.2
   rear_radius: 0.2
 weight_kinematics_turning_radius: 1
 weight_kinematics_forward_drive: 1
