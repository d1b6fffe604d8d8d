// The simulated robot of `tebvs simulate`: executes velocity commands at the
// control period through a first-order actuator lag with acceleration
// saturation, adds seeded Gaussian noise to the executed velocity and to the
// pose the planner is given, and integrates diff-drive (unicycle), car-like
// (bicycle) or omni kinematics. Deterministic for a given seed.
#ifndef TEBVS_SIM_ROBOT_MODEL_H_
#define TEBVS_SIM_ROBOT_MODEL_H_

#include <cstdint>
#include <random>
#include <vector>

#include "tebvs/core/options.h"
#include "tebvs/core/problem.h"
#include "tebvs/core/result.h"
#include "tebvs/core/se2.h"

namespace tebvs {

struct RobotState {
  Pose2 pose;
  double v = 0.0;  // executed velocities (with noise): what odometry sees
  double vy = 0.0;
  double omega = 0.0;
};

class SimRobot {
 public:
  SimRobot(const RobotOptions& robot, const SimulationOptions& sim,
           uint64_t seed);

  void Reset(const StartState& start);
  const RobotState& state() const { return state_; }

  // Executes `command` for one control period. The actuator state follows the
  // command with time constant actuator_time_constant (0: at once), its rate
  // of change clamped to acc_lim_x / acc_lim_y / acc_lim_theta; the executed
  // velocity is the actuator state plus N(0, v_std) / N(0, omega_std), drawn
  // once per period. Car-like robots turn with the bicycle model: the steering
  // angle atan(wheelbase omega / v) is clamped to atan(wheelbase /
  // min_turning_radius), so |omega| <= |v| / min_turning_radius; diff-drive
  // robots ignore vy. The pose is integrated in 10 midpoint steps.
  void Step(const VelocityCommand& command);

  // A command that replaces the one in effect `after` seconds into the
  // period (0 < after < control_period; sim/simulator.h, latency).
  struct CommandSwitch {
    double after = 0.0;
    VelocityCommand command;
  };
  // One control period that starts with `command` in effect and switches to
  // each of `switches` (in increasing `after`) at its time: a substep that a
  // switch falls in is split there. Without switches the same as Step().
  void Step(const VelocityCommand& command,
            const std::vector<CommandSwitch>& switches);

  // The pose the planner is given: the true pose plus N(0, pose_std) on x, y
  // and the heading.
  Pose2 MeasuredPose();

 private:
  RobotOptions robot_;
  SimulationOptions sim_;
  std::mt19937_64 rng_;
  RobotState state_;
  double act_v_ = 0.0, act_vy_ = 0.0, act_omega_ = 0.0;  // actuator state
};

}  // namespace tebvs

#endif  // TEBVS_SIM_ROBOT_MODEL_H_
