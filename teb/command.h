// The velocity command from the first poses of a band (teb_local_planner's
// getVelocityCommand): towards pose min(control_look_ahead_poses, n - 1 -
// prevent_look_ahead_poses_near_goal), at least pose 1,
// stopping earlier once the elapsed time reaches dt_ref * look_ahead; then
// saturated to the robot's limits.
#ifndef TEBVS_TEB_COMMAND_H_
#define TEBVS_TEB_COMMAND_H_

#include "tebvs/core/band.h"
#include "tebvs/core/options.h"
#include "tebvs/core/result.h"

namespace tebvs {

VelocityCommand ExtractCommand(const Band& band, const PlannerConfig& config);

// Clamps v to [-max_vel_x_backwards, max_vel_x], vy to [-max_vel_y, max_vel_y],
// omega to
// [-max_vel_theta, max_vel_theta]; omni: (v, vy) scaled into max_vel_trans.
// Car-like: the steering angle atan(wheelbase / R) with R = v / omega held >=
// min_turning_radius. With use_proportional_saturation, v, vy and omega are
// first scaled by one factor, the smallest that brings each within its limit
// (teb_local_planner's), so the command keeps its turning radius.
VelocityCommand SaturateCommand(VelocityCommand cmd, const RobotOptions& robot);

// Makes result->command safe to send (Planner::Plan calls it last): keeps the
// band's command in result->band_command; unless the plan is usable (status
// not failed, feasible, a finite command) sets result->command to zero
// velocity with safe = false and the reason.
void MakeCommandSafe(Result* result);

}  // namespace tebvs

#endif  // TEBVS_TEB_COMMAND_H_
