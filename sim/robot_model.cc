#include "sim/robot_model.h"

#include <algorithm>
#include <cmath>

namespace tebvs {
namespace {

// One actuator channel over `dt`: first-order lag towards `target`, the rate
// clamped to `acc` (exact for the lag; the clamp is applied per substep).
double Actuate(double state, double target, double tau, double acc, double dt) {
  const double wanted =
      tau > 0 ? state + (target - state) * (1.0 - std::exp(-dt / tau)) : target;
  const double max_step = acc * dt;
  return state + std::clamp(wanted - state, -max_step, max_step);
}

}  // namespace

SimRobot::SimRobot(const RobotOptions& robot, const SimulationOptions& sim,
                   uint64_t seed)
    : robot_(robot), sim_(sim), rng_(seed) {}

void SimRobot::Reset(const StartState& start) {
  state_.pose = start.pose;
  state_.v = act_v_ = start.v;
  state_.vy = act_vy_ = robot_.kinematics == Kinematics::kOmni ? start.vy : 0.0;
  state_.omega = act_omega_ = start.omega;
}

void SimRobot::Step(const VelocityCommand& command) { Step(command, {}); }

void SimRobot::Step(const VelocityCommand& command,
                    const std::vector<CommandSwitch>& switches) {
  constexpr int kSubsteps = 10;
  const double dt = sim_.control_period;
  const double h = dt / kSubsteps;
  const double tau = sim_.actuator_time_constant;
  const bool omni = robot_.kinematics == Kinematics::kOmni;
  std::normal_distribution<double> unit(0.0, 1.0);
  // Draw the noise every period in a fixed order, whatever the std, so that
  // runs with and without noise on one channel share the other's draws.
  const double nv = unit(rng_) * sim_.v_std;
  const double nvy = omni ? unit(rng_) * sim_.v_std : 0.0;
  const double nw = unit(rng_) * sim_.omega_std;
  double x = state_.pose.x(), y = state_.pose.y(), th = state_.pose.theta();
  double v = 0.0, vy = 0.0, w = 0.0;
  const VelocityCommand* in_effect = &command;
  size_t next = 0;
  // The actuators and the pose over `len` seconds under *in_effect.
  auto advance = [&](double len) {
    const double target_vy = omni ? in_effect->vy : 0.0;
    act_v_ = Actuate(act_v_, in_effect->v, tau, robot_.acc_lim_x, len);
    act_vy_ = Actuate(act_vy_, target_vy, tau, robot_.acc_lim_y, len);
    act_omega_ =
        Actuate(act_omega_, in_effect->omega, tau, robot_.acc_lim_theta, len);
    v = act_v_ + nv;
    vy = omni ? act_vy_ + nvy : 0.0;
    w = act_omega_ + nw;
    if (robot_.kinematics == Kinematics::kCarLike) {
      const double max_w = std::abs(v) / robot_.min_turning_radius;
      w = std::clamp(w, -max_w, max_w);
    }
    const double tm = th + 0.5 * w * len;
    x += (v * std::cos(tm) - vy * std::sin(tm)) * len;
    y += (v * std::sin(tm) + vy * std::cos(tm)) * len;
    th = NormalizeAngle(th + w * len);
  };
  const double eps = 1e-9 * h;
  for (int k = 0; k < kSubsteps; ++k) {
    const double a = k * h, b = (k + 1) * h;
    // Switches at the substep's start take effect for all of it.
    while (next < switches.size() && switches[next].after <= a + eps)
      in_effect = &switches[next++].command;
    if (next == switches.size() || switches[next].after >= b - eps) {
      advance(h);  // no switch inside: exactly as without latency
      continue;
    }
    double from = a;
    while (next < switches.size() && switches[next].after < b - eps) {
      advance(switches[next].after - from);
      from = switches[next].after;
      in_effect = &switches[next++].command;
    }
    advance(b - from);
  }
  state_.pose = Pose2(x, y, th);
  state_.v = v;
  state_.vy = vy;
  state_.omega = w;
}

Pose2 SimRobot::MeasuredPose() {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double ex = unit(rng_) * sim_.pose_std;
  const double ey = unit(rng_) * sim_.pose_std;
  const double et = unit(rng_) * sim_.pose_std;
  return Pose2(state_.pose.x() + ex, state_.pose.y() + ey,
               NormalizeAngle(state_.pose.theta() + et));
}

}  // namespace tebvs
