// Velocity command extraction and saturation.
#include "teb/command.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/trajectory.h"

namespace tebvs {

VelocityCommand ExtractCommand(const Band& band, const PlannerConfig& config) {
  VelocityCommand cmd;
  if (band.num_poses() < 2) return cmd;
  // teb_local_planner's getVelocityCommand, prevent_look_ahead_poses_near_goal
  // included (default 0: pose n - 1 at the farthest).
  int look_ahead = std::max(
      1, std::min(config.trajectory.control_look_ahead_poses,
                  band.num_poses() - 1 -
                      config.trajectory.prevent_look_ahead_poses_near_goal));
  double dt = 0.0;
  for (int k = 0; k < look_ahead; ++k) {
    dt += band.dt(k);
    if (dt >= config.trajectory.dt_ref * look_ahead) {
      look_ahead = k + 1;
      break;
    }
  }
  if (dt <= 0) return cmd;
  const double* a = band.pose(0).data();
  const double* b = band.pose(look_ahead).data();
  if (config.robot.kinematics == Kinematics::kOmni) {
    OmniVelocity(a, b, dt, &cmd.v, &cmd.vy, &cmd.omega);
  } else {
    DiffDriveVelocity(a, b, dt, &cmd.v, &cmd.omega);
  }
  return SaturateCommand(cmd, config.robot);
}

VelocityCommand SaturateCommand(VelocityCommand cmd, const RobotOptions& r) {
  if (r.use_proportional_saturation) {
    // teb_local_planner's saturateVelocity: one ratio for all, the smallest
    // (the path's curvature kept).
    auto ratio = [](double value, double lo, double hi) {
      if (value > hi && value > 0) return hi / value;
      if (value < -lo && value < 0) return -lo / value;
      return 1.0;
    };
    double k = std::min(ratio(cmd.v, r.max_vel_x_backwards, r.max_vel_x),
                        ratio(cmd.omega, r.max_vel_theta, r.max_vel_theta));
    if (r.kinematics == Kinematics::kOmni)
      k = std::min(k, ratio(cmd.vy, r.max_vel_y, r.max_vel_y));
    if (std::isfinite(k)) {
      cmd.v *= k;
      cmd.vy *= k;
      cmd.omega *= k;
    }
  }
  cmd.v = std::clamp(cmd.v, -r.max_vel_x_backwards, r.max_vel_x);
  cmd.omega = std::clamp(cmd.omega, -r.max_vel_theta, r.max_vel_theta);
  if (r.kinematics == Kinematics::kOmni) {
    cmd.vy = std::clamp(cmd.vy, -r.max_vel_y, r.max_vel_y);
    const double trans = std::hypot(cmd.v, cmd.vy);
    const double limit = EffectiveMaxVelTrans(r);
    if (trans > limit) {
      cmd.v *= limit / trans;
      cmd.vy *= limit / trans;
    }
  } else {
    cmd.vy = 0.0;
  }
  cmd.steering_angle = 0.0;
  if (r.kinematics == Kinematics::kCarLike && cmd.v != 0.0 &&
      cmd.omega != 0.0) {
    double radius = cmd.v / cmd.omega;
    if (std::abs(radius) < r.min_turning_radius) {
      radius = std::copysign(r.min_turning_radius, radius);
    }
    cmd.steering_angle = std::atan(r.wheelbase / radius);
  }
  return cmd;
}

void MakeCommandSafe(Result* result) {
  result->band_command = result->command;
  const VelocityCommand& c = result->command;
  std::string reason;
  if (result->status == PlanStatus::kFailed) {
    reason = "the plan failed";
  } else if (!result->feasible || result->status == PlanStatus::kInfeasible) {
    reason = "the plan is infeasible";
  } else if (!std::isfinite(c.v) || !std::isfinite(c.vy) ||
             !std::isfinite(c.omega) || !std::isfinite(c.steering_angle)) {
    reason = "the command is not finite";
  }
  if (reason.empty()) {
    result->command.safe = true;
    result->command.reason.clear();
    return;
  }
  if (!result->message.empty()) reason += ": " + result->message;
  result->command = VelocityCommand();
  result->command.safe = false;
  result->command.reason = std::move(reason);
}

}  // namespace tebvs
